// libFuzzer target: bytes as a case file, read the way `uwx CASE.yaml` reads it before it makes
// any particle (app/uwx.cpp): YamlReader, read_case, fill_warnings, the start's particle count and
// the memory estimate (and those of an explosion case's shock stage). Not the first dt estimate of
// `--check` (arithmetic on the checked numbers, in the solvers, which the fuzz build leaves out).
// Bad input must end in a ConfigError; any other exception, a crash, a sanitizer report or a hang
// is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "adapt/initial_count.hpp"
#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/yaml_reader.hpp"
#include "stage/charge_cases.hpp"
#include "stage/memory_estimate.hpp"

namespace {

/// What `uwx` works out from a case before it allocates particles.
void check_case(const uwx::CaseConfig& cfg) {
  (void)uwx::estimate_memory(cfg, uwx::adapt::initial_particle_count(cfg));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    uwx::YamlReader reader = uwx::YamlReader::from_string(text, "fuzz.yaml");
    const uwx::CaseConfig cfg = uwx::read_case(reader);
    (void)uwx::fill_warnings(cfg);
    check_case(cfg);
    // An explosion case: its shock stage's case, which run_explosion makes first.
    if (cfg.charge.enabled) check_case(uwx::shock_case(cfg));
  } catch (const uwx::ConfigError&) {
  }
  return 0;
}
