#include "io/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace uwx {

namespace {

std::string describe(const Range& r) {
  std::ostringstream s;
  s << r.what;
  if (r.unit && *r.unit) s << " in " << r.unit;
  return s.str();
}

std::string got(const YAML::Node& n) {
  if (n.IsNull()) return "nothing (null)";
  if (n.IsMap()) return n.size() == 0 ? "an empty map" : "a map";
  if (n.IsSequence()) return n.size() == 0 ? "an empty list" : "a list";
  return "\"" + shown_bytes(n.Scalar()) + "\"";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    prev.swap(cur);
  }
  return prev[b.size()];
}

/// Whether `n` is a number written out of a double's range (1e400, 5e-324): it parses as
/// digits, but strtod gives up on it.
bool out_of_double_range(const YAML::Node& n) {
  if (!n.IsScalar() || n.Scalar().empty()) return false;
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  (void)std::strtod(s.c_str(), &end);
  while (*end != '\0' && std::isspace(static_cast<unsigned char>(*end))) ++end;
  return errno == ERANGE && *end == '\0';
}

bool parse_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  try {
    std::size_t pos = 0;
    out = std::stod(s, &pos);
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    return pos == s.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

/// The one document of a file: a second one (after a `---` line) would be ignored by a reader
/// of the first, with everything it says.
YAML::Node single_document(const std::vector<YAML::Node>& docs, const std::string& file,
                           const std::string& what) {
  for (std::size_t k = 1; k < docs.size(); ++k)
    if (!docs[k].IsNull())  // an empty one (a trailing ---) says nothing
      throw ConfigError(file + ":" + std::to_string(docs[k].Mark().line + 1) +
                        ": a second YAML document (after a --- line): a " + what +
                        " file is one document; remove the --- and what follows, or merge them");
  return docs.empty() ? YAML::Node() : docs.front();
}

/// A settings file is a few kilobytes; one far larger is not one (a field file, a log).
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
/// yaml-cpp parses nested [ and { by recursion: a few hundred thousand of them overflow the
/// stack. No settings file nests more than a handful of levels.
constexpr int kMaxFlowDepth = 64;

/// The line (0-based) where [ / { nesting outside quotes and comments first passes the limit,
/// or -1.
int too_deep_at(const std::string& text) {
  int depth = 0, line = 0;
  char quote = 0;
  bool comment = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (ch == '\n') {
      ++line;
      comment = false;
      if (quote == '\'') quote = 0;  // a plain scalar's apostrophe is not a quote
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (ch == quote)
        quote = 0;
      else if (ch == '\\' && quote == '"')
        ++k;
      continue;
    }
    if (ch == '#' && (k == 0 || std::isspace(static_cast<unsigned char>(text[k - 1])))) {
      comment = true;
    } else if (ch == '"' ||
               (ch == '\'' && (k == 0 || !std::isalnum(static_cast<unsigned char>(text[k - 1]))))) {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxFlowDepth) return line;
    } else if ((ch == ']' || ch == '}') && depth > 0) {
      --depth;
    }
  }
  return -1;
}

/// The key path a line of block YAML sets (`particles.spacing` for "\tspacing: 0.05" below
/// "particles:"), from the keys of the lines above it that are indented less; "" if the line
/// holds no key.
std::string key_path_at(const std::string& text, int line) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (line < 0 || line >= static_cast<int>(lines.size())) return "";
  const auto key_of = [](const std::string& l, std::size_t& indent) {
    indent = l.find_first_not_of(" \t");
    if (indent == std::string::npos || l[indent] == '#' || l[indent] == '-') return std::string();
    const std::size_t colon = l.find(':', indent);
    if (colon == std::string::npos) return std::string();
    std::string k = l.substr(indent, colon - indent);
    while (!k.empty() && std::isspace(static_cast<unsigned char>(k.back()))) k.pop_back();
    return k;
  };
  std::size_t indent = 0;
  std::string path = key_of(lines[line], indent);
  if (path.empty()) return "";
  for (int k = line - 1; k >= 0 && indent > 0; --k) {
    std::size_t ind = 0;
    const std::string key = key_of(lines[k], ind);
    if (key.empty() || ind >= indent) continue;
    path = key + "." + path;
    indent = ind;
  }
  return path;
}

