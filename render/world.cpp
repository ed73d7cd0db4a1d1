#include "render/world.h"

#include <cstdio>
#include <stdexcept>

#include "render/input_error.h"

namespace boomerang::render {

namespace {
// fill_grey against the world list's range (the other fields keep their defaults).
void CheckFill(int fill_grey) {
  WorldParams p;
  p.fill_grey = fill_grey;
  ValidateParams("world", p);
}
}  // namespace

std::shared_ptr<const World> World::Load(const WorldParams& params) {
  ValidateParams("world", params);
  if (params.type == WorldParams::Type::kOrthophoto) {
    return FromOrthophoto(Orthophoto::Load(params.orthophoto, params.base_dir), params.fill_grey);
  }
  return Generated(params.generated, params.fill_grey);
}

std::shared_ptr<const World> World::FromOrthophoto(std::shared_ptr<const Orthophoto> orthophoto, int fill_grey) {
  if (!orthophoto) throw std::invalid_argument("World::FromOrthophoto: null orthophoto");
  CheckFill(fill_grey);
  std::shared_ptr<World> w(new World());
  w->type_ = WorldParams::Type::kOrthophoto;
  w->fill_grey_ = fill_grey;
  // The image's outer edges are at pixel coordinates -0.5 and size - 0.5.
  const double x0 = -0.5, y0 = -0.5, x1 = orthophoto->width() - 0.5, y1 = orthophoto->height() - 0.5;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x0, y1), Eigen::Vector2d(x1, y1)}) {
    const Eigen::Vector2d p = orthophoto->PixelToWorld(corner);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  w->extent_min_ = lo;
  w->extent_max_ = hi;
  w->pyramid_ = BuildPyramid(orthophoto->image(), fill_grey);
  w->orthophoto_ = std::move(orthophoto);
  return w;
}

std::shared_ptr<const World> World::Generated(const GeneratedWorldParams& params, int fill_grey) {
  CheckFill(fill_grey);
  std::shared_ptr<World> w(new World());
  w->type_ = WorldParams::Type::kGenerated;
  w->fill_grey_ = fill_grey;
  w->generated_ = std::make_shared<GeneratedWorld>(params);
  const double h = w->generated_->half_size_m();
  w->extent_min_ = Eigen::Vector2d(-h, -h);
  w->extent_max_ = Eigen::Vector2d(h, h);
  return w;
}

std::string World::Describe() const {
  char buf[512];
  const Eigen::Vector2d size = extent_max_ - extent_min_;
  if (type_ == WorldParams::Type::kOrthophoto) {
    std::snprintf(buf, sizeof buf, "orthophoto %s: %dx%d px, %.4f m/px (unit %s = %.6g m), %.0f m x %.0f m",
                  orthophoto_->source().c_str(), orthophoto_->width(), orthophoto_->height(),
                  orthophoto_->metres_per_pixel(), orthophoto_->unit_name().c_str(), orthophoto_->unit_m(), size.x(),
                  size.y());
  } else {
    std::snprintf(buf, sizeof buf, "generated world: seed %llu, %.0f m x %.0f m",
                  static_cast<unsigned long long>(generated_->params().seed), size.x(), size.y());
  }
  return buf;
}

}  // namespace boomerang::render
