// The operator CSV: header by name, rows validated with their line numbers, and playback
// that holds each row until the next while streaming at the rig's rate.
#include "host_sim/csv_operator.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace teleop::host_sim {
namespace {

/// A CSV with the header and one row per (t, right_grip, left_pad_y) triple.
std::string csv(const std::vector<std::array<double, 3>>& rows) {
  const std::vector<std::string> cols = operator_csv_columns();
  std::ostringstream s;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    s << (i ? "," : "") << cols[i];
  }
  s << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      double v = 0.0;
      if (cols[i] == "t") v = r[0];
      if (cols[i] == "right_grip") v = r[1];
      if (cols[i] == "left_pad_y") v = r[2];
      if (cols[i] == "head_qw" || cols[i] == "left_qw" || cols[i] == "right_qw") v = 1.0;
      if (cols[i] == "head_py") v = 1.6;
      s << (i ? "," : "") << v;
    }
    s << "\n";
  }
  return s.str();
}

TEST(OperatorCsv, ParsesEveryColumn_WhenWellFormed) {
  const CsvLoad l = parse_operator_csv(csv({{0.0, 0.0, 0.5}, {1.0, 1.0, -1.0}}), "rec.csv");
  ASSERT_TRUE(l.ok()) << l.error;
  ASSERT_EQ(l.rows.size(), 2U);
  EXPECT_DOUBLE_EQ(l.rows[1].t_s, 1.0);
  EXPECT_DOUBLE_EQ(l.rows[1].input.hands[1].grip, 1.0);
  EXPECT_DOUBLE_EQ(l.rows[0].input.hands[0].pad[1], 0.5);
  EXPECT_DOUBLE_EQ(l.rows[0].input.head.pose.position_m[1], 1.6);
  EXPECT_TRUE(l.rows[0].input.hands[0].pose.tracked);
}

TEST(OperatorCsv, AcceptsColumnsInAnyOrderAndComments_WhenHeaderNamesThem) {
  std::ostringstream text;
  text << "# recorded on the rig\n\n" << csv({{0.0, 1.0, 0.0}});
  const CsvLoad l = parse_operator_csv(text.str(), "rec.csv");
  ASSERT_TRUE(l.ok()) << l.error;
  EXPECT_EQ(l.rows.size(), 1U);
}

TEST(OperatorCsv, ReportsLineNumber_WhenFieldNotANumber) {
  const std::string good = csv({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}});
  const auto pos = good.rfind("\n1,");
  std::ostringstream text;
  text << good.substr(0, pos + 1) << 'x' << good.substr(pos + 2);
  const CsvLoad l = parse_operator_csv(text.str(), "rec.csv");
  EXPECT_FALSE(l.ok());
  EXPECT_NE(l.error.find("rec.csv:3:"), std::string::npos) << l.error;
  EXPECT_NE(l.error.find("'t'"), std::string::npos) << l.error;
}

TEST(OperatorCsv, ReportsLineNumber_WhenFieldCountWrong) {
  std::ostringstream text;
  text << csv({{0.0, 0.0, 0.0}}) << "2,3\n";
  const CsvLoad l = parse_operator_csv(text.str(), "rec.csv");
  EXPECT_NE(l.error.find("rec.csv:3: expected"), std::string::npos) << l.error;
}

TEST(OperatorCsv, Rejects_WhenTimeGoesBackwards) {
  const CsvLoad l = parse_operator_csv(csv({{1.0, 0.0, 0.0}, {0.5, 0.0, 0.0}}), "rec.csv");
  EXPECT_NE(l.error.find("rec.csv:3:"), std::string::npos) << l.error;
}

TEST(OperatorCsv, Rejects_WhenPadOutOfRange) {
  const CsvLoad l = parse_operator_csv(csv({{0.0, 0.0, 1.5}}), "rec.csv");
  EXPECT_NE(l.error.find("rec.csv:2:"), std::string::npos) << l.error;
  EXPECT_NE(l.error.find("left_pad_y"), std::string::npos) << l.error;
}

TEST(OperatorCsv, Rejects_WhenButtonNotBinary) {
  std::string text = csv({{0.0, 0.0, 0.0}});
  // right_menu is the 31st column (index 30): make it 0.5.
  const CsvLoad ok = parse_operator_csv(text, "rec.csv");
  ASSERT_TRUE(ok.ok());
  const std::vector<std::string> cols = operator_csv_columns();
  std::ostringstream row;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    row << (i ? "," : "") << (cols[i] == "right_menu" ? "0.5" : "0");
  }
  std::ostringstream all;
  all << text << row.str() << "\n";
  const CsvLoad l = parse_operator_csv(all.str(), "rec.csv");
  EXPECT_NE(l.error.find("right_menu"), std::string::npos) << l.error;
}

TEST(OperatorCsv, Rejects_WhenHeaderMissesAColumn) {
  const CsvLoad l = parse_operator_csv("t,head_qw\n0,1\n", "rec.csv");
  EXPECT_NE(l.error.find("rec.csv:1: header misses column"), std::string::npos) << l.error;
}

TEST(OperatorCsv, Rejects_WhenEmpty) {
  EXPECT_FALSE(parse_operator_csv("", "rec.csv").ok());
}

TEST(CsvOperator, HoldsEachRowAndStreamsAtRigRate_WhenPlayed) {
  CsvLoad l = parse_operator_csv(csv({{0.0, 0.0, 0.0}, {0.5, 1.0, 0.0}}), "rec.csv");
  ASSERT_TRUE(l.ok());
  CsvOperator op(std::move(l.rows), 90.0);
  io::OperatorInput<double> in{};
  Observation obs;
  std::uint32_t samples = 0;
  std::uint32_t last_seq = 0;
  for (int tick = 0; tick < 500; ++tick) {  // 1 s at 500 Hz
    obs.t_s = tick * 0.002;
    op.sample(obs, in);
    if (in.sequence != last_seq) {
      ++samples;
      last_seq = in.sequence;
    }
    EXPECT_DOUBLE_EQ(in.hands[1].grip, obs.t_s < 0.5 - 1e-9 ? 0.0 : 1.0) << obs.t_s;
  }
  EXPECT_NEAR(samples, 90U, 2U);  // the rig's 90 Hz, not one sample per row
  EXPECT_TRUE(op.finished());
}

}  // namespace
}  // namespace teleop::host_sim
