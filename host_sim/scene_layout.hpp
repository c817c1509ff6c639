#pragma once
// The static home a scene is set in, as plain data: walls, furniture with support
// surfaces, fixed containers (organiser pockets, a marked region), and the objects that can
// be grasped. World frame: x east, y north, z up [m]; everything axis-aligned so that the
// geometry tests can compute exact answers by hand.

#include <string>
#include <vector>

namespace teleop::host_sim {

/// A planar point or extent [m].
struct Vec2d {
  double x = 0.0;
  double y = 0.0;
};

/// An axis-aligned rectangle on the floor plan [m].
struct Rect {
  Vec2d center;
  Vec2d half_extent;

  bool contains(Vec2d p, double margin_m = 0.0) const noexcept {
    return p.x >= center.x - half_extent.x - margin_m &&
           p.x <= center.x + half_extent.x + margin_m &&
           p.y >= center.y - half_extent.y - margin_m && p.y <= center.y + half_extent.y + margin_m;
  }
};

/// Something the base cannot drive through: a wall, a table, a shelf, the wall organiser.
/// `levels_m` are the heights of its horizontal surfaces an object can rest on (a table
/// has one, a shelf several, a wall has none); `height_m` is its top, for the pictures.
struct Furniture {
  std::string name;
  Rect footprint;
  double height_m = 0.0;
  std::vector<double> levels_m;
};

/// A fixed receptacle an object may be released into (an organiser pocket, a marked region
/// on a shelf): its opening in plan and the height band [bottom, rim] it catches from.
struct Receptacle {
  std::string name;
  Rect opening;
  double bottom_m = 0.0;  ///< where a released object comes to rest [m]
  double rim_m = 0.0;     ///< a release above the rim still falls in when over the opening [m]
};

/// What an object is, for the rules that apply to it.
enum class ObjectKind {
  kItem,    ///< a thing to carry: container, bottle, cup, rag, clothing
  kBasket,  ///< carries what is released into it; may need two hands
  kMug,     ///< catches blocks poured from the bottle
  kBottle,  ///< holds blocks that pour out when tilted
};

/// An object as the scene places it. Its position is its centre; it rests with its bottom
/// (centre z - half_height) on the support below.
struct ObjectSpec {
  std::string name;
  ObjectKind kind = ObjectKind::kItem;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;  ///< centre, world frame [m]
  double radius_m = 0.03;                  ///< cylinder radius [m]
  double half_height_m = 0.05;             ///< [m]
  /// Grasp points relative to the centre [m]; empty = the centre. A basket's two handles.
  std::vector<Vec2d> handles_m;
  double handle_z_m = 0.0;  ///< handle height above the centre [m]
  int hands_needed = 1;     ///< 2: only held (and carried) when both grippers hold a handle
  int blocks = 0;           ///< bottle: blocks of "water" inside
};

/// The whole static layout of a scene.
struct SceneLayout {
  Rect room;  ///< inner extent of the walls [m]
  std::vector<Furniture> furniture;
  std::vector<Receptacle> receptacles;
  std::vector<ObjectSpec> objects;
  double base_x_m = 0.0, base_y_m = 0.0, base_yaw_rad = 0.0;  ///< robot start pose
  double torso_lift_m = 0.0;  ///< lift at the start [m] (clamped to the robot's range)
};

}  // namespace teleop::host_sim
