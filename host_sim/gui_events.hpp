#pragma once
// Which status frames deserve a picture of their own, so that a reviewer sees what the
// operator saw when it mattered: the first red mini-map, each GUI warning as it appears,
// each arm's extension warning, and the countdown's last minute. A kind that fired is not
// fired again within `min_spacing_s` of simulated time (a flag flickering at a threshold is
// one event), and a run keeps at most `max_events` pictures (the rest are counted).

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "firmware/control/control_params.hpp"
#include "firmware/io/status.hpp"

namespace teleop::host_sim {

class GuiEventDetector {
 public:
  explicit GuiEventDetector(double min_spacing_s = 1.0, std::size_t max_events = 200)
      : spacing_s_(min_spacing_s), max_(max_events) {}

  /// The event kinds this frame fires, in display order (usually none).
  std::vector<std::string> step(const io::Status<double>& s, const control::ControlParams& p,
                                double t_s);

  std::size_t fired() const noexcept { return fired_; }
  /// Events past max_events, not kept.
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  double spacing_s_;
  std::size_t max_;
  std::set<std::string> shown_;         // kinds on in the previous frame
  std::map<std::string, double> last_;  // kind -> when it last fired [s]
  bool red_seen_ = false;
  bool last_minute_seen_ = false;
  std::size_t fired_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace teleop::host_sim
