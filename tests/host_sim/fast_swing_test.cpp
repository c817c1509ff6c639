// A fast hand in every scene (issue 11, part 3): a test-only operator engages the right arm
// where the scene starts it and swings the controller straight at 1, 2 and 3 m/s (sampled
// at the rig's 90 Hz, as the scripted operators are), then holds it still. The simulated
// gripper must be within 1 cm of where the hand went within 0.5 s of the hand stopping,
// stay within 2 cm of the hand's straight path on its way (the catch-up follows the
// hand's path, not a joint-space line), and, where that path keeps clear of the scene's
// objects, knock nothing over.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "firmware/control/input_mapping.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::host_sim {
namespace {

constexpr std::size_t kR = robots::kRight;
constexpr double kRigRateHz = 90.0;
constexpr double kEngageS = 0.3;  ///< the grip is pressed here for 40 ms
constexpr double kSwingS = 0.6;   ///< the swing starts here

/// Engages the right arm, swings its controller by `d_base` (robot base frame) at
/// `speed_mps`, then holds everything still. Remembers where the gripper was when the
/// swing started (world frame), and where the hand is meant to end.
class SwingOperator final : public Operator {
 public:
  SwingOperator(const Vec3& d_base, double speed_mps) : d_base_(d_base), speed_(speed_mps) {}

  void sample(const Observation& obs, io::OperatorInput<double>& in) override {
    const double t = obs.t_s;
    if (t >= kSwingS && !started_) {
      started_ = true;
      start_world_ = obs.plant->gripper_pose(kR).translation;
      end_world_ = start_world_ + obs.plant->base_pose().rotation * d_base_;
    }
    const auto frame = static_cast<std::uint32_t>(std::floor(t * kRigRateHz + 1e-9));
    if (in.sequence != 0 && frame == last_frame_) {
      return;  // between the rig's frames the core sees the previous sample again
    }
    last_frame_ = frame;
    ++in.sequence;
    in.device = io::InputDevice::kViveWand;
    in.head.tracked = true;
    in.head.pose = math::to_msg(Pose3{math::Mat3<double>::Identity(), Vec3(0.0, 1.6, 0.0)});
    const math::Mat3<double> c = control::openxr_to_rep103_axes<double>();
    const double f = std::clamp((t - kSwingS) * speed_ / d_base_.norm(), 0.0, 1.0);
    for (std::size_t s = 0; s < 2; ++s) {
      io::ControllerInput<double>& ci = in.hands[s];
      Vec3 p(s == kR ? 0.2 : -0.2, 1.1, -0.3);
      if (s == kR) {
        p += c.transpose() * (d_base_ * f);
      }
      ci.pose.pose = math::to_msg(Pose3{math::Mat3<double>::Identity(), p});
      ci.pose.tracked = true;
      ci.grip = s == kR && t >= kEngageS && t < kEngageS + 0.04 ? 1.0 : 0.0;
    }
  }
  bool finished() const override { return false; }

  double stop_s() const { return kSwingS + d_base_.norm() / speed_; }
  bool started() const { return started_; }
  const Vec3& start_world() const { return start_world_; }
  const Vec3& end_world() const { return end_world_; }

 private:
  Vec3 d_base_;
  double speed_;
  std::uint32_t last_frame_ = 0;
  bool started_ = false;
  Vec3 start_world_ = Vec3::Zero();
  Vec3 end_world_ = Vec3::Zero();
};

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  return (p - (a + ab * t)).norm();
}

/// True when the segment a-b passes within `margin` of an object's cylinder.
bool passes_an_object(const ObjectWorld& w, const Vec3& a, const Vec3& b, double margin) {
  for (const ObjectState& o : w.objects()) {
    for (int k = 0; k <= 100; ++k) {
      const Vec3 p = a + (b - a) * (k / 100.0);
      const double planar = std::hypot(p.x() - o.position.x(), p.y() - o.position.y());
      if (planar < o.spec.radius_m + margin &&
          std::abs(p.z() - o.position.z()) < o.spec.half_height_m + margin) {
        return true;
      }
    }
  }
  return false;
}

struct Case {
  std::string scene;
  std::string swing;
  Vec3 d_base;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " / " << c.swing;
}

/// 20 cm swings from the arm's start pose, the hand's orientation held (the swings of
/// tests/control/fast_hand_test.cpp that every profile follows).
std::vector<Case> cases() {
  const std::vector<std::pair<std::string, Vec3>> swings = {
      {"up", Vec3(0.0, 0.0, 0.20)},
      {"out", Vec3(0.0, -0.20, 0.0)},
      {"up_out", Vec3(0.0, -0.14, 0.14)},
  };
  std::vector<Case> c;
  for (const Scene& s : all_scenes()) {
    for (const auto& [name, d] : swings) {
      c.push_back({s.name, name, d});
    }
  }
  return c;
}

class FastSwing : public testing::TestWithParam<Case> {};

TEST_P(FastSwing, GripperIsBackOnTheHandWithinHalfASecond_AndKnocksNothingOffItsPath) {
  const Scene& scene = *find_scene(GetParam().scene);
  for (const double v : {1.0, 2.0, 3.0}) {
    SCOPED_TRACE(std::to_string(v) + " m/s");
    auto op = std::make_unique<SwingOperator>(GetParam().d_base, v);
    const SwingOperator* swing = op.get();
    RunOptions opt;
    opt.seconds = swing->stop_s() + 0.7;
    opt.end_on_success = false;
    Simulation sim(scene, make_core_controller("tiago", 0.0), std::move(op), opt);
    double last_over_s = -1.0;  // the last time after the stop the error was 1 cm or more
    double max_path_m = 0.0;
    while (sim.step()) {
      if (!swing->started()) continue;
      const Vec3 g = sim.plant().gripper_pose(kR).translation;
      max_path_m =
          std::max(max_path_m, distance_to_segment(g, swing->start_world(), swing->end_world()));
      if (sim.t_s() >= swing->stop_s() && !((g - swing->end_world()).norm() < 0.01)) {
        last_over_s = sim.t_s();
      }
    }
    ASSERT_TRUE(sim.status().arms[kR].engaged);
    EXPECT_LT(last_over_s, swing->stop_s() + 0.5) << "path deviation " << max_path_m << " m";
    EXPECT_LE(max_path_m, 0.02);  // along the hand's path (the catch-up), not a joint line
    if (!passes_an_object(sim.objects(), swing->start_world(), swing->end_world(), 0.03)) {
      EXPECT_EQ(sim.errors().knocked_over, 0) << "path deviation " << max_path_m << " m";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, FastSwing, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& i) {
                           return i.param.scene + "_" + i.param.swing;
                         });

}  // namespace
}  // namespace teleop::host_sim
