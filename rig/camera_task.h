#pragma once
// Step 3 of a tick: the downward camera. Renders the true pose at the frame's t_sample
// into /drone/camera/1 and, when asked, appends it to a video file.
#include <memory>
#include <string>

#include "physics/truth.h"
#include "render/camera_params.h"
#include "render/world_params.h"
#include "rig/base/msgs/image.h"
#include "rig/base/rng.h"

namespace boomerang::rig {

class CameraTask {
 public:
  // Builds the renderer (an EGL context of its own) over the world. video_path empty:
  // no video. Throws when EGL is unavailable or the world cannot be loaded.
  CameraTask(const render::CameraParams& camera, const render::WorldParams& world, Rng noise_rng,
             const Eigen::Vector3d& world_offset_W, std::string video_path);
  ~CameraTask();
  CameraTask(const CameraTask&) = delete;
  CameraTask& operator=(const CameraTask&) = delete;

  // One frame of the true pose; the returned image is reused by the next call.
  const msgs::Image& Capture(const physics::Truth& truth);
  // Where the video went (the extension tells the codec), empty without one.
  const std::string& video_path() const;
  const std::string& backend_name() const;
  std::int64_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace boomerang::rig
