#include "rig/state_hash.h"

#include <cstdio>

namespace boomerang::rig {

std::uint64_t StateHash::value() const {
  std::uint64_t h = Mix(0x452821e638d01377ULL, count_);
  for (std::uint64_t lane : lanes_) h = Mix(h, lane);
  return h;
}

std::string StateHash::Hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value()));
  return buf;
}

}  // namespace boomerang::rig
