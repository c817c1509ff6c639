// The GUI's event frames: which status frames fire, once per appearance, flicker within the
// spacing joined, a cap on the pictures; and the warnings' keys and order.
#include "host_sim/gui_events.hpp"

#include <gtest/gtest.h>

#include "firmware/profiles/tiago_profile.hpp"
#include "host_sim/gui_warnings.hpp"

namespace teleop::host_sim {
namespace {

const control::ControlParams kParams = profiles::kTiagoParams;

io::Status<double> calm() {
  io::Status<double> s;
  s.minimap.proximity = io::Proximity::kClear;
  return s;
}

TEST(GuiWarnings, KeysInDisplayOrder_WhenSeveralRaised) {
  io::Status<double> s = calm();
  s.damping_active = true;
  s.limits_hit = io::kLimitHeadPan | io::kLimitTorso;
  s.minimap.proximity = io::Proximity::kRed;
  const std::vector<GuiWarning> w = gui_warnings(s, kParams);
  ASSERT_EQ(w.size(), 4U);
  EXPECT_EQ(w[0].key, "base_slowed");
  EXPECT_EQ(w[0].text, "BASE SLOWED (x0.5)");
  EXPECT_EQ(w[1].key, "head_pan_limit");
  EXPECT_EQ(w[2].key, "torso_at_limit");
  EXPECT_EQ(w[3].key, "obstacle_close");
  EXPECT_EQ(w[3].text, "OBSTACLE < 0.1 m");
  EXPECT_TRUE(gui_warnings(calm(), kParams).empty());
}

TEST(GuiEvents, FiresOnAppearanceOnly_WhenAWarningStaysOn) {
  GuiEventDetector d;
  io::Status<double> s = calm();
  EXPECT_TRUE(d.step(s, kParams, 0.0).empty());
  s.limits_hit = io::kLimitHeadPan;
  EXPECT_EQ(d.step(s, kParams, 0.002), std::vector<std::string>{"head_pan_limit"});
  EXPECT_TRUE(d.step(s, kParams, 0.004).empty());  // still on
  s.limits_hit = 0;
  EXPECT_TRUE(d.step(s, kParams, 2.0).empty());
  s.limits_hit = io::kLimitHeadPan;
  EXPECT_EQ(d.step(s, kParams, 3.0).size(), 1U);  // a new appearance, 3 s later
  EXPECT_EQ(d.fired(), 2U);
}

TEST(GuiEvents, FlickerWithinTheSpacing_IsOneEvent) {
  GuiEventDetector d(1.0);
  io::Status<double> s = calm();
  int fired = 0;
  for (int i = 0; i < 500; ++i) {  // on and off every tick for 1 s at 500 Hz
    s.damping_active = i % 2 == 0;
    fired += static_cast<int>(d.step(s, kParams, i * 0.002).size());
  }
  EXPECT_EQ(fired, 1);
}

TEST(GuiEvents, FirstRedMiniMapOnce_AndTheLastMinuteOnce) {
  GuiEventDetector d;
  io::Status<double> s = calm();
  s.minimap.proximity = io::Proximity::kRed;
  EXPECT_EQ(d.step(s, kParams, 1.0),
            (std::vector<std::string>{"first_red_minimap", "obstacle_close"}));
  s.minimap.proximity = io::Proximity::kClear;
  d.step(s, kParams, 2.0);
  s.minimap.proximity = io::Proximity::kRed;
  EXPECT_EQ(d.step(s, kParams, 5.0), std::vector<std::string>{"obstacle_close"});
  s.has_time_limit = true;
  s.remaining_s = 61.0;
  EXPECT_TRUE(d.step(s, kParams, 6.0).empty());
  s.remaining_s = 59.9;
  EXPECT_EQ(d.step(s, kParams, 7.0), std::vector<std::string>{"last_minute"});
  EXPECT_TRUE(d.step(s, kParams, 8.0).empty());
}

TEST(GuiEvents, EachArmsExtensionWarning_IsItsOwnKind) {
  GuiEventDetector d;
  io::Status<double> s = calm();
  s.arms[1].extension_warning = true;
  EXPECT_EQ(d.step(s, kParams, 0.0), std::vector<std::string>{"extension_warning_right"});
  s.arms[0].extension_warning = true;
  EXPECT_EQ(d.step(s, kParams, 0.1), std::vector<std::string>{"extension_warning_left"});
}

TEST(GuiEvents, KeepsAtMostTheCap_AndCountsTheRest) {
  GuiEventDetector d(0.0, 3);
  io::Status<double> s = calm();
  for (int i = 0; i < 10; ++i) {
    s.limits_hit = i % 2 == 0 ? io::kLimitTorso : 0U;
    d.step(s, kParams, i * 1.0);
  }
  EXPECT_EQ(d.fired(), 3U);
  EXPECT_EQ(d.dropped(), 2U);
}

}  // namespace
}  // namespace teleop::host_sim
