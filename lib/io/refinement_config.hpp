#pragma once
// The `refinement:` section of a case file (adapt/refinement.hpp; docs/input.md "Refinement").
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {

/// Read `refinement:` into c.refinement (absent: refinement off); throws ConfigError naming the
/// key and line for a bad value. Needs the domain, particles and fill already read.
void read_refinement(YamlReader& r, YAML::Node& root, CaseConfig& c);

}  // namespace uwx
