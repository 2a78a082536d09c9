#pragma once
// splitmix64: a seeded generator whose sequence is fixed by its definition (the standard
// library's distributions are not), so that seeded starts and samples are the same on every
// machine and library.
#include <cstddef>
#include <cstdint>

namespace wmr::study {

struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  std::size_t below(std::size_t n) { return std::size_t(uniform() * double(n)); }
};

}  // namespace wmr::study
