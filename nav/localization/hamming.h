#pragma once
// Bits that differ between two 32-byte ORB descriptors.
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

// The matchers loop over many descriptor pairs. x86-64's baseline has no POPCNT, so
// std::popcount becomes a libgcc call per word; the loops are compiled twice instead,
// with and without POPCNT, and the loader picks the one the CPU runs (an ifunc). The
// counts are integers: both clones give the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__)
#define BOOMERANG_POPCNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define BOOMERANG_POPCNT_CLONES
#endif

namespace boomerang::nav {

inline int HammingDistance(const std::array<std::uint8_t, 32>& a, const std::array<std::uint8_t, 32>& b) {
  int bits = 0;
  for (int w = 0; w < 4; ++w) {
    std::uint64_t x, y;
    std::memcpy(&x, a.data() + 8 * w, 8);
    std::memcpy(&y, b.data() + 8 * w, 8);
    bits += std::popcount(x ^ y);
  }
  return bits;
}

}  // namespace boomerang::nav
