#pragma once
// Small helpers the scene files share: furniture and objects by their numbers, and the
// pick / place sub-plans every manipulation scene is made of.

#include <memory>
#include <optional>
#include <string>

#include "host_sim/scene.hpp"

namespace teleop::host_sim::build {

inline Furniture table(std::string name, double cx, double cy, double hx, double hy,
                       double height_m) {
  return Furniture{std::move(name), {{cx, cy}, {hx, hy}}, height_m, {height_m}};
}

inline Furniture shelf(std::string name, double cx, double cy, double hx, double hy,
                       std::vector<double> levels_m, double top_m) {
  return Furniture{std::move(name), {{cx, cy}, {hx, hy}}, top_m, std::move(levels_m)};
}

/// A cylinder standing on a surface at height `surface_m`.
inline ObjectSpec item(std::string name, double x, double y, double surface_m, double radius_m,
                       double half_height_m, ObjectKind kind = ObjectKind::kItem) {
  ObjectSpec o;
  o.name = std::move(name);
  o.kind = kind;
  o.x_m = x;
  o.y_m = y;
  o.z_m = surface_m + half_height_m;
  o.radius_m = radius_m;
  o.half_height_m = half_height_m;
  return o;
}

/// A point fixed the first time it is asked for: "lift from where it is now".
inline TargetFn from_object_once(std::string name, const Vec3& offset) {
  auto fixed = std::make_shared<std::optional<Vec3>>();
  TargetFn live = object_point(std::move(name), offset);
  return [fixed, live](const Observation& obs) {
    if (!fixed->has_value()) {
      *fixed = live(obs);
    }
    return fixed->value();
  };
}

/// Where gripper `side` must be so that the object it holds has its centre at `centre`.
inline TargetFn carry_to(std::size_t side, std::string name, const Vec3& centre) {
  return [side, name = std::move(name), centre](const Observation& obs) {
    const ObjectState* o = obs.objects->find(name);
    const Vec3 g = obs.plant->gripper_pose(side).translation;
    return o == nullptr ? centre : Vec3(centre + (g - o->position));
  };
}

/// The hand's own position, fixed the first time it is asked for: "hold it here".
inline TargetFn hand_here(std::size_t side) {
  auto fixed = std::make_shared<std::optional<Vec3>>();
  return [fixed, side](const Observation& obs) {
    if (!fixed->has_value()) {
      *fixed = obs.plant->gripper_pose(side).translation;
    }
    return fixed->value();
  };
}

/// The hand's position when first asked for, moved by `offset` [m]: "lift the hand away".
inline TargetFn hand_offset_once(std::size_t side, const Vec3& offset) {
  auto fixed = std::make_shared<std::optional<Vec3>>();
  return [fixed, side, offset](const Observation& obs) {
    if (!fixed->has_value()) {
      *fixed = Vec3(obs.plant->gripper_pose(side).translation + offset);
    }
    return fixed->value();
  };
}

/// A point given in the base frame (x forward, y left) at a world height `z_m`: where a
/// person tucks a hand in while driving.
inline TargetFn in_base(double x_m, double y_m, double z_m) {
  return [x_m, y_m, z_m](const Observation& obs) {
    const Vec3 p = obs.plant->base_pose() * Vec3(x_m, y_m, 0.0);
    return Vec3(p.x(), p.y(), z_m);
  };
}

/// Where gripper `side` must be so that the bottle's mouth is `above_m` over the mug's rim
/// centre: followed while the bottle turns, so the blocks fall into the mug.
inline TargetFn pour_over(std::size_t side, std::string bottle, std::string mug, double above_m) {
  return [side, bottle = std::move(bottle), mug = std::move(mug), above_m](const Observation& obs) {
    const ObjectState* b = obs.objects->find(bottle);
    const ObjectState* m = obs.objects->find(mug);
    Vec3 g = obs.plant->gripper_pose(side).translation;  // not const: returned by move
    if (b == nullptr || m == nullptr) {
      return g;
    }
    const Vec3 mouth = b->position + b->rotation * Vec3(0, 0, b->spec.half_height_m);
    const Vec3 want(m->position.x(), m->position.y(),
                    m->position.z() + m->spec.half_height_m + above_m);
    return Vec3(want + (g - mouth));
  };
}

/// The phases of picking `name` with `side`: look, hover above, descend, close, lift.
inline void pick(Plan& plan, std::size_t side, const std::string& name, double lift_m = 0.12) {
  Phase approach;
  approach.push_back(look_at(object_point(name)));
  approach.push_back(reach(side, object_point(name, Vec3(0, 0, 0.12))));
  plan.push_back(std::move(approach));
  Phase descend;
  descend.push_back(reach(side, object_point(name), true));
  plan.push_back(std::move(descend));
  Phase close;
  close.push_back(grip(side, true));
  plan.push_back(std::move(close));
  Phase up;
  up.push_back(reach(side, from_object_once(name, Vec3(0, 0, lift_m))));
  plan.push_back(std::move(up));
}

/// The phases of placing what `side` holds with its centre at `centre`: carry above, lower,
/// open, move away upward.
inline void place(Plan& plan, std::size_t side, const std::string& name, const Vec3& centre,
                  double above_m = 0.10) {
  Phase carry;
  carry.push_back(look_at(point(centre)));
  carry.push_back(reach(side, carry_to(side, name, centre + Vec3(0, 0, above_m))));
  plan.push_back(std::move(carry));
  Phase lower;
  lower.push_back(reach(side, carry_to(side, name, centre), true));
  plan.push_back(std::move(lower));
  Phase open;
  open.push_back(grip(side, false));
  plan.push_back(std::move(open));
  Phase away;
  away.push_back(reach(side, hand_offset_once(side, Vec3(0, 0, 0.10)), true));
  plan.push_back(std::move(away));
}

/// One phase from a list of actions (move-only, so no initializer_list).
template <class... A>
Phase phase(A&&... actions) {
  Phase p;
  (p.push_back(std::forward<A>(actions)), ...);
  return p;
}

/// A phase that first steps the torso to `lift_m`, then does `actions`; on a robot without
/// a lift (G1) just the actions: its plans place things where its fixed shoulders reach.
template <class... A>
Phase with_torso(const SceneFit& fit, double lift_m, A&&... actions) {
  Phase p;
  if (fit.has_lift()) {
    p.push_back(torso(lift_m));
  }
  (p.push_back(std::forward<A>(actions)), ...);
  return p;
}

}  // namespace teleop::host_sim::build
