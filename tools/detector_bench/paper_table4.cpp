#include "tools/detector_bench/paper_table4.h"

namespace boomerang::tools::detector_bench {

std::optional<PaperFigures> PaperTable4(const std::string& d) {
  if (d == "FAST") return PaperFigures{7807, 95.96, 13.8, 0.144};
  if (d == "GFTT") return PaperFigures{577, 94.17, 32.2, 0.812};
  if (d == "SIFT") return PaperFigures{1230, 93.9, 502.9, 0.2312};
  if (d == "SURF") return PaperFigures{1153, 98.6, 364.4, 0.31};
  if (d == "MSER") return PaperFigures{230, 93.45, 117.3, 0.6875};
  if (d == "STAR") return PaperFigures{173, 99.9, 27.6, 0.826};
  if (d == "ORB") return PaperFigures{692, 99.7, 25.3, 0.0187};
  return std::nullopt;
}

}  // namespace boomerang::tools::detector_bench
