// Clutch (firmware/control/clutch.hpp) on its own: the arm's engage/pause state machine in
// toggle mode (the paper's) and hold (dead-man) mode, and the pauses forced by link loss,
// tracking loss and the menu button.

#include "firmware/control/clutch.hpp"

#include <gtest/gtest.h>

namespace teleop::control {
namespace {

/// A tick with the link alive and the hand tracked.
ClutchIn live(bool grip, bool menu = false) {
  return ClutchIn{true, true, grip, menu};
}
/// A tick with the link alive but the hand not tracked.
ClutchIn untracked(bool grip) {
  return ClutchIn{true, false, grip, false};
}
/// A tick with the link lost (the buttons are whatever the stale sample says).
ClutchIn no_link(bool grip, bool menu = false) {
  return ClutchIn{false, true, grip, menu};
}

/// Engages a toggle clutch with one click (press, release).
void click(Clutch& c) {
  c.step(live(true));
  c.step(live(false));
}

// ---- toggle mode -------------------------------------------------------------------------

TEST(Clutch, StartsPaused_WhenNothingIsPressed) {
  Clutch c(ClutchMode::kToggle);
  EXPECT_FALSE(c.engaged());
  const ClutchOut out = c.step(live(false));
  EXPECT_FALSE(out.engaged);
  EXPECT_FALSE(out.engaged_now);
  EXPECT_FALSE(out.paused);
  EXPECT_FALSE(out.menu_pressed);
}

TEST(Clutch, ToggleEngagesOnTheGripEdge_AndReportsEngagedNowOnThatTickOnly) {
  Clutch c(ClutchMode::kToggle);
  // WHEN the grip is pressed and then held
  const ClutchOut press = c.step(live(true));
  const ClutchOut held = c.step(live(true));
  const ClutchOut released = c.step(live(false));
  // THEN the press engages (the control origin resets once), holding and releasing do not
  EXPECT_TRUE(press.engaged);
  EXPECT_TRUE(press.engaged_now);
  EXPECT_FALSE(press.paused);
  EXPECT_TRUE(held.engaged);
  EXPECT_FALSE(held.engaged_now);
  EXPECT_TRUE(released.engaged);
  EXPECT_FALSE(released.engaged_now);
  EXPECT_FALSE(released.paused);
}

TEST(Clutch, TogglePausesOnTheNextGripEdge_AndEngagesAgainOnTheOneAfter) {
  Clutch c(ClutchMode::kToggle);
  click(c);
  const ClutchOut second = c.step(live(true));
  EXPECT_FALSE(second.engaged);
  EXPECT_TRUE(second.paused);
  EXPECT_FALSE(second.engaged_now);
  c.step(live(false));
  const ClutchOut third = c.step(live(true));
  EXPECT_TRUE(third.engaged);
  EXPECT_TRUE(third.engaged_now);
}

TEST(Clutch, ToggleIgnoresAGripPressedWhileTrackingIsLost_EvenOnceTrackingReturns) {
  Clutch c(ClutchMode::kToggle);
  // GIVEN the hand untracked when the grip goes down
  const ClutchOut lost = c.step(untracked(true));
  EXPECT_FALSE(lost.engaged);
  EXPECT_TRUE(lost.paused);
  // WHEN tracking returns with the grip still held
  const ClutchOut back = c.step(live(true));
  // THEN the press was spent while lost: no engage until a new press
  EXPECT_FALSE(back.engaged);
  EXPECT_FALSE(back.engaged_now);
  c.step(live(false));
  EXPECT_TRUE(c.step(live(true)).engaged_now);
}

TEST(Clutch, TrackingLossPausesAnEngagedArm_OnEveryLostTick) {
  Clutch c(ClutchMode::kToggle);
  click(c);
  ASSERT_TRUE(c.engaged());
  for (int k = 0; k < 3; ++k) {
    const ClutchOut out = c.step(untracked(false));
    EXPECT_FALSE(out.engaged) << "lost tick " << k;
    EXPECT_TRUE(out.paused) << "lost tick " << k;
  }
  // Tracking back: still paused (re-engaging is the operator's choice).
  const ClutchOut back = c.step(live(false));
  EXPECT_FALSE(back.engaged);
  EXPECT_FALSE(back.paused);
}

TEST(Clutch, LinkLossPausesAndReadsNoButton_SoAGripEdgeDuringItDoesNothing) {
  Clutch c(ClutchMode::kToggle);
  click(c);
  const ClutchOut lost = c.step(no_link(true, true));
  EXPECT_FALSE(lost.engaged);
  EXPECT_TRUE(lost.paused);
  EXPECT_FALSE(lost.engaged_now);
  EXPECT_FALSE(lost.menu_pressed);  // the menu is not read either
  EXPECT_FALSE(c.engaged());
}

TEST(Clutch, MenuEdgePausesAnEngagedArmOnce_AndHoldingItDoesNotRepeat) {
  Clutch c(ClutchMode::kToggle);
  click(c);
  const ClutchOut press = c.step(live(false, true));
  EXPECT_TRUE(press.menu_pressed);
  EXPECT_TRUE(press.paused);
  EXPECT_FALSE(press.engaged);
  const ClutchOut held = c.step(live(false, true));
  EXPECT_FALSE(held.menu_pressed);
  EXPECT_FALSE(held.paused);
}

TEST(Clutch, MenuEdgeOfAPausedArmStillReportsThePress_ForHoming) {
  Clutch c(ClutchMode::kToggle);
  const ClutchOut out = c.step(live(false, true));
  EXPECT_TRUE(out.menu_pressed);
  EXPECT_TRUE(out.paused);
  EXPECT_FALSE(out.engaged);
}

TEST(Clutch, AMenuHeldThroughALinkLossIsNotANewPress_WhenTheLinkReturns) {
  Clutch c(ClutchMode::kToggle);
  ASSERT_TRUE(c.step(live(false, true)).menu_pressed);
  c.step(no_link(false, true));
  EXPECT_FALSE(c.step(live(false, true)).menu_pressed);
}

TEST(Clutch, ResetPauses_AndAGripHeldAcrossItIsNotANewPress) {
  Clutch c(ClutchMode::kToggle);
  c.step(live(true));
  ASSERT_TRUE(c.engaged());
  c.reset();
  EXPECT_FALSE(c.engaged());
  // The edge carries over: the grip still held after reset does not engage.
  EXPECT_FALSE(c.step(live(true)).engaged);
}

TEST(Clutch, ToggleGripPressOnTheMenuTick_PausesAnEngagedArm) {
  Clutch c(ClutchMode::kToggle);
  click(c);
  // WHEN grip and menu go down in the same sample
  const ClutchOut out = c.step(live(true, true));
  // THEN both ask for a pause: the arm must end paused (and the menu starts homing)
  EXPECT_TRUE(out.menu_pressed);
  EXPECT_FALSE(out.engaged);
  EXPECT_FALSE(out.engaged_now);
}

// ---- hold (dead-man) mode ----------------------------------------------------------------

TEST(Clutch, HoldEngagesWhileTheGripIsHeld_AndPausesOnTheTickItIsReleased) {
  Clutch c(ClutchMode::kHold);
  const ClutchOut press = c.step(live(true));
  EXPECT_TRUE(press.engaged);
  EXPECT_TRUE(press.engaged_now);
  for (int k = 0; k < 3; ++k) {
    const ClutchOut held = c.step(live(true));
    EXPECT_TRUE(held.engaged);
    EXPECT_FALSE(held.engaged_now);
  }
  const ClutchOut release = c.step(live(false));
  EXPECT_FALSE(release.engaged);
  EXPECT_TRUE(release.paused);
  // Released and released again: nothing more to pause.
  EXPECT_FALSE(c.step(live(false)).paused);
}

TEST(Clutch, HoldNeedsAReleaseAfterTrackingLoss_EvenWithTheGripHeldThroughout) {
  Clutch c(ClutchMode::kHold);
  ASSERT_TRUE(c.step(live(true)).engaged);
  // GIVEN a forced pause (tracking lost) while the dead-man is held
  const ClutchOut lost = c.step(untracked(true));
  EXPECT_TRUE(lost.paused);
  EXPECT_FALSE(lost.engaged);
  // WHEN tracking returns and the grip is still held
  for (int k = 0; k < 5; ++k) {
    EXPECT_FALSE(c.step(live(true)).engaged) << "held tick " << k;
  }
  // THEN only release-and-press engages again
  c.step(live(false));
  const ClutchOut again = c.step(live(true));
  EXPECT_TRUE(again.engaged);
  EXPECT_TRUE(again.engaged_now);
}

TEST(Clutch, HoldNeedsAReleaseAfterLinkLoss_EvenWithTheGripHeldThroughout) {
  Clutch c(ClutchMode::kHold);
  ASSERT_TRUE(c.step(live(true)).engaged);
  EXPECT_TRUE(c.step(no_link(true)).paused);
  EXPECT_FALSE(c.step(live(true)).engaged);
  c.step(live(false));
  EXPECT_TRUE(c.step(live(true)).engaged);
}

TEST(Clutch, HoldNeedsAReleaseAfterTheMenu_EvenWithTheGripHeldThroughout) {
  Clutch c(ClutchMode::kHold);
  ASSERT_TRUE(c.step(live(true)).engaged);
  const ClutchOut menu = c.step(live(true, true));
  EXPECT_TRUE(menu.menu_pressed);
  EXPECT_TRUE(menu.paused);
  EXPECT_FALSE(menu.engaged);
  EXPECT_FALSE(c.step(live(true, false)).engaged);
  c.step(live(false));
  EXPECT_TRUE(c.step(live(true)).engaged);
}

TEST(Clutch, HoldDoesNotEngageWhileTrackingIsLost) {
  Clutch c(ClutchMode::kHold);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(c.step(untracked(true)).engaged) << "lost tick " << k;
  }
}

TEST(Clutch, HoldAfterAReleaseOfTwoTicksEngagesOnTheNextPress) {
  Clutch c(ClutchMode::kHold);
  c.step(live(true));
  c.step(live(false));
  c.step(live(false));
  EXPECT_TRUE(c.step(live(true)).engaged_now);
}

TEST(Clutch, HoldAfterAReleaseOfOneTickEngagesOnTheNextPress) {
  Clutch c(ClutchMode::kHold);
  c.step(live(true));
  EXPECT_TRUE(c.step(live(false)).paused);
  // the grip was released (for one tick) and pressed again: a dead-man press
  const ClutchOut again = c.step(live(true));
  EXPECT_TRUE(again.engaged);
  EXPECT_TRUE(again.engaged_now);
}

}  // namespace
}  // namespace teleop::control
