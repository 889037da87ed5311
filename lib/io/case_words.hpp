#pragma once
// Small words of the case reader's messages and choices, shared by its sections.
#include <cstdio>
#include <string>

#include "kernel/kernel.hpp"

namespace uwx {

/// Whether `s` may name a file in an output folder (a case, a campaign): letters, digits, `_ - .`,
/// not starting with a dot (no path, no hidden file), 1 to 100 characters.
inline bool safe_file_name(const std::string& s) {
  return !s.empty() && s.size() <= 100 && s[0] != '.' &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
             std::string::npos;
}

/// The name of axis d: "x", "y", "z".
inline const char* axis_name(int d) {
  return d == 0 ? "x" : d == 1 ? "y" : "z";
}

/// A number as %g prints it, for messages.
inline std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// particles.kernel's (and charge.shock.kernel's) choice.
inline KernelType parse_kernel(const std::string& s) {
  return s == "wendland_c2"    ? KernelType::wendland_c2
         : s == "cubic_spline" ? KernelType::cubic_spline
                               : KernelType::gaussian;
}

}  // namespace uwx
