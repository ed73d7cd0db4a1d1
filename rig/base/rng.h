#pragma once
// Named, seeded random streams (OpenVINS style). Every consumer of randomness owns one
// stream derived from (trial seed, stream name), so adding a sensor never shifts the
// noise of another. The engine is xoshiro256**; the distributions are written here
// because the standard library's differ between implementations.
//
// The engine and the ziggurat's fast path are inline: the sensors and the turbulence draw
// 15 normals per physics tick, and a call per draw cost as much as the draw.
#include <array>
#include <cstdint>
#include <string_view>

namespace boomerang {

namespace rng_detail {
// Ziggurat tables for the standard normal (Marsaglia & Tsang 2000, 128 layers). Built
// once from exp/log (rng.cpp); the same binary and libm give the same tables.
struct ZigguratTables {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;       // start of the tail
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer
  std::array<std::int64_t, kLayers> k{};
  std::array<double, kLayers> w{};
  std::array<double, kLayers> f{};
  ZigguratTables();
};

inline const ZigguratTables& Ziggurat() {
  static const ZigguratTables tables;
  return tables;
}
}  // namespace rng_detail

class Rng {
 public:
  // A stream for `name` under `seed`: the same pair always gives the same sequence.
  static Rng Stream(std::uint64_t seed, std::string_view name);

  explicit Rng(std::uint64_t seed);

  std::uint64_t NextU64() {
    const std::uint64_t result = RotL(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = RotL(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // Standard normal by Marsaglia and Tsang's ziggurat (2000), 128 layers: about 98.8 %
  // of draws cost one table look-up and a multiply, the rest fall back to exact
  // rejection (NormalTail, out of line).
  double Normal() {
    using rng_detail::ZigguratTables;
    const ZigguratTables& z = rng_detail::Ziggurat();
    // Layer index and the signed 32-bit abscissa from separate bits of one draw.
    const std::uint64_t u = NextU64();
    const int iz = static_cast<int>(u & (ZigguratTables::kLayers - 1));
    const std::int64_t hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(u >> 32));
    if ((hz < 0 ? -hz : hz) < z.k[iz]) return static_cast<double>(hz) * z.w[iz];
    return NormalTail(hz, iz);
  }
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }
  // Uniform integer in [0, n) without modulo bias.
  std::uint64_t UniformInt(std::uint64_t n);

 private:
  static std::uint64_t RotL(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  double NormalTail(std::int64_t hz, int iz);
  std::array<std::uint64_t, 4> s_{};
};

// 64-bit FNV-1a of a string, used to name streams.
std::uint64_t HashName(std::string_view name);
// SplitMix64 finaliser: a good 64-bit mixer.
std::uint64_t Mix64(std::uint64_t x);

}  // namespace boomerang
