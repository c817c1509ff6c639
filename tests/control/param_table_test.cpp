// The parameter table: every field of ControlParams is in it once, its accessors read and
// write that field, its ranges reject what they should, the text form reads back what it
// writes, and validation names the first problem. A Core built from non-default parameters
// behaves by them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include "firmware/control/control_param_text.hpp"
#include "firmware/profiles/profiles.hpp"
#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

/// A value inside the entry's range, other than `v` (the middle, or the other bool/enum).
double other_value(const ParamInfo& p, double v) {
  if (p.type != ParamType::kDouble) {
    if (p.name == "arm_ik_period_ticks") {
      return v == 2.0 ? 4.0 : 2.0;
    }
    return v == p.min ? p.max : p.min;
  }
  const double mid = 0.5 * (p.min + p.max);
  return mid == v ? 0.25 * p.min + 0.75 * p.max : mid;
}

TEST(ParamTable, NamesAreUniqueAndEveryEntryDocumented) {
  std::set<std::string_view> names;
  for (const ParamInfo& p : kControlParamTable) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_FALSE(p.reason.empty()) << p.name;
    EXPECT_LT(p.min, p.max) << p.name;
    EXPECT_EQ(find_param(p.name), &p);
  }
  EXPECT_EQ(find_param("no_such_parameter"), nullptr);
}

TEST(ParamTable, EachSetterWritesItsOwnFieldOnly) {
  // GIVEN the defaults, WHEN one entry is set to another value, THEN that entry reads it
  // back and every other entry is unchanged (no two entries share a field, no entry is
  // wired to the wrong one).
  for (const ParamInfo& p : kControlParamTable) {
    ControlParams c = profiles::kTiagoParams;
    const double v = other_value(p, p.get(c));
    ASSERT_EQ(check_value(p, v), ParamStatus::kOk) << p.name;
    p.set(c, v);
    EXPECT_EQ(p.get(c), v) << p.name;
    for (const ParamInfo& q : kControlParamTable) {
      if (&q != &p) {
        EXPECT_EQ(q.get(c), q.get(profiles::kTiagoParams)) << p.name << " changed " << q.name;
      }
    }
  }
}

/// The data members declared in control_params.hpp, as parameter names ("assist." for the
/// AssistOptions group), read from the header itself.
std::set<std::string> declared_fields() {
  std::ifstream f(std::string(TELEOP_SOURCE_DIR) + "/firmware/control/control_params.hpp");
  std::set<std::string> out;
  std::string line;
  std::string prefix;
  while (std::getline(f, line)) {
    if (line.rfind("struct AssistOptions", 0) == 0) {
      prefix = "assist.";
    } else if (line.rfind("struct ControlParams", 0) == 0) {
      prefix.clear();
    } else if (line.rfind("struct CoreConfig", 0) == 0) {
      break;  // the run's configuration, not a parameter
    }
    // A member line: two spaces, a type the table knows, a name, " = ".
    for (const char* type : {"double ", "int ", "bool ", "ClutchMode ", "ExtensionMeasure "}) {
      const std::string head = std::string("  ") + type;
      if (line.rfind(head, 0) != 0) {
        continue;
      }
      const std::size_t eq = line.find(" = ", head.size());
      const std::string name = line.substr(head.size(), eq - head.size());
      if (eq != std::string::npos && !name.empty() &&
          name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_0123456789") == std::string::npos) {
        out.insert(prefix + name);
      }
    }
  }
  return out;
}

TEST(ParamTable, HasAnEntryForEveryDeclaredField) {
  const std::set<std::string> fields = declared_fields();
  ASSERT_GT(fields.size(), 30U);
  std::set<std::string> entries;
  for (const ParamInfo& p : kControlParamTable) {
    entries.insert(std::string(p.name));
  }
  EXPECT_EQ(entries, fields);
}

TEST(ParamTable, EveryProfileDefault_Validates) {
  EXPECT_TRUE(validate_params(profiles::TiagoProfile::kDefaultParams).ok());
  EXPECT_TRUE(validate_params(profiles::TiagoMcuProfile::kDefaultParams).ok());
  EXPECT_TRUE(validate_params(profiles::G1Profile::kDefaultParams).ok());
  EXPECT_TRUE(validate_params(profiles::SrsProfile::kDefaultParams).ok());
  static_assert(validate_params(profiles::kTiagoParams).ok(), "checked at compile time too");
}

