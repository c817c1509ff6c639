#include "host_sim/gui_events.hpp"

#include "host_sim/gui_warnings.hpp"

namespace teleop::host_sim {

std::vector<std::string> GuiEventDetector::step(const io::Status<double>& s,
                                                const control::ControlParams& p, double t_s) {
  std::vector<std::string> on;
  for (const GuiWarning& w : gui_warnings(s, p)) {
    on.push_back(w.key);
  }
  if (s.arms[0].extension_warning) {
    on.emplace_back("extension_warning_left");
  }
  if (s.arms[1].extension_warning) {
    on.emplace_back("extension_warning_right");
  }
  std::vector<std::string> fire;
  if (!red_seen_ && s.minimap.proximity == io::Proximity::kRed) {
    red_seen_ = true;
    fire.emplace_back("first_red_minimap");
  }
  if (!last_minute_seen_ && s.has_time_limit && s.remaining_s < 60.0) {
    last_minute_seen_ = true;
    fire.emplace_back("last_minute");
  }
  std::set<std::string> now;
  for (const std::string& k : on) {
    now.insert(k);
    if (shown_.count(k) != 0) {
      continue;  // still on: not a new event
    }
    const auto it = last_.find(k);
    if (it != last_.end() && t_s - it->second < spacing_s_) {
      continue;  // back within the spacing: the same event flickering
    }
    fire.push_back(k);
  }
  shown_ = std::move(now);
  std::vector<std::string> kept;
  for (std::string& k : fire) {
    last_[k] = t_s;
    if (fired_ < max_) {
      kept.push_back(std::move(k));
      ++fired_;
    } else {
      ++dropped_;
    }
  }
  return kept;
}

}  // namespace teleop::host_sim
