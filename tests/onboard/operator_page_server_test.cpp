// The operator page's server against a real TLS client on 127.0.0.1: its files, its one
// WebSocket connection judged by the link's guard like UDP, and the ways a stranger could
// try to use it: no key, a replayed recording, a second page, a page on another site, an
// oversize message. The test thread plays both the browser (PageClients) and the control
// tick (the link's poll and status); the server runs on its own thread as in the program.

#include "hal/linux/onboard/operator_page_server.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <string>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "firmware/protocol/byte_codec.hpp"
#include "firmware/protocol/operator_sender.hpp"
#include "hal/linux/camera_frame.hpp"
#include "hal/linux/operator_link.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "tests/onboard/page_client_rig.hpp"

namespace teleop::onboard {
namespace {

using testing::Bytes;
using testing::PageClient;
using testing::PageClients;
using Auth = hal::SodiumHmac128;
using Link = hal::OperatorLink<double, Auth>;
using Sender = protocol::OperatorSender<double, Auth>;

constexpr std::uint64_t kRobotNonce = 0x5eed5eed12345678ULL;
constexpr std::uint32_t kPumpMs = 3000;  // a bound only: every wait ends on its condition

std::array<std::uint8_t, 32> key(std::uint8_t first) {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(first + i);
  }
  return k;
}

void write_file(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

/// A page directory of the layout the server mounts, and a certificate from tools/keygen.
class PageFiles {
 public:
  PageFiles() {
    root_ = std::filesystem::temp_directory_path() /
            ("teleop_page_" + std::to_string(::getpid()) + "_" + std::to_string(++count_));
    std::filesystem::remove_all(root_);
    write_file(root_ / "page/www/index.html", kIndex);
    write_file(root_ / "page/node_modules/three/build/three.module.js", "export const X = 1;\n");
    write_file(root_ / "page/node_modules/@webxr-input-profiles/registry/dist/profilesList.json",
               "{}\n");
    write_file(root_ / "secret.txt", "not for the network\n");
    const std::string cmd = std::string(TELEOP_SOURCE_DIR) + "/tools/keygen --tls 127.0.0.1 " +
                            (root_ / "page.crt").string() + " " + (root_ / "page.key").string() +
                            " >/dev/null";
    ok_ = std::system(cmd.c_str()) == 0;
  }
  ~PageFiles() { std::filesystem::remove_all(root_); }
  PageFiles(const PageFiles&) = delete;
  PageFiles& operator=(const PageFiles&) = delete;

  bool ok() const { return ok_; }
  PageServerConfig config() const {
    PageServerConfig c;
    c.listen_address = "127.0.0.1";
    c.listen_port = 0;
    c.tls_cert_file = (root_ / "page.crt").string();
    c.tls_key_file = (root_ / "page.key").string();
    c.page_dir = (root_ / "page").string();
    return c;
  }
  static constexpr const char* kIndex = "<!doctype html><title>operator</title>\n";

 private:
  static inline int count_ = 0;
  std::filesystem::path root_;
  bool ok_ = false;
};

/// The server, the robot's link behind it, and the operator's sender for one test.
class PageServerTest : public ::testing::Test {
 protected:
  void start(const PageServerConfig& cfg) {
    ASSERT_TRUE(files_.ok());
    ASSERT_TRUE(clients_.ok());
    std::string error;
    server_ = start_operator_page_server(cfg, robot_auth_, frames_, error);
    ASSERT_NE(server_, nullptr) << error;
    hal::LinkConfig lc;
    lc.bind_address = "127.0.0.1";
    ASSERT_EQ(link_.open(lc, robot_auth_, kRobotNonce), hal::LinkStatus::kOk);
    link_.attach_page(&server_->port());
    status_.tick = 7;
  }
  void SetUp() override {
    PageServerConfig cfg = files_.config();
    cfg.handshake_grace_ms = 300;
    cfg.owner_idle_ms = 300;
    cfg.notice_period_ms = 100;
    start(cfg);
  }

  /// The control tick: every pending message through the guard, then the status.
  void tick() {
    const std::uint64_t now = hal::monotonic_ns();
    (void)link_.poll_input(now);
    (void)link_.send_status(status_, now);
  }

  Bytes packet(Sender& s) {
    Bytes b(protocol::kOperatorInputBytes);
    io::OperatorInput<double> in;
    in.device = io::InputDevice::kQuest3;
    in.head.tracked = true;
    in.head.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
    EXPECT_EQ(s.encode(in, hal::monotonic_ns(), b).status, protocol::ProtocolStatus::kOk);
    return b;
  }

  /// Sends the operator's packets on `c` until one is accepted and a status verified,
  /// answering the robot's statuses as the page does. True when bound.
  bool drive_until_bound(PageClient& c, Sender& s) {
    std::size_t seen = 0;
    const bool ok = clients_.pump(
        [&] { return s.robot_nonce() == kRobotNonce && link_.guard_counters().accepted > 0; },
        kPumpMs,
        [&] {
          for (; seen < c.binary.size(); ++seen) {
            io::Status<double> st;
            (void)s.accept_status(c.binary[seen], hal::monotonic_ns(), st);
          }
          if (c.open && c.to_send.empty()) {
            clients_.send(c, packet(s));
          }
          tick();
        });
    return ok;
  }

  PageFiles files_;
  hal::FrameMailbox frames_;
  PageClients clients_;
  std::unique_ptr<OperatorPageServer> server_;
  const Auth robot_auth_{key(1)};
  const Auth operator_auth_{key(1)};
  const Auth stranger_auth_{key(99)};
  Link link_;
  io::Status<double> status_{};
};

TEST_F(PageServerTest, Page_IsServedOverHttps_AndNothingOutsideItsMounts) {
  const std::uint16_t port = server_->listen_port();
  PageClient& index = clients_.get(port, "/");
  PageClient& three = clients_.get(port, "/vendor/three/three.module.js");
  PageClient& escape = clients_.get(port, "/../secret.txt");
  PageClient& escape2 = clients_.get(port, "/vendor/three/%2e%2e/%2e%2e/%2e%2e/%2e%2e/secret.txt");
  ASSERT_TRUE(clients_.pump(
      [&] { return index.closed && three.closed && escape.closed && escape2.closed; }, kPumpMs));
  EXPECT_EQ(index.http_status, 200);
  EXPECT_EQ(index.body, PageFiles::kIndex);
  EXPECT_EQ(three.http_status, 200);
  EXPECT_EQ(three.body, "export const X = 1;\n");
  EXPECT_NE(escape.http_status, 200);
  EXPECT_EQ(escape.body.find("not for the network"), std::string::npos);
  EXPECT_NE(escape2.http_status, 200);
  EXPECT_EQ(escape2.body.find("not for the network"), std::string::npos);
}

TEST_F(PageServerTest, Packets_OverTheWebSocket_AreJudgedByTheGuard_AndAnswered) {
  PageClient& c = clients_.connect(server_->listen_port());
  Sender s(operator_auth_, 0xa11ce);
  ASSERT_TRUE(drive_until_bound(c, s));
  // The handshake went as on UDP: one unbound packet answered, then accepted ones.
  EXPECT_GE(link_.guard_counters().unbound, 1U);
  EXPECT_GE(link_.counters().unbound_replies, 1U);
  EXPECT_EQ(link_.operator_session(), 0xa11ceU);
  EXPECT_EQ(link_.counters().page_messages, link_.counters().datagrams);
  // And the statuses keep coming to the bound page, verified by its sender.
  const std::size_t before = c.binary.size();
  ASSERT_TRUE(
      clients_.pump([&] { return c.binary.size() >= before + 3; }, kPumpMs, [&] { tick(); }));
  io::Status<double> st;
  const protocol::StatusVerdict v = s.accept_status(c.binary.back(), hal::monotonic_ns(), st);
  EXPECT_TRUE(v == protocol::StatusVerdict::kAccepted) << protocol::to_string(v);
  EXPECT_EQ(st.tick, 7U);
  EXPECT_TRUE(c.texts.empty());
}

TEST_F(PageServerTest, SecondPage_WhileTheFirstIsLive_IsRefusedWithAReason) {
  PageClient& first = clients_.connect(server_->listen_port());
  Sender s(operator_auth_, 0xf125);
  ASSERT_TRUE(drive_until_bound(first, s));
  PageClient& second = clients_.connect(server_->listen_port());
  Sender s2(operator_auth_, 0x5ec0);
  ASSERT_TRUE(clients_.pump([&] { return second.closed; }, kPumpMs,
                            [&] {
                              if (first.to_send.empty()) {
                                clients_.send(first,
                                              packet(s));  // the first operator keeps driving
                              }
                              tick();
                            }));
  EXPECT_EQ(second.close_code, 4001);
  EXPECT_EQ(second.close_reason, "another operator is connected");
  EXPECT_FALSE(first.closed);
  EXPECT_EQ(server_->counters().refused, 1U);
  EXPECT_EQ(link_.operator_session(), 0xf125U);
}

TEST_F(PageServerTest, Stranger_WithoutTheKey_HoldsTheSlotOnlyForTheGrace_AndIsToldWhy) {
  PageClient& stranger = clients_.connect(server_->listen_port());
  Sender forger(stranger_auth_, 0xbad);
  // Its forgeries are refused by the tag, and the page is told so (at a bounded rate).
  ASSERT_TRUE(clients_.pump([&] { return !stranger.texts.empty(); }, kPumpMs,
                            [&] {
                              if (stranger.open && stranger.to_send.empty()) {
                                clients_.send(stranger, packet(forger));
                              }
                              tick();
                            }));
  EXPECT_NE(stranger.texts.front().find(R"("verdict":"bad_tag")"), std::string::npos)
      << stranger.texts.front();
  EXPECT_EQ(link_.guard_counters().accepted, 0U);
  // Once the grace has passed, the real operator's page takes the slot.
  const std::uint64_t grace_end = hal::monotonic_ns() + 300'000'000ULL;
  ASSERT_TRUE(
      clients_.pump([&] { return hal::monotonic_ns() > grace_end; }, kPumpMs, [&] { tick(); }));
  PageClient& real = clients_.connect(server_->listen_port());
  Sender s(operator_auth_, 0x0e1);
  ASSERT_TRUE(drive_until_bound(real, s));
  ASSERT_TRUE(clients_.pump([&] { return stranger.closed; }, kPumpMs, [&] { tick(); }));
  EXPECT_EQ(stranger.close_code, 4002);
  EXPECT_EQ(server_->counters().displaced, 1U);
}

TEST_F(PageServerTest, Replayer_OfARecordedSession_CannotKeepTheSlot) {
  // A genuine session, recorded on the wire, then closed. Each packet goes once the last
  // was judged, so every recorded one reached the robot (a held-back packet is another
  // attack, bounded by freshness).
  PageClient& real = clients_.connect(server_->listen_port());
  Sender s(operator_auth_, 0x0ec);
  std::vector<Bytes> recorded;
  ASSERT_TRUE(clients_.pump(
      [&] { return s.robot_nonce() == kRobotNonce && link_.guard_counters().accepted >= 3; },
      kPumpMs,
      [&] {
        for (const Bytes& b : real.binary) {
          io::Status<double> st;
          (void)s.accept_status(b, hal::monotonic_ns(), st);
        }
        real.binary.clear();
        if (real.open && real.to_send.empty() &&
            link_.counters().page_messages == recorded.size()) {
          recorded.push_back(packet(s));
          clients_.send(real, recorded.back());
        }
        tick();
      }));
  ASSERT_TRUE(clients_.pump([&] { return link_.counters().page_messages == recorded.size(); },
                            kPumpMs, [&] { tick(); }))
      << link_.counters().page_messages << " of " << recorded.size() << ", ring full "
      << server_->counters().ring_full << ", queued " << real.to_send.size();
  clients_.close(real);
  ASSERT_TRUE(clients_.pump([&] { return real.closed; }, kPumpMs, [&] { tick(); }));
  const std::uint32_t accepted = link_.guard_counters().accepted;
  // The recorder replays it on a new connection: nothing is accepted (the handshake packets
  // it holds are answered, but with a blank status), so after the grace the next page takes
  // the slot.
  PageClient& replayer = clients_.connect(server_->listen_port());
  std::size_t next = 0;
  const std::uint64_t grace_end = hal::monotonic_ns() + 400'000'000ULL;
  ASSERT_TRUE(clients_.pump([&] { return hal::monotonic_ns() > grace_end; }, kPumpMs,
                            [&] {
                              if (replayer.open && replayer.to_send.empty()) {
                                clients_.send(replayer, recorded[next++ % recorded.size()]);
                              }
                              tick();
                            }));
  EXPECT_EQ(link_.guard_counters().accepted, accepted);
  EXPECT_GT(link_.guard_counters().replayed, 0U);
  ASSERT_FALSE(replayer.binary.empty());
  Sender recorded_session(operator_auth_, 0x0ec);
  for (const Bytes& b : replayer.binary) {
    io::Status<double> st;
    st.tick = 99;
    const protocol::StatusVerdict v = recorded_session.accept_status(b, hal::monotonic_ns(), st);
    EXPECT_TRUE(v == protocol::StatusVerdict::kRebound || v == protocol::StatusVerdict::kAccepted)
        << protocol::to_string(v);
    EXPECT_EQ(st.tick, 0U);  // the robot's state goes to the bound operator only
  }
  PageClient& next_page = clients_.connect(server_->listen_port());
  Sender s2(operator_auth_, 0x0ed);
  ASSERT_TRUE(drive_until_bound(next_page, s2));
  ASSERT_TRUE(clients_.pump([&] { return replayer.closed; }, kPumpMs, [&] { tick(); }));
  EXPECT_EQ(replayer.close_code, 4002);
}

/// The start of a 16 x 8 PNG: what the frame's sniffing reads.
Bytes png_start() {
  Bytes b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13,
             'I',  'H', 'D', 'R', 0,    0,    0,    16,   0, 0, 0, 8};
  for (int i = 0; i < 100; ++i) {
    b.push_back(static_cast<std::uint8_t>(i));
  }
  return b;
}

bool is_frame(const Bytes& m) {
  return m.size() >= 4 && m[0] == 'T' && m[1] == 'O' && m[2] == 'P' && m[3] == 'C';
}

TEST_F(PageServerTest, CameraPictures_GoTaggedAndBound_ToTheAcceptedOperatorOnly) {
  const Bytes picture = png_start();
  // A page without the key is connected, and the camera runs: it gets no picture.
  PageClient& stranger = clients_.connect(server_->listen_port());
  Sender forger(stranger_auth_, 0xbad);
  std::uint64_t stamp = 1;
  ASSERT_TRUE(clients_.pump([&] { return link_.guard_counters().bad_tag >= 20; }, kPumpMs,
                            [&] {
                              if (stranger.open && stranger.to_send.empty()) {
                                clients_.send(stranger, packet(forger));
                              }
                              ASSERT_TRUE(frames_.offer(picture, stamp++));
                              tick();
                            }));
  for (const Bytes& m : stranger.binary) {
    EXPECT_FALSE(is_frame(m));
  }
  clients_.close(stranger);
  ASSERT_TRUE(clients_.pump([&] { return stranger.closed; }, kPumpMs, [&] { tick(); }));
  // The operator's page, once bound and accepted, gets the pictures.
  PageClient& c = clients_.connect(server_->listen_port());
  Sender s(operator_auth_, 0xca3);
  ASSERT_TRUE(drive_until_bound(c, s));
  auto frame = [&c]() -> const Bytes* {
    for (const Bytes& m : c.binary) {
      if (is_frame(m)) {
        return &m;
      }
    }
    return nullptr;
  };
  ASSERT_TRUE(clients_.pump([&] { return frame() != nullptr; }, kPumpMs,
                            [&] {
                              if (c.to_send.empty()) {
                                clients_.send(c, packet(s));
                              }
                              (void)frames_.offer(picture, stamp++);
                              tick();
                            }));
  const Bytes& f = *frame();
  ASSERT_EQ(f.size(), hal::kFrameHeaderBytes + picture.size() + hal::kFrameTagBytes);
  EXPECT_EQ(f[4], 2);                                                  // version
  EXPECT_EQ(f[5], static_cast<std::uint8_t>(hal::ImageFormat::kPng));  // format
  EXPECT_EQ(protocol::get_u32(f, 8), f.size());
  EXPECT_EQ(protocol::get_u64(f, 12), kRobotNonce);
  EXPECT_GE(protocol::get_u64(f, 20), 1U);
  EXPECT_EQ(protocol::get_u64(f, 36), 0xca3U);
  EXPECT_EQ(protocol::get_u16(f, 44), 16);
  EXPECT_EQ(protocol::get_u16(f, 46), 8);
  EXPECT_TRUE(std::equal(picture.begin(), picture.end(), f.begin() + hal::kFrameHeaderBytes));
  const std::span<const std::uint8_t> all(f);
  const std::size_t body = f.size() - hal::kFrameTagBytes;
  EXPECT_TRUE(operator_auth_.verify(all.first(body), all.subspan(body).first<16>()));
  EXPECT_FALSE(stranger_auth_.verify(all.first(body), all.subspan(body).first<16>()));
  EXPECT_GE(server_->counters().frames, 1U);
}

TEST_F(PageServerTest, CrossSiteOrigin_OrAnotherPath_CannotOpenTheLink) {
  // libwebsockets' client writes "http://" before the origin it is given, so these are the
  // origins http://https://evil.example and http://127.0.0.1:PORT (a plain-HTTP page on the
  // robot's own address): neither is this server's https origin. The page's own origin is
  // tested with the real browser.
  const std::uint16_t port = server_->listen_port();
  PageClient& evil = clients_.connect(port, "/link", "https://evil.example");
  PageClient& plain = clients_.connect(port, "/link", "127.0.0.1:" + std::to_string(port));
  PageClient& path = clients_.connect(port, "/other");
  PageClient& tool = clients_.connect(port, "/link");  // no origin: not a browser page
  ASSERT_TRUE(clients_.pump([&] { return evil.closed && plain.closed && path.closed && tool.open; },
                            kPumpMs));
  EXPECT_TRUE(evil.failed);
  EXPECT_FALSE(evil.open);
  EXPECT_TRUE(plain.failed);
  EXPECT_TRUE(path.failed);
  EXPECT_EQ(server_->counters().bad_upgrade, 3U);
}

TEST_F(PageServerTest, OversizeMessage_IsCountedAsOnUdp_AndGarbageByTheGuard) {
  PageClient& c = clients_.connect(server_->listen_port());
  clients_.send(c, Bytes(4000, 0x55));  // larger than one MTU
  clients_.send(c, Bytes(12, 0x01));    // too short for a header
  ASSERT_TRUE(
      clients_.pump([&] { return link_.counters().page_messages >= 2; }, kPumpMs, [&] { tick(); }));
  EXPECT_EQ(link_.counters().oversize, 1U);
  EXPECT_EQ(link_.guard_counters().too_short, 1U);
  EXPECT_EQ(link_.guard_counters().accepted, 0U);
}

TEST(PageServerStart, MissingFiles_AreOneLineErrors) {
  const Auth auth(key(1));
  const auto frames = std::make_unique<hal::FrameMailbox>();
  PageFiles files;
  ASSERT_TRUE(files.ok());
  std::string error;
  PageServerConfig no_page = files.config();
  no_page.page_dir += "/nowhere";
  EXPECT_EQ(start_operator_page_server(no_page, auth, *frames, error), nullptr);
  EXPECT_NE(error.find("no operator page"), std::string::npos) << error;
  PageServerConfig no_cert = files.config();
  no_cert.tls_cert_file += ".missing";
  EXPECT_EQ(start_operator_page_server(no_cert, auth, *frames, error), nullptr);
  EXPECT_NE(error.find("tools/keygen --tls"), std::string::npos) << error;
  PageServerConfig bad_cert = files.config();
  bad_cert.tls_cert_file = bad_cert.tls_key_file;  // a key is not a certificate
  EXPECT_EQ(start_operator_page_server(bad_cert, auth, *frames, error), nullptr);
  EXPECT_NE(error.find("not a PEM certificate and its private key"), std::string::npos) << error;
  PageServerConfig other_key = files.config();
  PageFiles second;  // a certificate whose key is another one
  ASSERT_TRUE(second.ok());
  other_key.tls_key_file = second.config().tls_key_file;
  EXPECT_EQ(start_operator_page_server(other_key, auth, *frames, error), nullptr);
  EXPECT_NE(error.find("not a PEM certificate and its private key"), std::string::npos) << error;
}

TEST(PageServerStart, PortInUse_IsRefused) {
  const Auth auth(key(1));
  const auto frames = std::make_unique<hal::FrameMailbox>();
  PageFiles files;
  ASSERT_TRUE(files.ok());
  std::string error;
  const auto first = start_operator_page_server(files.config(), auth, *frames, error);
  ASSERT_NE(first, nullptr) << error;
  PageServerConfig same = files.config();
  same.listen_port = first->listen_port();
  EXPECT_EQ(start_operator_page_server(same, auth, *frames, error), nullptr);
  EXPECT_EQ(error.rfind("cannot serve", 0), 0U) << error;
}

}  // namespace
}  // namespace teleop::onboard
