// The anti-replay window: newer, late (reordered) and replayed counters, the window's edge,
// large jumps, and a differential check against a plain set of seen counters.

#include "firmware/protocol/replay_window.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>

namespace teleop::protocol {
namespace {

TEST(ReplayWindow, Fresh_EveryPositiveCounterIsNewer_ZeroIsReplayed) {
  const ReplayWindow<256> w;
  EXPECT_EQ(w.classify(1), WindowVerdict::kNewer);
  EXPECT_EQ(w.classify(~std::uint64_t{0}), WindowVerdict::kNewer);
  EXPECT_EQ(w.classify(0), WindowVerdict::kReplayed);
}

TEST(ReplayWindow, Accepted_IsReplayed_GapsAreLate_Once) {
  ReplayWindow<256> w;
  w.accept(10);
  EXPECT_EQ(w.newest(), 10U);
  EXPECT_EQ(w.classify(10), WindowVerdict::kReplayed);
  EXPECT_EQ(w.classify(9), WindowVerdict::kLate);
  w.mark_late(9);
  EXPECT_EQ(w.classify(9), WindowVerdict::kReplayed);
  EXPECT_EQ(w.classify(11), WindowVerdict::kNewer);
}

TEST(ReplayWindow, Edge_OlderThanTheWindowIsReplayed) {
  ReplayWindow<256> w;
  w.accept(1000);
  EXPECT_EQ(w.classify(1000 - 255), WindowVerdict::kLate);
  EXPECT_EQ(w.classify(1000 - 256), WindowVerdict::kReplayed);
}

TEST(ReplayWindow, BigJump_ClearsTheBitmap_OldSeenStayReplayed) {
  ReplayWindow<256> w;
  w.accept(5);
  w.accept(6);
  w.accept(6 + 1000);
  EXPECT_EQ(w.classify(5), WindowVerdict::kReplayed) << "now older than the window";
  EXPECT_EQ(w.classify(6 + 999), WindowVerdict::kLate);
  w.accept(6 + 1064);  // a shift of exactly one word keeps 1006 seen, 1005 not
  EXPECT_EQ(w.classify(1006), WindowVerdict::kReplayed);
  EXPECT_EQ(w.classify(1007), WindowVerdict::kLate);
}

TEST(ReplayWindow, Differential_AgainstASetOfSeenCounters) {
  std::mt19937 g(12345);
  ReplayWindow<256> w;
  std::set<std::uint64_t> seen;
  std::uint64_t newest = 0;
  for (int i = 0; i < 20000; ++i) {
    // Mostly forward steps, some reordering, the occasional jump.
    const std::uint32_t r = static_cast<std::uint32_t>(g());
    std::uint64_t c = newest + 1 + r % 3;
    if (r % 5 == 0 && newest > 300) {
      c = newest - r % 300;
    } else if (r % 97 == 0) {
      c = newest + 200 + r % 200;
    }
    WindowVerdict expect = WindowVerdict::kNewer;
    if (c <= newest) {
      expect = (newest - c >= 256 || seen.count(c) != 0) ? WindowVerdict::kReplayed
                                                         : WindowVerdict::kLate;
    }
    ASSERT_EQ(w.classify(c), expect) << "counter " << c << " newest " << newest;
    if (expect == WindowVerdict::kNewer) {
      w.accept(c);
      newest = c;
      seen.insert(c);
    } else if (expect == WindowVerdict::kLate) {
      w.mark_late(c);
      seen.insert(c);
    }
  }
}

}  // namespace
}  // namespace teleop::protocol
