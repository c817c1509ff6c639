#include "host_sim/objects.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace teleop::host_sim {

namespace {
Vec3 handle_world(const ObjectState& o, std::size_t h) {
  if (o.spec.handles_m.empty()) {
    return o.position;
  }
  const Vec2d& d = o.spec.handles_m[h];
  return o.position + o.rotation * Vec3(d.x, d.y, o.spec.handle_z_m);
}

std::size_t handle_count(const ObjectState& o) {
  return std::max<std::size_t>(1, o.spec.handles_m.size());
}

double planar_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}
}  // namespace

double tilt_rad(const ObjectState& o) {
  return std::acos(std::clamp(o.rotation(2, 2), -1.0, 1.0));
}

ObjectWorld::ObjectWorld(const SceneLayout& layout, const ObjectRules& rules)
    : layout_(layout), rules_(rules) {
  for (const ObjectSpec& s : layout.objects) {
    ObjectState o;
    o.spec = s;
    o.position = Vec3(s.x_m, s.y_m, s.z_m);
    o.blocks = s.blocks;
    objects_.push_back(o);
  }
  // Settle every object onto what it was placed on, so that "support" names it.
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    release(i, true);
  }
}

const ObjectState* ObjectWorld::find(const std::string& name) const {
  const int i = index_of(name);
  return i < 0 ? nullptr : &objects_[static_cast<std::size_t>(i)];
}

int ObjectWorld::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].spec.name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int ObjectWorld::held_object(std::size_t side) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].held_by[side]) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void ObjectWorld::update(RobotPlant& plant, const io::Command<double>& cmd, double dt_s) {
  for (std::size_t side = 0; side < 2; ++side) {
    const bool closed = cmd.gripper_closed[side];
    if (closed && !was_closed_[side]) {
      try_grasp(plant, side);
    } else if (!closed && was_closed_[side]) {
      const int held = held_object(side);
      if (held >= 0) {
        ObjectState& o = objects_[static_cast<std::size_t>(held)];
        o.held_by[side] = false;
        if (o.where == Where::kHeld && o.holders() < o.spec.hands_needed) {
          release(static_cast<std::size_t>(held));
        }
      }
    }
    was_closed_[side] = closed;
    const int held = held_object(side);
    // A gripper closes on what it holds: its fingers stop at the object's width.
    const double stop =
        held < 0
            ? 0.0
            : std::min(2.0 * objects_[static_cast<std::size_t>(held)].spec.radius_m,
                       plant.spec().gripper.max_opening_m) *
                  (objects_[static_cast<std::size_t>(held)].spec.handles_m.empty() ? 1.0 : 0.2);
    plant.set_gripper_stop(side, stop);
  }
  follow_holders(plant);
  check_knocks(plant);
  pour(dt_s);
}

void ObjectWorld::try_grasp(RobotPlant& plant, std::size_t side) {
  const Pose3& g = plant.gripper_pose(side);
  double best = std::numeric_limits<double>::infinity();
  int best_i = -1;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const ObjectState& o = objects_[i];
    if (o.where == Where::kKnocked || o.held_by[side]) {
      continue;
    }
    for (std::size_t h = 0; h < handle_count(o); ++h) {
      const double d = (handle_world(o, h) - g.translation).norm();
      if (d < best) {
        best = d;
        best_i = static_cast<int>(i);
      }
    }
  }
  if (best_i < 0 || best > rules_.near_miss_distance_m) {
    return;  // closing in free space is not an attempt at anything
  }
  if (best > rules_.capture_distance_m) {
    ++errors_.failed_grasps;
    return;
  }
  ObjectState& o = objects_[static_cast<std::size_t>(best_i)];
  o.held_by[side] = true;
  o.grip_offset[side] = g.inverse() * Pose3{o.rotation, o.position};
  if (o.holders() >= o.spec.hands_needed) {
    o.where = Where::kHeld;
    o.support.clear();
    o.container = -1;
  }
}

void ObjectWorld::follow_holders(const RobotPlant& plant) {
  const std::array<Pose3, 2> g{plant.gripper_pose(0), plant.gripper_pose(1)};
  for (auto& o : objects_) {
    if (o.where != Where::kHeld) {
      continue;
    }
    if (o.holders() == 1) {
      const std::size_t s = o.held_by[0] ? 0 : 1;
      const Pose3 p = g[s] * o.grip_offset[s];
      o.position = p.translation;
      o.rotation = p.rotation;
    } else {
      // Two hands: carried by the mean of where each hand puts it; orientation kept, as a
      // rigid two-handed carry would keep the basket level.
      o.position =
          0.5 * ((g[0] * o.grip_offset[0]).translation + (g[1] * o.grip_offset[1]).translation);
    }
    o.max_tilt_rad = std::max(o.max_tilt_rad, tilt_rad(o));
  }
  // Contents ride in their basket.
  for (ObjectState& o : objects_) {
    if (o.where == Where::kInBasket && o.container >= 0) {
      o.position = objects_[static_cast<std::size_t>(o.container)].position + o.container_offset;
    }
  }
}