/// Where the last document yaml-cpp parsed started (its events only, no nodes).
class DocumentStart : public YAML::EventHandler {
 public:
  YAML::Mark mark;
  void OnDocumentStart(const YAML::Mark& m) override { mark = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// YAML::LoadAll, with a ',' outside [ ] and { } a syntax error: there yaml-cpp 0.7 makes an empty
/// document without consuming the ',' and LoadAll loops for ever, its memory growing (found by
/// tests/fuzz). The documents' starts are parsed first: the same one twice is that loop.
std::vector<YAML::Node> load_all(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStart doc;
  int last = -1;
  while (parser.HandleNextDocument(doc)) {
    if (doc.mark.pos == last) {
      const std::size_t at = static_cast<std::size_t>(last);
      throw YAML::ParserException(
          doc.mark, "unexpected '" + shown_bytes(text.substr(at < text.size() ? at : 0, 1)) +
                        "' (a ',' belongs inside [ ] or { })");
    }
    last = doc.mark.pos;
  }
  return YAML::LoadAll(text);
}

/// Parse a settings file's text: its one document, with syntax errors at their line.
YAML::Node parse_settings(const std::string& text, const std::string& file,
                          const std::string& what) {
  if (const int deep = too_deep_at(text); deep >= 0)
    throw ConfigError(file + ":" + std::to_string(deep + 1) + ": lists and maps nested more than " +
                      std::to_string(kMaxFlowDepth) + " deep: not a " + what + " file");
  try {
    return single_document(load_all(text), file, what);
  } catch (const YAML::ParserException& e) {
    std::string where = file + ":" + std::to_string(e.mark.line + 1) + ": ";
    std::string hint;
    // Tabs are not indentation in YAML; yaml-cpp's message then does not say so.
    std::istringstream in(text);
    std::string l;
    for (int k = 0; k <= e.mark.line; ++k)
      if (!std::getline(in, l)) l.clear();
    const std::size_t lead = l.find_first_not_of(" \t");
    if (l.find('\t') < lead) {
      if (const std::string key = key_path_at(text, e.mark.line); !key.empty()) where += key + ": ";
      hint = " (the line is indented with a tab: YAML indents with spaces only)";
    }
    throw ConfigError(where + "YAML syntax error: " + shown_bytes(e.msg) + hint);
  }
}

}  // namespace

YamlReader YamlReader::from_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path + ": is a folder, not a " + what + " file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;  // the system's reason (no such file, permission denied, ...)
    throw ConfigError(path + ": cannot open the " + what + " file" +
                      (err ? std::string(": ") + std::strerror(err) : std::string()));
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxFileBytes)
    throw ConfigError(path + ": " + std::to_string(bytes) + " bytes is not a " + what +
                      " file (at most " + std::to_string(kMaxFileBytes >> 20) + " MiB)");
  std::ostringstream text;
  text << in.rdbuf();
  return from_text(text.str(), path, what);
}

YamlReader YamlReader::from_string(const std::string& text, const std::string& name) {
  if (text.size() > kMaxFileBytes)
    throw ConfigError(name + ": " + std::to_string(text.size()) +
                      " bytes is not a case file (at most " + std::to_string(kMaxFileBytes >> 20) +
                      " MiB)");
  return from_text(text, name, "case");
}

YamlReader YamlReader::from_text(const std::string& text, const std::string& name,
                                 const std::string& what) {
  YamlReader r;
  r.file_ = name;
  r.root_ = parse_settings(text, name, what);
  if (!r.root_.IsMap())
    throw ConfigError(name + ": expected a YAML map of " + what + " settings at the top");
  r.expect_map(r.root_, "");
  return r;
}

