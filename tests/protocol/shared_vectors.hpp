#pragma once
// Reads the packet vectors shared with the operator's page (tests/protocol/vectors/*.txt; the
// format is described at the top of each file): one block a vector, one "NAME VALUE..."
// field a line. The page's tests read the same files, so both sides must produce the same
// bytes for the same input.

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "firmware/protocol/packet.hpp"

namespace teleop::protocol::testing {

/// One operator-input vector: the key, the header and input to encode, the expected bytes.
struct InputVector {
  std::string name;
  int line = 0;  ///< where its block starts, for failure messages
  std::array<std::uint8_t, 32> key{};
  Header header;
  io::OperatorInput<double> input;
  std::vector<std::uint8_t> packet;
};

/// One status vector.
struct StatusVector {
  std::string name;
  int line = 0;
  std::array<std::uint8_t, 32> key{};
  Header header;
  io::Status<double> status;
  std::vector<std::uint8_t> packet;
};

/// The words of one field line after its name, and the helpers that convert them; the first
/// failure is kept in `error` (empty while every conversion succeeded).
class FieldReader {
 public:
  FieldReader(std::vector<std::string> words, std::string& error, const std::string& where)
      : words_(std::move(words)), error_(&error), where_(where) {}

  std::size_t size() const { return words_.size(); }

  std::uint64_t u64(std::size_t i) {
    if (!has(i)) {
      return 0;
    }
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(words_[i].c_str(), &end, 0);
    if (errno != 0 || end == words_[i].c_str() || *end != '\0' || words_[i][0] == '-') {
      fail(std::string("not an unsigned 64-bit integer: ").append(words_[i]));
      return 0;
    }
    return v;
  }

  double real(std::size_t i) {
    if (!has(i)) {
      return 0.0;
    }
    char* end = nullptr;
    const double v = std::strtod(words_[i].c_str(), &end);
    if (end == words_[i].c_str() || *end != '\0') {
      fail(std::string("not a real number: ").append(words_[i]));
    }
    return v;
  }

  bool flag(std::size_t i) {
    const std::uint64_t v = u64(i);
    if (v > 1) {
      fail(std::string("not 0 or 1: ").append(words_[i]));
    }
    return v == 1;
  }

  std::vector<std::uint8_t> hex(std::size_t i) {
    std::vector<std::uint8_t> out;
    if (!has(i)) {
      return out;
    }
    const std::string& s = words_[i];
    if (s.size() % 2 != 0) {
      fail("odd number of hex digits");
      return out;
    }
    for (std::size_t k = 0; k < s.size(); k += 2) {
      const int hi = digit(s[k]);
      const int lo = digit(s[k + 1]);
      if (hi < 0 || lo < 0) {
        fail("not a hex digit");
        return {};
      }
      out.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    }
    return out;
  }

  void fail(const std::string& what) {
    if (error_->empty()) {
      *error_ = std::string(where_).append(": ").append(what);
    }
  }

 private:
  static int digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  bool has(std::size_t i) {
    if (i < words_.size()) {
      return true;
    }
    fail("too few values");
    return false;
  }