TEST(ParamTable, OutOfRangeAndNonFinite_AreRefusedNamingTheParameter) {
  for (const ParamInfo& p : kControlParamTable) {
    for (const double bad : {p.min - 1.0, p.max + 1.0, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
      ControlParams c = profiles::kTiagoParams;
      p.set(c, bad);
      if (p.type == ParamType::kBool || p.type == ParamType::kEnum) {
        continue;  // the field's type cannot hold an out-of-range value
      }
      if (p.type == ParamType::kInt && !std::isfinite(bad)) {
        continue;  // int conversion of NaN is not a value; set_param refuses it first
      }
      const ParamCheck r = validate_params(c);
      EXPECT_EQ(r.status, ParamStatus::kOutOfRange) << p.name << " = " << bad;
      EXPECT_EQ(r.param, &p) << p.name;
    }
    EXPECT_EQ(check_value(p, std::numeric_limits<double>::quiet_NaN()), ParamStatus::kOutOfRange);
  }
}

TEST(ParamTable, RangeEnds_AreAccepted) {
  for (const ParamInfo& p : kControlParamTable) {
    EXPECT_EQ(check_value(p, p.min), ParamStatus::kOk) << p.name;
    if (p.name != "arm_ik_period_ticks") {
      EXPECT_EQ(check_value(p, p.max), ParamStatus::kOk) << p.name;
    }
  }
}

TEST(ParamTable, IkPeriod_MustBeAPowerOfTwo) {
  const ParamInfo& p = *find_param("arm_ik_period_ticks");
  EXPECT_EQ(check_value(p, 1.0), ParamStatus::kOk);
  EXPECT_EQ(check_value(p, 2.0), ParamStatus::kOk);
  EXPECT_EQ(check_value(p, 4.0), ParamStatus::kOk);
  EXPECT_EQ(check_value(p, 8.0), ParamStatus::kOk);
  EXPECT_EQ(check_value(p, 3.0), ParamStatus::kNotPowerOfTwo);
  EXPECT_EQ(check_value(p, 6.0), ParamStatus::kNotPowerOfTwo);
  EXPECT_EQ(check_value(p, 2.5), ParamStatus::kBadValue);
}

TEST(ParamTable, OrderedPairs_MustBeOrdered) {
  ControlParams c = profiles::kTiagoParams;
  c.pad_dead_zone = 0.5;  // both in range, but the dead zone not below the saturation
  c.pad_saturation = 0.4;
  const ParamCheck r = validate_params(c);
  EXPECT_EQ(r.status, ParamStatus::kOrder);
  EXPECT_EQ(r.param->name, "pad_dead_zone");
  EXPECT_EQ(r.other->name, "pad_saturation");
  c = profiles::kTiagoParams;
  c.proximity_caution_m = c.proximity_red_m;
  EXPECT_EQ(validate_params(c).status, ParamStatus::kOrder);
}

TEST(ParamText, FormatThenParse_GivesTheSameValue) {
  ControlParams c = profiles::kTiagoMcuParams;
  c.clutch = ClutchMode::kHold;
  c.quaternion_tolerance = 1.0 / 3.0 * 1e-3;
  c.vive_base_pad_needs_click = false;
  for (const ParamInfo& p : kControlParamTable) {
    char buf[48];
    const std::size_t n = format_param_value(p, c, buf);
    ASSERT_GT(n, 0U) << p.name;
    ControlParams d = profiles::kTiagoParams;
    const ParamCheck r = set_param(d, p.name, std::string_view(buf, n));
    ASSERT_TRUE(r.ok()) << p.name << " = " << std::string(buf, n);
    EXPECT_EQ(p.get(d), p.get(c)) << p.name;
  }
}

TEST(ParamText, TooSmallABuffer_WritesNothing) {
  char buf[2];
  EXPECT_EQ(format_param_value(*find_param("clutch"), profiles::kTiagoParams, buf), 0U);
  EXPECT_EQ(format_param_value(*find_param("tick_rate_hz"), profiles::kTiagoParams, buf), 0U);
}

TEST(ParamText, RefusedAssignment_LeavesTheParametersUnchanged) {
  ControlParams c = profiles::kTiagoParams;
  EXPECT_EQ(set_param(c, "delta_arm_m", "9").status, ParamStatus::kOutOfRange);
  EXPECT_EQ(set_param(c, "delta_arm_m", "0.6x").status, ParamStatus::kBadValue);
  EXPECT_EQ(set_param(c, "delta_arm_m", "").status, ParamStatus::kBadValue);
  EXPECT_EQ(set_param(c, "delta_arm", "0.6").status, ParamStatus::kUnknownName);
  EXPECT_EQ(set_param(c, "clutch", "2").status, ParamStatus::kBadValue);
  EXPECT_EQ(set_param_assignment(c, "delta_arm_m 0.6").status, ParamStatus::kSyntax);
  EXPECT_EQ(c.delta_arm_m, profiles::kTiagoParams.delta_arm_m);
  EXPECT_EQ(c.clutch, ClutchMode::kToggle);
}

TEST(ParamText, File_CommentsBlankLinesAndTheLastAssignmentWins) {
  ControlParams c = profiles::kTiagoParams;
  const ParamFileCheck r = apply_param_text(c,
                                            "# robot computer, kitchen trial\n"
                                            "\n"
                                            "  delta_arm_m = 0.6 # warn earlier\r\n"
                                            "clutch=hold\n"
                                            "delta_arm_m=0.65");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(c.delta_arm_m, 0.65);
  EXPECT_EQ(c.clutch, ClutchMode::kHold);
}

TEST(ParamText, File_StopsAtTheFirstBadLineAndNamesIt) {
  ControlParams c = profiles::kTiagoParams;
  const ParamFileCheck r = apply_param_text(c, "damping_alpha = 0.4\n\nfoo = 1\nclutch = hold\n");
  EXPECT_EQ(r.check.status, ParamStatus::kUnknownName);
  EXPECT_EQ(r.line, 3U);
  EXPECT_EQ(c.damping_alpha, 0.4);           // lines before it applied
  EXPECT_EQ(c.clutch, ClutchMode::kToggle);  // lines after it not
}

TEST(ParamCore, DeltaArmAndAlpha_TakeEffectAtRunTime) {
  // GIVEN TIAGo driving forward at full pad, WHEN the damping threshold is lowered below
  // the home pose's extension, THEN the base is slowed by the configured alpha.
  testing::Loop<double> plain;
  plain.left_pad(0.0, 1.0, true);
  plain.run(500);
  const double home_ext = plain.last.status.arms[robots::kRight].extension_m;
  ASSERT_GT(home_ext, 0.15);
  ControlParams p = profiles::kTiagoParams;
  p.delta_arm_m = home_ext - 0.05;
  p.damping_alpha = 0.25;
  ASSERT_TRUE(validate_params(p).ok());
  testing::Loop<double> tuned(p);
  tuned.left_pad(0.0, 1.0, true);
  tuned.run(500);
  const double v_plain = plain.last.command.base.vx_mps;
  const double v_tuned = tuned.last.command.base.vx_mps;
  EXPECT_GT(v_plain, 0.2);
  EXPECT_TRUE(tuned.last.status.damping_active);
  EXPECT_NEAR(v_tuned, 0.25 * v_plain, 1e-12);
}

TEST(ParamCore, TickRate_SetsThePeriodAndTheWatchdog) {
  ControlParams p = profiles::kTiagoParams;
  p.tick_rate_hz = 250.0;
  testing::Loop<double> loop(p);
  EXPECT_DOUBLE_EQ(loop.core.period_s(), 0.004);
  loop.run(3);
  // 0.1 s at 250 Hz = 25 ticks: the 25th stale tick is alive, the 26th is not.
  for (int i = 0; i < 25; ++i) {
    EXPECT_EQ(loop.tick_stale().status.input_flags & io::kInputLost, 0U) << i;
  }
  EXPECT_NE(loop.tick_stale().status.input_flags & io::kInputLost, 0U);
}

}  // namespace
}  // namespace teleop::control

