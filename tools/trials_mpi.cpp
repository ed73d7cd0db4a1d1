#include "tools/trials_mpi.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rig/base/bad_input.h"
#include "rig/config/config_node.h"
#include "tools/exit_codes.h"
#if BOOMERANG_WITH_MPI
#include <mpi.h>
#endif

namespace boomerang::tools {

bool MpiWorld::Active() {
  // A world of one is a local run (and gives the same results).
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* size = std::getenv(var);
    if (size != nullptr && std::atoi(size) > 1) return true;
  }
  return false;
}

#if BOOMERANG_WITH_MPI

namespace {
// Gathers each rank's text on rank 0 (others get "").
std::vector<std::string> GatherText(const std::string& mine, int rank, int size) {
  const int length = static_cast<int>(mine.size());
  std::vector<int> lengths(rank == 0 ? size : 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(lengths.size(), 0);
  long total = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    offsets[r] = static_cast<int>(total);
    total += lengths[r];
  }
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> parts;
  for (std::size_t r = 0; r < lengths.size(); ++r) parts.push_back(all.substr(offsets[r], lengths[r]));
  return parts;
}
}  // namespace

int RunTrialsMpi(trials::TrialsRunOptions o) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string out_dir = o.out_dir;
  try {
    o.part_index = rank;
    o.part_count = size;
    o.out_dir = out_dir + "/rank-" + std::to_string(rank);
    o.progress_label = "rank " + std::to_string(rank + 1) + "/" + std::to_string(size);
    std::vector<nlohmann::ordered_json> lines;
    trials::RunTrialsPart(o, &lines);
    std::string text;
    for (const auto& l : lines) {
      if (l["trial"].get<int>() < o.trials) text += l.dump() + "\n";
    }
    const std::vector<std::string> parts = GatherText(text, rank, size);
    if (rank == 0) {
      std::vector<nlohmann::ordered_json> all;
      for (const std::string& part : parts) {
        std::istringstream in(part);
        for (std::string line; std::getline(in, line);) all.push_back(nlohmann::ordered_json::parse(line));
      }
      trials::TrialsRunOptions whole = o;
      whole.part_index = 0;
      whole.part_count = 1;
      whole.out_dir = out_dir;
      trials::WriteTrialsOutputs(out_dir, trials::TrialsManifest(whole), std::move(all), nullptr);
      nlohmann::ordered_json manifest = trials::TrialsManifest(whole);
      std::ofstream(out_dir + "/trials.json") << manifest.dump(2) << '\n';
      if (o.progress) std::fprintf(stderr, "rank 0: merged %d ranks into %s/results.jsonl\n", size, out_dir.c_str());
    }
  } catch (const std::exception& e) {
    // Every rank must stop, so the error cannot travel up to main(): the same codes here.
    std::fprintf(stderr, "error (rank %d): %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, dynamic_cast<const BadInput*>(&e) ? kExitBadInput : kExitFailure);
  }
  MPI_Finalize();
  return 0;
}

#else

int RunTrialsMpi(trials::TrialsRunOptions) {
  throw rig::ConfigError("mpirun", 0, "trials",
                         "this boomerang was built without MPI (configure found no OpenMPI): run --shard I/K "
                         "per process and `boomerang trials-merge`, or rebuild with libopenmpi-dev installed");
}

#endif

}  // namespace boomerang::tools
