#include "tools/trials/results_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "rig/config/config_node.h"

namespace boomerang::tools::trials {

ResultsWriter::ResultsWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "ab")) {
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot open for appending");
}

ResultsWriter::~ResultsWriter() {
  if (file_) std::fclose(file_);
}

void ResultsWriter::Append(const nlohmann::ordered_json& line) {
  const std::string text = line.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0) {
    throw std::runtime_error(path_ + ": write failed");
  }
}

ResultsRead ReadResults(const std::string& path, bool repair) {
  ResultsRead read;
  std::ifstream in(path, std::ios::binary);
  if (!in) return read;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0, good_end = 0;
  int line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    const std::size_t nl = text.find('\n', pos);
    const bool complete = nl != std::string::npos;
    const std::string line = text.substr(pos, (complete ? nl : text.size()) - pos);
    const std::size_t next = complete ? nl + 1 : text.size();
    nlohmann::ordered_json j;
    bool ok = complete;
    if (ok) {
      try {
        j = nlohmann::ordered_json::parse(line);
        ok = j.is_object() && j.contains("trial") && j["trial"].is_number_integer();
      } catch (const nlohmann::json::exception&) {
        ok = false;
      }
    }
    if (!ok) {
      if (next < text.size())
        throw ResultsFileError(path, line_no, "not a results line (a JSON object with \"trial\")");
      read.dropped_partial_tail = true;
      break;
    }
    read.lines.push_back(std::move(j));
    good_end = next;
    pos = next;
  }
  if (repair && read.dropped_partial_tail) std::filesystem::resize_file(path, good_end);
  return read;
}

void SortByTrial(std::vector<nlohmann::ordered_json>& lines) {
  std::stable_sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) {
    return a["trial"].template get<int>() < b["trial"].template get<int>();
  });
}

void WriteSortedResults(const std::string& path, std::vector<nlohmann::ordered_json> lines) {
  SortByTrial(lines);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    for (const auto& l : lines) out << l.dump() << '\n';
    out.flush();
    if (!out) throw std::runtime_error(tmp + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace boomerang::tools::trials