  std::vector<std::string> words_;
  std::string* error_;
  std::string where_;
};

/// A block: its kind ("vector" or "status"), name, first line and field lines.
struct Block {
  std::string kind;
  std::string name;
  int line = 0;
  std::vector<std::pair<std::string, std::vector<std::string>>> fields;
  std::vector<int> field_lines;
};

/// Splits a vector file into blocks; `error` names the first malformed line.
inline std::vector<Block> read_blocks(const std::string& path, std::string& error) {
  std::vector<Block> blocks;
  std::ifstream in(path);
  if (!in) {
    error = std::string("cannot open ").append(path);
    return blocks;
  }
  std::string text;
  int n = 0;
  bool open = false;
  while (std::getline(in, text)) {
    ++n;
    std::istringstream ls(text);
    std::vector<std::string> words;
    for (std::string w; ls >> w;) {
      words.push_back(w);
    }
    if (words.empty() || words[0][0] == '#') {
      continue;
    }
    const std::string where = std::string(path).append(":").append(std::to_string(n));
    if (!open) {
      if ((words[0] != "vector" && words[0] != "status") || words.size() != 2) {
        error = std::string(where).append(": expected 'vector NAME' or 'status NAME'");
        return blocks;
      }
      blocks.push_back(Block{words[0], words[1], n, {}, {}});
      open = true;
    } else if (words[0] == "end") {
      open = false;
    } else {
      const std::string name = words[0];
      words.erase(words.begin());
      blocks.back().fields.emplace_back(name, std::move(words));
      blocks.back().field_lines.push_back(n);
    }
  }
  if (open) {
    error = std::string(path).append(": the last block has no 'end'");
  }
  return blocks;
}

inline void read_header_field(const std::string& name, FieldReader& f, Header& h,
                              std::array<std::uint8_t, 32>& key, bool& known) {
  known = true;
  if (name == "key") {
    const std::vector<std::uint8_t> k = f.hex(0);
    if (k.size() != key.size()) {
      f.fail("a key is 32 bytes");
    } else {
      std::copy(k.begin(), k.end(), key.begin());
    }
  } else if (name == "session") {
    h.session_id = f.u64(0);
  } else if (name == "counter") {
    h.counter = f.u64(0);
  } else if (name == "timestamp_ns") {
    h.timestamp_ns = f.u64(0);
  } else if (name == "peer") {
    h.peer = f.u64(0);
  } else {
    known = false;
  }
}

inline void read_pose(FieldReader& f, std::size_t at, io::TrackedPose<double>& p) {
  p.tracked = f.flag(at);
  for (std::size_t i = 0; i < 3; ++i) {
    p.pose.position_m[i] = f.real(at + 1 + i);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    p.pose.orientation_wxyz[i] = f.real(at + 4 + i);
  }
}

/// The vectors of `path`, one per block: the header fields and the key are read here, every
/// other field by `read_field(name, reader, vector)`; `error` is set (and the result partial)
/// on the first malformed line or block.
template <class Vector, class ReadField>
std::vector<Vector> load_vectors(const std::string& path, std::string& error,
                                 ReadField&& read_field) {
  std::vector<Vector> out;
  for (const Block& b : read_blocks(path, error)) {
    if (!error.empty()) {
      break;
    }
    Vector v;
    v.name = b.name;
    v.line = b.line;
    for (std::size_t i = 0; i < b.fields.size() && error.empty(); ++i) {
      const auto& [name, words] = b.fields[i];
      FieldReader f(words, error,
                    std::string(path).append(":").append(std::to_string(b.field_lines[i])));
      bool known = false;
      read_header_field(name, f, v.header, v.key, known);
      if (!known) {
        read_field(name, f, v);
      }
    }
    out.push_back(v);
  }
  return out;
}

/// The operator-input vectors of `path` (load_vectors).
inline std::vector<InputVector> load_input_vectors(const std::string& path, std::string& error) {
  return load_vectors<InputVector>(
      path, error, [](const std::string& name, FieldReader& f, InputVector& v) {
        if (name == "device") {
          v.input.device = static_cast<io::InputDevice>(f.u64(0));
        } else if (name == "estop") {
          v.input.estop = f.flag(0);
        } else if (name == "head") {
          read_pose(f, 0, v.input.head);
        } else if (name == "left" || name == "right") {
          io::ControllerInput<double>& h = v.input.hands[name == "left" ? 0 : 1];
          read_pose(f, 0, h.pose);
          h.grip = f.real(8);
          h.trigger = f.real(9);
          h.pad = {f.real(10), f.real(11)};
          h.menu = f.flag(12);
          h.pad_pressed = f.flag(13);
        } else if (name == "packet") {
          v.packet = f.hex(0);
        } else {
          f.fail(std::string("unknown field ").append(name));
        }
      });
}

/// The status vectors of `path` (load_vectors).
inline std::vector<StatusVector> load_status_vectors(const std::string& path, std::string& error) {
  return load_vectors<StatusVector>(
      path, error, [](const std::string& name, FieldReader& f, StatusVector& v) {
        io::Status<double>& s = v.status;
        if (name == "tick") {
          s.tick = static_cast<std::uint32_t>(f.u64(0));
        } else if (name == "left_arm" || name == "right_arm") {
          io::ArmStatus<double>& a = s.arms[name == "left_arm" ? 0 : 1];
          a.engaged = f.flag(0);
          a.homing = f.flag(1);
          a.gripper_closed = f.flag(2);
          a.extension_warning = f.flag(3);
          a.ik_status = static_cast<std::uint8_t>(f.u64(4));
          a.extension_m = f.real(5);
        } else if (name == "torso_lift_m") {
          s.torso_lift_m = f.real(0);
        } else if (name == "torso_fraction") {
          s.torso_fraction = f.real(0);
        } else if (name == "remaining_s") {
          s.remaining_s = f.real(0);
        } else if (name == "limits_hit") {
          s.limits_hit = static_cast<std::uint32_t>(f.u64(0));
        } else if (name == "input_flags") {
          s.input_flags = static_cast<std::uint32_t>(f.u64(0));
        } else if (name == "damping_active") {
          s.damping_active = f.flag(0);
        } else if (name == "has_time_limit") {
          s.has_time_limit = f.flag(0);
        } else if (name == "guard_active") {
          s.guard_active = f.flag(0);
        } else if (name == "proximity") {
          s.minimap.proximity = static_cast<io::Proximity>(f.u64(0));
        } else if (name == "estop") {
          s.estop = static_cast<io::EstopState>(f.u64(0));
        } else if (name == "min_distance_m") {
          s.minimap.min_distance_m = f.real(0);
        } else if (name == "points") {
          if (f.size() % 2 != 0 || f.size() / 2 > io::kMiniMapPoints) {
            f.fail("points: pairs, at most 72");
            return;
          }
          s.minimap.count = static_cast<std::uint16_t>(f.size() / 2);
          for (std::size_t k = 0; k < s.minimap.count; ++k) {
            s.minimap.points_m[k] = {f.real(2 * k), f.real(2 * k + 1)};
          }
        } else if (name == "packet") {
          v.packet = f.hex(0);
        } else {
          f.fail(std::string("unknown field ").append(name));
        }
      });
}

}  // namespace teleop::protocol::testing
