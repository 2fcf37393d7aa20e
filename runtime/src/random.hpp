// Small deterministic random numbers for the runtime: SplitMix64 and a stateless hash, the
// same on every platform (std:: distributions are not), no global state.
#pragma once

#include <cstdint>

namespace breakwave::detail {

inline uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// hash64 in two halves, for many hashes that share (a, b): the prefix once, then the rest.
inline uint64_t hash64_prefix(uint64_t a, uint64_t b) {
  return mix64(mix64(a + 0x9e3779b97f4a7c15ull) ^ (b + 0x632be59bd9b4e019ull));
}
inline uint64_t hash64_rest(uint64_t prefix, uint64_t c, uint64_t d) {
  return mix64(mix64(prefix ^ (c + 0x85ebca6b0e2a9c1dull)) ^ (d + 0xc2b2ae3d27d4eb4full));
}

// A stateless hash of up to four values, for per-line / per-particle random decisions.
inline uint64_t hash64(uint64_t a, uint64_t b = 0, uint64_t c = 0, uint64_t d = 0) {
  return hash64_rest(hash64_prefix(a, b), c, d);
}

// Uniform in [0, 1) with 53 random bits.
inline double unit_double(uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() { return mix64(state_ += 0x9e3779b97f4a7c15ull); }
  double uniform() { return unit_double(next()); }

 private:
  uint64_t state_;
};

}  // namespace breakwave::detail
