#pragma once
// The case file's schema: every key with its type, unit, default, allowed values and help, in
// one table (case_schema.cpp). The reader (io/case_config.cpp) takes each key's range and
// default from it, so config.resolved.yaml holds its defaults, and the key tables of
// docs/input.md are printed from it (`uwx --keys`; tests/unit/io/case_schema_test.cpp fails
// when the docs and the schema differ).
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace uwx {

enum class KeyType {
  map,
  list,
  number,
  integer,
  boolean,
  name,
  choice,
  vector,
  text,
  faces,
  number_or_off
};

struct KeySpec {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  /// Dotted path: `<name>` stands for a material's name, `<face>` for a wall face, `[k]` for an
  /// entry of a list.
  const char* key = "";
  const char* section = "";  ///< the table of docs/input.md that lists it
  KeyType type = KeyType::number;
  const char* unit = "";
  bool required = false;
  double dflt = 0.0;             ///< the default of a number, integer or boolean (0, 1)
  const char* choices = "";      ///< a choice's values, "a|b|c"
  const char* dflt_choice = "";  ///< a choice's default
  double lo = -kInf, hi = kInf;  ///< the range of a number, integer or vector's components
  bool lo_open = false, hi_open = false;
  const char* alt_when = "";      ///< where a second default applies ("shock stage", "gas")
  double alt = 0.0;               ///< that default
  const char* default_text = "";  ///< the default in words, where it depends on other keys
  const char* allowed = "";       ///< the allowed values in words, instead of the range's
  const char* also = "";          ///< conditions beyond the range, in words
  const char* help = "";

  /// Not required: read with `dflt` (`dflt_choice`), or, where default_text says it depends on
  /// other keys, with the default the reader works out.
  bool has_default() const { return !required; }
  std::vector<std::string> choice_list() const;
  bool in_range(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// The range in an error message's words: "a positive number", "a number in range [0.5, 3]".
  std::string range_words() const;
};

/// Every key of a case file, in the order of docs/input.md.
std::span<const KeySpec> case_schema();

/// The entry whose key matches the concrete `path` ("materials.water.density",
/// "fill[2].lo"); throws std::logic_error if none does (a key the reader reads is missing from
/// the schema).
const KeySpec& key_spec(std::string_view path);

/// The sections of docs/input.md's key tables, in order.
std::vector<std::string> schema_sections();

/// The Markdown table of a section's keys, as docs/input.md has it between
/// `<!-- keys: section -->` and `<!-- /keys -->`.
std::string schema_table(std::string_view section);

/// Every section's table between its markers, one after another (`uwx --keys`).
std::string schema_tables();

}  // namespace uwx
