#pragma once
// The one error type for bad input: the message already names the file, line and key.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace uwx {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Text from a file as a message shows it: printable ASCII as is, every other byte as \xNN (a
/// terminal shows no garbage, and the user sees which byte it is).
inline std::string shown_bytes(const std::string& s) {
  std::string out;
  for (const unsigned char ch : s) {
    if (ch >= 0x20 && ch < 0x7f) {
      out.push_back(static_cast<char>(ch));
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(ch));
      out.append(buf);
    }
  }
  return out;
}

}  // namespace uwx
