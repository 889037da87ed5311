// libFuzzer target: bytes as a transition.json (the bubble sizing an explosion run writes at the
// transition and reads back on a restart in the bubble stage, stage/simulation.cpp), through
// bubble::parse_transition_json, which read_transition_json calls with the file's text. A bad
// file must end in a ConfigError; any other exception, a crash, a sanitizer report or a hang is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "bubble/transition.hpp"
#include "io/config_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)uwx::bubble::parse_transition_json(text, "transition.json");
  } catch (const uwx::ConfigError&) {
  }
  return 0;
}
