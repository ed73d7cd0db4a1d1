#include "tools/trials/trials_progress.h"

#include <unistd.h>

namespace boomerang::tools::trials {

namespace {
std::string Duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  }
  return buf;
}
}  // namespace

TrialsProgress::TrialsProgress(int total, std::string label, bool enabled)
    : total_(total),
      label_(std::move(label)),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {
  if (enabled_ && !tty_) std::fprintf(stderr, "%s: %d to run\n", label_.c_str(), total_);
}

void TrialsProgress::TrialDone(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  failed_ += failed ? 1 : 0;
  Print(false);
}

void TrialsProgress::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  Print(true);
}

void TrialsProgress::Print(bool final) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
    std::fprintf(stderr, "\r%s [%s%s] %d/%d done, %d failed, %s elapsed, ETA %s ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done_, total_, failed_,
                 Duration(elapsed).c_str(), done_ > 0 ? Duration(eta).c_str() : "?");
    if (final) std::fprintf(stderr, "\n");
    return;
  }
  const int decile = total_ > 0 ? 10 * done_ / total_ : 10;
  const bool due = final || decile > last_decile_ || std::chrono::duration<double>(now - last_print_).count() >= 30.0;
  if (!due) return;
  last_decile_ = decile;
  last_print_ = now;
  std::fprintf(stderr, "%s: %d/%d done, %d failed, %s elapsed%s\n", label_.c_str(), done_, total_, failed_,
               Duration(elapsed).c_str(), final || done_ == 0 ? "" : (", ETA " + Duration(eta)).c_str());
}

}  // namespace boomerang::tools::trials
