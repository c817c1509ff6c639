#include "host_sim/physics_world.hpp"

#include <algorithm>
#include <cmath>

namespace teleop::host_sim {

namespace {
constexpr double kWallThickness_m = 0.1;
// Box2D's solver iterations: the defaults of its testbed; enough for one disc against boxes.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

double approach(double current, double target, double max_delta) {
  return current + std::clamp(target - current, -max_delta, max_delta);
}

void add_static_box(b2World& world, const Rect& r) {
  b2BodyDef def;
  def.type = b2_staticBody;
  def.position.Set(static_cast<float>(r.center.x), static_cast<float>(r.center.y));
  b2Body* body = world.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(r.half_extent.x), static_cast<float>(r.half_extent.y));
  body->CreateFixture(&box, 0.0f);
}
}  // namespace

/// Counts contacts that begin between the base's fixture and any static fixture.
class PhysicsWorld::ContactCounter final : public b2ContactListener {
 public:
  explicit ContactCounter(const b2Body* base) : base_(base) {}
  void BeginContact(b2Contact* contact) override {
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    if ((a == base_ && b->GetType() == b2_staticBody) ||
        (b == base_ && a->GetType() == b2_staticBody)) {
      ++count_;
    }
  }
  int count() const noexcept { return count_; }

 private:
  const b2Body* base_;
  int count_ = 0;
};

PhysicsWorld::PhysicsWorld(const SceneLayout& layout, const BaseDriveLimits& limits)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))), limits_(limits) {
  const Rect& room = layout.room;
  const double t = kWallThickness_m / 2.0;
  const double hx = room.half_extent.x + kWallThickness_m;
  const double hy = room.half_extent.y + kWallThickness_m;
  add_static_box(*world_, {{room.center.x, room.center.y + room.half_extent.y + t}, {hx, t}});
  add_static_box(*world_, {{room.center.x, room.center.y - room.half_extent.y - t}, {hx, t}});
  add_static_box(*world_, {{room.center.x + room.half_extent.x + t, room.center.y}, {t, hy}});
  add_static_box(*world_, {{room.center.x - room.half_extent.x - t, room.center.y}, {t, hy}});
  for (const Furniture& f : layout.furniture) {
    add_static_box(*world_, f.footprint);
  }

  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(layout.base_x_m), static_cast<float>(layout.base_y_m));
  def.angle = static_cast<float>(layout.base_yaw_rad);
  // No sleeping: a sleeping base would ignore the next velocity command for a tick.
  def.allowSleep = false;
  def.bullet = true;
  base_ = world_->CreateBody(&def);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(limits.footprint_radius_m);
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = 100.0f;  // [kg/m^2]: ~28 kg for a 0.3 m disc; only ratios matter here
  fd.friction = 0.0f;   // slide along walls rather than stick
  base_->CreateFixture(&fd);

  counter_ = std::make_unique<ContactCounter>(base_);
  world_->SetContactListener(counter_.get());
}

PhysicsWorld::~PhysicsWorld() {
  world_->SetContactListener(nullptr);
}

void PhysicsWorld::step(double vx_mps, double vy_mps, double wz_radps, double dt_s) {
  vx_mps = std::clamp(vx_mps, -limits_.max_vx_mps, limits_.max_vx_mps);
  vy_mps = std::clamp(vy_mps, -limits_.max_vy_mps, limits_.max_vy_mps);
  wz_radps = std::clamp(wz_radps, -limits_.max_wz_radps, limits_.max_wz_radps);
  const double yaw = static_cast<double>(base_->GetAngle());
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double target_x = c * vx_mps - s * vy_mps;
  const double target_y = s * vx_mps + c * vy_mps;
  // Start from the body's actual velocity so that a wall that stopped it is respected.
  const b2Vec2 v = base_->GetLinearVelocity();
  const double dv = limits_.max_accel_mps2 * dt_s;
  vx_world_ = approach(static_cast<double>(v.x), target_x, dv);
  vy_world_ = approach(static_cast<double>(v.y), target_y, dv);
  wz_ = approach(static_cast<double>(base_->GetAngularVelocity()), wz_radps,
                 limits_.max_accel_wz_radps2 * dt_s);
  base_->SetLinearVelocity(b2Vec2(static_cast<float>(vx_world_), static_cast<float>(vy_world_)));
  base_->SetAngularVelocity(static_cast<float>(wz_));
  world_->Step(static_cast<float>(dt_s), kVelocityIterations, kPositionIterations);
}

PlanarState PhysicsWorld::base() const noexcept {
  PlanarState s;
  const b2Vec2 p = base_->GetPosition();
  s.x_m = static_cast<double>(p.x);
  s.y_m = static_cast<double>(p.y);
  s.yaw_rad = std::remainder(static_cast<double>(base_->GetAngle()), 2.0 * M_PI);
  const b2Vec2 v = base_->GetLinearVelocity();
  const double c = std::cos(s.yaw_rad);
  const double sn = std::sin(s.yaw_rad);
  s.vx_mps = c * static_cast<double>(v.x) + sn * static_cast<double>(v.y);
  s.vy_mps = -sn * static_cast<double>(v.x) + c * static_cast<double>(v.y);
  s.wz_radps = static_cast<double>(base_->GetAngularVelocity());
  return s;
}

int PhysicsWorld::collisions() const noexcept {
  return counter_->count();
}

void PhysicsWorld::set_base_pose(double x_m, double y_m, double yaw_rad) {
  base_->SetTransform(b2Vec2(static_cast<float>(x_m), static_cast<float>(y_m)),
                      static_cast<float>(yaw_rad));
  base_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  base_->SetAngularVelocity(0.0f);
}

}  // namespace teleop::host_sim
