#include <polarscan/io/scan_pcd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>
#include <sstream>

#include <pcl/point_types.h>

namespace polarscan {
namespace io {
namespace detail {

namespace {
const char kTag[] = "# polarscan";

ScanGeometry parseGeometryLine(const std::string& path, std::size_t line, const std::string& text) {
  const std::string expected = "expected '# polarscan angle_min=<rad> angle_increment=<rad> beams=<N>', got '" + text + "'";
  std::istringstream in(text.substr(sizeof(kTag) - 1));
  ScanGeometry g;
  bool has_min = false, has_inc = false, has_beams = false;
  std::string token;
  while (in >> token) {
    const std::size_t eq = token.find('=');
    if (eq == std::string::npos) throw FormatError(path, line, expected);
    const std::string key = token.substr(0, eq);
    const std::string value = token.substr(eq + 1);
    char* end = nullptr;
    if (key == "angle_min") {
      g.angle_min = std::strtod(value.c_str(), &end);
      has_min = true;
    } else if (key == "angle_increment") {
      g.angle_increment = std::strtod(value.c_str(), &end);
      has_inc = true;
    } else if (key == "beams") {
      const long long n = std::strtoll(value.c_str(), &end, 10);
      g.beam_count = n < 0 ? 0 : static_cast<std::size_t>(n);
      has_beams = true;
    } else {
      continue;  // later versions may add keys
    }
    if (value.empty() || end != value.c_str() + value.size()) throw FormatError(path, line, key + " is not a number in " + expected);
  }
  if (!has_min || !has_inc || !has_beams) throw FormatError(path, line, expected);
  try {
    g.validate();
  } catch (const ScanModelError& e) {
    throw FormatError(path, line, e.what());
  }
  return g;
}
std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/** \brief PCL's ASCII reader takes "abc" for a number and a line cut short (a truncated file) without
  * complaint: check every value of the body and, given `per_point` > 0, the number of values per line. */
void requireNumericBody(std::istream& in, const std::string& path, std::size_t first_line,
                        const std::vector<std::string>& fields, std::size_t per_point) {
  std::string text;
  for (std::size_t line = first_line; std::getline(in, text); ++line) {
    const std::vector<std::string> values = words(text);
    if (per_point > 0 && !values.empty() && values.size() != per_point)
      throw FormatError(path, line, "not a readable PCD file: expected " + std::to_string(per_point) +
                                        " values per point, got " + std::to_string(values.size()) + " (truncated?)");
    for (std::size_t k = 0; k < values.size(); ++k) {
      char* end = nullptr;
      std::strtod(values[k].c_str(), &end);
      if (end != values[k].c_str() + values[k].size())  // a NUL inside the value is not its end
        throw FormatError(path, line, "value " + std::to_string(k + 1) +
                                          (fields.size() == values.size() ? " (" + fields[k] + ")" : std::string()) +
                                          ": expected a number, got '" + values[k] + "'");
    }
  }
}

/** \brief PCL's header loop does not stop at DATA: it reads on, skipping blank and comment lines, and takes
  * every later line that starts with a header keyword (as a prefix, after trimming) as header too, until
  * the first line that does not. A body that repeats header lines after DATA (a fuzz finding: a second
  * `COUNT [1 1 2` set PCL's field offsets from a failed read, and its reader then read far out of its
  * buffer) is therefore refused here. `in` is just after the DATA line and is left there. */
void requireNoHeaderAfterData(std::istream& in, const std::string& path, std::size_t first_line) {
  static const char* const kPclKeywords[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE",   "TYPE", "COUNT",
                                             "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  const std::streampos body = in.tellg();
  std::string text;
  for (std::size_t line = first_line; std::getline(in, text); ++line) {
    if (text.empty()) continue;       // as PCL: skipped; a line of only whitespace ends its header
    std::istringstream tokens(text);  // PCL's line type: the first word, whitespace as std::isspace says
    std::string first;
    if (!(tokens >> first)) break;
    if (first[0] == '#') continue;
    for (const char* keyword : kPclKeywords)
      if (first.rfind(keyword, 0) == 0)
        throw FormatError(path, line, "not a readable PCD file: a header line ('" + first + "') after DATA, "
                                      "which PCL's reader would take as header (corrupt file?)");
    break;
  }
  in.clear();
  in.seekg(body);
}

/** \brief Bytes of one point: the sum of SIZE x COUNT over the fields. */
double pointSize(const std::vector<std::string>& sizes, const std::vector<std::string>& counts) {
  double bytes = 0.0;
  for (std::size_t k = 0; k < sizes.size(); ++k)
    bytes += std::strtod(sizes[k].c_str(), nullptr) *
             (counts.size() == sizes.size() ? std::strtod(counts[k].c_str(), nullptr) : 1.0);
  return bytes;
}

/** \brief Bytes from the stream's position to the end of the file (the position is kept). */
double bytesLeft(std::istream& in) {
  const std::streampos body = in.tellg();
  in.seekg(0, std::ios::end);
  const double left = static_cast<double>(in.tellg() - body);
  in.seekg(body);
  return left;
}

/** \brief PCL's reader trusts the header's sizes (fuzz findings: it allocated and cleared the 250 MB a
  * corrupt binary_compressed block stated, and read a binary body past the end of a short file). The
  * body must hold POINTS points of the header's size; a compressed block must state exactly that size
  * uncompressed and fit in the file. `in` is at the first byte after the header. */
void requireBodySize(std::istream& in, const std::string& path, std::size_t line, bool compressed, double points,
                     double point_size) {
  const double needed = points * point_size;
  const double left = bytesLeft(in);
  if (!compressed) {
    if (left < needed)
      throw FormatError(path, line, "not a readable PCD file (truncated?): the header needs " + std::to_string(needed) +
                                        " bytes of points, the file holds " + std::to_string(left));
    return;
  }
  std::uint32_t block[2] = {0, 0};  // compressed, uncompressed size [bytes], little endian as PCL writes them
  if (!in.read(reinterpret_cast<char*>(block), sizeof block))
    throw FormatError(path, line, "binary_compressed: the file ends before the sizes of its compressed block");
  if (static_cast<double>(block[1]) != needed)
    throw FormatError(path, line, "binary_compressed: the block says " + std::to_string(block[1]) +
                                      " bytes uncompressed, the header " + std::to_string(needed) +
                                      " (POINTS x point size): corrupt file");
  if (static_cast<double>(block[0]) > left - sizeof block)
    throw FormatError(path, line, "binary_compressed: the block says " + std::to_string(block[0]) +
                                      " compressed bytes, the file holds " + std::to_string(left - sizeof block) +
                                      " (truncated?)");
}

}  // namespace

std::optional<ScanGeometry> readScanPCDGeometry(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open file");
  if (in.peek() == std::ifstream::traits_type::eof()) throw FormatError(path, 0, "file is empty");
  // PCL 1.13's reader crashes on some files without a header, so the header is checked here first.
  static const std::set<std::string> keywords{"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE",  "COUNT",
                                              "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  std::set<std::string> seen;
  std::optional<ScanGeometry> geometry;
  std::vector<std::string> fields, sizes, types, counts, data;
  std::size_t type_line = 0;
  double points = 0.0;
  std::string text;
  std::size_t line = 1;
  for (; std::getline(in, text); ++line) {
    if (text.empty()) continue;  // PCL skips empty lines...
    // ...but ends its header at a line of only whitespace (a fuzz finding: a " " line before WIDTH left PCL
    // a cloud of no points, whose conversion bound a reference to its first point, UBSan).
    if (text.find_first_not_of(" \t\r\v\f") == std::string::npos)
      throw FormatError(path, line, "not a readable PCD file: a header line of only whitespace, where PCL's reader "
                                    "ends the header");
    if (text.back() == '\r') text.pop_back();
    if (text.rfind(kTag, 0) == 0) geometry = parseGeometryLine(path, line, text);
    const std::size_t start = text.find_first_not_of(" \t");
    if (text[start] == '#') continue;
    const std::string key = text.substr(start, text.find_first_of(" \t", start) - start);
    if (!keywords.count(key))
      throw FormatError(path, line, "not a PCD file: expected a header keyword (VERSION FIELDS SIZE TYPE COUNT WIDTH "
                                    "HEIGHT VIEWPOINT POINTS DATA), got '" + text.substr(0, 60) + "'");
    seen.insert(key);
    if (key == "FIELDS" || key == "COLUMNS") fields = words(text.substr(start + key.size()));
    if (key == "COUNT") {
      counts = words(text.substr(start + key.size()));
      // A field of COUNT 0 made PCL's conversion read past the end of its buffer (a fuzz finding).
      for (const std::string& c : counts)
        if (std::strtol(c.c_str(), nullptr, 10) < 1)
          throw FormatError(path, line, "COUNT " + c + ": every field needs a count >= 1");
    }
    if (key == "TYPE") {
      types = words(text.substr(start + key.size()));
      type_line = line;
    }
    if (key == "SIZE") {
      sizes = words(text.substr(start + key.size()));
      // A SIZE of -4 made PCL's conversion read past the end of its buffer too (a fuzz finding).
      for (const std::string& z : sizes)
        if (z != "1" && z != "2" && z != "4" && z != "8")
          throw FormatError(path, line, "SIZE " + z + ": every field is 1, 2, 4 or 8 bytes");
    }
    if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      // PCL's reader allocates what the header says before reading: a scan has at most kMaxBeamCount points.
      const std::vector<std::string> value = words(text.substr(start + key.size()));
      const unsigned long long n = value.empty() ? 0 : std::strtoull(value[0].c_str(), nullptr, 10);
      if (n > ScanGeometry::kMaxBeamCount)
        throw FormatError(path, line, key + " " + value[0] + " is more than the " +
                                          std::to_string(ScanGeometry::kMaxBeamCount) + " beams a scan may have");
      // PCL converts a cloud of no points by binding a reference to its first point (a fuzz finding, UBSan);
      // a scan has a point per beam anyway.
      if (key == "POINTS" && n == 0) throw FormatError(path, line, "POINTS 0: a scan has a point on every beam");
      if (key == "POINTS") points = static_cast<double>(n);
    }
    if (key == "DATA") {  // end of the header
      data = words(text.substr(start + key.size()));
      // PCL reads the word after DATA with vector::at, and lets its out_of_range through (a fuzz finding).
      if (data.empty()) throw FormatError(path, line, "DATA without its format (ascii, binary or binary_compressed)");
      requireNoHeaderAfterData(in, path, line + 1);
      break;
    }
  }
  for (const char* required : {"FIELDS", "SIZE", "TYPE", "WIDTH", "POINTS", "DATA"})
    if (!seen.count(required))
      throw FormatError(path, 0, std::string("not a PCD file: its header has no ") + required + " line");
  // More FIELDS than SIZE or TYPE entries made PCL's reader dereference null (a fuzz finding).
  if (sizes.size() != fields.size() || types.size() != fields.size() || (!counts.empty() && counts.size() != fields.size()))
    throw FormatError(path, 0, "not a PCD file: FIELDS has " + std::to_string(fields.size()) + " names, SIZE " +
                                   std::to_string(sizes.size()) + ", TYPE " + std::to_string(types.size()) +
                                   ", COUNT " + std::to_string(counts.size()) + " entries (they must match)");
  // A TYPE PCL has no type for (a fuzz finding: TYPE T left x unmapped, and PCL's conversion then bound a
  // reference to the first point of an empty cloud, UBSan): I or U of 1, 2 or 4 bytes, F of 4 or 8.
  for (std::size_t k = 0; k < types.size(); ++k) {
    const std::string t = types[k].size() == 1 ? std::string(1, static_cast<char>(std::toupper(
                                                                     static_cast<unsigned char>(types[k][0]))))
                                               : types[k];
    const bool valid = (t == "I" || t == "U") ? sizes[k] != "8" : t == "F" && (sizes[k] == "4" || sizes[k] == "8");
    if (!valid)
      throw FormatError(path, type_line, "TYPE " + types[k] + " of SIZE " + sizes[k] + " (field " + fields[k] +
                                             "): expected I or U of 1, 2 or 4 bytes, or F of 4 or 8");
  }
  // As PCL's reader decides: binary_compressed or binary by the prefix of the word after DATA, else ascii
  // (a fuzzed "binary_compressed<garbage>" went past this check as not compressed, and PCL allocated).
  const std::string format = data.empty() ? std::string() : data[0];
  const bool compressed = format.rfind("binary_compressed", 0) == 0;
  if (!compressed && format.rfind("binary", 0) != 0) {
    std::size_t per_point = counts.empty() ? fields.size() : 0;  // values per point: the sum of COUNT
    for (const std::string& c : counts) per_point += std::strtoul(c.c_str(), nullptr, 10);
    requireNumericBody(in, path, line + 1, fields, per_point);
  } else {
    requireBodySize(in, path, line + 1, compressed, points, pointSize(sizes, counts));
  }
  return geometry;
}

void finishScanPCD(const std::string& temporary, const std::string& path, const ScanGeometry& geometry) {
  std::string content;
  {
    std::ifstream in(temporary, std::ios::binary);
    if (!in) {
      std::remove(temporary.c_str());
      throw FormatError(path, 0, "cannot reopen the PCD file just written");
    }
    content.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  char line[160];
  std::snprintf(line, sizeof(line), "%s angle_min=%.17g angle_increment=%.17g beams=%zu\n", kTag, geometry.angle_min,
                geometry.angle_increment, geometry.beam_count);
  const std::size_t first_eol = content.find('\n');
  content.insert(first_eol == std::string::npos ? 0 : first_eol + 1, line);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::remove(temporary.c_str());
      throw FormatError(path, 0, "cannot write PCD file");
    }
  }
  commitTemporaryFile(temporary, path);
}

}  // namespace detail

#define POLARSCAN_INSTANTIATE_SCAN_PCD(T)                                                                \
  template void saveScanPCD<T>(const std::string&, const pcl::PointCloud<T>&, const ScanGeometry&, bool); \
  template ScanGeometry loadScanPCD<T>(const std::string&, pcl::PointCloud<T>&);
POLARSCAN_INSTANTIATE_SCAN_PCD(pcl::PointXYZ)
POLARSCAN_INSTANTIATE_SCAN_PCD(pcl::PointXYZI)
POLARSCAN_INSTANTIATE_SCAN_PCD(pcl::PointXYZRGB)

}  // namespace io
}  // namespace polarscan
