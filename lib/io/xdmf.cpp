#include "io/xdmf.hpp"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "io/format_double.hpp"
#include "io/text_file.hpp"

namespace uwx {
namespace {

/// `s` with the five XML special characters escaped (attribute values and text).
std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// XDMF NumberType and Precision of an element type. uint64 is described as Int/8: ParaView's
/// XDMF readers have no 64-bit unsigned type, and HDF5 converts on reading (exact below 2^63).
std::pair<const char*, int> xdmf_number_type(ElemType t) {
  switch (t) {
    case ElemType::f64:
      return {"Float", 8};
    case ElemType::i32:
      return {"Int", 4};
    case ElemType::i64:
      return {"Int", 8};
    case ElemType::u8:
      return {"UChar", 1};
    case ElemType::u64:
      return {"Int", 8};
  }
  throw std::logic_error("xdmf_number_type: unknown ElemType");
}

std::string data_item(const std::string& h5_file, const std::string& dataset, std::uint64_t n,
                      int ncomp, ElemType t) {
  const auto [number_type, precision] = xdmf_number_type(t);
  std::string dims = std::to_string(n);
  if (ncomp > 1) dims.append(" ").append(std::to_string(ncomp));
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + xml_escape(h5_file) + ":/" +
         xml_escape(dataset) + "</DataItem>";
}

const char* attribute_type(int ncomp) {
  if (ncomp == 1) return "Scalar";
  if (ncomp == 3) return "Vector";
  return "Matrix";
}

/// `h5_path` relative to the folder of `xmf_path` (absolute when there is no relative path).
std::string relative_to(const std::string& h5_path, const std::string& xmf_path) {
  namespace fs = std::filesystem;
  const fs::path h5 = fs::absolute(h5_path).lexically_normal();
  const fs::path dir = fs::absolute(xmf_path).parent_path().lexically_normal();
  const fs::path rel = h5.lexically_relative(dir);
  return rel.empty() ? h5.generic_string() : rel.generic_string();
}

/// `s` with %, tab, newline, comma and colon written as %XX (the separators of the step record).
std::string escape_field(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : s) {
    if (c == '%' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == ':') {
      const auto u = static_cast<unsigned char>(c);
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

std::string unescape_field(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] != '%') {
      out += s[k];
      continue;
    }
    unsigned v = 0;
    if (k + 2 >= s.size()) throw std::invalid_argument("bad escape in '" + s + "'");
    const auto res = std::from_chars(s.data() + k + 1, s.data() + k + 3, v, 16);
    if (res.ptr != s.data() + k + 3) throw std::invalid_argument("bad escape in '" + s + "'");
    out += static_cast<char>(v);
    k += 2;
  }
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= s.size(); ++k)
    if (k == s.size() || s[k] == sep) {
      parts.push_back(s.substr(start, k - start));
      start = k + 1;
    }
  return parts;
}

template <class T>
T parse_number(const std::string& s) {
  T v{};
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size())
    throw std::invalid_argument("'" + s + "' is not a number");
  return v;
}

}  // namespace

std::string encode_xdmf_steps(const std::vector<XdmfStep>& steps) {
  std::string out;
  for (const XdmfStep& st : steps) {
    const H5Output& c = st.content;
    for (const std::string& field :
         {format_double(st.time), escape_field(st.h5_file), std::to_string(c.global_n),
          escape_field(c.geometry), escape_field(c.topology)}) {
      out += field;
      out += '\t';
    }
    for (std::size_t k = 0; k < c.attributes.size(); ++k) {
      const DatasetInfo& a = c.attributes[k];
      if (k > 0) out += ',';
      out += escape_field(a.name);
      out += ':';
      out += std::to_string(a.ncomp);
      out += ':';
      out += std::to_string(static_cast<int>(a.type));
    }
    out += "\n";
  }
  return out;
}

