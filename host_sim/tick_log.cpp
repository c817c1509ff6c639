#include "host_sim/tick_log.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>

#include "host_sim/output_file.hpp"

namespace teleop::host_sim {

namespace {
void put(std::string& row, double v, int precision = 6) {
  std::array<char, 32> buf{};
  // -0.000000 and 0.000000 would differ only by the sign of a rounding: print one zero.
  if (v > -0.5e-6 && v < 0.5e-6) {
    v = 0.0;
  }
  const auto r =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, precision);
  row.append(buf.data(), r.ptr);
  row.push_back(',');
}
void put_u64(std::string& row, std::uint64_t v) {
  std::array<char, 24> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  row.append(buf.data(), r.ptr);
  row.push_back(',');
}
void put_int(std::string& row, long long v) {
  std::array<char, 24> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  row.append(buf.data(), r.ptr);
  row.push_back(',');
}
}  // namespace

std::string TickLog::header() {
  std::string h = "tick,t,head_pan,head_tilt";
  for (const char* side : {"left", "right"}) {
    for (int j = 1; j <= 7; ++j) {
      h += std::string(",") + side + "_q" + std::to_string(j);
    }
  }
  h += ",left_gripper,right_gripper,torso_z,base_vx,base_vy,base_wz,base_x,base_y,base_yaw,"
       "left_engaged,right_engaged,left_extension,right_extension,damping,min_obstacle_m,"
       "input_lost,active,limits_hit,errors,tick_start_ns,input_rx_ns,command_ns";
  return h;
}

TickLog::TickLog(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (file_ == nullptr) {
    fail(errno);
    return;
  }
  const std::string h = header() + "\n";
  if (std::fwrite(h.data(), 1, h.size(), file_) != h.size()) {
    fail(errno);
  }
  row_.reserve(1024);
}

TickLog::~TickLog() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

void TickLog::fail(int errno_value) {
  if (error_.empty()) {
    error_ = output_error(path_, std::strerror(errno_value));
  }
}

bool TickLog::close() {
  if (file_ != nullptr) {
    // The stream buffers: a full disk may show only at the flush or the close.
    if (std::fflush(file_) != 0) {
      fail(errno);
    }
    if (std::fclose(file_) != 0) {
      fail(errno);
    }
    file_ = nullptr;
  }
  return ok();
}

void TickLog::write(double t_s, const io::TickRecord<double>& rec, const io::RobotState<double>& st,
                    int errors) {
  if (file_ == nullptr || !ok()) {
    return;
  }
  row_.clear();
  put_int(row_, rec.tick);
  put(row_, t_s, 3);
  put(row_, st.head_pan_tilt_rad[0]);
  put(row_, st.head_pan_tilt_rad[1]);
  for (const auto& arm : st.arm_q_rad) {
    for (const double q : arm) {
      put(row_, q);
    }
  }
  put(row_, st.gripper_opening_m[0]);
  put(row_, st.gripper_opening_m[1]);
  put(row_, st.torso_lift_m);
  put(row_, rec.command.base.vx_mps);
  put(row_, rec.command.base.vy_mps);
  put(row_, rec.command.base.wz_radps);
  put(row_, st.base.x_m);
  put(row_, st.base.y_m);
  put(row_, st.base.yaw_rad);
  put_int(row_, rec.engaged[0] ? 1 : 0);
  put_int(row_, rec.engaged[1] ? 1 : 0);
  put(row_, rec.extension_m[0]);
  put(row_, rec.extension_m[1]);
  put_int(row_, rec.damping_active ? 1 : 0);
  put(row_, rec.min_obstacle_m);
  put_int(row_, (rec.input_flags & io::kInputLost) != 0 ? 1 : 0);
  put_int(row_, rec.active);
  put_int(row_, rec.limits_hit);
  put_int(row_, errors);
  put_u64(row_, rec.stages.tick_start_ns);
  put_u64(row_, rec.stages.input_rx_ns);
  put_u64(row_, rec.stages.command_ns);
  row_.back() = '\n';
  if (std::fwrite(row_.data(), 1, row_.size(), file_) != row_.size()) {
    fail(errno);
  }
}

}  // namespace teleop::host_sim
