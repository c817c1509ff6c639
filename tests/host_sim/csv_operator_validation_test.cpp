// The operator CSV's checks on bad input: a byte-order mark, duplicated columns, times
// beyond the longest run or not finite, values beyond the operator-input packet's ranges,
// the dropout column; and the playback of rows that share a t or mark a dropout.
#include <gtest/gtest.h>

#include <charconv>
#include <string>

#include "firmware/protocol/operator_input_packet.hpp"
#include "host_sim/csv_operator.hpp"
#include "host_sim/run_limits.hpp"
#include "tests/host_sim/recording.hpp"

namespace teleop::host_sim {
namespace {

using recording::csv_text;
using recording::Row;

/// The parse error for one data row with `column` set to `value` (empty when it parses).
std::string error_for(const std::string& column, const std::string& value) {
  return parse_operator_csv(csv_text({{{column, value}}}), "rec.csv").error;
}

std::string num(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

TEST(OperatorCsvInput, Parses_WhenFileStartsWithUtf8ByteOrderMark) {
  const CsvLoad l = parse_operator_csv("\xEF\xBB\xBF" + csv_text({{}}), "rec.csv");
  ASSERT_TRUE(l.ok()) << l.error;
  EXPECT_EQ(l.rows.size(), 1U);
}

TEST(OperatorCsvInput, RejectsWithLineAndColumn_WhenAColumnIsNamedTwice) {
  std::string text = csv_text({{}});
  text.insert(text.find('\n'), ",left_px");
  const std::size_t row = text.find('\n') + 1;
  text.insert(text.find('\n', row), ",5");
  const CsvLoad l = parse_operator_csv(text, "rec.csv");
  EXPECT_FALSE(l.ok());
  EXPECT_NE(l.error.find("rec.csv:1: column 'left_px' appears twice"), std::string::npos)
      << l.error;
}

TEST(OperatorCsvInput, RejectsWithLine_WhenTimeBeyondTheLongestRun) {
  for (const char* t : {"1e6", "1e300", "86400.5"}) {
    const std::string e = parse_operator_csv(csv_text({{{"t", "0"}}, {{"t", t}}}), "rec.csv").error;
    EXPECT_NE(e.find("rec.csv:3: column 't'"), std::string::npos) << t << ": " << e;
    EXPECT_NE(e.find("86400"), std::string::npos) << e;
  }
  EXPECT_EQ(error_for("t", std::to_string(kMaxRunSeconds)), "");
}

TEST(OperatorCsvInput, RejectsAsNotFinite_WhenTimeIsInfOrNan) {
  for (const char* t : {"inf", "-inf", "nan", "1e999"}) {
    const std::string e = error_for("t", t);
    EXPECT_NE(e.find("rec.csv:2: column 't' must be a finite number"), std::string::npos)
        << t << ": " << e;
  }
}

TEST(OperatorCsvInput, AppliesThePacketPositionRange_ToEveryPosition) {
  const std::string max = num(protocol::kMaxPositionM);
  for (const char* c : {"head_px", "left_py", "right_pz"}) {
    EXPECT_EQ(error_for(c, max), "") << c;
    EXPECT_EQ(error_for(c, "-" + max), "") << c;
    const std::string e = error_for(c, max + ".5");
    EXPECT_NE(e.find(std::string("rec.csv:2: column '") + c + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  }
}

TEST(OperatorCsvInput, AppliesThePacketQuaternionRange_ToEveryComponent) {
  const std::string max = num(protocol::kMaxQuatComponent);
  for (const char* c : {"head_qx", "left_qw", "right_qz"}) {
    EXPECT_EQ(error_for(c, max), "") << c;  // what the packet carries passes here too
    const std::string e = error_for(c, "1.02");
    EXPECT_NE(e.find(std::string("rec.csv:2: column '") + c + "'"), std::string::npos) << e;
  }
}

TEST(OperatorCsvInput, RejectsWithLine_WhenGripBeyondUnitRange) {
  EXPECT_NE(error_for("left_trigger", "1.5").find("rec.csv:2: column 'left_trigger'"),
            std::string::npos);
  EXPECT_NE(error_for("right_grip", "-0.1").find("rec.csv:2: column 'right_grip'"),
            std::string::npos);
}

TEST(OperatorCsvInput, ReadsTheOptionalDropoutColumn_WhenPresent) {
  const CsvLoad l = parse_operator_csv(
      csv_text({{{"t", "0"}}, {{"t", "1"}, {"dropout", "1"}}}, {"dropout"}), "rec.csv");
  ASSERT_TRUE(l.ok()) << l.error;
  EXPECT_FALSE(l.rows[0].dropout);
  EXPECT_TRUE(l.rows[1].dropout);
  const CsvLoad bad = parse_operator_csv(csv_text({{{"dropout", "0.5"}}}, {"dropout"}), "rec.csv");
  EXPECT_NE(bad.error.find("rec.csv:2: column 'dropout' must be 0 or 1"), std::string::npos)
      << bad.error;
}

/// Plays `rows` at 500 Hz for `seconds`; per tick the sample's sequence and right grip.
struct Played {
  std::vector<std::uint32_t> sequence;
  std::vector<double> grip;
};
Played play(const std::string& text, double seconds) {
  CsvLoad l = parse_operator_csv(text, "rec.csv");
  EXPECT_TRUE(l.ok()) << l.error;
  CsvOperator op(std::move(l.rows), 90.0);
  io::OperatorInput<double> in{};
  Played p;
  for (int tick = 0; tick * 0.002 < seconds - 1e-9; ++tick) {
    Observation obs;
    obs.t_s = tick * 0.002;
    op.sample(obs, in);
    p.sequence.push_back(in.sequence);
    p.grip.push_back(in.hands[1].grip);
  }
  return p;
}

TEST(CsvOperatorPlayback, PlaysEachRowOfATieForOneTick_WhenPressAndReleaseShareT) {
  const Played p = play(csv_text({{{"t", "0"}},
                                  {{"t", "0.5"}, {"right_grip", "1"}},
                                  {{"t", "0.5"}, {"right_grip", "0"}},
                                  {{"t", "0.51"}, {"right_grip", "0"}}}),
                        1.0);
  const std::size_t at = 250;  // t = 0.5 s
  EXPECT_EQ(p.grip[at - 1], 0.0);
  EXPECT_EQ(p.grip[at], 1.0);  // the press is sent, as its own sample
  EXPECT_NE(p.sequence[at], p.sequence[at - 1]);
  EXPECT_EQ(p.grip[at + 1], 0.0);  // and the release on the next tick
  EXPECT_NE(p.sequence[at + 1], p.sequence[at]);
  EXPECT_EQ(p.grip[at + 5], 0.0);  // the row after keeps its own time (0.51 s)
  EXPECT_NE(p.sequence[at + 5], p.sequence[at + 4]);
}

TEST(CsvOperatorPlayback, SendsNoNewSample_DuringARecordedDropout) {
  const Played p = play(
      csv_text({{{"t", "0"}}, {{"t", "0.2"}, {"dropout", "1"}}, {{"t", "0.6"}}}, {"dropout"}), 1.0);
  EXPECT_NE(p.sequence[99], p.sequence[90]);    // streaming at 90 Hz before (t < 0.2 s)
  EXPECT_EQ(p.sequence[299], p.sequence[100]);  // nothing from 0.2 s to 0.6 s
  EXPECT_NE(p.sequence[300], p.sequence[299]);  // the link is back at 0.6 s
  EXPECT_NE(p.sequence[400], p.sequence[300]);
}

}  // namespace
}  // namespace teleop::host_sim