std::vector<XdmfStep> decode_xdmf_steps(const std::string& text) {
  std::vector<XdmfStep> steps;
  std::size_t line_no = 0;
  for (const std::string& line : split(text, '\n')) {
    ++line_no;
    if (line.empty()) continue;
    try {
      const std::vector<std::string> f = split(line, '\t');
      if (f.size() != 6) throw std::invalid_argument("expected 6 tab-separated fields");
      XdmfStep st;
      st.time = parse_number<double>(f[0]);
      st.h5_file = unescape_field(f[1]);
      st.content.global_n = parse_number<std::uint64_t>(f[2]);
      st.content.geometry = unescape_field(f[3]);
      st.content.topology = unescape_field(f[4]);
      if (!f[5].empty())
        for (const std::string& a : split(f[5], ',')) {
          const std::vector<std::string> p = split(a, ':');
          if (p.size() != 3) throw std::invalid_argument("bad dataset entry '" + a + "'");
          const int type = parse_number<int>(p[2]);
          if (type < 0 || type > static_cast<int>(ElemType::u64))
            throw std::invalid_argument("unknown element type " + p[2]);
          st.content.attributes.push_back(
              {unescape_field(p[0]), parse_number<int>(p[1]), static_cast<ElemType>(type)});
        }
      steps.push_back(std::move(st));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("XDMF step record, line " + std::to_string(line_no) + ": " +
                                  e.what());
    }
  }
  return steps;
}

XdmfSeries::XdmfSeries(std::string xmf_path, MPI_Comm comm)
    : xmf_path_(std::move(xmf_path)), comm_(comm) {}

void XdmfSeries::add_step(double time, const std::string& h5_path, const H5Output& content) {
  if (!steps_.empty() && !(time > steps_.back().time))
    throw std::invalid_argument("XdmfSeries('" + xmf_path_ + "'): time " + format_double(time) +
                                " of '" + h5_path + "' is not after the last step's time " +
                                format_double(steps_.back().time));
  steps_.push_back({time, relative_to(h5_path, xmf_path_), content});
  write_index();
}

std::size_t XdmfSeries::resume(std::vector<XdmfStep> steps, const std::string& recorded_dir) {
  namespace fs = std::filesystem;
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  std::vector<char> exists(steps.size(), 1);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const fs::path f(steps[k].h5_file);
    steps[k].h5_file = (f.is_absolute() ? f : fs::path(recorded_dir) / f).string();
    std::error_code ec;
    if (rank == 0) exists[k] = fs::is_regular_file(steps[k].h5_file, ec) ? 1 : 0;
  }
  if (!exists.empty())
    MPI_Bcast(exists.data(), static_cast<int>(exists.size()), MPI_CHAR, 0, comm_);
  steps_.clear();
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (!exists[k] || (!steps_.empty() && !(steps[k].time > steps_.back().time))) {
      ++dropped;
      continue;
    }
    steps_.push_back(
        {steps[k].time, relative_to(steps[k].h5_file, xmf_path_), std::move(steps[k].content)});
  }
  write_index();
  return dropped;
}

std::string XdmfSeries::xml() const {
  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  s += "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  s += "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n";
  s += "  <Domain>\n";
  s += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfStep& st : steps_) {
    const H5Output& c = st.content;
    const std::string n = std::to_string(c.global_n);
    const std::string name = std::filesystem::path(st.h5_file).stem().string();
    s += "      <Grid Name=\"" + xml_escape(name) + "\" GridType=\"Uniform\">\n";
    s += "        <Time Value=\"" + format_double(st.time) + "\"/>\n";
    s += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
         "\" NodesPerElement=\"1\">\n";
    s += "          " + data_item(st.h5_file, c.topology, c.global_n, 1, ElemType::i64) + "\n";
    s += "        </Topology>\n";
    s += "        <Geometry GeometryType=\"XYZ\">\n";
    s += "          " + data_item(st.h5_file, c.geometry, c.global_n, 3, ElemType::f64) + "\n";
    s += "        </Geometry>\n";
    for (const DatasetInfo& a : c.attributes) {
      s += "        <Attribute Name=\"" + xml_escape(a.name) + "\" AttributeType=\"" +
           attribute_type(a.ncomp) + "\" Center=\"Node\">\n";
      s += "          " + data_item(st.h5_file, a.name, c.global_n, a.ncomp, a.type) + "\n";
      s += "        </Attribute>\n";
    }
    s += "      </Grid>\n";
  }
  s += "    </Grid>\n";
  s += "  </Domain>\n";
  s += "</Xdmf>\n";
  return s;
}

void XdmfSeries::write_index() const {
  write_text_file(xmf_path_, xml(), comm_);  // whole or not at all: through a .tmp and a rename
}

}  // namespace uwx
