#pragma once
// Parameters of the simulated downward camera: the IMX219's optics binned to the output
// size, Brown-Conrady distortion, the mount on the body and the sensor effects.
// GL-free and YAML-free: the list in Serialize (rig/base/params.h) names each key, its
// unit and its range, for the rig's YAML binding, CameraModel's check and the docs.
#include <Eigen/Core>

#include "rig/base/params.h"

namespace boomerang::render {

// OpenCV's five-coefficient Brown-Conrady model (k1, k2, p1, p2, k3), in normalised
// image coordinates, so one set holds for every binning of the same lens.
struct BrownConrady {
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;
  bool IsZero() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("k1", k1, "", Range::Any());
    a->Visit("k2", k2, "", Range::Any());
    a->Visit("p1", p1, "", Range::Any());
    a->Visit("p2", p2, "", Range::Any());
    a->Visit("k3", k3, "", Range::Any());
  }
};

// Where the camera sits on the body, and whether a gimbal holds it level.
struct CameraMount {
  // Camera position in the body frame (FLU), m. The orientation is nadir (R_BC below).
  Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();
  // A two-axis gimbal that holds the camera level (roll and pitch removed, yaw kept).
  bool gimbal_level = false;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("p_BC", p_BC, "m", Range::Any());
    a->Visit("gimbal_level", gimbal_level);
  }
};

struct CameraParams {
  // Lens focal length, mm. IMX219 module (Raspberry Pi Camera v2): 3.04 mm.
  double focal_length_mm = 3.04;
  // Photosite pitch, µm. IMX219: 1.12 µm.
  double pixel_size_um = 1.12;
  // Active sensor size, photosites. IMX219: 3280 x 2464.
  int sensor_width_px = 3280;
  int sensor_height_px = 2464;

  // Output image size, px. The sensor is binned by one factor
  // s = min(sensor_width_px / width, sensor_height_px / height) (not necessarily an integer),
  // square pixels, and the excess of the other axis cropped about the centre: 640x480 keeps
  // the full width (s = 5.125), 512x512 the central 2464 x 2464 square (s = 4.8125).
  int width = 640;
  int height = 480;

  // Intrinsics override, px. fx = 0 derives all four from the optics: fx = fy =
  // focal / (pixel * s), cx = (width - 1) / 2, cy = (height - 1) / 2 (OpenCV's pixel-centre
  // convention). fx > 0 uses fx, fy, cx, cy as given (fy = 0 means fy = fx): a calibrated
  // camera.
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  // Lens distortion applied by the renderer. The defaults are estimated, not measured:
  // a mild barrel typical of small phone-class lenses of this field of view (62 x 49 deg).
  BrownConrady distortion{-0.18, 0.05, 0.0005, -0.0003, 0.0};

  // Frame rate, Hz. The rig publishes /drone/camera/1 at this rate.
  double rate_hz = 20.0;

  CameraMount mount;

  // Exposure gain applied to the rendered (display-encoded) values.
  double exposure_gain = 1.0;
  // Contrast about mid-grey, on the display-encoded values v in [0, 1] after the gain
  // (clipped to [0, 1] first): out = clamp((v - 0.5) * contrast + 0.5, 0, 1), before the
  // noise and the luma. 1 = unchanged (the same shader as without it).
  double contrast = 1.0;
  // Additive Gaussian sensor noise, 1-sigma in grey levels (0-255), per channel.
  double noise_sigma = 0.0;
  // Exposure time, s. 0 = no motion blur. Otherwise the frame is the average of
  // blur_samples sub-frames spread evenly over the exposure, the body moving on its
  // velocity and angular velocity at t_sample (the middle of the exposure).
  double exposure_time_s = 0.0;
  // Sub-frames per blurred frame.
  int blur_samples = 5;
  // Output one grey channel (CV_8UC1) instead of BGR (CV_8UC3).
  bool mono = false;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("focal_length_mm", focal_length_mm, "mm", Range::Positive());
    a->Visit("pixel_size_um", pixel_size_um, "um", Range::Positive());
    a->Visit("sensor_width_px", sensor_width_px, "px", Range::Between(1, 100000));
    a->Visit("sensor_height_px", sensor_height_px, "px", Range::Between(1, 100000));
    a->Visit("width", width, "px", Range::Between(1, 8192));
    a->Visit("height", height, "px", Range::Between(1, 8192));
    a->Visit("fx", fx, "px", Range::NonNegative());
    a->Visit("fy", fy, "px", Range::NonNegative());
    a->Visit("cx", cx, "px", Range::Any());
    a->Visit("cy", cy, "px", Range::Any());
    a->Check(fx > 0.0 || (fy == 0.0 && cx == 0.0 && cy == 0.0), "fx",
             "fy, cx and cy are used only with fx > 0 (a calibrated camera): give fx too");
    a->Section("distortion", distortion);
    a->Visit("rate_hz", rate_hz, "Hz", Range::Above(0, 1000));
    a->Section("mount", mount);
    a->Visit("exposure_gain", exposure_gain, "", Range::Above(0, 16));
    a->Visit("contrast", contrast, "", Range::Above(0, 4));
    a->Visit("noise_sigma", noise_sigma, "grey levels", Range::Between(0, 64));
    a->Visit("exposure_time_s", exposure_time_s, "s", Range::Between(0, 0.1));
    a->Visit("blur_samples", blur_samples, "", Range::Between(2, 64));
    a->Visit("mono", mono);
  }
};

}  // namespace boomerang::render
