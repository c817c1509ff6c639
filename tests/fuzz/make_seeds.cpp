// make_seeds DIR: writes the packet and operator-CSV seeds of the fuzz targets into
// DIR/<target>/ (the committed tests/fuzz/corpus/ came from it). Few, small, and each packet
// stream a scenario that reaches one group of checks (sessions, replays, reordering,
// freshness, rotation, the tag budget, values), so the fuzzer starts behind the tag. The
// parameter-text seeds are hand-written files.

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/operator_link_guard.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "host_sim/csv_operator.hpp"
#include "tests/fuzz/fuzz_link.hpp"
#include "tests/fuzz/seed_stream.hpp"
#include "tests/protocol/test_packets.hpp"

namespace {

namespace fs = std::filesystem;
namespace p = teleop::protocol;
namespace f = teleop::fuzz;
namespace io = teleop::io;
namespace t = teleop::protocol::testing;

constexpr std::uint32_t kTickUs = 2000;
constexpr std::uint64_t kA = 0xA1A1A1A1A1A1A1A1ULL;
constexpr std::uint64_t kB = 0xB2B2B2B2B2B2B2B2ULL;

bool write(const fs::path& path, const f::Bytes& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(file);
}

/// An operator packet of `session` number `counter` stamped now, bound to `peer`.
f::Bytes op(const f::SeedStream& s, std::uint64_t session, std::uint64_t counter,
            std::uint64_t peer = f::kRobotNonce, std::uint64_t delay_ns = 0) {
  return f::operator_packet(p::Header{0, session, counter, s.sender_ns() - delay_ns, peer},
                            t::sample_input<double>());
}

/// A status of robot session `robot` number `counter` stamped now, answering `peer`.
f::Bytes st(const f::SeedStream& s, std::uint64_t robot, std::uint64_t counter,
            const io::Status<double>& status = t::sample_status<double>(),
            std::uint64_t peer = f::kOperatorSession, std::uint64_t delay_ns = 0) {
  return f::status_packet(p::Header{0, robot, counter, s.sender_ns() - delay_ns, peer}, status);
}

bool write_operator_seeds(const fs::path& dir) {
  bool ok = true;
  f::SeedStream one;  // the smallest: one packet, accepted
  ok = write(dir / "one.bin", one.add(op(one, kA, 1)).bytes()) && ok;

  f::SeedStream w;  // a session: newer, reordered (late), replayed, an e-stop packet
  w.add(op(w, kA, 1)).wait_us(kTickUs).add(op(w, kA, 2)).wait_us(kTickUs).add(op(w, kA, 4));
  w.add(op(w, kA, 3)).add(op(w, kA, 2)).wait_us(kTickUs);
  io::OperatorInput<double> estop = t::sample_input<double>();
  estop.estop = true;
  w.add(f::operator_packet(p::Header{0, kA, 5, w.sender_ns(), f::kRobotNonce}, estop));
  ok = write(dir / "window.bin", w.bytes()) && ok;

  f::SeedStream r;  // unbound first, then a restarted operator: B retires A for good
  r.add(op(r, kA, 1, 0)).wait_us(kTickUs).add(op(r, kA, 2)).wait_us(kTickUs).add(op(r, kB, 1));
  r.wait_us(kTickUs).add(op(r, kA, 3)).wait_us(kTickUs).add(op(r, kB, 2));
  ok = write(dir / "restart.bin", r.bytes()) && ok;

  f::SeedStream a;  // freshness: one packet held back 150 ms, then a fresh one
  a.add(op(a, kA, 1)).wait_us(150'000).add(op(a, kA, 2, f::kRobotNonce, 150'000'000));
  a.wait_us(kTickUs).add(op(a, kA, 3));
  ok = write(dir / "stale.bin", a.bytes()) && ok;

  // A flood in one tick: garbage, short, over-long, version 1, forged; the budget is spent.
  f::SeedStream fl;
  f::Bytes longer = op(fl, kA, 1);
  longer.push_back(0);
  f::Bytes v1 = op(fl, kA, 1);
  v1[p::kOffVersion] = 1;
  fl.add(f::Bytes(p::kOperatorInputBytes, 0x47)).add(f::Bytes(p::kHeaderBytes, 0));
  fl.add(f::retagged(longer)).add(f::retagged(v1));
  for (std::uint32_t i = 0; i <= f::kTagChecksPerTick; ++i) {
    fl.add(f::forged(op(fl, kA, 1)), f::kRecordForged);
  }
  fl.wait_us(kTickUs).add(op(fl, kA, 1));
  ok = write(dir / "flood.bin", fl.bytes()) && ok;

  // Nine sessions fill the retired table: the nonce rotates and the ninth goes on bound to
  // the new nonce (rotation.bin); held back, a tenth session finds the table full.
  f::SeedStream ro;
  f::SeedStream full;
  for (std::uint64_t i = 1; i <= p::kRetiredSessions + 1; ++i) {
    const bool last = i == p::kRetiredSessions + 1;
    ro.wait_us(kTickUs).add(op(ro, kA + i, 1));
    full.wait_us(kTickUs).add(op(full, kA + i, 1), last ? f::kRecordHold : std::uint8_t{0});
  }
  ro.wait_us(kTickUs).add(op(ro, kA + p::kRetiredSessions + 1, 2, f::next_nonce(f::kRobotNonce)));
  full.wait_us(kTickUs).add(op(full, kB, 1));
  ok = write(dir / "rotation.bin", ro.bytes()) && ok;
  ok = write(dir / "table_full.bin", full.bytes()) && ok;
  return ok;
}

bool write_status_seeds(const fs::path& dir) {
  bool ok = true;
  f::SeedStream one;  // the first status: the operator learns the robot's nonce
  ok = write(dir / "one.bin", one.add(st(one, kA, 1, io::Status<double>{})).bytes()) && ok;

  f::SeedStream w;  // a robot session: newer, reordered (late), replayed, a full mini-map
  w.add(st(w, kA, 1)).wait_us(20'000).add(st(w, kA, 2)).wait_us(20'000).add(st(w, kA, 4));
  w.add(st(w, kA, 3)).add(st(w, kA, 2)).wait_us(20'000);
  io::Status<double> full = t::sample_status<double>();
  full.minimap.count = io::kMiniMapPoints;
  for (std::size_t i = 0; i < io::kMiniMapPoints; ++i) {
    full.minimap.points_m[i] = {0.25 * static_cast<double>(i), -0.5};
  }
  w.add(st(w, kA, 5, full));
  ok = write(dir / "window.bin", w.bytes()) && ok;

  f::SeedStream r;  // another session answered, a robot restart, the old robot replayed
  r.add(st(r, kA, 1, t::sample_status<double>(), kB)).add(st(r, kA, 1)).wait_us(20'000);
  r.add(st(r, kB, 1)).wait_us(20'000).add(st(r, kA, 2)).add(st(r, 0, 1)).wait_us(20'000);
  r.add(st(r, kB, 2)).add(f::forged(st(r, kB, 3)), f::kRecordForged);
  ok = write(dir / "restart.bin", r.bytes()) && ok;

  f::SeedStream a;  // freshness: one status held back 150 ms
  a.add(st(a, kA, 1)).wait_us(150'000);
  a.add(st(a, kA, 2, t::sample_status<double>(), f::kOperatorSession, 150'000'000));
  ok = write(dir / "stale.bin", a.bytes()) && ok;

  // A finding of v2: a status of robot session 0 was accepted before the first rebind.
  f::SeedStream zero;
  zero.add(st(zero, 0, 1)).wait_us(20'000).add(st(zero, kA, 1));
  ok = write(dir / "session_zero_first.bin", zero.bytes()) && ok;

  // The first finding (v1): an unused mini-map point of -0.0 passed a float comparison, so
  // two datagrams meant one status. Here authentic, so it reaches the value checks.
  f::Bytes nz = st(f::SeedStream{}, kA, 1);
  nz[p::status_detail::kOffPoints + 8 * (io::kMiniMapPoints - 1) + 3] = 0x80;
  f::SeedStream z;
  ok = write(dir / "negative_zero_unused_point.bin", z.add(f::retagged(nz)).bytes()) && ok;
  return ok;
}

/// A CSV header (columns in `order`) and rows of t, right grip and left pad x.
std::string csv(const std::vector<std::string>& order,
                const std::vector<std::array<double, 3>>& rows) {
  std::string s;
  for (std::size_t i = 0; i < order.size(); ++i) {
    s.append(i != 0 ? "," : "").append(order[i]);
  }
  s.append("\n");
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < order.size(); ++i) {
      double v = 0.0;
      const std::string& c = order[i];
      v = c == "t" ? r[0] : c == "right_grip" ? r[1] : c == "left_pad_x" ? r[2] : v;
      v = c == "head_qw" || c == "left_qw" || c == "right_qw" ? 1.0 : v;
      v = c == "head_py" ? 1.6 : v;
      std::array<char, 32> num{};
      std::snprintf(num.data(), num.size(), "%g", v);
      s.append(i != 0 ? "," : "").append(num.data());
    }
    s.append("\n");
  }
  return s;
}

bool write_text(const fs::path& path, const std::string& text) {
  return write(path, f::Bytes(text.begin(), text.end()));
}

bool write_csv_seeds(const fs::path& dir) {
  const std::vector<std::string> cols = teleop::host_sim::operator_csv_columns();
  bool ok = write_text(dir / "two_rows.csv", csv(cols, {{0.0, 0.0, 0.5}, {0.5, 1.0, -1.0}}));
  const std::vector<std::string> reversed(cols.rbegin(), cols.rend());
  std::string text = "# recorded on the rig\r\n\r\n";
  text.append(csv(reversed, {{0.25, 0.5, 0.0}}));
  return write_text(dir / "reversed_columns.csv", text) && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: make_seeds DIR\n", stderr);
    return 2;
  }
  const fs::path dir(argv[1]);
  bool ok = write_operator_seeds(dir / "fuzz_operator_packet");
  ok = write_status_seeds(dir / "fuzz_status_packet") && ok;
  ok = write_csv_seeds(dir / "fuzz_operator_csv") && ok;
  if (!ok) {
    std::fputs("make_seeds: could not write every seed\n", stderr);
    return 1;
  }
  return 0;
}
