#pragma once
// A sensor stuck on one value: its samples repeat bit for bit. A working MEMS sensor's
// noise never gives two equal samples in a row, so a run of them is a fault (a frozen
// driver, a dead bus returning the last register).
#include <array>
#include <cstddef>

namespace boomerang::nav {

template <std::size_t N>
class StuckDetector {
 public:
  explicit StuckDetector(int stuck_samples = 25) : stuck_samples_(stuck_samples) {}

  // One sample; true while the last stuck_samples samples were all the same.
  bool Observe(const std::array<double, N>& sample) {
    repeats_ = (has_last_ && sample == last_) ? repeats_ + 1 : 1;
    last_ = sample;
    has_last_ = true;
    return stuck();
  }
  bool stuck() const { return repeats_ >= stuck_samples_; }
  void Reset() {
    has_last_ = false;
    repeats_ = 0;
  }

 private:
  int stuck_samples_;
  std::array<double, N> last_{};
  bool has_last_ = false;
  int repeats_ = 0;
};

}  // namespace boomerang::nav
