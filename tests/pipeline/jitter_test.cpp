// Outline jitter with and without sub-cell refinement, on a synthetic progressive wave whose
// particles move smoothly through the grid with a per-frame random disorder (as MPS
// particles do). Prints the table reported in docs/performance.md and checks that the
// refinement measurably reduces frame-to-frame jitter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "breakwave/bake/pipeline/outline.hpp"
#include "breakwave/bake/pipeline/outline_profile.hpp"
#include "synthetic.hpp"

namespace breakwave::bake {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kL0 = 0.02, kDepth = 0.24, kLength = 3.0, kAmp = 0.04;
constexpr double kPeriod = 1.3, kWaveLength = 1.6, kInterval = 1.0 / 120;

double eta(double x, double t) { return kDepth + kAmp * std::sin(2 * kPi * (x / kWaveLength - t / kPeriod)); }

// Columns of particles stretched to fill 0 .. eta - l0/2 (the free surface is l0/2 above
// the top particle), swaying with the wave's orbital motion, plus Gaussian disorder.
void wave_frame(double t, double sigma, std::mt19937& rng, ParticleFrame& f) {
  f = {};
  f.l0 = kL0;
  f.time = t;
  std::normal_distribution<double> noise(0.0, sigma * kL0);
  const int columns = static_cast<int>(kLength / kL0);
  for (int i = 0; i < columns; ++i) {
    const double x_rest = (i + 0.3) * kL0;
    const double sway = 0.5 * kAmp * std::cos(2 * kPi * (x_rest / kWaveLength - t / kPeriod));
    const double x = x_rest + sway;
    const double top = eta(x, t) - 0.5 * kL0;
    const int rows = static_cast<int>(std::lround(kDepth / kL0));
    for (int j = 0; j <= rows; ++j) {
      const double y = top * j / rows;
      testing::add_particle(f, ParticleType::fluid, x + noise(rng), y + noise(rng));
    }
  }
  testing::wall_line(f, -kL0, -kL0, -kL0, 0.5);
  testing::wall_line(f, kLength + kL0, -kL0, kLength + kL0, 0.5);
  testing::wall_line(f, 0, -kL0, kLength, -kL0);
}

struct Jitter {
  double error_rms = 0;   // RMS of outline height - true surface, its mean removed [m]
  double jitter_rms = 0;  // RMS second time difference of that error / sqrt(6) [m]
};

Jitter measure(const OutlineSettings& settings, double sigma) {
  OutlineExtractor ex(settings);
  std::mt19937 rng(7);
  ParticleFrame f;
  std::vector<Vec2f> outline;
  const ProfileSampling sampling{0.2f, static_cast<float>(kL0 / 2)};
  const size_t samples = static_cast<size_t>((kLength - 0.4) / (kL0 / 2));
  std::vector<float> top(samples), low(samples);
  const int frames = static_cast<int>(2 * kPeriod / kInterval);
  std::vector<std::vector<double>> err(static_cast<size_t>(frames), std::vector<double>(samples));
  double mean = 0;
  for (int k = 0; k < frames; ++k) {
    const double t = k * kInterval;
    wave_frame(t, sigma, rng, f);
    EXPECT_TRUE(ex.extract(f, outline).ok());
    sample_profile(outline, sampling, top, low);
    for (size_t i = 0; i < samples; ++i) {
      const double x = sampling.x0 + static_cast<double>(i) * sampling.dx;
      err[static_cast<size_t>(k)][i] = top[i] - eta(x, t);
      mean += err[static_cast<size_t>(k)][i];
    }
  }
  mean /= static_cast<double>(frames) * static_cast<double>(samples);
  double e2 = 0, j2 = 0;
  size_t ne = 0, nj = 0;
  for (size_t k = 0; k < err.size(); ++k)
    for (size_t i = 0; i < samples; ++i) {
      e2 += (err[k][i] - mean) * (err[k][i] - mean);
      ++ne;
      if (k >= 1 && k + 1 < err.size()) {
        const double d2 = err[k + 1][i] - 2 * err[k][i] + err[k - 1][i];
        j2 += d2 * d2;
        ++nj;
      }
    }
  return {std::sqrt(e2 / static_cast<double>(ne)), std::sqrt(j2 / static_cast<double>(nj) / 6)};
}

TEST(OutlineJitter, RefinementReducesJitter) {
  std::printf("outline jitter, synthetic wave (l0 = %.3f m, a = %.3f m, %d frames at 1/120 s)\n", kL0, kAmp,
              static_cast<int>(2 * kPeriod / kInterval));
  std::printf("%-10s %-8s %-10s %14s %14s\n", "mode", "smooth", "disorder", "error_rms/l0", "jitter_rms/l0");
  for (double sigma : {0.0, 0.05, 0.1}) {
    // [mode][smooth]; modes: grid, refined bilinear, refined quadratic.
    Jitter result[3][2];
    const char* names[3] = {"grid", "bilinear", "quadratic"};
    for (int mode = 0; mode < 3; ++mode)
      for (int smooth = 0; smooth < 2; ++smooth) {
        OutlineSettings s;
        s.refine = mode > 0;
        s.splat = mode == 2 ? OutlineSplat::quadratic : OutlineSplat::bilinear;
        s.smoothing.iterations = smooth ? 4 : 0;
        result[mode][smooth] = measure(s, sigma);
        std::printf("%-10s %-8s %-10.2f %14.4f %14.4f\n", names[mode], smooth ? "taubin4" : "off", sigma,
                    result[mode][smooth].error_rms / kL0, result[mode][smooth].jitter_rms / kL0);
      }
    // The claim the refinement is kept for: less jitter, with or without the smoothing pass.
    for (int mode = 1; mode < 3; ++mode) {
      EXPECT_LT(result[mode][1].jitter_rms, 0.75 * result[0][1].jitter_rms) << names[mode] << ", disorder " << sigma;
      EXPECT_LT(result[mode][0].jitter_rms, 0.75 * result[0][0].jitter_rms) << names[mode] << ", disorder " << sigma;
      EXPECT_LT(result[mode][1].error_rms, result[0][1].error_rms) << names[mode] << ", disorder " << sigma;
    }
  }
}

}  // namespace
}  // namespace breakwave::bake
