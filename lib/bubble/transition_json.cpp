// Reading transition.json back (bubble/transition.hpp: transition_json writes it).
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iterator>
#include <string>

#include "bubble/transition.hpp"
#include "io/config_error.hpp"

namespace uwx::bubble {

BubbleSizing read_transition_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot be read (the explosion run's bubble sizing)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_transition_json(text, path);
}

BubbleSizing parse_transition_json(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);  // JSON is YAML 1.2 flow syntax
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not a transition.json (" + e.msg + ")");
  }
  if (!root.IsMap()) throw ConfigError(path + ": not a transition.json (no object)");
  const auto num = [&](const char* key) {
    const YAML::Node n = root[key];
    try {
      if (n && n.IsScalar()) return n.as<double>();
    } catch (const YAML::Exception&) {
    }
    throw ConfigError(path + ": the key \"" + key + "\" is missing or not a number");
  };
  BubbleSizing b;
  b.state.t = num("t_star");
  b.state.p0 = num("P0");
  b.r0 = num("R0");
  b.state.volume = num("V0");
  b.state.error = num("k1_law_error");
  b.state.w = num("charge_mass");
  b.state.depth = num("depth");
  b.p_ref = num("P_ref");
  b.sound_speed = num("sound_speed");
  b.r_max_rp = num("Rmax_RP");
  b.r_max_km = num("Rmax_KM");
  b.r_max_empirical = num("Rmax_empirical");
  b.r_max_used = num("Rmax_used");
  b.p_at_r_max = num("P_Rmax");
  b.half_period_rp = num("half_period_RP");
  b.half_period_km = num("half_period_KM");
  b.half_period_empirical = num("half_period_empirical");
  const YAML::Node c = root["Rmax_choice"];
  const std::string choice = c && c.IsScalar() ? c.as<std::string>() : "";
  if (choice == "mean")
    b.choice = RmaxChoice::mean;
  else if (choice == "rayleigh_plesset")
    b.choice = RmaxChoice::rayleigh_plesset;
  else if (choice == "empirical")
    b.choice = RmaxChoice::empirical;
  else if (choice == "keller_miksis")
    b.choice = RmaxChoice::keller_miksis;
  else
    throw ConfigError(path +
                      ": the key \"Rmax_choice\" is missing or not one of mean, "
                      "rayleigh_plesset, empirical, keller_miksis");
  return b;
}

}  // namespace uwx::bubble
