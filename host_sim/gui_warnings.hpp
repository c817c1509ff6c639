#pragma once
// The warnings the operator's GUI shows for one status frame, in the order it stacks them,
// each with a stable key: gui.png draws them, and the event frames (gui_events.hpp) fire
// when one appears. No cairo here, so the rules are tested without drawing.

#include <string>
#include <vector>

#include "firmware/control/control_params.hpp"
#include "firmware/io/status.hpp"

namespace teleop::host_sim {

struct GuiWarning {
  std::string key;   ///< snake_case, stable (event file names, events.csv)
  std::string text;  ///< as the GUI prints it
};

/// Every warning `s` raises, in display order.
std::vector<GuiWarning> gui_warnings(const io::Status<double>& s, const control::ControlParams& p);

/// A threshold as the GUI prints it ("0.7", "0.55").
std::string gui_number(double v);

}  // namespace teleop::host_sim
