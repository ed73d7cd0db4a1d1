#include "rig/base/rng.h"

#include <cmath>

namespace boomerang {

namespace rng_detail {

ZigguratTables::ZigguratTables() {
  const double m1 = 2147483648.0;  // 2^31
  double dn = kR, tn = dn;
  const double q = kV / std::exp(-0.5 * dn * dn);
  k[0] = static_cast<std::int64_t>((dn / q) * m1);
  k[1] = 0;
  w[0] = q / m1;
  w[kLayers - 1] = dn / m1;
  f[0] = 1.0;
  f[kLayers - 1] = std::exp(-0.5 * dn * dn);
  for (int i = kLayers - 2; i >= 1; --i) {
    dn = std::sqrt(-2.0 * std::log(kV / dn + std::exp(-0.5 * dn * dn)));
    k[i + 1] = static_cast<std::int64_t>((dn / tn) * m1);
    tn = dn;
    f[i] = std::exp(-0.5 * dn * dn);
    w[i] = dn / m1;
  }
}

}  // namespace rng_detail

std::uint64_t HashName(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng Rng::Stream(std::uint64_t seed, std::string_view name) { return Rng(Mix64(seed) ^ HashName(name)); }

Rng::Rng(std::uint64_t seed) {
  // Seed the four words from SplitMix64, as the xoshiro authors recommend.
  std::uint64_t x = seed;
  for (auto& word : s_) {
    x += 0x9e3779b97f4a7c15ULL;
    word = Mix64(x);
  }
}

double Rng::NormalTail(std::int64_t hz, int iz) {
  using rng_detail::ZigguratTables;
  const ZigguratTables& z = rng_detail::Ziggurat();
  for (;;) {
    const double x = static_cast<double>(hz) * z.w[iz];
    if (iz == 0) {  // the tail beyond R, by Marsaglia's exponential method
      double tx, ty;
      do {
        tx = -std::log(1.0 - Uniform01()) / ZigguratTables::kR;
        ty = -std::log(1.0 - Uniform01());
      } while (ty + ty < tx * tx);
      return hz > 0 ? ZigguratTables::kR + tx : -ZigguratTables::kR - tx;
    }
    if (z.f[iz] + Uniform01() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x)) return x;
    const std::uint64_t u = NextU64();
    iz = static_cast<int>(u & (ZigguratTables::kLayers - 1));
    hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(u >> 32));
    if ((hz < 0 ? -hz : hz) < z.k[iz]) return static_cast<double>(hz) * z.w[iz];
  }
}

std::uint64_t Rng::UniformInt(std::uint64_t n) {
  if (n == 0) return 0;
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x;
  do {
    x = NextU64();
  } while (x >= limit);
  return x % n;
}

}  // namespace boomerang
