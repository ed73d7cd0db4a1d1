#pragma once
// A fixed delay of whole messages: Push hands back the message pushed `depth` pushes
// earlier (with its own old time stamp), or nothing until that many have come in. Sized
// once; never allocates after.
#include <cstddef>
#include <vector>

namespace boomerang::rig {

template <class Msg>
class DelayRing {
 public:
  explicit DelayRing(std::size_t depth = 0) : ring_(depth + 1) {}

  // Stores m; returns the message `depth` pushes old (valid until the next Push), or
  // null while fewer have come in.
  const Msg* Push(const Msg& m) {
    ring_[next_] = m;
    next_ = (next_ + 1) % ring_.size();  // now the oldest slot
    if (count_ < ring_.size()) ++count_;
    return count_ < ring_.size() ? nullptr : &ring_[next_];
  }

 private:
  std::vector<Msg> ring_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
};

}  // namespace boomerang::rig
