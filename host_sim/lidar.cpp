#include "host_sim/lidar.hpp"

#include <algorithm>
#include <cmath>

namespace teleop::host_sim {

namespace {
/// Keeps the nearest hit that is not the base.
class NearestHit final : public b2RayCastCallback {
 public:
  explicit NearestHit(const b2Body* ignore) : ignore_(ignore) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2& /*point*/, const b2Vec2& /*normal*/,
                      float fraction) override {
    if (fixture->GetBody() == ignore_) {
      return -1.0f;  // Box2D: ignore this fixture and continue
    }
    fraction_ = std::min(fraction_, fraction);
    return fraction;  // clip the ray here: only nearer hits are reported from now on
  }
  float fraction() const noexcept { return fraction_; }

 private:
  const b2Body* ignore_;
  float fraction_ = 1.0f;
};
}  // namespace

void cast_scan(const PhysicsWorld& world, const LidarConfig& cfg, io::RangeScan<double>& out) {
  const int rays = std::clamp(cfg.rays, 1, static_cast<int>(io::kMaxScanRays));
  const PlanarState base = world.base();
  const double ox = base.x_m + cfg.mount_offset_m * std::cos(base.yaw_rad);
  const double oy = base.y_m + cfg.mount_offset_m * std::sin(base.yaw_rad);
  out.count = static_cast<std::uint16_t>(rays);
  out.angle_min_rad = -M_PI;
  out.angle_increment_rad = 2.0 * M_PI / rays;
  out.range_max_m = cfg.range_max_m;
  const b2Vec2 origin(static_cast<float>(ox), static_cast<float>(oy));
  for (int i = 0; i < rays; ++i) {
    const double a = base.yaw_rad + out.angle_min_rad + out.angle_increment_rad * i;
    const b2Vec2 end(static_cast<float>(ox + cfg.range_max_m * std::cos(a)),
                     static_cast<float>(oy + cfg.range_max_m * std::sin(a)));
    NearestHit hit(world.base_body());
    world.world().RayCast(&hit, origin, end);
    out.ranges_m[static_cast<std::size_t>(i)] =
        static_cast<double>(hit.fraction()) * cfg.range_max_m;
  }
  ++out.sequence;
}

void Lidar::update(const PhysicsWorld& world, double t_s) {
  // Integer scan index so that float time never skips or doubles a scan.
  if (t_s + 1e-9 >= static_cast<double>(next_scan_) / cfg_.rate_hz) {
    cast_scan(world, cfg_, scan_);
    ++next_scan_;
  }
}

}  // namespace teleop::host_sim
