#include "io/schema_reads.hpp"

#include <stdexcept>

#include "io/case_schema.hpp"

namespace uwx::schema {

const KeySpec& spec(const std::string& path, const std::string& key, KeyType type) {
  const KeySpec& s = key_spec(YamlReader::join(path, key));
  if (s.type != type)
    throw std::logic_error(YamlReader::join(path, key) +
                           ": read as another type than the schema's");
  return s;
}

Range range(const KeySpec& s) {
  return {s.lo, s.hi, s.lo_open, s.hi_open, s.range_words(), s.unit};
}

double number_or(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                 double dflt) {
  return r.get_number(map, path, key, range(spec(path, key, KeyType::number)), dflt);
}

double number(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key) {
  const KeySpec& s = spec(path, key, KeyType::number);
  if (s.has_default()) return r.get_number(map, path, key, range(s), s.dflt);
  return r.get_number(static_cast<const YAML::Node&>(map), path, key, range(s));
}

double number_alt(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                  bool alt) {
  const KeySpec& s = spec(path, key, KeyType::number);
  return r.get_number(map, path, key, range(s), alt ? s.alt : s.dflt);
}

long integer(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key) {
  const KeySpec& s = spec(path, key, KeyType::integer);
  const long lo = static_cast<long>(s.lo), hi = static_cast<long>(s.hi);
  if (s.has_default()) return r.get_integer(map, path, key, lo, hi, static_cast<long>(s.dflt));
  return r.get_integer(static_cast<const YAML::Node&>(map), path, key, lo, hi);
}

long integer_or(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                long dflt) {
  const KeySpec& s = spec(path, key, KeyType::integer);
  return r.get_integer(map, path, key, static_cast<long>(s.lo), static_cast<long>(s.hi), dflt);
}

bool boolean_or(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key,
                bool dflt) {
  (void)spec(path, key, KeyType::boolean);
  return r.get_bool(map, path, key, dflt);
}

bool boolean(YamlReader& r, YAML::Node& map, const std::string& path, const std::string& key) {
  return boolean_or(r, map, path, key, spec(path, key, KeyType::boolean).dflt != 0);
}

std::string choice(YamlReader& r, YAML::Node& map, const std::string& path,
                   const std::string& key) {
  const KeySpec& s = spec(path, key, KeyType::choice);
  if (s.has_default()) return r.get_choice(map, path, key, s.choice_list(), s.dflt_choice);
  return r.get_choice(static_cast<const YAML::Node&>(map), path, key, s.choice_list());
}

std::string name(YamlReader& r, const YAML::Node& map, const std::string& path,
                 const std::string& key) {
  (void)spec(path, key, KeyType::name);
  return r.get_string(map, path, key);
}

int gas_material(YamlReader& r, const YAML::Node& map, const std::string& path,
                 const std::string& key, const std::vector<MaterialConfig>& materials) {
  const std::string gas = name(r, map, path, key);
  int index = -1;
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == gas) index = static_cast<int>(k);
  const std::string full = path + "." + key;
  if (index < 0) r.fail(map[key], full, "no material named \"" + gas + "\"");
  if (materials[static_cast<std::size_t>(index)].phase != MaterialPhase::gas)
    r.fail(map[key], full, "material \"" + gas + "\" is not phase: gas");
  return index;
}

std::array<double, 3> vector(YamlReader& r, const YAML::Node& map, const std::string& path,
                             const std::string& key, int n) {
  return r.get_vector(map, path, key, n, range(spec(path, key, KeyType::vector)));
}

std::array<double, 3> vector_or(YamlReader& r, YAML::Node& map, const std::string& path,
                                const std::string& key, int n, const std::array<double, 3>& dflt) {
  return r.get_vector(map, path, key, n, range(spec(path, key, KeyType::vector)), dflt);
}

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace uwx::schema
