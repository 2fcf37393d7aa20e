#include "noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace breakwave {
namespace {

NoiseTable make(float beta, uint32_t rows = 64, uint64_t seed = 7, uint32_t T = 1024) {
  NoiseSettings s;
  s.beta = beta;
  s.table_length = T;
  auto r = NoiseTable::create(s, rows, seed);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.value();
}

// Least-squares slope of log(power) against log(f) over f in [f0, f1], the periodogram
// averaged over all rows (each row minus its mean).
double spectral_slope(const NoiseTable& t, uint32_t f0, uint32_t f1) {
  const uint32_t T = t.columns();
  std::vector<double> power(f1 + 1, 0.0);
  for (uint32_t k = 0; k < t.rows(); ++k) {
    double mean = 0;
    for (uint32_t i = 0; i < T; ++i) mean += t.stored(k, i);
    mean /= T;
    for (uint32_t f = f0; f <= f1; ++f) {
      double re = 0, im = 0;
      for (uint32_t i = 0; i < T; ++i) {
        const double a = 2 * std::numbers::pi * f * i / T, v = t.stored(k, i) - mean;
        re += v * std::cos(a);
        im += v * std::sin(a);
      }
      power[f] += re * re + im * im;
    }
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (uint32_t f = f0; f <= f1; ++f) {
    const double x = std::log(double(f)), y = std::log(power[f]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    n += 1;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(Noise, ValuesInRangeAndTableMeanIsOne) {
  for (float beta : {0.0f, 1.0f, 2.0f, 3.0f}) {
    NoiseTable t = make(beta);
    long double sum = 0;
    double lo = 10, hi = -10;
    for (uint32_t k = 0; k < t.rows(); ++k)
      for (uint32_t i = 0; i < t.columns(); ++i) {
        const double v = t.value(k, i);
        sum += v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    EXPECT_GE(lo, 0.75 - 1e-6) << beta;
    EXPECT_LE(hi, 1.25 + 1e-6) << beta;
    EXPECT_GT(hi - lo, 0.4) << "the range is used";
    EXPECT_NEAR(double(sum / (long double)(t.rows() * t.columns())), 1.0, 1e-12) << beta;
  }
}

TEST(Noise, RowsKeepTheirOwnSmallBiases) {
  NoiseTable t = make(2.0f);
  double spread = 0;
  for (uint32_t k = 0; k < t.rows(); ++k) {
    double m = 0;
    for (uint32_t i = 0; i < t.columns(); ++i) m += t.value(k, i);
    spread = std::max(spread, std::abs(m / t.columns() - 1.0));
  }
  EXPECT_GT(spread, 1e-4);
  EXPECT_LT(spread, 0.25);
}

TEST(Noise, SpectralSlopeMatchesBetaOverADecade) {
  for (float beta : {0.0f, 1.0f, 2.0f, 3.0f}) {
    NoiseTable t = make(beta);
    const double slope = spectral_slope(t, 8, 80);
    std::printf("beta %.1f: measured spectral slope %.3f over f = 8 .. 80\n", beta, slope);
    EXPECT_NEAR(slope, -double(beta), 0.3) << "beta " << beta;
  }
}

TEST(Noise, NeighbouringRowsAreCorrelatedAndTheTableIsCyclicInK) {
  NoiseTable t = make(2.0f, 64);
  const auto corr = [&](uint32_t a, uint32_t b) {
    double ma = 0, mb = 0;
    const uint32_t T = t.columns();
    for (uint32_t i = 0; i < T; ++i) {
      ma += t.stored(a, i);
      mb += t.stored(b, i);
    }
    ma /= T;
    mb /= T;
    double sab = 0, saa = 0, sbb = 0;
    for (uint32_t i = 0; i < T; ++i) {
      const double x = t.stored(a, i) - ma, y = t.stored(b, i) - mb;
      sab += x * y;
      saa += x * x;
      sbb += y * y;
    }
    return sab / std::sqrt(saa * sbb);
  };
  double near = 0, far = 0, wrap = 0;
  for (uint32_t k = 0; k < 64; ++k) {
    near += corr(k, (k + 1) % 64);
    far += std::abs(corr(k, (k + 32) % 64));
  }
  wrap = corr(63, 0);
  EXPECT_GT(near / 64, 0.5);
  EXPECT_LT(far / 64, near / 64 - 0.3);
  EXPECT_GT(wrap, 0.3) << "row K-1 neighbours row 0";
}

TEST(Noise, SameSeedSameFieldOtherSeedOtherField) {
  EXPECT_EQ(make(2.0f, 20, 5).values(), make(2.0f, 20, 5).values());
  EXPECT_NE(make(2.0f, 20, 5).values(), make(2.0f, 20, 6).values());
}

TEST(Noise, OutOfRangeSettingsAreRefused) {
  const auto refused = [](NoiseSettings s) {
    auto r = NoiseTable::create(s, 16, 1);
    return !r.ok() && r.status().code() == StatusCode::invalid_argument &&
           !r.status().message().empty();
  };
  NoiseSettings s;
  s.beta = -0.5f;
  EXPECT_TRUE(refused(s));
  s = {};
  s.beta = std::nanf("");
  EXPECT_TRUE(refused(s));
  s = {};
  s.table_length = 1000;
  EXPECT_TRUE(refused(s));
  s = {};
  s.table_length = 8;
  EXPECT_TRUE(refused(s));
  s = {};
  s.octaves = 0;
  EXPECT_TRUE(refused(s));
  s = {};
  s.amplitude = 0.7f;
  EXPECT_TRUE(refused(s));
  EXPECT_FALSE(NoiseTable::create(NoiseSettings{}, 0, 1).ok());
  EXPECT_TRUE(NoiseTable::create(NoiseSettings{}, 1, 1).ok());
}

}  // namespace
}  // namespace breakwave
