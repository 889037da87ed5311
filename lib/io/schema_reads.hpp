#pragma once
// Reads of a case file's keys through the schema (io/case_schema.hpp): a key's range, choices
// and default are its KeySpec's, so the reader states none of them. The *_or forms take the
// default that the schema gives in words (default_text) from the caller, who knows the context;
// number_alt picks the schema's second default (alt, where alt_when holds).
#include <array>
#include <string>
#include <vector>

#include "io/case_config.hpp"
#include "io/case_schema.hpp"
#include "io/yaml_reader.hpp"

namespace uwx::schema {

/// The schema's entry of path.key, which must be of `type` (std::logic_error otherwise).
const KeySpec& spec(const std::string& path, const std::string& key, KeyType type);
/// A number's range with the words of its error messages.
Range range(const KeySpec& s);

/// The schema's default, or the required key.
double number(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key);
double number_or(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                 double dflt);
/// The schema's default, or its second default where `alt` (its alt_when) holds.
double number_alt(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                  bool alt);
long integer(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key);
long integer_or(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                long dflt);
bool boolean(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key);
bool boolean_or(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                bool dflt);
std::string choice(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key);
std::string name(YamlReader& r, const YAML::Node& map, const std::string& path,
                 const std::string& key);
/// A name that must be a `phase: gas` material of `materials`: its index (ConfigError naming
/// the key otherwise).
int gas_material(YamlReader& r, const YAML::Node& map, const std::string& path,
                 const std::string& key, const std::vector<MaterialConfig>& materials);
/// A required list of n numbers (n = the case's dimension).
std::array<double, 3> vector(YamlReader& r, const YAML::Node& map, const std::string& path,
                             const std::string& key, int n);
std::array<double, 3> vector_or(YamlReader& r, YAML::Node& map, const std::string& path,
                                const std::string& key, int n, const std::array<double, 3>& dflt);

}  // namespace uwx::schema
