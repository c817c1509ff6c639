// make_seeds DIR: writes the packet and operator-CSV seeds of the fuzz targets into
// DIR/<target>/ (the committed tests/fuzz/corpus/ came from it). Valid inputs only, a few
// each, small: the fuzzer mutates from inputs that pass every check. The parameter-text
// seeds are hand-written files.

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "host_sim/csv_operator.hpp"
#include "tests/protocol/test_packets.hpp"

namespace {

namespace fs = std::filesystem;
namespace p = teleop::protocol;

bool write(const fs::path& path, std::span<const std::uint8_t> bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(f);
}

bool write_text(const fs::path& path, const std::string& text) {
  return write(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

template <std::size_t N, class Message>
bool write_packet(const fs::path& path, const Message& m) {
  std::array<std::uint8_t, N> b{};
  return p::encode(m, std::span<std::uint8_t>(b)).status == p::ProtocolStatus::kOk &&
         write(path, b);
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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: make_seeds DIR\n", stderr);
    return 2;
  }
  const fs::path dir(argv[1]);
  namespace t = teleop::protocol::testing;
  namespace io = teleop::io;
  bool ok = true;

  const fs::path op = dir / "fuzz_operator_packet";
  ok = write_packet<p::kOperatorInputBytes>(op / "sample.bin", t::sample_input<double>()) && ok;
  ok = write_packet<p::kOperatorInputBytes>(op / "default.bin", io::OperatorInput<double>{}) && ok;

  const fs::path st = dir / "fuzz_status_packet";
  ok = write_packet<p::kStatusBytes>(st / "sample.bin", t::sample_status<double>()) && ok;
  ok = write_packet<p::kStatusBytes>(st / "default.bin", io::Status<double>{}) && ok;
  io::Status<double> full = t::sample_status<double>();
  full.minimap.count = io::kMiniMapPoints;
  for (std::size_t i = 0; i < io::kMiniMapPoints; ++i) {
    full.minimap.points_m[i] = {0.25 * static_cast<double>(i), -0.5};
  }
  ok = write_packet<p::kStatusBytes>(st / "full_minimap.bin", full) && ok;

  const fs::path cs = dir / "fuzz_operator_csv";
  std::vector<std::string> cols = teleop::host_sim::operator_csv_columns();
  ok = write_text(cs / "two_rows.csv", csv(cols, {{0.0, 0.0, 0.5}, {0.5, 1.0, -1.0}})) && ok;
  std::vector<std::string> reversed(cols.rbegin(), cols.rend());
  ok = write_text(cs / "reversed_columns.csv",
                  "# recorded on the rig\r\n\r\n" + csv(reversed, {{0.25, 0.5, 0.0}})) &&
       ok;
  if (!ok) {
    std::fputs("make_seeds: could not write every seed\n", stderr);
    return 1;
  }
  return 0;
}
