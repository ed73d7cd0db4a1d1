#include "tools/detector_bench/detector_registry.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "rig/base/bad_input.h"

namespace boomerang::tools::detector_bench {

TEST_CASE("The registry has the paper's seven detectors and the five added ones", "[rig][detector_bench]") {
  const std::vector<std::string> expected = {"FAST", "GFTT",  "SIFT",  "SURF",  "MSER", "STAR",
                                             "ORB",  "AGAST", "BRISK", "AKAZE", "KAZE", "HARRIS"};
  CHECK(DetectorNames() == expected);
  int in_paper = 0;
  for (const std::string& n : DetectorNames()) {
    const BenchDetector d = MakeDetector(n);
    INFO(n);
    CHECK(d.name == n);
    in_paper += InPaperTable(n);
    if (n == "SURF" && !d.available()) {
      // Never silently dropped: kept, with the reason.
      CHECK(d.unavailable.rfind("unavailable in this OpenCV build", 0) == 0);
    } else {
      CHECK(d.available());
    }
  }
  CHECK(in_paper == 7);
  CHECK(MakeDetector("ORB").own_descriptor);
  CHECK_FALSE(MakeDetector("FAST").own_descriptor);
  CHECK(MakeDetector("SIFT").norm == cv::NORM_L2);
  CHECK_THROWS_WITH(MakeDetector("BLOB"), Catch::Contains("valid: FAST, GFTT"));
}

TEST_CASE("Detector lists: all, case, duplicates, unknown names", "[rig][detector_bench]") {
  CHECK(ParseDetectorList("all") == DetectorNames());
  CHECK(ParseDetectorList("") == DetectorNames());
  CHECK(ParseDetectorList("orb, fast,ORB") == std::vector<std::string>{"ORB", "FAST"});
  CHECK_THROWS_WITH(ParseDetectorList("ORB,nope"), Catch::Contains("unknown detector 'NOPE'"));
  CHECK_THROWS_AS(ParseDetectorList(","), boomerang::BadInput);
}

TEST_CASE("Borrowed ORB descriptors keep the detector's own keypoints", "[rig][detector_bench]") {
  cv::Mat img(200, 200, CV_8UC1, cv::Scalar(90));
  for (int i = 0; i < 30; ++i) {
    cv::circle(img, {20 + (i * 37) % 160, 20 + (i * 53) % 160}, 3 + i % 5, cv::Scalar(40 + (i * 71) % 200), cv::FILLED);
  }
  const BenchDetector fast = MakeDetector("FAST");
  std::vector<cv::KeyPoint> kps;
  fast.detector->detect(img, kps);
  REQUIRE(kps.size() > 20);
  std::vector<cv::KeyPoint> described = kps;
  cv::Mat desc;
  Describe(fast, img, described, desc);
  CHECK(desc.rows == static_cast<int>(described.size()));
  CHECK(desc.cols == 32);
  REQUIRE(!described.empty());
  for (const cv::KeyPoint& k : described) {
    CHECK(k.size == 7.0f);  // FAST's own size, not ORB's patch
    CHECK(k.pt.x >= 31.0f);
    CHECK(k.pt.x < 169.0f);
  }
}

}  // namespace boomerang::tools::detector_bench