namespace {
// The index k of "--set list.k.key=..." (or list[k]), checked against the list's length.
std::size_t sequence_index(const std::string& part, std::size_t size, const std::string& path) {
  if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos)
    throw ConfigError("--set " + path + ": " + part + " is not a list index (0, 1, ...)");
  const std::size_t k = std::stoul(part);
  if (k >= size)
    throw ConfigError("--set " + path + ": index " + part + " is past the end of a list of " +
                      std::to_string(size));
  return k;
}
}  // namespace

void YamlReader::set_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::ParserException& e) {
    throw ConfigError("--set " + path + ": cannot parse value \"" + value + "\": " + e.msg);
  }
  // "fill[1].hi" and "fill.1.hi" both name the second entry of the list fill.
  std::string dotted;
  for (const char ch : path) {
    if (ch == '[')
      dotted += '.';
    else if (ch != ']')
      dotted += ch;
  }
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw ConfigError("--set " + path + ": empty key in the path");
    parts.push_back(p);
  }
  // Walk down, creating maps where needed (an unknown path is then reported by finish()).
  std::vector<YAML::Node> chain{root_};
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    if (chain.back().IsSequence()) {
      const std::size_t index = sequence_index(parts[k], chain.back().size(), path);
      chain.push_back(chain.back()[index]);
      if (!chain.back().IsMap())
        throw ConfigError("--set " + path + ": entry " + parts[k] + " is not a map");
      continue;
    }
    YAML::Node next = chain.back()[parts[k]];
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[k]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[k]];
      // A map made here comes from the command line: errors about it name the --set.
      std::string made = parts[0];
      for (std::size_t j = 1; j <= k; ++j) made += "." + parts[j];
      overrides_.insert(made);
    }
    if (!next.IsMap() && !next.IsSequence())
      throw ConfigError("--set " + path + ": " + parts[k] + " is not a map or a list");
    chain.push_back(next);
  }
  if (chain.back().IsSequence())
    chain.back()[sequence_index(parts.back(), chain.back().size(), path)] = parsed;
  else
    chain.back()[parts.back()] = parsed;
  // Errors name the key as the reader spells it: fill[1].hi.
  std::string spelled;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const bool index =
        k > 0 && !parts[k].empty() && parts[k].find_first_not_of("0123456789") == std::string::npos;
    spelled += index ? "[" + parts[k] + "]" : (k ? "." : "") + parts[k];
  }
  overrides_.insert(spelled);
}

std::string YamlReader::location(const YAML::Node& node, const std::string& path) const {
  for (const auto& o : overrides_)
    if (path == o || path.rfind(o + ".", 0) == 0 || path.rfind(o + "[", 0) == 0)
      return "--set " + shown_bytes(path);
  const auto mark = node.Mark();
  if (mark.is_null()) return file_ + ": " + shown_bytes(path);
  return file_ + ":" + std::to_string(mark.line + 1) + ": " + shown_bytes(path);
}

YAML::Node YamlReader::mark_node(const YAML::Node& map, const std::string& key,
                                 const YAML::Node& value) const {
  // The key's line: an empty value (`spacing:` at a line end) is marked at the token after it,
  // often on the next line, and an alias (`density: *a`) at its anchor.
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->first;
  return value;
}

void YamlReader::fail(const YAML::Node& node, const std::string& path,
                      const std::string& message) const {
  throw ConfigError(location(node, path) + ": " + message);
}

bool YamlReader::has(const YAML::Node& map, const std::string& key) const {
  const YAML::Node& cmap = map;
  return cmap[key].IsDefined();
}

const YAML::Node YamlReader::child(const YAML::Node& map, const std::string& path,
                                   const std::string& key) {
  const YAML::Node& cmap = map;
  const YAML::Node c = cmap[key];
  const std::string full = join(path, key);
  if (!c.IsDefined()) {
    std::string hint;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!read_.count(join(path, k)) && edit_distance(k, key) <= 2)
        hint = " (is \"" + k + "\" at line " + std::to_string(it->first.Mark().line + 1) +
               " a misspelling?)";
    }
    fail(map, full, "missing required key" + hint);
  }
  consumed(full);
  return c;
}

