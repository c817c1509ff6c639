// A parameters file of any bytes: apply_param_text never crashes or trips a sanitizer, every
// parameter keeps a value its own check accepts whatever the text (a bad assignment changes
// nothing), and a refused file names a non-empty line by its 1-based number.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "firmware/control/control_param_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace c = teleop::control;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  c::ControlParams p;
  const c::ParamFileCheck r = c::apply_param_text(p, text);
  for (const c::ParamInfo& info : c::kControlParamTable) {
    if (c::check_value(info, info.get(p)) != c::ParamStatus::kOk) {
      std::abort();
    }
  }
  if (!r.ok() && (r.line == 0 || r.text.empty() || r.check.status == c::ParamStatus::kOk)) {
    std::abort();
  }
  return 0;
}
