#pragma once
// Bits that differ between two 32-byte ORB descriptors.
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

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