void ObjectWorld::release(std::size_t index, bool settle) {
  ObjectState& o = objects_[index];
  o.held_by = {false, false};
  const double bottom = o.position.z() - o.spec.half_height_m;
  const Vec2d xy{o.position.x(), o.position.y()};
  const double slack = 0.03;  // [m] a release just below a rim or surface still lands on it

  // 1. A basket (or the mug) under it.
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    const ObjectState& c = objects_[j];
    if (j == index || (c.spec.kind != ObjectKind::kBasket && c.spec.kind != ObjectKind::kMug)) {
      continue;
    }
    const double c_bottom = c.position.z() - c.spec.half_height_m;
    const double c_rim = c.position.z() + c.spec.half_height_m;
    if (planar_distance(o.position, c.position) < c.spec.radius_m && bottom >= c_bottom - slack &&
        bottom <= c_rim + rules_.max_drop_m) {
      o.where = Where::kInBasket;
      o.support = c.spec.name;
      o.container = static_cast<int>(j);
      if (!settle) {
        o.position.z() = c_bottom + o.spec.half_height_m;
      }
      o.container_offset = o.position - c.position;
      return;
    }
  }
  // 2. A fixed receptacle (organiser pocket, marked region).
  for (const Receptacle& r : layout_.receptacles) {
    if (r.opening.contains(xy) && bottom >= r.bottom_m - slack &&
        bottom <= r.rim_m + rules_.max_drop_m) {
      o.where = Where::kInReceptacle;
      o.support = r.name;
      o.position.z() = r.bottom_m + o.spec.half_height_m;
      return;
    }
  }
  // 3. The highest furniture level at or below the object's bottom.
  double best_level = -1.0;
  const Furniture* best = nullptr;
  int best_index = 0;
  for (const Furniture& f : layout_.furniture) {
    if (!f.footprint.contains(xy)) {
      continue;
    }
    for (std::size_t k = 0; k < f.levels_m.size(); ++k) {
      const double lv = f.levels_m[k];
      if (lv <= bottom + slack && lv > best_level) {
        best_level = lv;
        best = &f;
        best_index = static_cast<int>(k);
      }
    }
  }
  if (best != nullptr && bottom - best_level <= rules_.max_drop_m) {
    o.where = Where::kResting;
    o.support = best->name;
    o.support_level = best_index;
    o.position.z() = best_level + o.spec.half_height_m;
    return;
  }
  // 4. Nothing catches it: the floor, an error unless it started there.
  o.where = Where::kOnFloor;
  o.support = "floor";
  if (!settle && o.position.z() - o.spec.half_height_m > 0.01) {
    ++errors_.failed_releases;
  }
  o.position.z() = o.spec.half_height_m;
}

void ObjectWorld::check_knocks(const RobotPlant& plant) {
  const PlanarState base = plant.world().base();
  const Vec3 base_p(base.x_m, base.y_m, 0.0);
  const double base_speed = std::hypot(base.vx_mps, base.vy_mps);
  const double footprint = plant.spec().base.footprint_radius_m;
  for (auto& o : objects_) {
    if (o.where == Where::kHeld || o.where == Where::kKnocked || o.where == Where::kInBasket) {
      continue;
    }
    for (std::size_t side = 0; side < 2; ++side) {
      if (held_object(side) >= 0 || o.held_by[side]) {
        continue;  // a gripper carrying something, or holding this one's handle
      }
      const Vec3 g = plant.gripper_pose(side).translation;
      const bool inside = planar_distance(g, o.position) < o.spec.radius_m &&
                          std::abs(g.z() - o.position.z()) < o.spec.half_height_m;
      if (inside && plant.gripper_speed(side) > rules_.knock_speed_mps) {
        o.where = Where::kKnocked;
        ++errors_.knocked_over;
      }
    }
    if (o.where == Where::kKnocked) {
      continue;
    }
    const double d = planar_distance(base_p, o.position);
    const bool low = o.position.z() - o.spec.half_height_m < rules_.base_height_m;
    if (low && d < footprint + o.spec.radius_m) {
      if (base_speed > rules_.knock_speed_mps * 0.25) {
        o.where = Where::kKnocked;
        ++errors_.knocked_over;
      } else {
        // Slow contact pushes it aside, radially out of the footprint.
        const double k = (footprint + o.spec.radius_m) / std::max(d, 1e-6);
        o.position.x() = base_p.x() + (o.position.x() - base_p.x()) * k;
        o.position.y() = base_p.y() + (o.position.y() - base_p.y()) * k;
      }
    }
  }
}

void ObjectWorld::pour(double dt_s) {
  for (ObjectState& b : objects_) {
    if (b.spec.kind != ObjectKind::kBottle || b.where != Where::kHeld || b.blocks <= 0) {
      continue;
    }
    if (tilt_rad(b) < rules_.pour_tilt_rad) {
      pour_clock_s_ = 0.0;
      continue;
    }
    pour_clock_s_ += dt_s;
    if (pour_clock_s_ < rules_.pour_interval_s) {
      continue;
    }
    pour_clock_s_ = 0.0;
    --b.blocks;
    const Vec3 mouth = b.position + b.rotation * Vec3(0.0, 0.0, b.spec.half_height_m);
    bool caught = false;
    for (ObjectState& m : objects_) {
      if (m.spec.kind != ObjectKind::kMug || m.where == Where::kKnocked) {
        continue;
      }
      const double rim = m.position.z() + m.spec.half_height_m;
      if (planar_distance(mouth, m.position) < m.spec.radius_m && mouth.z() >= rim - 0.01 &&
          mouth.z() <= rim + rules_.max_drop_m) {
        ++m.blocks;
        caught = true;
        break;
      }
    }
    if (!caught) {
      ++errors_.spills;
    }
  }
}

}  // namespace teleop::host_sim
