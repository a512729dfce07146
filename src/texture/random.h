#pragma once
// A small seeded generator (SplitMix64, Steele, Lea & Flood 2014) whose sequence is the
// same on every platform and standard library, so a seed reproduces a texture anywhere
// (std::uniform_int_distribution does not promise that).
#include <cstdint>

namespace topmod::texture_detail {

class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in 0..n-1 (n small: the modulo bias is below 2^-60).
  uint32_t below(uint32_t n) { return uint32_t(next() % n); }
  // Uniform in [0, 1).
  double unit() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }

 private:
  uint64_t state_;
};

}  // namespace topmod::texture_detail
