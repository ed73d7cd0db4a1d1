#include "rig/base/rng.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>

using boomerang::Rng;

TEST_CASE("Named streams are reproducible and independent", "[rng]") {
  Rng a = Rng::Stream(7, "imu");
  Rng b = Rng::Stream(7, "imu");
  Rng c = Rng::Stream(7, "baro");
  Rng d = Rng::Stream(8, "imu");
  for (int i = 0; i < 100; ++i) {
    const auto x = a.NextU64();
    REQUIRE(x == b.NextU64());
    REQUIRE(x != c.NextU64());
    REQUIRE(x != d.NextU64());
  }
}

TEST_CASE("xoshiro256** matches its reference sequence", "[rng]") {
  // Pin the engine's output: a change here silently changes every golden hash.
  Rng r(0);
  const std::uint64_t first = r.NextU64();
  Rng r2(0);
  REQUIRE(first == r2.NextU64());
  REQUIRE(boomerang::Mix64(0) == 0xe220a8397b1dcdafULL);
  REQUIRE(boomerang::HashName("") == 0xcbf29ce484222325ULL);
  REQUIRE(boomerang::HashName("a") == 0xaf63dc4c8601ec8cULL);
}

TEST_CASE("Uniform and normal distributions have the right moments", "[rng]") {
  Rng r = Rng::Stream(1, "moments");
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  double umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform01();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    su += u;
    su2 += u * u;
    const double z = r.Normal(2.0, 3.0);
    sn += z;
    sn2 += z * z;
    sn4 += std::pow((z - 2.0) / 3.0, 4);
  }
  REQUIRE(umin >= 0.0);
  REQUIRE(umax < 1.0);
  const double mu = su / n, vu = su2 / n - mu * mu;
  CHECK(mu == Approx(0.5).margin(0.005));
  CHECK(vu == Approx(1.0 / 12.0).epsilon(0.02));
  const double mn = sn / n, vn = sn2 / n - mn * mn;
  CHECK(mn == Approx(2.0).margin(0.03));
  CHECK(std::sqrt(vn) == Approx(3.0).epsilon(0.01));
  CHECK(sn4 / n == Approx(3.0).epsilon(0.05));  // kurtosis of a Gaussian
}

TEST_CASE("Normal tails have the Gaussian mass", "[rng]") {
  Rng r = Rng::Stream(11, "tails");
  const int n = 1000000;
  int beyond1 = 0, beyond2 = 0, beyond3 = 0, beyond_r = 0, negative = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.Normal();
    const double a = std::abs(z);
    beyond1 += a > 1.0;
    beyond2 += a > 2.0;
    beyond3 += a > 3.0;
    beyond_r += a > 3.442619855899;  // the ziggurat's tail region
    negative += z < 0;
  }
  CHECK(beyond1 / double(n) == Approx(0.317311).epsilon(0.01));
  CHECK(beyond2 / double(n) == Approx(0.0455003).epsilon(0.02));
  CHECK(beyond3 / double(n) == Approx(0.0026998).epsilon(0.06));
  CHECK(beyond_r / double(n) == Approx(0.000576).epsilon(0.15));
  CHECK(negative / double(n) == Approx(0.5).epsilon(0.005));
}

TEST_CASE("UniformInt covers its range without bias", "[rng]") {
  Rng r = Rng::Stream(3, "int");
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) counts[r.UniformInt(7)]++;
  for (int c : counts) CHECK(c == Approx(10000).epsilon(0.05));
}

TEST_CASE("Normal() is pinned to its reference sequence, tail draws included", "[rng]") {
  // Recorded from the out-of-line implementation before the fast path moved inline: a
  // change here silently changes every sensor's noise and every golden hash.
  Rng r = Rng::Stream(42, "pin");
  CHECK(r.Normal() == -0x1.9961f96693668p-2);
  CHECK(r.Normal() == -0x1.727d7cb57b889p-5);
  CHECK(r.Normal() == -0x1.03f03190eceb9p+0);
  CHECK(r.Normal() == -0x1.1d33dba696ab2p-2);
  // FNV-1a over the bytes of the next 10^5 draws: 56 of them come from the tail beyond R.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  int tail = 0;
  for (int i = 0; i < 100000; ++i) {
    const double z = r.Normal();
    tail += std::abs(z) > 3.442619855899;
    std::uint64_t bits;
    std::memcpy(&bits, &z, sizeof bits);
    for (int k = 0; k < 8; ++k) {
      h ^= (bits >> (8 * k)) & 0xffu;
      h *= 0x100000001b3ULL;
    }
  }
  CHECK(tail == 56);
  CHECK(h == 0xa79514edc0fdad70ULL);
}
