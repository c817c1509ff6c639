// The onboard program's parts that need no socket: its command lines, the latency
// statistics, the sim clock and tools/send's delay queue.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "hal/linux/onboard/latency_stats.hpp"
#include "hal/linux/onboard/onboard_options.hpp"
#include "hal/linux/onboard/tick_timer.hpp"
#include "hal/linux/send/delay_queue.hpp"
#include "hal/linux/send/send_options.hpp"

namespace teleop::onboard {
namespace {

TEST(OnboardCli, Defaults_NeedOnlyTheKey) {
  const OnboardParse p = parse_onboard_cli({"--key", "k"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.options.robot, "sim");
  EXPECT_EQ(p.options.listen_port, 47800);
  EXPECT_EQ(p.options.clock, ClockMode::kWall);
  EXPECT_FALSE(p.options.realtime);
}

TEST(OnboardCli, EveryOption_IsRead) {
  const OnboardParse p = parse_onboard_cli(
      {"--key",    "k",           "--robot", "sim",     "--scene",       "laundry",   "--profile",
       "g1",       "--params",    "p",       "--param", "a=1",           "--param",   "b=2",
       "--listen", "127.0.0.1:0", "--clock", "sim",     "--realtime",    "--seconds", "12.5",
       "--seed",   "7",           "--out",   "o",       "--sim-timeout", "0.5"});
  ASSERT_TRUE(p.ok()) << p.error;
  const OnboardOptions& o = p.options;
  EXPECT_EQ(o.scene, "laundry");
  EXPECT_EQ(o.profile, "g1");
  EXPECT_EQ(o.params_file, "p");
  ASSERT_EQ(o.param_sets.size(), 2U);
  EXPECT_EQ(o.param_sets[1], "b=2");
  EXPECT_EQ(o.listen_address, "127.0.0.1");
  EXPECT_EQ(o.listen_port, 0);
  EXPECT_EQ(o.clock, ClockMode::kSim);
  EXPECT_TRUE(o.realtime);
  EXPECT_DOUBLE_EQ(o.seconds, 12.5);
  EXPECT_EQ(o.seed, 7U);
  EXPECT_EQ(o.out_dir, "o");
  EXPECT_DOUBLE_EQ(o.sim_timeout_s, 0.5);
}

TEST(OnboardCli, BadArguments_AreOneLineErrors) {
  const std::array<std::vector<std::string>, 11> bad{{
      {},                                         // no key
      {"--key"},                                  // no value
      {"--key", "k", "--robot", "tiago-ros"},     // not a robot side of this build
      {"--key", "k", "--listen", "localhost:1"},  // not dotted
      {"--key", "k", "--listen", "127.0.0.1"},    // no port
      {"--key", "k", "--listen", "127.0.0.1:65536"},
      {"--key", "k", "--clock", "fast"},
      {"--key", "k", "--seconds", "nan"},
      {"--key", "k", "--seconds", "1e300"},
      {"--key", "k", "--seed", "-1"},
      {"--key", "k", "--frobnicate", "1"},
  }};
  for (const auto& args : bad) {
    const OnboardParse p = parse_onboard_cli(args);
    EXPECT_FALSE(p.ok());
    EXPECT_EQ(p.error.find('\n'), std::string::npos) << p.error;
  }
}

TEST(OnboardCli, OperatorPage_ItsOptions_AndWhatTheyNeed) {
  const OnboardParse p =
      parse_onboard_cli({"--key", "k", "--operator-page", "--tls-cert", "c.pem", "--tls-key",
                         "k.pem", "--page-listen", "127.0.0.1:0", "--page-dir", "pages"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_TRUE(p.options.operator_page);
  EXPECT_EQ(p.options.tls_cert_file, "c.pem");
  EXPECT_EQ(p.options.tls_key_file, "k.pem");
  EXPECT_EQ(p.options.page_address, "127.0.0.1");
  EXPECT_EQ(p.options.page_port, 0);
  EXPECT_EQ(p.options.page_dir, "pages");
  const OnboardParse d = parse_onboard_cli({"--key", "k"});
  EXPECT_FALSE(d.options.operator_page);
  EXPECT_EQ(d.options.page_port, 47843);
  const std::array<std::pair<std::vector<std::string>, const char*>, 5> bad{{
      {{"--key", "k", "--operator-page"}, "needs --tls-cert"},
      {{"--key", "k", "--operator-page", "--tls-cert", "c"}, "needs --tls-cert"},
      {{"--key", "k", "--tls-cert", "c", "--tls-key", "k"}, "need --operator-page"},
      {{"--key", "k", "--page-listen", "127.0.0.1:1"}, "need --operator-page"},
      {{"--key", "k", "--operator-page", "--tls-cert", "c", "--tls-key", "k", "--clock", "sim"},
       "wall clock"},
  }};
  for (const auto& [args, why] : bad) {
    const OnboardParse b = parse_onboard_cli(args);
    EXPECT_FALSE(b.ok());
    EXPECT_NE(b.error.find(why), std::string::npos) << b.error;
  }
  EXPECT_FALSE(parse_onboard_cli({"--key", "k", "--operator-page", "--tls-cert", "c", "--tls-key",
                                  "k", "--page-listen", "robot:443"})
                   .ok());
}

TEST(SendCli, BadArguments_AreOneLineErrors) {
  const std::array<std::vector<std::string>, 8> bad{{
      {"x.csv"},                                       // no key
      {"--key", "k"},                                  // no CSV
      {"--key", "k", "a.csv", "b.csv"},                // two CSVs
      {"--key", "k", "--loss", "1", "a.csv"},          // certain loss
      {"--key", "k", "--rate", "0", "a.csv"},          // no progress
      {"--key", "k", "--jitter", "-1", "a.csv"},       // negative delay
      {"--key", "k", "--to", "127.0.0.1:0", "a.csv"},  // no port to send to
      {"--key", "k", "--clock", "sim", "--loss", "0.1", "a.csv"},
  }};
  for (const auto& args : bad) {
    const send::SendParse p = send::parse_send_cli(args);
    EXPECT_FALSE(p.ok());
    EXPECT_EQ(p.error.find('\n'), std::string::npos) << p.error;
  }
  const send::SendParse good =
      send::parse_send_cli({"--key", "k", "--to", "127.0.0.1:5000", "--loss", "0.5", "--jitter",
                            "20", "--rate", "2", "--seed", "3", "a.csv"});
  ASSERT_TRUE(good.ok()) << good.error;
  EXPECT_EQ(good.options.to_address, "127.0.0.1");
  EXPECT_EQ(good.options.to_port, 5000);
  EXPECT_DOUBLE_EQ(good.options.loss, 0.5);
  EXPECT_DOUBLE_EQ(good.options.jitter_ms, 20.0);
}

TEST(LatencyStats, Quantiles_OfAKnownSpread) {
  LatencyStats s;
  EXPECT_EQ(s.quantile_ns(0.5), 0U);
  for (std::uint64_t i = 1; i <= 100; ++i) {
    s.add(i * 10000);  // 10 µs .. 1 ms
  }
  EXPECT_EQ(s.count(), 100U);
  EXPECT_EQ(s.max_ns(), 1000000U);
  // The median sample is 500 µs: reported as its bin's upper edge, 501 µs.
  EXPECT_EQ(s.quantile_ns(0.5), 501000U);
  EXPECT_EQ(s.quantile_ns(0.99), 991000U);
  EXPECT_EQ(s.quantile_ns(1.0), 1000000U);  // capped at the exact maximum
}

TEST(LatencyStats, BeyondTheRange_IsTheExactMaximum) {
  LatencyStats s;
  s.add(5);
  s.add(3 * LatencyStats::kRangeNs);
  EXPECT_EQ(s.quantile_ns(0.99), 3 * LatencyStats::kRangeNs);
  EXPECT_EQ(s.quantile_ns(0.0), 1000U);
}

TEST(TickTimer, SimClock_AdvancesOnePeriodPerWait) {
  TickTimer t(ClockMode::kSim, 2000000);
  t.start();
  EXPECT_EQ(t.now_ns(), 0U);
  EXPECT_EQ(t.wait(), 0U);
  EXPECT_EQ(t.now_ns(), 2000000U);
  (void)t.wait();
  EXPECT_EQ(t.now_ns(), 4000000U);
  EXPECT_EQ(t.overruns(), 0U);
}

TEST(DelayQueue, EarliestDueLeavesFirst_AndFullIsRefused) {
  send::DelayQueue<2, 4> q;
  const std::array<std::uint8_t, 2> a{1, 1};
  const std::array<std::uint8_t, 2> b{2, 2};
  const std::array<std::uint8_t, 2> c{3, 3};
  const std::array<std::uint8_t, 5> big{};
  EXPECT_FALSE(q.push(big, 0));
  EXPECT_TRUE(q.push(a, 30));
  EXPECT_TRUE(q.push(b, 10));  // sent later, due earlier: overtakes a
  EXPECT_FALSE(q.push(c, 0));  // no slot left
  EXPECT_TRUE(q.pop_due(5).empty());
  auto first = q.pop_due(40);
  ASSERT_EQ(first.size(), 2U);
  EXPECT_EQ(first[0], 2);
  auto second = q.pop_due(40);
  ASSERT_EQ(second.size(), 2U);
  EXPECT_EQ(second[0], 1);
  EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace teleop::onboard
