#include "header_check.h"

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {
namespace {

std::uintmax_t fileSize(std::ifstream& in) {
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  in.seekg(here);
  return size < 0 ? 0 : static_cast<std::uintmax_t>(size);
}

/** Bytes of one PLY scalar type; 0 if unknown. */
int plyTypeSize(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

std::string tooMany(const std::string& what, double claimed, double room) {
  std::ostringstream s;
  s.precision(15);
  s << "its header claims " << claimed << " " << what << " but the file has room for at most "
    << room << " (truncated or corrupt)";
  return s.str();
}

} // namespace

std::string plyHeaderProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::uintmax_t size = fileSize(in);
  std::string line, format;
  struct Element {
    std::string name;
    double count = 0;
    double min_bytes = 0; ///< binary: smallest possible size of one element; ascii: values
  };
  std::vector<Element> elements;
  bool ended = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      Element e;
      if (!(words >> e.name >> e.count) || e.count < 0)
        return "its header has a malformed element line";
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty())
        return "its header has a property before any element";
      std::string type;
      words >> type;
      if (type == "list" && elements.back().name == "vertex")
        return "its header gives the vertex element a list property (VTK's reader cannot)";
      if (type == "list") {
        std::string count_type;
        words >> count_type;
        type = count_type; // an empty list still stores its count
      }
      elements.back().min_bytes += format == "ascii" ? 1 : plyTypeSize(type);
    } else if (keyword == "end_header") {
      ended = true;
      break;
    } else if (keyword != "ply" && keyword != "comment" && keyword != "obj_info" &&
               !keyword.empty()) {
      // A misspelt keyword shifts the following properties onto the wrong element, which
      // crashes VTK's reader.
      return "its header has an unknown line '" + line.substr(0, 40) + "'";
    }
  }
  if (!ended)
    return ""; // not a PLY header at all: the reader says what it is
  const double room = static_cast<double>(size) - static_cast<double>(in.tellg());
  double needed = 0;
  for (const auto& e : elements) {
    // ASCII: every value takes at least one character and one separator.
    const double per = format == "ascii" ? 2 * e.min_bytes : e.min_bytes;
    if (per > 0 && e.count * per > room)
      return tooMany(e.name + "s", e.count, room / per);
    needed += e.count * per;
  }
  if (needed > room)
    return tooMany("bytes of elements", needed, room);
  return "";
}

std::string pcdHeaderProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::uintmax_t size = fileSize(in);
  std::string line, data;
  std::vector<double> sizes, counts;
  std::vector<std::string> fields, types;
  double points = -1, width = 0, height = 1;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    double v = 0;
    std::string word;
    if (keyword == "FIELDS")
      while (words >> word)
        fields.push_back(word);
    else if (keyword == "TYPE")
      while (words >> word)
        types.push_back(word);
    else if (keyword == "SIZE")
      while (words >> v)
        sizes.push_back(v);
    else if (keyword == "COUNT")
      while (words >> v)
        counts.push_back(v);
    else if (keyword == "WIDTH")
      words >> width;
    else if (keyword == "HEIGHT")
      words >> height;
    else if (keyword == "POINTS")
      words >> points;
    else if (keyword == "DATA") {
      words >> data;
      break;
    }
  }
  if (data.empty())
    return ""; // the reader reports a header without DATA
  // Field layout: PCL's reader trusts these and indexes with them.
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size()))
    return "its header lists " + std::to_string(fields.size()) + " fields but " +
           std::to_string(sizes.size()) + " sizes and " + std::to_string(types.size()) + " types";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const double sz = sizes[i], c = i < counts.size() ? counts[i] : 1;
    if (!(sz == 1 || sz == 2 || sz == 4 || sz == 8) ||
        (types[i] != "F" && types[i] != "I" && types[i] != "U"))
      return "its header gives field '" + fields[i] + "' an impossible size or type";
    if (!(c >= 1 && c <= 1e6) || c != static_cast<double>(static_cast<long long>(c)))
      return "its header gives field '" + fields[i] + "' an impossible count";
  }
  if (points < -0.5 && points != -1) // -1: no POINTS line
    return "its header has a negative point count";
  if (width < 0 || height < 0 || (points != -1 && points != width * height))
    return "its header's POINTS is not WIDTH x HEIGHT";
  const double n = width * height;
  double point_bytes = 0, values = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const double c = i < counts.size() ? counts[i] : 1;
    point_bytes += sizes[i] * c;
    values += c;
  }
  const double room = static_cast<double>(size) - static_cast<double>(in.tellg());
  if (data == "binary" && n * point_bytes > room)
    return tooMany("points", n, point_bytes > 0 ? room / point_bytes : 0);
  if (data == "ascii" && n * 2 * values > room)
    return tooMany("points", n, values > 0 ? room / (2 * values) : 0);
  if (data == "binary_compressed") {
    std::uint32_t compressed = 0, uncompressed = 0;
    in.read(reinterpret_cast<char*>(&compressed), 4);
    in.read(reinterpret_cast<char*>(&uncompressed), 4);
    if (!in || compressed > room - 8)
      return "its compressed data is truncated";
    if (static_cast<double>(uncompressed) != n * point_bytes)
      return "its compressed data does not hold the points its header claims";
    // LZF's best case is a back-reference of 264 bytes in 3: no stream expands more than 88x
    // (plus a literal run), so a larger claim is a lie that PCL would allocate before finding.
    if (static_cast<double>(uncompressed) > 88.0 * compressed + 64.0)
      return "its compressed data (" + std::to_string(compressed) +
             " bytes) cannot expand to the " + std::to_string(uncompressed) +
             " bytes its header claims";
  }
  return "";
}

std::string stlHeaderProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::uintmax_t size = fileSize(in);
  char head[80] = {};
  in.read(head, 80);
  if (!in || std::string(head, 5) == "solid")
    return ""; // too short for binary, or ASCII: the reader decides
  std::uint32_t triangles = 0;
  in.read(reinterpret_cast<char*>(&triangles), 4);
  if (!in)
    return "";
  const double room = static_cast<double>(size) - 84.0;
  if (50.0 * triangles > room)
    return tooMany("triangles", triangles, room / 50.0);
  return "";
}

} // namespace detail
} // namespace ibs
} // namespace pcl
