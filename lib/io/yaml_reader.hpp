#pragma once
// Schema-checked access to a YAML tree. Every read names its key path; a missing, mistyped or
// out-of-range value, and (at finish()) every key nobody read, is a ConfigError of the form
//   case.yaml:14: materials.water.density: expected a positive number, got "abc"
// Optional keys that are absent are filled with their default in the tree, so that dumping the
// tree afterwards gives the resolved configuration.
#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "io/config_error.hpp"

namespace uwx {

/// A numeric range check with the words used in error messages (io/case_schema.hpp makes them).
struct Range {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  std::string what = "a number";  ///< e.g. "a positive number"
  const char* unit = "";          ///< SI unit for messages, e.g. "kg/m^3"

  bool ok(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
};

class YamlReader {
 public:
  /// Load a file (syntax errors become ConfigErrors with the line); `what` names its kind in
  /// messages ("case", "campaign").
  static YamlReader from_file(const std::string& path, const std::string& what = "case");
  /// From YAML text (tests); `name` stands for the file in messages.
  static YamlReader from_string(const std::string& text, const std::string& name);

  /// Apply a `--set a.b.c=value` override before reading (value parsed as YAML).
  void set_override(const std::string& assignment);

  YAML::Node& root() { return root_; }
  const std::string& file() const { return file_; }

  // --- reads; `path` is the dotted path of the parent map, `key` the child ---
  double get_number(const YAML::Node& map, const std::string& path, const std::string& key,
                    const Range& r);
  double get_number(YAML::Node& map, const std::string& path, const std::string& key,
                    const Range& r, double dflt);
  long get_integer(const YAML::Node& map, const std::string& path, const std::string& key, long lo,
                   long hi);
  long get_integer(YAML::Node& map, const std::string& path, const std::string& key, long lo,
                   long hi, long dflt);
  bool get_bool(YAML::Node& map, const std::string& path, const std::string& key, bool dflt);
  std::string get_string(const YAML::Node& map, const std::string& path, const std::string& key);
  std::string get_choice(const YAML::Node& map, const std::string& path, const std::string& key,
                         const std::vector<std::string>& choices);
  std::string get_choice(YAML::Node& map, const std::string& path, const std::string& key,
                         const std::vector<std::string>& choices, const std::string& dflt);
  /// A list of exactly n numbers (n = the case's dimension), each in range.
  std::array<double, 3> get_vector(const YAML::Node& map, const std::string& path,
                                   const std::string& key, int n, const Range& r);
  std::array<double, 3> get_vector(YAML::Node& map, const std::string& path, const std::string& key,
                                   int n, const Range& r, const std::array<double, 3>& dflt);
  /// A required child map (or sequence with want_seq).
  YAML::Node get_map(const YAML::Node& map, const std::string& path, const std::string& key);
  YAML::Node get_map(YAML::Node& map, const std::string& path, const std::string& key,
                     bool create_if_missing);
  YAML::Node get_sequence(const YAML::Node& map, const std::string& path, const std::string& key);
  bool has(const YAML::Node& map, const std::string& key) const;
  /// A required child of any kind, marked as read (its caller checks what it holds).
  YAML::Node get_node(const YAML::Node& map, const std::string& path, const std::string& key) {
    return child(map, path, key);
  }

  /// Mark a map as read so that finish() checks its keys; (reads mark keys automatically).
  void expect_map(const YAML::Node& node, const std::string& path);

  /// Throw for the first key (in file order) that no read consumed.
  void finish() const;

  /// An error at a node: "file:line: path: message" (or "--set path: message").
  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const;

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  static YamlReader from_text(const std::string& text, const std::string& name,
                              const std::string& what);
  std::string location(const YAML::Node& node, const std::string& path) const;
  /// The node whose line an error about map[key] = value gives: its key's.
  YAML::Node mark_node(const YAML::Node& map, const std::string& key,
                       const YAML::Node& value) const;
  const YAML::Node child(const YAML::Node& map, const std::string& path, const std::string& key);
  void consumed(const std::string& path) { read_.insert(path); }

  std::string file_;
  YAML::Node root_;
  std::set<std::string> read_;       ///< key paths read
  std::set<std::string> overrides_;  ///< key paths set on the command line
  struct MapSeen {
    YAML::Node node;
    std::string path;
  };
  std::vector<MapSeen> maps_;  ///< maps whose keys finish() checks
};

}  // namespace uwx
