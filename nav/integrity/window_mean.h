#pragma once
// The mean of the last n values pushed (a ring with a running sum): the integrity
// monitor's windows over map-fix NIS and alignment scales. Sized once; never allocates
// after.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace boomerang::nav {

class WindowMean {
 public:
  explicit WindowMean(std::size_t n) : ring_(n, 0.0) {}

  void Push(double v) {
    if (count_ == ring_.size()) sum_ -= ring_[next_];  // full: the oldest leaves
    ring_[next_] = v;
    sum_ += v;
    next_ = (next_ + 1) % ring_.size();
    count_ = std::min(count_ + 1, ring_.size());
  }
  bool full() const { return count_ == ring_.size(); }
  // 0 before any value.
  double mean() const { return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_); }

 private:
  std::vector<double> ring_;
  std::size_t next_ = 0, count_ = 0;
  double sum_ = 0.0;
};

}  // namespace boomerang::nav
