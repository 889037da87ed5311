// The case schema (io/case_schema.hpp) against docs/input.md and the reader: the docs' key
// tables are the schema's, every key of every example input is in it, and each entry is
// well formed (a default inside its range, a choice's default among its choices).
#include "io/case_schema.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::filesystem::path kSource = UWX_SOURCE_DIR;

TEST(CaseSchema, DocsKeyTablesAreTheSchemas) {
  const std::string doc = read_text(kSource / "docs/input.md");
  ASSERT_FALSE(doc.empty());
  std::set<std::string> found;
  const std::string open = "<!-- keys: ", close = "<!-- /keys -->";
  for (std::size_t at = doc.find(open); at != std::string::npos; at = doc.find(open, at + 1)) {
    const std::size_t name_end = doc.find(" -->\n", at);
    ASSERT_NE(name_end, std::string::npos);
    const std::string section = doc.substr(at + open.size(), name_end - at - open.size());
    const std::size_t body = name_end + 5, end = doc.find(close, body);
    ASSERT_NE(end, std::string::npos) << section << ": no " << close;
    EXPECT_TRUE(found.insert(section).second) << section << " twice in docs/input.md";
    EXPECT_EQ(doc.substr(body, end - body), schema_table(section))
        << "docs/input.md's table of " << section
        << " is not the schema's: build uwx and run tools/update_input_docs.py";
  }
  for (const std::string& s : schema_sections())
    EXPECT_TRUE(found.count(s)) << "docs/input.md has no table of " << s
                                << " (tools/update_input_docs.py adds the markers' contents)";
  EXPECT_EQ(found.size(), schema_sections().size());
}

TEST(CaseSchema, EntriesAreWellFormed) {
  std::set<std::string> keys;
  for (const KeySpec& s : case_schema()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key << " twice";
    EXPECT_NE(std::string(s.help), "") << s.key;
    const bool own_default = s.has_default() && s.default_text[0] == '\0';
    if (s.type == KeyType::choice) {
      const auto c = s.choice_list();
      EXPECT_FALSE(c.empty()) << s.key;
      if (own_default) {
        EXPECT_NE(std::find(c.begin(), c.end(), s.dflt_choice), c.end()) << s.key;
      }
    }
    if (own_default && (s.type == KeyType::number || s.type == KeyType::integer)) {
      EXPECT_TRUE(s.in_range(s.dflt)) << s.key << " default " << s.dflt;
      if (s.alt_when[0] != '\0') {
        EXPECT_TRUE(s.in_range(s.alt)) << s.key << " alt " << s.alt;
      }
    }
    if (s.type == KeyType::integer) {
      EXPECT_EQ(s.dflt, std::floor(s.dflt)) << s.key;
    }
  }
}

TEST(CaseSchema, PatternsMatchConcreteKeys) {
  EXPECT_STREQ(key_spec("materials.water.density").key, "materials.<name>.density");
  EXPECT_STREQ(key_spec("fill[12].lo").key, "fill[k].lo");
  EXPECT_STREQ(key_spec("domain.walls.x_lo").key, "domain.walls.<face>");
  EXPECT_STREQ(key_spec("charge.shock.shells").key, "charge.shock.shells");
  EXPECT_THROW(key_spec("particles.spacings"), std::logic_error);
  EXPECT_THROW(key_spec("fill[x].lo"), std::logic_error);
  EXPECT_STREQ(key_spec("materials.water").key, "materials.<name>");
  EXPECT_THROW(key_spec("materials.water.density.x"), std::logic_error);
}

// Every key of every resolved example case (defaults filled in) is a schema key: the reader
// reads nothing the schema and the docs do not list.
TEST(CaseSchema, EveryResolvedKeyOfTheInputsIsInTheSchema) {
  int cases = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource / "inputs")) {
    if (e.path().extension() != ".yaml") continue;
    YamlReader r = YamlReader::from_file(e.path().string());
    ASSERT_NO_THROW((void)read_case(r)) << e.path();
    ++cases;
    std::vector<std::pair<std::string, YAML::Node>> todo{{"", r.root()}};
    while (!todo.empty()) {
      auto [path, node] = todo.back();
      todo.pop_back();
      if (node.IsMap()) {
        for (auto it = node.begin(); it != node.end(); ++it) {
          const std::string p = YamlReader::join(path, it->first.Scalar());
          EXPECT_NO_THROW((void)key_spec(p)) << e.path().filename() << ": " << p;
          todo.emplace_back(p, it->second);
        }
      } else if (node.IsSequence() && (path == "fill" || path == "gauges")) {
        for (std::size_t k = 0; k < node.size(); ++k)
          todo.emplace_back(path + "[" + std::to_string(k) + "]", node[k]);
      }
    }
  }
  EXPECT_GT(cases, 20);
}

}  // namespace
}  // namespace uwx
