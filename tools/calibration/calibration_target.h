#pragma once
// The synthetic calibration target (/drone/camera/calibration): a chessboard lying on
// the ground, seen by the true camera (distortion on) from a fixed, varied set of poses
// so that nav's calibration can be checked against the truth. The rig owns it because
// it needs the renderer and the true intrinsics; nav sees only the frames.
//
// The board is an in-memory orthophoto (render::Orthophoto -> render::World): squares of
// texels_per_square texels, a white margin, and the fill grey beyond. World frame: the
// board's centre at the origin, x along its rows (east), y up its columns (north), z up.
// Inner corner (i, j) (i along a row, j down a column: the order FindChessboard reports)
// lies at ((i - (cols - 1) / 2) square, ((rows - 1) / 2 - j) square, 0).
//
// The poses: the board in the frame's centre filling most of it, at each edge, and in
// each corner (lens distortion is only recoverable where the corners reach the image's
// edges), seen at up to 40 degrees from its normal, rotated in the image by up to 90
// degrees. Each pose is solved so that the board's outline (distorted) sits at the
// planned place and size in the frame, margin_px inside the border.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/camera_model.h"
#include "render/renderer.h"
#include "rig/base/msgs/image.h"
#include "rig/base/params.h"

namespace boomerang::tools {

struct CalibrationTargetParams {
  // Inner corners per row and per column; cols != rows.
  int cols = 9;
  int rows = 6;
  // Side of one square, m. Only scales the poses (the camera's distance).
  double square_m = 0.025;
  // Texture resolution, texels per square side. Well above the squares'
  // size in the frame (<= ~60 px), so edges are anti-aliased by mipmapping, not blocky.
  int texels_per_square = 128;
  // White border around the board, squares. The detector needs a quiet zone.
  int margin_squares = 1;
  // Grey levels of the squares and of the ground beyond the board.
  int black_grey = 25;
  int white_grey = 230;
  int fill_grey = 120;
  // Closest the board's outline comes to the image border, px.
  double margin_px = 3.0;
  // Sensor noise, 1-sigma grey levels. The camera's own noise_sigma is ignored.
  double noise_sigma = 0.0;
  std::uint64_t seed = 1;  // the noise stream's seed

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("cols", cols, "", Range::Between(2, 40));
    a->Visit("rows", rows, "", Range::Between(2, 40));
    a->Check(cols != rows, "cols", "must differ from rows (the board's orientation must be unique)");
    a->Visit("square_m", square_m, "m", Range::Above(0, 100));
    a->Visit("texels_per_square", texels_per_square, "", Range::Between(16, 512));
    a->Visit("margin_squares", margin_squares, "squares", Range::Between(1, 8));
    a->Visit("black_grey", black_grey, "grey level", Range::Between(0, 255));
    a->Visit("white_grey", white_grey, "grey level", Range::Between(0, 255));
    a->Visit("fill_grey", fill_grey, "grey level", Range::Between(0, 255));
    a->Visit("margin_px", margin_px, "px", Range::Between(1, 50));
    a->Visit("noise_sigma", noise_sigma, "grey levels", Range::Between(0, 64));
    a->Visit("seed", seed);
  }
};

// One planned view: where the board's outline sits and how it is turned.
struct CalibrationViewPlan {
  double align_x = 0.0;      // -1 left edge, 0 centred, 1 right edge of the frame
  double align_y = 0.0;      // -1 top, 0 centred, 1 bottom
  double size = 0.5;         // outline's larger extent / the frame's (less margins), (0, 1]
  double view_deg = 0.0;     // angle between the line of sight and the board's normal, [0, 60]
  double azimuth_deg = 0.0;  // direction of that tilt about the line of sight
  double roll_deg = 0.0;     // the board's rotation in the image
};

// The fixed plan (23 views): 7 centred, 4 at the edges, 12 in the corners.
std::vector<CalibrationViewPlan> DefaultCalibrationPlan();

// The board texture (CV_8UC3 BGR), (cols + 1 + 2 margin) x (rows + 1 + 2 margin) squares.
cv::Mat MakeChessboardTexture(const CalibrationTargetParams& params);

class CalibrationTarget {
 public:
  // Creates the renderer (std::runtime_error without EGL). Throws std::invalid_argument
  // for params out of range or a view that cannot be placed.
  CalibrationTarget(const render::CameraParams& camera, const CalibrationTargetParams& params = {},
                    const std::vector<CalibrationViewPlan>& plan = DefaultCalibrationPlan());
  ~CalibrationTarget();
  CalibrationTarget(const CalibrationTarget&) = delete;
  CalibrationTarget& operator=(const CalibrationTarget&) = delete;

  int view_count() const { return static_cast<int>(X_WC_.size()); }
  const Eigen::Isometry3d& X_WC(int view) const { return X_WC_.at(static_cast<std::size_t>(view)); }

  // Frame `view` of /drone/camera/calibration (t_sample = view / rate_hz).
  void Render(int view, msgs::Image& out);
  msgs::Image Render(int view);
  std::vector<msgs::Image> RenderAll();

  // Truth, for tests: inner corner (i, j) in the world; every inner corner of `view`
  // projected by the true camera (distortion on), in FindChessboard's order.
  Eigen::Vector3d CornerWorld(int i, int j) const;
  std::vector<cv::Point2f> TrueCorners(int view) const;

  const render::CameraModel& camera() const { return camera_; }
  const CalibrationTargetParams& params() const { return params_; }
  const std::string& backend_name() const { return renderer_->backend_name(); }

 private:
  render::CameraModel camera_;
  CalibrationTargetParams params_;
  std::vector<Eigen::Isometry3d> X_WC_;
  std::unique_ptr<render::Renderer> renderer_;
};

}  // namespace boomerang::tools
