// The 2D fBm noise table Noise(k, t) that jitters each line's playback rate (paper sec. 2.3).
//
// Built once by spectral synthesis: the power spectrum is |f_t|^-beta along t (so every row k
// is a 1D fBm in t) times a fast fall-off along k (so neighbouring rows are correlated).
// Values lie in [1 - amplitude, 1 + amplitude] (the paper's [0.75, 1.25]) and their mean over
// the whole table is 1, so playback keeps real time on average; single rows keep small biases
// (the DC terms of the k-frequencies), as in the paper. The table is periodic in t and in k.
#pragma once

#include <cstdint>
#include <vector>

#include "breakwave/status.hpp"
#include "breakwave/wave_settings.hpp"

namespace breakwave {

Status validate_noise_settings(const NoiseSettings& s);

class NoiseTable {
 public:
  // rows: K, the extent in k (>= 1). Deterministic for a seed.
  static Result<NoiseTable> create(const NoiseSettings& settings, uint32_t rows, uint64_t seed);

  uint32_t rows() const { return rows_; }
  uint32_t columns() const { return columns_; }
  // The stored value; value(k, t) with the mean correction is what the sampler uses.
  float stored(uint32_t row, uint32_t column) const {
    return values_[size_t(row) * columns_ + column];
  }
  // Noise(k, t) with k and t taken cyclically. The float table's mean differs from 1 by a
  // rounding residue; `mean_correction` removes it so a full cycle averages 1 to ~1e-15.
  double value(uint64_t row, uint64_t column) const {
    return double(stored(uint32_t(row % rows_), uint32_t(column % columns_))) + mean_correction_;
  }
  double mean_correction() const { return mean_correction_; }
  const std::vector<float>& values() const { return values_; }

 private:
  uint32_t rows_ = 0, columns_ = 0;
  double mean_correction_ = 0;
  std::vector<float> values_;  // row-major [row][column]
};

}  // namespace breakwave
