#pragma once
// The message bus: one typed Topic<T> per name. A message published at tick k with a
// latency of L ticks is delivered at tick k + L, in publication order. Topics hold a
// fixed-capacity ring, so publishing never allocates in the loop.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace boomerang::rig {

template <class T>
class Topic {
 public:
  Topic(std::string name, std::int64_t latency_ticks, std::size_t capacity = 64)
      : name_(std::move(name)), latency_ticks_(latency_ticks), ring_(capacity) {
    if (latency_ticks < 0) throw std::invalid_argument(name_ + ": negative latency");
  }

  const std::string& name() const { return name_; }
  std::int64_t latency_ticks() const { return latency_ticks_; }

  void Publish(const T& msg, std::int64_t now_tick) {
    const std::size_t capacity = ring_.size();
    if (size_ == capacity) throw std::logic_error(name_ + ": queue full (nobody reads this topic?)");
    // Ring indices wrap by a compare, not a modulo: a division per message would cost more
    // than the copy.
    std::size_t tail = head_ + size_;
    if (tail >= capacity) tail -= capacity;
    Slot& s = ring_[tail];
    s.deliver_tick = now_tick + latency_ticks_;
    s.msg = msg;
    ++size_;
    ++published_;
  }

  // Calls f(msg) for every message due by now_tick, oldest first.
  template <class F>
  void Deliver(std::int64_t now_tick, F&& f) {
    while (size_ > 0 && ring_[head_].deliver_tick <= now_tick) {
      const T& msg = ring_[head_].msg;
      if (++head_ == ring_.size()) head_ = 0;
      --size_;
      last_ = msg;
      has_last_ = true;
      f(msg);
    }
  }

  // The most recently delivered message (valid once has_last()).
  const T& last() const { return last_; }
  bool has_last() const { return has_last_; }
  std::uint64_t published() const { return published_; }

 private:
  struct Slot {
    std::int64_t deliver_tick = 0;
    T msg{};
  };
  std::string name_;
  std::int64_t latency_ticks_;
  std::vector<Slot> ring_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::uint64_t published_ = 0;
  T last_{};
  bool has_last_ = false;
};

}  // namespace boomerang::rig
