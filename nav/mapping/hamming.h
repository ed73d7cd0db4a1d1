#pragma once
// Bits that differ between two binary descriptors: the one Hamming distance of the
// project (the map's merging, the localiser's matching, the detector benchmark's).
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

// The matchers loop over many descriptor pairs. x86-64's baseline has no POPCNT, so
// std::popcount becomes a libgcc call per word; such loops are compiled twice instead,
// with and without POPCNT, and the loader picks the one the CPU runs (an ifunc). The
// counts are integers: both clones give the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__)
#define BOOMERANG_POPCNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define BOOMERANG_POPCNT_CLONES
#endif

namespace boomerang::nav {

// Over `words` 64-bit words (a descriptor of any length, zero padded to whole words).
inline int HammingDistance(const std::uint64_t* a, const std::uint64_t* b, int words) {
  int bits = 0;
  for (int w = 0; w < words; ++w) bits += std::popcount(a[w] ^ b[w]);
  return bits;
}

// Two 32-byte ORB descriptors.
inline int HammingDistance(const std::array<std::uint8_t, 32>& a, const std::array<std::uint8_t, 32>& b) {
  std::uint64_t x[4], y[4];
  std::memcpy(x, a.data(), 32);
  std::memcpy(y, b.data(), 32);
  return HammingDistance(x, y, 4);
}

}  // namespace boomerang::nav
