// fBm noise table by spectral synthesis (Saupe 1988, "Algorithms for random fractals"):
// random phases, amplitudes sqrt(P(f)), an inverse FFT along t per k-frequency, then a direct
// sum over the few k-frequencies (rows need not be a power of two, so any K works).
#include "noise.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "random.hpp"

namespace breakwave {

namespace {

using cplx = std::complex<double>;

// k-frequencies kept: |f_k| <= this. Power falls as (1 + |f_k|)^-2, so rows a few apart
// are strongly correlated and far rows nearly independent.
constexpr int kMaxRowFrequency = 8;
// Amplitude of the rows' own constant biases relative to the f_t = 1 component: small, as in
// the paper (about +-1% of the rate), so lines drift apart slowly until dk mixes them.
constexpr double kRowBias = 0.15;

// In-place iterative radix-2 inverse DFT (unnormalised), n a power of two.
void inverse_fft(std::vector<cplx>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const double ang = 2 * std::numbers::pi / double(len);
    const cplx wl(std::cos(ang), std::sin(ang));
    for (size_t i = 0; i < n; i += len) {
      cplx w(1);
      for (size_t j = 0; j < len / 2; ++j) {
        const cplx u = a[i + j], v = a[i + j + len / 2] * w;
        a[i + j] = u + v;
        a[i + j + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

bool power_of_two(uint32_t v) { return v && !(v & (v - 1)); }

}  // namespace

Status validate_noise_settings(const NoiseSettings& s) {
  const auto bad = [](std::string m) { return Status(StatusCode::invalid_argument, std::move(m)); };
  if (!(s.beta >= 0.0f && s.beta <= 4.0f)) return bad("noise.beta must be in [0, 4]");
  if (s.octaves < 1 || s.octaves > 16) return bad("noise.octaves must be in [1, 16]");
  if (!power_of_two(s.table_length) || s.table_length < 16 || s.table_length > 65536)
    return bad("noise.table_length must be a power of two in [16, 65536]");
  if (!(s.amplitude >= 0.0f && s.amplitude <= 0.5f))
    return bad("noise.amplitude must be in [0, 0.5]");
  return {};
}

Result<NoiseTable> NoiseTable::create(const NoiseSettings& settings, uint32_t rows, uint64_t seed) {
  if (Status s = validate_noise_settings(settings); !s.ok()) return s;
  if (rows < 1) return Status(StatusCode::invalid_argument, "noise table needs at least one row");
  try {
    const uint32_t T = settings.table_length;
    const int max_fk = std::min<int>(kMaxRowFrequency, int((rows - 1) / 2));
    const uint32_t max_ft =
        std::min<uint32_t>(T / 2, 1u << std::min<uint32_t>(settings.octaves, 16));
    detail::SplitMix64 rng(seed ^ 0x6e6f697365ull);  // "noise"

    // One complex time series per k-frequency: c_fk(t) = sum_ft A e^{i(2 pi ft t / T + phi)}.
    std::vector<std::vector<cplx>> series;
    for (int fk = -max_fk; fk <= max_fk; ++fk) {
      std::vector<cplx> spec(T);
      const double row_gain = 1.0 / (1.0 + std::abs(fk));  // sqrt of (1+|fk|)^-2
      for (uint32_t ft = 0; ft <= max_ft; ++ft) {
        const double phase = 2 * std::numbers::pi * rng.uniform();
        // ft = 0 with fk != 0: the rows' own small biases (sum to zero over k).
        if (ft == 0 && fk == 0) continue;
        const double a =
            row_gain * (ft == 0 ? kRowBias : std::pow(double(ft), -0.5 * settings.beta));
        spec[ft] = std::polar(a, phase);
      }
      inverse_fft(spec);
      series.push_back(std::move(spec));
    }

    std::vector<double> field(size_t(rows) * T);
    for (uint32_t k = 0; k < rows; ++k) {
      for (int fk = -max_fk; fk <= max_fk; ++fk) {
        const double ang = 2 * std::numbers::pi * double(fk) * double(k) / double(rows);
        const cplx rot(std::cos(ang), std::sin(ang));
        const std::vector<cplx>& c = series[size_t(fk + max_fk)];
        double* row = &field[size_t(k) * T];
        for (uint32_t t = 0; t < T; ++t) row[t] += (c[t] * rot).real();
      }
    }

    // Zero mean (analytically already zero; removes round-off), then scale into the range.
    double mean = 0;
    for (double v : field) mean += v;
    mean /= double(field.size());
    double peak = 0;
    for (double& v : field) peak = std::max(peak, std::abs(v -= mean));
    const double scale = peak > 0 ? double(settings.amplitude) / peak : 0.0;

    NoiseTable table;
    table.rows_ = rows;
    table.columns_ = T;
    table.values_.resize(field.size());
    long double stored_mean = 0;  // long double: the correction must be exact to ~1e-15
    for (size_t i = 0; i < field.size(); ++i) {
      const double v =
          std::clamp(1.0 + field[i] * scale, 1.0 - settings.amplitude, 1.0 + settings.amplitude);
      table.values_[i] = float(v);
      stored_mean += (long double)table.values_[i];
    }
    table.mean_correction_ = double(1.0L - stored_mean / (long double)field.size());
    return table;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory building the noise table");
  }
}

}  // namespace breakwave
