#pragma once
// The sections of a case that size a bubble: `transition:` (a shock-stage case) and `charge:`
// (an explosion case, whose water, depth, P_atm and g come from the case itself: the liquid
// block that holds the charge). Parts of read_case (io/case_config.cpp), which calls them after
// the materials, the fill and physics are read.
#include <yaml-cpp/yaml.h>

#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {

/// Radius of a TNT sphere of `mass` kg at the JWL defaults' 1630 kg/m^3 [m].
double charge_radius(double mass);

void read_transition(YamlReader& r, YAML::Node& root, CaseConfig& c);
void read_charge(YamlReader& r, YAML::Node& root, CaseConfig& c);

}  // namespace uwx
