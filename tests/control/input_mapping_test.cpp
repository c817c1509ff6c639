#include "firmware/control/input_mapping.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "firmware/control/pad_mapping.hpp"

namespace teleop::control {
namespace {

TEST(InputMapping, OpenXrForwardIsRep103PlusX) {
  // GIVEN a device 1 m ahead of the stage origin (-z in OpenXR), 0.5 m up, 0.2 m right.
  math::PoseMsg<double> m;
  m.position_m = {0.2, 0.5, -1.0};
  const math::Pose<double> p = openxr_to_rep103(m);
  // THEN in REP-103 it is +x forward, -y (right), +z up, with identity rotation.
  EXPECT_DOUBLE_EQ(p.translation.x(), 1.0);
  EXPECT_DOUBLE_EQ(p.translation.y(), -0.2);
  EXPECT_DOUBLE_EQ(p.translation.z(), 0.5);
  EXPECT_TRUE(p.rotation.isApprox(math::Mat3<double>::Identity(), 1e-15));
}

TEST(InputMapping, OpenXrYawLeftIsRep103PositiveYaw) {
  // A head turned 90 deg to the left: rotation about OpenXR +y (up) by +90 deg.
  const double h = std::sqrt(0.5);
  math::PoseMsg<double> m;
  m.orientation_wxyz = {h, 0.0, h, 0.0};
  const math::Pose<double> p = openxr_to_rep103(m);
  // The body x axis (forward) now points along REP-103 +y (left).
  EXPECT_NEAR(p.rotation(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(p.rotation(1, 0), 1.0, 1e-15);
  EXPECT_NEAR(p.rotation(2, 0), 0.0, 1e-15);
}

TEST(InputMapping, NonUnitOrNonFiniteQuaternionIsInvalid) {
  math::PoseMsg<double> m;
  EXPECT_TRUE(pose_msg_valid(m, 1e-3));
  m.orientation_wxyz = {0.9, 0.0, 0.0, 0.0};
  EXPECT_FALSE(pose_msg_valid(m, 1e-3));
  m.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
  m.position_m[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(pose_msg_valid(m, 1e-3));
  m.position_m[1] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(pose_msg_valid(m, 1e-3));
}

TEST(InputMapping, QuestGripHasThresholdAndHysteresis) {
  InputMapper<double> mapper(ControlParams{});
  io::OperatorInput<double> in{};
  in.device = io::InputDevice::kQuest3;
  const std::array<double, 7> grip{0.5, 0.61, 0.5, 0.41, 0.39, 0.59, 0.61};
  const std::array<bool, 7> want{false, true, true, true, false, false, true};
  for (std::size_t k = 0; k < grip.size(); ++k) {
    in.hands[0].grip = grip[k];
    EXPECT_EQ(mapper.step(in).hands[0].grip, want[k]) << "sample " << k;
  }
}

TEST(InputMapping, QuestStickPressNeedsNoClick) {
  InputMapper<double> mapper(ControlParams{});
  io::OperatorInput<double> in{};
  in.device = io::InputDevice::kQuest3;
  in.hands[1].pad = {0.0, 0.7};
  EXPECT_TRUE(mapper.step(in).hands[1].pad_pressed);
  in.hands[1].pad = {0.0, 0.5};  // inside the hysteresis band: still pressed
  EXPECT_TRUE(mapper.step(in).hands[1].pad_pressed);
  in.hands[1].pad = {0.0, 0.3};
  EXPECT_FALSE(mapper.step(in).hands[1].pad_pressed);
}

TEST(InputMapping, VivePadPressIsTheClick) {
  InputMapper<double> mapper(ControlParams{});
  io::OperatorInput<double> in{};
  in.hands[1].pad = {0.0, 0.9};
  EXPECT_FALSE(mapper.step(in).hands[1].pad_pressed);
  EXPECT_FALSE(mapper.step(in).hands[0].pad_drives);
  in.hands[1].pad_pressed = true;
  in.hands[0].pad_pressed = true;
  const MappedInput<double> m = mapper.step(in);
  EXPECT_TRUE(m.hands[1].pad_pressed);
  EXPECT_TRUE(m.hands[0].pad_drives);
}

TEST(InputMapping, InvalidButtonValueKeepsPreviousState) {
  InputMapper<double> mapper(ControlParams{});
  io::OperatorInput<double> in{};
  in.hands[0].grip = 1.0;
  EXPECT_TRUE(mapper.step(in).hands[0].grip);
  in.hands[0].grip = std::numeric_limits<double>::quiet_NaN();
  const MappedInput<double> m = mapper.step(in);
  EXPECT_FALSE(m.hands[0].buttons_valid);
  EXPECT_TRUE(m.hands[0].grip);
  in.hands[0].grip = 0.0;
  in.hands[0].pad = {2.0, 0.0};  // out of range
  EXPECT_FALSE(mapper.step(in).hands[0].buttons_valid);
}

TEST(PadMapping, DominantAxisWithMargin) {
  const double margin = 0.2;
  EXPECT_EQ(classify_pad<double>({0.1, 0.9}, true, margin), PadDirection::kUp);
  EXPECT_EQ(classify_pad<double>({0.1, -0.9}, true, margin), PadDirection::kDown);
  EXPECT_EQ(classify_pad<double>({-0.9, 0.1}, true, margin), PadDirection::kLeft);
  EXPECT_EQ(classify_pad<double>({0.9, 0.1}, true, margin), PadDirection::kRight);
  EXPECT_EQ(classify_pad<double>({0.6, 0.7}, true, margin), PadDirection::kNone);
  EXPECT_EQ(classify_pad<double>({0.1, 0.9}, false, margin), PadDirection::kNone);
}

TEST(PadMapping, DeadZoneSaturationAndShaping) {
  const PadShaper<double> m{0.15, 0.95, 0.5};
  EXPECT_EQ(m.fraction(0.1), 0.0);
  EXPECT_EQ(m.fraction(0.15), 0.0);
  EXPECT_EQ(m.fraction(0.95), 1.0);
  EXPECT_EQ(m.fraction(1.2), 1.0);
  // Halfway: n = 0.5 -> 0.5 * 0.5 + 0.5 * 0.125.
  EXPECT_DOUBLE_EQ(m.fraction(0.55), 0.3125);
  // A full diagonal stays within the unit disc.
  const auto v = m.map({1.0, 1.0});
  EXPECT_NEAR(v[0] * v[0] + v[1] * v[1], 1.0, 1e-15);
}

}  // namespace
}  // namespace teleop::control
