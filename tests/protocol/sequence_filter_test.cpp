// SequenceFilter: new, duplicate, stale, restart, and wraparound at 2^32.

#include "firmware/protocol/sequence_filter.hpp"

#include <gtest/gtest.h>

namespace teleop::protocol {
namespace {

using V = SequenceVerdict;

TEST(SequenceFilter, FirstThenNewerDuplicateStale) {
  SequenceFilter f;
  EXPECT_FALSE(f.has_last());
  EXPECT_EQ(f.check(10), V::kFirst);
  EXPECT_EQ(f.check(11), V::kNewer);
  EXPECT_EQ(f.check(11), V::kDuplicate);
  EXPECT_EQ(f.check(14), V::kNewer);  // 12 and 13 missing
  EXPECT_EQ(f.check(12), V::kStale);  // reordered: arrives late
  EXPECT_EQ(f.last(), 14U);
  EXPECT_EQ(f.duplicates(), 1U);
  EXPECT_EQ(f.stale(), 1U);
  EXPECT_EQ(f.missed(), 2U);
}

TEST(SequenceFilter, Accepted) {
  EXPECT_TRUE(accepted(V::kFirst));
  EXPECT_TRUE(accepted(V::kNewer));
  EXPECT_TRUE(accepted(V::kRestart));
  EXPECT_FALSE(accepted(V::kDuplicate));
  EXPECT_FALSE(accepted(V::kStale));
}

TEST(SequenceFilter, Wraparound_IsAStepForward) {
  SequenceFilter f;
  EXPECT_EQ(f.check(0xFFFFFFFEU), V::kFirst);
  EXPECT_EQ(f.check(0xFFFFFFFFU), V::kNewer);
  EXPECT_EQ(f.check(0U), V::kNewer);
  EXPECT_EQ(f.check(2U), V::kNewer);
  EXPECT_EQ(f.check(0xFFFFFFFFU), V::kStale) << "three behind across the wrap";
  EXPECT_EQ(f.check(1U), V::kStale);
  EXPECT_EQ(f.missed(), 1U);
}

TEST(SequenceFilter, FarBehind_IsARestart) {
  SequenceFilter f(100);
  EXPECT_EQ(f.check(5000), V::kFirst);
  EXPECT_EQ(f.check(4900), V::kStale);    // exactly the window
  EXPECT_EQ(f.check(4899), V::kRestart);  // one more: the sender started over
  EXPECT_EQ(f.last(), 4899U);
  EXPECT_EQ(f.check(0), V::kRestart);
  EXPECT_EQ(f.check(1), V::kNewer);
  EXPECT_EQ(f.restarts(), 2U);
}

TEST(SequenceFilter, HalfRangeAhead_IsNewer_HalfPlusOne_IsBehind) {
  SequenceFilter f(10);
  f.check(0);
  EXPECT_EQ(f.check(0x7FFFFFFFU), V::kNewer);
  SequenceFilter g(10);
  g.check(0);
  EXPECT_EQ(g.check(0x80000000U), V::kRestart) << "2^31 ahead is ambiguous: taken as behind";
}

TEST(SequenceFilter, MissedSaturates) {
  SequenceFilter f(0);
  f.check(0);
  f.check(0x7FFFFFFFU);
  f.check(0xFFFFFFFEU);
  f.check(0x7FFFFFFDU);
  EXPECT_EQ(f.missed(), 0xFFFFFFFFU);
}

TEST(SequenceFilter, Reset_ForgetsLastAndCounters) {
  SequenceFilter f;
  f.check(7);
  f.check(7);
  f.reset();
  EXPECT_FALSE(f.has_last());
  EXPECT_EQ(f.duplicates(), 0U);
  EXPECT_EQ(f.check(3), V::kFirst);
}

}  // namespace
}  // namespace teleop::protocol
