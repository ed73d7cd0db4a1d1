#pragma once
// Repeatability in the sense of Mikolajczyk et al. ("A comparison of affine region
// detectors", IJCV 2005) and the Oxford / VLBenchmarks protocol:
//  - a keypoint is the region around it: a circle of radius size / 2 (OpenCV's size is
//    the neighbourhood's diameter). A region of the first image is mapped into the second
//    by the local affine map of H at its centre: an ellipse.
//  - only regions in the common part count: a region of the first image whose mapped
//    ellipse lies inside the second image, and a region of the second whose back-mapped
//    one lies inside the first.
//  - overlap error = 1 - area(E_a ∩ E_b) / area(E_a ∪ E_b), with both regions first scaled
//    about their own centres by one factor that brings the mapped first-image region to a
//    radius of 30 px (the centres stay put): so the error measures position and shape
//    relative to a standard size, whatever the detector's scale.
//  - a correspondence is a pair with overlap error <= 40 %; the pairs are matched one to
//    one, smallest error first. Repeatability = correspondences / min(common_a, common_b).
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

#include "rig/base/params.h"

namespace boomerang::tools::detector_bench {

// The region (x - centre)^T M (x - centre) <= 1, M symmetric positive definite.
struct Ellipse {
  cv::Point2d centre;
  cv::Matx22d M = cv::Matx22d::eye();
  double Area() const;
  // Radius of the circle of the same area: det(M)^(-1/4).
  double EquivalentRadius() const;
  // The largest semi-axis.
  double MajorRadius() const;
  // Whether M is a multiple of the identity (to 1e-9 relative): a circle.
  bool IsCircle() const;
  // Scaled by `s` about its centre (the radii times s).
  Ellipse Scaled(double s) const;
  static Ellipse Circle(const cv::Point2d& centre, double radius);
};

// 1 - IoU of two ellipses: exact for two circles, otherwise integrated numerically
// (columns of the first ellipse mapped to the unit disc; error below 1e-3).
double OverlapError(const Ellipse& a, const Ellipse& b);

// The region of keypoint k of the first image as seen in the second (H: first -> second).
// False where H maps the centre to infinity.
bool MapRegion(const cv::KeyPoint& k, const cv::Matx33d& H, Ellipse& out);

struct RepeatabilityParams {
  // Largest overlap error of a correspondence. 0.4 as in the Oxford protocol.
  double max_overlap_error = 0.4;
  // Radius the regions are normalised to before the overlap, px. 30 as in the protocol.
  double normalised_radius_px = 30.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("max_overlap_error", max_overlap_error, "", Range{0.0, 1.0, true, true});
    a->Visit("normalised_radius_px", normalised_radius_px, "px", Range::Positive());
  }
};

struct Correspondence {
  int a = 0;
  int b = 0;
  double overlap_error = 1.0;
};

// The regions of one pair in the second image's frame, and which lie in the common part.
struct CommonPart {
  std::vector<Ellipse> a_in_b;  // first-image regions mapped into the second image
  std::vector<Ellipse> b;       // second-image regions (circles)
  std::vector<char> a_common, b_common;
  int common_a = 0, common_b = 0;
};
CommonPart FindCommonPart(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                          const cv::Matx33d& H_ab, cv::Size size_a, cv::Size size_b);

// Normalised overlap error of region i of the first image and j of the second.
double PairOverlapError(const CommonPart& part, int i, int j, const RepeatabilityParams& params = {});

struct RepeatabilityResult {
  int common_a = 0;
  int common_b = 0;
  std::vector<Correspondence> correspondences;  // one to one, ascending in a
  // Percent; 0 when either common part is empty.
  double RepeatabilityPercent() const;
};

RepeatabilityResult Repeatability(const CommonPart& part, const RepeatabilityParams& params = {});
RepeatabilityResult Repeatability(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                                  const cv::Matx33d& H_ab, cv::Size size_a, cv::Size size_b,
                                  const RepeatabilityParams& params = {});

}  // namespace boomerang::tools::detector_bench
