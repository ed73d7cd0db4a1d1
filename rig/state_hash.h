#pragma once
// A running 64-bit hash of the truth state at every tick. It mixes the exact bit
// patterns of the doubles, so any change anywhere in the simulated path shows.
//
// Words go round-robin into four lanes, each a multiply-xorshift chain: a tick's 17
// words then make four short chains the CPU runs side by side instead of one long one
// (one chain cost ~10 cycles a word, latency bound). value() folds the lanes and the word
// count, in order, so the order of the words still matters.
#include <array>
#include <cstdint>
#include <cstring>
#include <string>

namespace boomerang::rig {

class StateHash {
 public:
  void Add(std::uint64_t word) {
    std::uint64_t& h = lanes_[count_++ & (kLanes - 1)];
    h = Mix(h, word);
  }
  void Add(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    Add(bits);
  }
  std::uint64_t value() const;
  std::string Hex() const;

 private:
  static constexpr std::size_t kLanes = 4;
  // Multiply-xorshift per word: cheap, good avalanche.
  static std::uint64_t Mix(std::uint64_t h, std::uint64_t word) {
    h ^= word + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
    return h ^ (h >> 32);
  }
  // Distinct starting values (hex digits of pi), so the lanes are not interchangeable.
  std::array<std::uint64_t, kLanes> lanes_{0x243f6a8885a308d3ULL, 0x13198a2e03707344ULL, 0xa4093822299f31d0ULL,
                                           0x082efa98ec4e6c89ULL};
  std::uint64_t count_ = 0;
};

}  // namespace boomerang::rig
