// restart_difference (io/case_config.hpp): where the resolved case of a restart differs from the
// checkpoint's, ignoring the keys a restart may change.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {

namespace {

bool restart_may_change(const std::string& path) {
  return path == "time.end" || path == "time.max_steps" || path == "output" ||
         path.rfind("output.", 0) == 0 || path == "checkpoint" || path.rfind("checkpoint.", 0) == 0;
}

std::string scalar_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return n.Scalar();
  return n.IsMap() ? "a map" : "a list";
}

bool same_scalar(const YAML::Node& a, const YAML::Node& b) {
  if (a.Scalar() == b.Scalar()) return true;
  double x = 0, y = 0;
  bool p = false, q = false;
  if (YAML::convert<double>::decode(a, x) && YAML::convert<double>::decode(b, y)) return x == y;
  if (YAML::convert<bool>::decode(a, p) && YAML::convert<bool>::decode(b, q)) return p == q;
  return false;
}

/// First difference below `path` ("" at the root), or "".
std::string first_difference(const YAML::Node& a, const YAML::Node& b, const std::string& path) {
  if (restart_may_change(path)) return "";
  const auto differ = [&](const std::string& p, const YAML::Node& x, const YAML::Node& y) {
    return p + " (" + scalar_text(x) + " then, " + scalar_text(y) + " now)";
  };
  if (a.Type() != b.Type()) return differ(path, a, b);
  if (a.IsScalar()) return same_scalar(a, b) ? "" : differ(path, a, b);
  if (a.IsSequence()) {
    if (a.size() != b.size())
      return path + " (" + std::to_string(a.size()) + " entries then, " + std::to_string(b.size()) +
             " now)";
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string d = first_difference(a[k], b[k], path + "[" + std::to_string(k) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  if (!a.IsMap()) return "";
  std::vector<std::string> keys_a, keys_b;
  for (auto it = a.begin(); it != a.end(); ++it) keys_a.push_back(it->first.Scalar());
  for (auto it = b.begin(); it != b.end(); ++it) keys_b.push_back(it->first.Scalar());
  for (const std::string& k : keys_a) {
    const std::string p = YamlReader::join(path, k);
    const YAML::Node bk = b[k];
    if (!bk.IsDefined()) {
      if (restart_may_change(p)) continue;
      return p + " (" + scalar_text(a[k]) + " then, missing now)";
    }
    const std::string d = first_difference(a[k], bk, p);
    if (!d.empty()) return d;
  }
  for (const std::string& k : keys_b) {
    const std::string p = YamlReader::join(path, k);
    if (!a[k].IsDefined() && !restart_may_change(p))
      return p + " (missing then, " + scalar_text(b[k]) + " now)";
  }
  if (path == "materials" && keys_a != keys_b)
    return "materials (the order of the materials, which is their index, changed)";
  return "";
}

}  // namespace

std::string restart_difference(const std::string& then, const YAML::Node& now) {
  YAML::Node old;
  try {
    old = YAML::Load(then);
  } catch (const YAML::Exception& e) {
    throw ConfigError("the recorded case is not valid YAML: " + e.msg);
  }
  return first_difference(old, now, "");
}

}  // namespace uwx