double YamlReader::get_number(const YAML::Node& map, const std::string& path,
                              const std::string& key, const Range& r) {
  const YAML::Node c = child(map, path, key);
  const std::string full = join(path, key);
  double v = 0;
  if (!parse_double(c, v)) {
    std::string msg = "expected " + describe(r) + ", got " + got(c);
    if (out_of_double_range(c))
      msg += " (beyond what a double holds: from about 2.2e-308 to 1.8e308 in size)";
    else if (c.IsScalar() && shown_bytes(c.Scalar()) != c.Scalar())
      msg += " (it holds bytes that are not printable text)";
    else if (c.IsScalar() && r.unit && *r.unit)
      msg += " (values are plain numbers in SI units, without a unit suffix)";
    fail(mark_node(map, key, c), full, msg);
  }
  if (!r.ok(v))
    fail(mark_node(map, key, c), full, "expected " + describe(r) + ", got " + c.Scalar());
  return v;
}

double YamlReader::get_number(YAML::Node& map, const std::string& path, const std::string& key,
                              const Range& r, double dflt) {
  if (!has(map, key)) {
    map[key] = dflt;
    consumed(join(path, key));
    return dflt;
  }
  return get_number(static_cast<const YAML::Node&>(map), path, key, r);
}

long YamlReader::get_integer(const YAML::Node& map, const std::string& path, const std::string& key,
                             long lo, long hi) {
  const YAML::Node c = child(map, path, key);
  const std::string full = join(path, key);
  double v = 0;
  const std::string what = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!parse_double(c, v) || v != std::floor(v))
    fail(mark_node(map, key, c), full, "expected " + what + ", got " + got(c));
  if (v < lo || v > hi)
    fail(mark_node(map, key, c), full, "expected " + what + ", got " + c.Scalar());
  return static_cast<long>(v);
}

long YamlReader::get_integer(YAML::Node& map, const std::string& path, const std::string& key,
                             long lo, long hi, long dflt) {
  if (!has(map, key)) {
    map[key] = dflt;
    consumed(join(path, key));
    return dflt;
  }
  return get_integer(static_cast<const YAML::Node&>(map), path, key, lo, hi);
}

bool YamlReader::get_bool(YAML::Node& map, const std::string& path, const std::string& key,
                          bool dflt) {
  if (!has(map, key)) {
    map[key] = dflt;
    consumed(join(path, key));
    return dflt;
  }
  const YAML::Node c = child(map, path, key);
  const std::string s = c.IsScalar() ? c.Scalar() : "";
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(mark_node(map, key, c), join(path, key), "expected true or false, got " + got(c));
}

std::string YamlReader::get_string(const YAML::Node& map, const std::string& path,
                                   const std::string& key) {
  const YAML::Node c = child(map, path, key);
  if (!c.IsScalar() || c.Scalar().empty())
    fail(mark_node(map, key, c), join(path, key), "expected a name, got " + got(c));
  return c.Scalar();
}

std::string YamlReader::get_choice(const YAML::Node& map, const std::string& path,
                                   const std::string& key,
                                   const std::vector<std::string>& choices) {
  const YAML::Node c = child(map, path, key);
  const std::string s = c.IsScalar() ? c.Scalar() : "";
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string list;
    for (const auto& ch : choices) list += (list.empty() ? "" : ", ") + ch;
    fail(mark_node(map, key, c), join(path, key), "expected one of " + list + ", got " + got(c));
  }
  return s;
}

std::string YamlReader::get_choice(YAML::Node& map, const std::string& path, const std::string& key,
                                   const std::vector<std::string>& choices,
                                   const std::string& dflt) {
  if (!has(map, key)) {
    map[key] = dflt;
    consumed(join(path, key));
    return dflt;
  }
  return get_choice(static_cast<const YAML::Node&>(map), path, key, choices);
}

