#pragma once
// Parameters as text: one `name = value` assignment, or a parameters file of them (the same
// file host_sim and a robot computer read). Values: decimal numbers, true/false for a bool,
// an enum's value name. '#' starts a comment; blank lines are ignored. No heap: the text is
// read in place, and a value is formatted into a caller's buffer.

#include <charconv>
#include <cstddef>
#include <span>
#include <string_view>
#include <system_error>

#include "firmware/control/control_param_table.hpp"

namespace teleop::control {

namespace param_detail {
constexpr std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}
}  // namespace param_detail

/// The value `text` means for `param`; false when it is not one of the type's forms.
inline bool parse_param_value(const ParamInfo& param, std::string_view text, double& out) noexcept {
  text = param_detail::trim(text);
  if (param.type == ParamType::kBool) {
    if (text == "true" || text == "1") {
      out = 1.0;
      return true;
    }
    if (text == "false" || text == "0") {
      out = 0.0;
      return true;
    }
    return false;
  }
  if (param.type == ParamType::kEnum) {
    for (std::size_t i = 0; i < param.choices.size(); ++i) {
      if (!param.choices[i].empty() && text == param.choices[i]) {
        out = static_cast<double>(i);
        return true;
      }
    }
    return false;
  }
  const char* end = text.data() + text.size();
  if (param.type == ParamType::kInt) {
    long n = 0;
    const auto r = std::from_chars(text.data(), end, n);
    if (text.empty() || r.ptr != end || r.ec == std::errc::invalid_argument) {
      return false;
    }
    // Too large for a long: a value, but out of any range.
    out = r.ec == std::errc() ? static_cast<double>(n) : param.max + 1.0;
    return true;
  }
  const auto r = std::from_chars(text.data(), end, out);
  if (text.empty() || r.ptr != end || r.ec == std::errc::invalid_argument) {
    return false;
  }
  if (r.ec == std::errc::result_out_of_range) {
    out = param.max + 1.0;  // a number, beyond every range (1e999 or 1e-999 alike: refused)
  }
  return true;
}

/// Sets `name` to `value` in `p` when both are good; `p` is unchanged otherwise.
inline ParamCheck set_param(ControlParams& p, std::string_view name,
                            std::string_view value) noexcept {
  ParamCheck c;
  c.param = find_param(param_detail::trim(name));
  if (c.param == nullptr) {
    c.status = ParamStatus::kUnknownName;
    return c;
  }
  double v = 0.0;
  if (!parse_param_value(*c.param, value, v)) {
    c.status = ParamStatus::kBadValue;
    return c;
  }
  c.status = check_value(*c.param, v);
  if (c.ok()) {
    c.param->set(p, v);
  }
  return c;
}

/// One `name=value` (or `name = value`) assignment.
inline ParamCheck set_param_assignment(ControlParams& p, std::string_view assignment) noexcept {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    ParamCheck c;
    c.status = ParamStatus::kSyntax;
    return c;
  }
  return set_param(p, assignment.substr(0, eq), assignment.substr(eq + 1));
}

/// A parameters file applied in order; stops at the first bad line (its 1-based number in
/// `line`). A file may name a parameter more than once: the last assignment wins.
struct ParamFileCheck {
  ParamCheck check;
  std::size_t line = 0;
  std::string_view text;  ///< the bad line as written (comment and line end removed)
  bool ok() const noexcept { return check.ok(); }
};

inline ParamFileCheck apply_param_text(ControlParams& p, std::string_view text) noexcept {
  ParamFileCheck r;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    text.remove_prefix(3);  // a UTF-8 byte-order mark is not part of the first name
  }
  std::size_t line_no = 0;
  while (!text.empty()) {
    // Lines end in LF, CRLF or a lone CR.
    const std::size_t nl = text.find_first_of("\r\n");
    std::string_view line = text.substr(0, nl);
    std::size_t skip = nl == std::string_view::npos ? text.size() : nl + 1;
    if (nl != std::string_view::npos && text[nl] == '\r' && nl + 1 < text.size() &&
        text[nl + 1] == '\n') {
      ++skip;
    }
    text.remove_prefix(skip);
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    line = param_detail::trim(line);
    if (line.empty()) {
      continue;
    }
    r.check = set_param_assignment(p, line);
    if (!r.check.ok()) {
      r.line = line_no;
      r.text = line;
      return r;
    }
  }
  return r;
}

/// `param`'s value in `p` as text (the form parse_param_value reads back to the same value);
/// the number of characters written, 0 when `out` is too small.
inline std::size_t format_param_value(const ParamInfo& param, const ControlParams& p,
                                      std::span<char> out) noexcept {
  const double v = param.get(p);
  std::string_view word;
  if (param.type == ParamType::kBool) {
    word = v != 0.0 ? "true" : "false";
  } else if (param.type == ParamType::kEnum) {
    const std::size_t i = static_cast<std::size_t>(v);
    if (!(v >= 0.0) || i >= param.choices.size()) {
      return 0;  // not one of the enum's values
    }
    word = param.choices[i];
  }
  if (!word.empty()) {
    if (word.size() > out.size()) {
      return 0;
    }
    return word.copy(out.data(), word.size());
  }
  const auto r = param.type == ParamType::kInt
                     ? std::to_chars(out.data(), out.data() + out.size(), static_cast<long>(v))
                     : std::to_chars(out.data(), out.data() + out.size(), v);
  return r.ec == std::errc() ? static_cast<std::size_t>(r.ptr - out.data()) : 0U;
}

}  // namespace teleop::control