namespace teleop::control {
namespace {

TEST(ParamText, ValuesBeyondDoubleOrLong_AreOutOfRangeNotGarbage) {
  ControlParams c = profiles::kTiagoParams;
  EXPECT_EQ(set_param(c, "delta_arm_m", "1e999").status, ParamStatus::kOutOfRange);
  EXPECT_EQ(set_param(c, "delta_arm_m", "-1e999").status, ParamStatus::kOutOfRange);
  EXPECT_EQ(set_param(c, "arm_ik_work_per_tick", "99999999999999999999999").status,
            ParamStatus::kOutOfRange);
  EXPECT_EQ(c.delta_arm_m, profiles::kTiagoParams.delta_arm_m);
}

TEST(ParamText, IntegersMustBeWrittenAsIntegers) {
  ControlParams c = profiles::kTiagoParams;
  EXPECT_EQ(set_param(c, "arm_ik_period_ticks", "2.0").status, ParamStatus::kBadValue);
  EXPECT_EQ(set_param(c, "arm_ik_period_ticks", "2e0").status, ParamStatus::kBadValue);
  EXPECT_TRUE(set_param(c, "arm_ik_period_ticks", " 2 ").ok());
  EXPECT_EQ(c.arm_ik_period_ticks, 2);
}

TEST(ParamText, File_ByteOrderMarkAndEveryLineEnding) {
  ControlParams c = profiles::kTiagoParams;
  const ParamFileCheck r =
      apply_param_text(c,
                       "\xEF\xBB\xBF"
                       "delta_arm_m = 0.6\r\ndamping_alpha = 0.3\rclutch = hold\n");
  ASSERT_TRUE(r.ok()) << static_cast<int>(r.check.status) << " line " << r.line;
  EXPECT_EQ(c.delta_arm_m, 0.6);
  EXPECT_EQ(c.damping_alpha, 0.3);
  EXPECT_EQ(c.clutch, ClutchMode::kHold);
  // Line numbers count CRLF once and a lone CR once.
  const ParamFileCheck bad = apply_param_text(c, "a_ok_line_is_not_here\r\n");
  EXPECT_EQ(bad.line, 1U);
  const ParamFileCheck third = apply_param_text(c, "delta_arm_m=0.6\r\n\rnope = 1\n");
  EXPECT_EQ(third.line, 3U);
  EXPECT_EQ(third.text, "nope = 1");
}

TEST(ParamTable, RepeatIntervalShorterThanATick_IsRefused) {
  ControlParams c = profiles::kTiagoParams;
  c.torso_repeat_interval_s = 0.001;  // half a tick at 500 Hz: it would round to "no repeat"
  const ParamCheck r = validate_params(c);
  EXPECT_EQ(r.status, ParamStatus::kBelowOneTick);
  EXPECT_EQ(r.param->name, "torso_repeat_interval_s");
  c.torso_repeat_interval_s = 0.002;  // exactly one tick
  EXPECT_TRUE(validate_params(c).ok());
}

TEST(ParamTable, WatchdogAndJumpFloors_CoverAHeadsetFrame) {
  // The lowest allowed timeout spans several frames at the slowest rig rate we serve
  // (Vive at 50 Hz: 20 ms), so a valid setting never drops the link between samples.
  const ParamInfo* timeout = find_param("input_timeout_s");
  const ParamInfo* rate = find_param("tick_rate_hz");
  ASSERT_TRUE(timeout != nullptr && rate != nullptr);
  EXPECT_GE(timeout->min, 2 * 0.02);
  EXPECT_GE(timeout->min * rate->min, 2.0);
}

TEST(ParamText, AnEnumValueOutsideItsNames_FormatsAsNothing) {
  ControlParams c = profiles::kTiagoParams;
  c.clutch = static_cast<ClutchMode>(7);
  char buf[16];
  EXPECT_EQ(format_param_value(*find_param("clutch"), c, buf), 0U);
  EXPECT_EQ(validate_params(c).status, ParamStatus::kOutOfRange);
}

}  // namespace
}  // namespace teleop::control