std::array<double, 3> YamlReader::get_vector(const YAML::Node& map, const std::string& path,
                                             const std::string& key, int n, const Range& r) {
  const YAML::Node c = child(map, path, key);
  const std::string full = join(path, key);
  const std::string what = "a list of " + std::to_string(n) + " numbers (one per dimension)";
  if (!c.IsSequence() || static_cast<int>(c.size()) != n)
    fail(mark_node(map, key, c), full,
         "expected " + what + ", got " +
             (c.IsSequence() ? "a list of " + std::to_string(c.size()) : got(c)));
  std::array<double, 3> out{0, 0, 0};
  for (int d = 0; d < n; ++d) {
    double v = 0;
    const YAML::Node e = c[d];
    const std::string ep = full + "[" + std::to_string(d) + "]";
    if (!parse_double(e, v)) fail(e, ep, "expected " + describe(r) + ", got " + got(e));
    if (!r.ok(v)) fail(e, ep, "expected " + describe(r) + ", got " + e.Scalar());
    out[d] = v;
  }
  return out;
}

std::array<double, 3> YamlReader::get_vector(YAML::Node& map, const std::string& path,
                                             const std::string& key, int n, const Range& r,
                                             const std::array<double, 3>& dflt) {
  if (!has(map, key)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (int d = 0; d < n; ++d) seq.push_back(dflt[d]);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    map[key] = seq;
    consumed(join(path, key));
    return dflt;
  }
  return get_vector(static_cast<const YAML::Node&>(map), path, key, n, r);
}

YAML::Node YamlReader::get_map(const YAML::Node& map, const std::string& path,
                               const std::string& key) {
  YAML::Node c = child(map, path, key);
  if (!c.IsMap())
    fail(mark_node(map, key, c), join(path, key), "expected a map of settings, got " + got(c));
  expect_map(c, join(path, key));
  return c;
}

YAML::Node YamlReader::get_map(YAML::Node& map, const std::string& path, const std::string& key,
                               bool create_if_missing) {
  if (!has(map, key) && create_if_missing) {
    map[key] = YAML::Node(YAML::NodeType::Map);
    consumed(join(path, key));
    YAML::Node c = map[key];
    expect_map(c, join(path, key));
    return c;
  }
  return get_map(static_cast<const YAML::Node&>(map), path, key);
}

YAML::Node YamlReader::get_sequence(const YAML::Node& map, const std::string& path,
                                    const std::string& key) {
  YAML::Node c = child(map, path, key);
  if (!c.IsSequence() || c.size() == 0)
    fail(mark_node(map, key, c), join(path, key), "expected a non-empty list, got " + got(c));
  return c;
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& path) {
  // yaml-cpp keeps repeated keys and lookups find the first: refuse them rather than ignore one.
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string k = it->first.Scalar();
      const int line = it->first.Mark().line + 1;
      const auto [pos, fresh] = first_line.emplace(k, line);
      if (!fresh)
        fail(it->first, join(path, k),
             "duplicate key (first given at line " + std::to_string(pos->second) + ")");
    }
  }
  maps_.push_back({node, path});
}

void YamlReader::finish() const {
  // Report the unknown key that comes first in the file.
  int best_line = -1;
  std::string best;
  for (const auto& m : maps_) {
    if (!m.node.IsMap()) continue;
    for (auto it = m.node.begin(); it != m.node.end(); ++it) {
      const std::string k = it->first.Scalar();
      const std::string full = join(m.path, k);
      if (read_.count(full)) continue;
      std::string known;
      for (auto jt = m.node.begin(); jt != m.node.end(); ++jt) {
        const std::string s = jt->first.Scalar();
        if (read_.count(join(m.path, s))) known += (known.empty() ? "" : ", ") + s;
      }
      const int line = it->first.Mark().line;
      std::string msg = location(it->first, full) + ": unknown key";
      if (!known.empty()) msg += " (known keys here: " + known + ")";
      if (best.empty() || (line >= 0 && line < best_line)) {
        best = msg;
        best_line = line;
      }
    }
  }
  if (!best.empty()) throw ConfigError(best);
}

}  // namespace uwx
