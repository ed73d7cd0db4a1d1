#pragma once
// DIR/results.jsonl: one JSON line per finished trial. Lines are appended and flushed as
// trials end, from any worker thread, so a killed run keeps every trial it finished; the
// line being written when it died is the only one that can be cut short, and reading
// drops (and, to resume, cuts off) such a tail.
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rig/base/bad_input.h"

namespace boomerang::tools::trials {

// A results.jsonl line that is not a result (a JSON object with "trial"): names the file
// and the line. Bad input: the folder given holds something else.
class ResultsFileError : public BadInput {
 public:
  ResultsFileError(const std::string& path, int line, const std::string& what)
      : BadInput(path + ":" + std::to_string(line) + ": " + what) {}
};

class ResultsWriter {
 public:
  // Opens `path` for appending (creating it). Throws std::runtime_error naming it.
  explicit ResultsWriter(const std::string& path);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  // Writes the line and flushes it to the OS; safe to call from several threads.
  void Append(const nlohmann::ordered_json& line);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

struct ResultsRead {
  std::vector<nlohmann::ordered_json> lines;
  bool dropped_partial_tail = false;  // the last line was cut short (a killed run)
};

// Reads a results file (a missing file is empty). An unreadable line before the last is a
// ResultsFileError naming the file and the line; an unreadable last line is dropped, and with
// `repair` cut off the file so that appending can go on.
ResultsRead ReadResults(const std::string& path, bool repair);

// Writes the lines sorted by trial to `path` (through a temporary file and a rename, so
// the file is never half-written).
void WriteSortedResults(const std::string& path, std::vector<nlohmann::ordered_json> lines);

// Sorts by "trial" (ascending).
void SortByTrial(std::vector<nlohmann::ordered_json>& lines);

}  // namespace boomerang::tools::trials
