#include <catch2/catch.hpp>

#include "rig/bus.h"
#include "rig/clock.h"
#include "rig/rate.h"
#include "rig/state_hash.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

using namespace boomerang::rig;

TEST_CASE("Clock counts integer ticks", "[clock]") {
  Clock c(1000);
  CHECK(c.tick_ns() == 1'000'000);
  for (int i = 0; i < 123456; ++i) c.Advance();
  CHECK(c.now() == 123'456'000'000LL);  // exact: no float accumulation
  CHECK(c.TicksFor(2.5) == 2500);
  CHECK_THROWS_AS(Clock(0), std::invalid_argument);
  CHECK_THROWS_AS(Clock(3), std::invalid_argument);  // 1e9/3 is not whole
}

TEST_CASE("Task rates must divide the physics rate", "[scheduler]") {
  CHECK(TaskRate("imu", 1000, 1000).period_ticks() == 1);
  CHECK(TaskRate("gps", 10, 1000).period_ticks() == 100);
  CHECK(TaskRate("camera", 20, 1000).period_ticks() == 50);
  CHECK_THROWS_WITH(TaskRate("baro", 300, 1000), "baro rate 300 Hz does not divide the physics rate 1000 Hz");
  CHECK_THROWS_AS(TaskRate("x", 2000, 1000), RateError);
  CHECK_THROWS_AS(TaskRate("x", 0, 1000), RateError);
  CHECK_THROWS_AS(TaskRate("x", -5, 1000), RateError);
}

TEST_CASE("A task runs exactly at its period and phase", "[scheduler]") {
  TaskRate r("gps", 10, 1000, 3);
  int runs = 0;
  for (int tick = 0; tick < 1000; ++tick) {
    if (r.Due(tick)) {
      CHECK(tick % 100 == 3);
      ++runs;
    }
  }
  CHECK(runs == 10);
}

TEST_CASE("Due agrees with the modulo for every period, phase and tick", "[scheduler]") {
  // Due tests divisibility by multiplying with the period's inverse; check it against
  // the plain definition on periods with and without odd and power-of-two parts.
  auto check = [](const TaskRate& r, std::int64_t phase, std::int64_t from, std::int64_t to) {
    const std::int64_t period = r.period_ticks();
    for (std::int64_t tick = from; tick < to; ++tick) {
      const bool want = tick >= phase && (tick - phase) % period == 0;
      if (r.Due(tick) != want) {
        FAIL_CHECK("period " << period << " phase " << phase << " tick " << tick);
        return;
      }
    }
  };
  for (int period = 1; period <= 300; ++period) {
    for (std::int64_t phase : {0, 1, 7, 299}) {
      const TaskRate r("t", 1.0, period, phase);  // 1 Hz on a `period` Hz clock
      const std::int64_t ph = phase % period;
      check(r, ph, 0, 2000);
      check(r, ph, (std::int64_t{1} << 32) - 700, (std::int64_t{1} << 32) + 700);
      check(r, ph, std::numeric_limits<std::int64_t>::max() - 1500, std::numeric_limits<std::int64_t>::max());
    }
  }
  for (int rate : {1000, 500, 250, 200, 125, 100, 50, 40, 25, 20, 10, 8, 5, 4, 2, 1}) {
    check(TaskRate("t", rate, 1000), 0, 0, 20000);
  }
  CHECK_FALSE(TaskRate().Due(0));
  CHECK_FALSE(TaskRate("t", 10, 1000, 5).Due(4));  // before its phase
}

TEST_CASE("Bus delivers after the latency, in publication order", "[bus]") {
  Topic<int> t("/drone/gps/fix", 50, 8);
  t.Publish(1, 0);
  t.Publish(2, 10);
  std::vector<int> got;
  auto sink = [&](int v) { got.push_back(v); };
  t.Deliver(49, sink);
  CHECK(got.empty());
  t.Deliver(50, sink);
  CHECK(got == std::vector<int>{1});
  t.Deliver(100, sink);
  CHECK(got == std::vector<int>{1, 2});
  CHECK(t.last() == 2);
  for (int i = 0; i < 8; ++i) t.Publish(i, 200);
  CHECK_THROWS_AS(t.Publish(9, 200), std::logic_error);  // full: a bug, never silent loss
}

TEST_CASE("Bus keeps the order and the latency across the ring's wrap-around", "[bus]") {
  Topic<int> t("/x", 2, 5);  // a ring of 5 slots, wrapped many times below
  int published = 0;
  std::vector<int> got;
  for (std::int64_t tick = 0; tick < 300; ++tick) {
    for (int k = 0; k < 1 + tick % 2; ++k) t.Publish(published++, tick);  // 1, 2, 1, 2, ...
    t.Deliver(tick, [&](int v) {
      // Message v went out at tick (2 v + 1) / 3 (one per even tick, two per odd one).
      CHECK(tick - (2 * v + 1) / 3 == 2);
      got.push_back(v);
    });
  }
  REQUIRE(got.size() == static_cast<std::size_t>(published - 3));  // the last 3 still in flight
  for (std::size_t i = 0; i < got.size(); ++i) REQUIRE(got[i] == static_cast<int>(i));
  CHECK(t.published() == static_cast<std::uint64_t>(published));
}

TEST_CASE("State hash: every word, every bit and the word count matter", "[hash]") {
  // The words go round-robin into four lanes: a difference must show whichever lane it
  // lands in, and swapping two words (adjacent: different lanes; four apart: same lane) too.
  std::vector<double> words;
  for (int i = 0; i < 37; ++i) words.push_back(std::sin(0.1 * i) * 100.0);
  auto hash_of = [](const std::vector<double>& w) {
    StateHash h;
    for (double v : w) h.Add(v);
    return h.value();
  };
  const std::uint64_t ref = hash_of(words);
  for (std::size_t i = 0; i < words.size(); ++i) {
    for (int bit : {0, 31, 52, 63}) {
      std::vector<double> w = words;
      std::uint64_t b;
      std::memcpy(&b, &w[i], sizeof b);
      b ^= std::uint64_t{1} << bit;
      std::memcpy(&w[i], &b, sizeof b);
      REQUIRE(hash_of(w) != ref);
    }
    for (std::size_t j : {i + 1, i + 4}) {
      if (j >= words.size()) continue;
      std::vector<double> w = words;
      std::swap(w[i], w[j]);
      REQUIRE(hash_of(w) != ref);
    }
  }
  // Two sign flips must not cancel (a plain xor-multiply chain would let them).
  std::vector<double> w = words;
  w[3] = -w[3];
  w[7] = -w[7];
  CHECK(hash_of(w) != ref);
  StateHash empty, zero;
  zero.Add(0.0);
  CHECK(empty.value() != zero.value());
}

TEST_CASE("State hash sees every bit", "[hash]") {
  StateHash a, b;
  a.Add(1.0);
  b.Add(std::nextafter(1.0, 2.0));
  CHECK(a.value() != b.value());
  StateHash c, d;
  c.Add(1.0);
  c.Add(2.0);
  d.Add(2.0);
  d.Add(1.0);
  CHECK(c.value() != d.value());  // order matters
  CHECK(StateHash().Hex().size() == 16);
}
