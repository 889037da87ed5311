#pragma once
// The benchmarks' command lines: the options one at a time, each with its value where it takes
// one, and the same messages for a missing value or an unknown option.
#include <string>

#include "io/config_error.hpp"

namespace bench {

/// while (a.next()) { if (a.is("--steps")) o.steps = std::stol(a.value()); ... else
/// a.unknown(usage); }
class Args {
 public:
  Args(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool next() {
    if (++k_ >= argc_) return false;
    option_ = argv_[k_];
    return true;
  }
  bool is(const char* name) const { return option_ == name; }
  /// The argument after the option (and past it).
  std::string value() {
    if (k_ + 1 >= argc_) throw uwx::ConfigError(option_ + ": needs a value");
    return argv_[++k_];
  }
  [[noreturn]] void unknown(const std::string& usage) const {
    throw uwx::ConfigError("unknown option " + option_ + "\nusage: " + usage);
  }

 private:
  int argc_;
  char** argv_;
  int k_ = 0;
  std::string option_;
};

}  // namespace bench
