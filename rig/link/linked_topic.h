#pragma once
// A topic whose messages cross the serial link: Publish hands a message to the link and
// keeps it until its arrival time; Deliver hands over, in order, those that have arrived.
// The link keeps FIFO order, so the queue is sorted by arrival as long as the topic uses
// one link.
#include <cstddef>
#include <utility>
#include <vector>

#include "rig/base/msgs/time.h"
#include "rig/link/serial_link.h"

namespace boomerang::link {

template <class Msg>
class LinkedTopic {
 public:
  // payload_bytes: the message's serialised size (rig/link/wire_format.h).
  LinkedTopic(const char* name, int payload_bytes) : name_(name), payload_bytes_(payload_bytes) {}

  // Sends msg at t_send; keeps it unless the link drops it. extra_delay: held this much
  // longer after its arrival (a link fault's delay); a message held behind it waits too.
  LinkTransfer Publish(const Msg& msg, msgs::TimeNs t_send, SerialLink& link, msgs::TimeNs extra_delay = 0) {
    const LinkTransfer x = link.Send(t_send, payload_bytes_);
    if (x.drop == LinkDrop::kNone) Push(x.t_arrival + extra_delay, msg);
    return x;
  }

  // Calls f(const Msg&) for every kept message that has arrived by t_now, oldest first.
  template <class F>
  void Deliver(msgs::TimeNs t_now, F&& f) {
    while (size_ > 0 && ring_[head_].t_arrival <= t_now) {
      Entry& e = ring_[head_];
      head_ = (head_ + 1) % ring_.size();
      --size_;
      f(static_cast<const Msg&>(e.msg));
    }
  }

  const char* name() const { return name_; }
  int payload_bytes() const { return payload_bytes_; }
  std::size_t in_flight() const { return size_; }

 private:
  struct Entry {
    msgs::TimeNs t_arrival = 0;
    Msg msg{};
  };

  // A ring that grows (doubling) only when full: the messages in flight are bounded by
  // the link's buffer and the jitter, so in steady state it never allocates.
  void Push(msgs::TimeNs t_arrival, const Msg& msg) {
    if (size_ == ring_.size()) {
      std::vector<Entry> grown(ring_.empty() ? 8 : 2 * ring_.size());
      for (std::size_t i = 0; i < size_; ++i) grown[i] = std::move(ring_[(head_ + i) % ring_.size()]);
      ring_ = std::move(grown);
      head_ = 0;
    }
    Entry& e = ring_[(head_ + size_) % ring_.size()];
    e.t_arrival = t_arrival;
    e.msg = msg;
    ++size_;
  }

  const char* name_;
  int payload_bytes_;
  std::vector<Entry> ring_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace boomerang::link
