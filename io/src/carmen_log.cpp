#include <polarscan/io/carmen_log.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string_view>

#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>

namespace polarscan {
namespace io {

const char* toString(CarmenMessage type) {
  switch (type) {
    case CarmenMessage::kFlaser: return "FLASER";
    case CarmenMessage::kRobotLaser1: return "ROBOTLASER1";
    case CarmenMessage::kOdom: return "ODOM";
    case CarmenMessage::kLaserReading: return "LASER_READING";
  }
  return "?";
}

ScanGeometry flaserGeometry(std::size_t beams) {
  if (beams < 2) throw ScanModelError("FLASER scan needs at least 2 beams, got " + std::to_string(beams));
  ScanGeometry g;
  g.beam_count = beams;
  g.angle_min = -0.5 * M_PI;
  g.angle_increment = M_PI / static_cast<double>(beams % 2 == 0 ? beams : beams - 1);
  return g;
}

namespace {

/** \brief The whitespace-separated fields of one line, with what is needed to name a bad one. */
class Fields {
 public:
  /** \brief Splits `text` at the characters `std::istream >> std::string` splits at in the C locale; the
    * fields are views into `text`, which must outlive this. (Views, not an istringstream's copies: every
    * line is parsed twice, once by detectSaturation.) */
  Fields(const std::string& text, const std::string& file, std::size_t line) : file_(file), line_(line) {
    auto space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };  // \t \n \v \f \r
    const char* const end = text.data() + text.size();
    for (const char* p = text.data(); p != end;) {
      if (space(*p)) {
        ++p;
        continue;
      }
      const char* start = p;
      while (p != end && !space(*p)) ++p;
      fields_.emplace_back(start, static_cast<std::size_t>(p - start));
    }
  }
  std::size_t size() const { return fields_.size(); }
  std::string_view operator[](std::size_t i) const { return fields_[i]; }
  bool empty() const { return fields_.empty(); }

  [[noreturn]] void fail(const std::string& what) const {
    throw FormatError(file_, line_, std::string(fields_[0]) + ": " + what);
  }

  /** \brief A finite number: poses, timestamps, grid parameters. */
  double number(std::size_t i, const char* name) const {
    const double v = reading(i, name);
    if (!std::isfinite(v))
      fail("field " + std::to_string(i) + " (" + name + "): expected a finite number, got '" + std::string(fields_[i]) + "'");
    return v;
  }

  /** \brief A number that may be inf or nan: a range reading (no return). */
  double reading(std::size_t i, const char* name) const {
    const std::string_view s = fields_[i];
    double v = 0.0;
    // from_chars takes the decimal forms logs hold a few times faster than strtod, to the same double;
    // what it does not take whole (a leading '+', hex, out of range) goes to strtod as before, which
    // stops at the space or the terminating NUL after the field.
    const auto parsed = std::from_chars(s.data(), s.data() + s.size(), v);
    if (parsed.ec == std::errc() && parsed.ptr == s.data() + s.size()) return v;
    char* end = nullptr;
    v = std::strtod(s.data(), &end);
    if (s.empty() || end != s.data() + s.size())  // a NUL inside the field is not its end
      fail("field " + std::to_string(i) + " (" + name + "): expected a number, got '" + std::string(s) + "'");
    return v;
  }

  std::size_t count(std::size_t i, const char* name) const {
    const std::string_view s = fields_[i];
    char* end = nullptr;
    const long long v = std::strtoll(s.data(), &end, 10);
    if (s.empty() || end != s.data() + s.size() || v < 0)
      fail("field " + std::to_string(i) + " (" + name + "): expected a count >= 0, got '" + std::string(s) + "'");
    return static_cast<std::size_t>(v);
  }

  /** \brief Fails unless the line has `expected` fields; `layout` says what they are. */
  void requireSize(std::size_t expected, const std::string& layout) const {
    if (fields_.size() != expected)
      fail("expected " + std::to_string(expected) + " fields (" + layout + "), got " + std::to_string(fields_.size()));
  }

  Pose2D pose(std::size_t i, const char* name) const { return {number(i, name), number(i + 1, name), number(i + 2, name)}; }

 private:
  std::vector<std::string_view> fields_;
  const std::string& file_;
  std::size_t line_;
};

/** \brief Reads n ranges starting at field `first`, mapping no-return readings to NaN. */
void readRanges(const Fields& f, std::size_t first, std::size_t n, const CarmenLogOptions& options,
                float scanner_max, std::vector<float>& ranges) {
  ranges.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const float r = static_cast<float>(f.reading(first + k, "range"));
    bool no_return = !std::isfinite(r) || r <= 0.0f || r < options.min_range || r >= options.max_range || r >= scanner_max;
    for (float code : options.no_return_values) no_return = no_return || std::abs(r - code) <= 5e-4f;
    ranges[k] = no_return ? std::numeric_limits<float>::quiet_NaN() : r;
  }
}

/** \brief Fails unless the line holds n ranges after field `first` plus `trailing` fields. */
void requireRanges(const Fields& f, std::size_t first, std::size_t n, std::size_t trailing, const std::string& layout) {
  if (f.size() == first + n + trailing) return;
  const long got = static_cast<long>(f.size()) - static_cast<long>(first + trailing);
  f.fail("expected " + std::to_string(n) + " ranges followed by " + std::to_string(trailing) + " fields (" + layout +
         "), got " + (got >= 0 ? std::to_string(got) + " ranges" : "only " + std::to_string(f.size()) + " fields"));
}

/** \brief Reads `KEY n r1..rn` followed by `trailing` fields; \return the index of the first trailing field. */
std::size_t readCountedRanges(const Fields& f, std::size_t trailing, const std::string& layout,
                              const CarmenLogOptions& options, std::vector<float>& ranges) {
  if (f.size() < 2) f.fail("expected the number of readings");
  const std::size_t n = f.count(1, "num_readings");
  if (n < 2) f.fail("expected at least 2 readings, got " + std::to_string(n));
  requireRanges(f, 2, n, trailing, layout);
  readRanges(f, 2, n, options, std::numeric_limits<float>::infinity(), ranges);
  return 2 + n;
}

void setFlaserScan(CarmenRecord& r, const CarmenLogOptions& options) {
  const ScanGeometry g = flaserGeometry(r.scan.ranges.size());
  r.scan.angle_min = g.angle_min;
  r.scan.angle_increment = g.angle_increment;
  r.scan.range_min = options.min_range;
  r.scan.range_max = options.max_range;
  r.scan.timestamp = r.timestamp;
}

void parseFlaser(const Fields& f, CarmenRecord& r, const CarmenLogOptions& options) {
  const std::size_t t = readCountedRanges(
      f, 9, "x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp", options, r.scan.ranges);
  r.laser = f.pose(t, "laser pose");
  r.odom = f.pose(t + 3, "odometry pose");
  r.timestamp = f.number(t + 6, "ipc_timestamp");
  r.host = f[t + 7];
  r.logger_timestamp = f.number(t + 8, "logger_timestamp");
  setFlaserScan(r, options);
}

void parseLaserReading(const Fields& f, CarmenRecord& r, const CarmenLogOptions& options) {
  const std::size_t t = readCountedRanges(f, 4, "x y theta timestamp", options, r.scan.ranges);
  r.laser = r.odom = f.pose(t, "pose");
  r.timestamp = r.logger_timestamp = f.number(t + 3, "timestamp");
  r.host.clear();
  setFlaserScan(r, options);
}

void parseRobotLaser1(const Fields& f, CarmenRecord& r, const CarmenLogOptions& options) {
  if (f.size() < 9)
    f.fail("expected laser_type start_angle field_of_view angular_resolution maximum_range accuracy "
           "remission_mode num_readings, got only " + std::to_string(f.size()) + " fields");
  const double start = f.number(2, "start_angle");
  const double resolution = f.number(4, "angular_resolution");
  const float scanner_max = static_cast<float>(f.number(5, "maximum_range"));
  const std::size_t n = f.count(8, "num_readings");
  if (n < 2) f.fail("expected at least 2 readings, got " + std::to_string(n));
  if (f.size() < 10 + n)
    f.fail("expected " + std::to_string(n) + " ranges and num_remissions, got " + std::to_string(f.size()) + " fields");
  const std::size_t m = f.count(9 + n, "num_remissions");
  const std::size_t t = 10 + n + m;
  f.requireSize(t + 14, std::to_string(n) + " ranges, " + std::to_string(m) +
                            " remissions, laser pose, robot pose, tv rv forward_safety_dist side_safety_dist "
                            "turn_axis ipc_timestamp ipc_hostname logger_timestamp");
  readRanges(f, 9, n, options, scanner_max, r.scan.ranges);
  r.laser = f.pose(t, "laser pose");
  r.odom = f.pose(t + 3, "robot pose");
  r.timestamp = f.number(t + 11, "ipc_timestamp");
  r.host = f[t + 12];
  r.logger_timestamp = f.number(t + 13, "logger_timestamp");
  r.scan.angle_min = start;
  r.scan.angle_increment = resolution;
  r.scan.range_min = options.min_range;
  r.scan.range_max = std::min(options.max_range, scanner_max);
  r.scan.timestamp = r.timestamp;
}

void parseOdom(const Fields& f, CarmenRecord& r) {
  r.scan = LaserScan();
  if (f.size() == 5) {  // GMapping .gfs output: ODOM x y theta timestamp
    r.odom = r.laser = f.pose(1, "pose");
    r.timestamp = r.logger_timestamp = f.number(4, "timestamp");
    r.host.clear();
    return;
  }
  f.requireSize(10, "x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp");
  r.odom = r.laser = f.pose(1, "pose");
  for (std::size_t i = 4; i < 7; ++i) f.number(i, i == 4 ? "tv" : i == 5 ? "rv" : "accel");
  r.timestamp = f.number(7, "ipc_timestamp");
  r.host = f[8];
  r.logger_timestamp = f.number(9, "logger_timestamp");
}

}  // namespace

bool parseCarmenLine(const std::string& text, CarmenRecord& record, const CarmenLogOptions& options,
                     const std::string& file, std::size_t line) {
  const std::size_t start = text.find_first_not_of(" \t\r");
  if (start == std::string::npos || text[start] == '#') return false;
  const Fields f(text, file, line);
  if (f.empty()) return false;  // only whitespace the stream splits on but the test above keeps (\v, \f)
  const std::string_view key = f[0];
  if (key == "FLASER") {
    record.type = CarmenMessage::kFlaser;
    parseFlaser(f, record, options);
  } else if (key == "ROBOTLASER1") {
    record.type = CarmenMessage::kRobotLaser1;
    parseRobotLaser1(f, record, options);
  } else if (key == "ODOM") {
    record.type = CarmenMessage::kOdom;
    parseOdom(f, record);
  } else if (key == "LASER_READING") {
    record.type = CarmenMessage::kLaserReading;
    parseLaserReading(f, record, options);
  } else {
    return false;
  }
  record.line = line;
  return true;
}

namespace {

std::string formatFloat(float v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

}  // namespace

void writeFlaserLine(std::ostream& out, const CarmenRecord& record, float no_return) {
  const LaserScan& s = record.scan;
  if (s.geometry() != flaserGeometry(s.ranges.size()))
    throw ScanModelError("writeFlaserLine: a " + std::to_string(s.ranges.size()) +
                         "-beam FLASER scan must start at -90 deg with the FLASER convention's step");
  std::ostringstream line;
  line << "FLASER " << s.ranges.size();
  for (float r : s.ranges) line << ' ' << formatFloat(s.isReturn(r) ? r : no_return);
  line << std::fixed << std::setprecision(6);
  for (const Pose2D* p : {&record.laser, &record.odom}) line << ' ' << p->x << ' ' << p->y << ' ' << p->theta;
  line << ' ' << record.timestamp << ' ' << (record.host.empty() ? "polarscan" : record.host) << ' '
       << record.logger_timestamp << '\n';
  out << line.str();
}

namespace {

/** \brief The text of a log file, plain or gzip (recognised by its magic bytes). */
struct LogText {
  std::ifstream file;
  boost::iostreams::filtering_istream in;

  /** \throws FormatError when the file cannot be opened or is empty. */
  explicit LogText(const std::string& path) : file(path, std::ios::binary) {
    if (!file) throw FormatError(path, 0, "cannot open file");
    const int first = file.get();
    const int second = file.get();
    if (first == std::ifstream::traits_type::eof()) throw FormatError(path, 0, "file is empty");
    file.clear();
    file.seekg(0);
    if (first == 0x1f && second == 0x8b) in.push(boost::iostreams::gzip_decompressor());
    in.push(file);
  }
};

/** \brief Adds the value of a `PARAM robot_front_laser_max VALUE ...` line (the FLASER laser's maximum
  * range, as GMapping's and MRPT's CARMEN readers take it) to the histogram's stated maximum. */
void readStatedMaximum(const std::string& text, std::size_t line, SaturationHistogram& histogram) {
  const std::size_t start = text.find_first_not_of(" \t\r");
  if (start == std::string::npos || text.compare(start, 6, "PARAM ") != 0) return;
  std::istringstream in(text.substr(start));
  std::string key, name, value;
  if (!(in >> key >> name >> value) || name != "robot_front_laser_max") return;
  char* end = nullptr;
  const float v = std::strtof(value.c_str(), &end);
  if (end == value.c_str() + value.size()) histogram.addStatedMaximum(name, v, line);
}

}  // namespace

// Why a first pass over the whole file rather than detection over a prefix of it: a robot may drive for
// minutes among near walls before it first looks into open space, so the saturated readings need not be
// in any prefix, and the scans of the prefix would have to be held back until the value is known. The
// pass keeps nothing but the histogram (at most SaturationHistogram::kLimit / kBinWidth bins, 3.2 MB, for
// any length of log), so memory stays bounded; it costs a second parse of the file.
Saturation detectSaturation(const std::string& path, const SaturationDetection& detection) {
  LogText log(path);
  CarmenLogOptions raw;  // every reading as written: no code mapped, no cap, no detection
  raw.no_return_values.clear();
  raw.saturation.enabled = false;
  SaturationHistogram histogram;
  CarmenRecord record;
  std::string text;
  for (std::size_t line = 1; std::getline(log.in, text); ++line) {
    try {
      if (parseCarmenLine(text, record, raw, path, line)) {
        if (record.hasScan()) histogram.add(record.scan);
      } else {
        readStatedMaximum(text, line, histogram);
      }
    } catch (const FormatError&) {
      // a malformed line: the reader reports it with its place
    }
  }
  return histogram.find(detection);  // a read error ends the pass; the reader reports it
}

struct CarmenLogReader::Impl {
  Impl(const std::string& p, const CarmenLogOptions& o) : path(p), options(o), log(p) {}
  std::string path;
  CarmenLogOptions options;
  LogText log;
  Saturation saturation;
  std::size_t line = 0;
  std::string text;
  bool read_error = false;  ///< the stream broke: reported once, then the log ends
};

CarmenLogReader::CarmenLogReader(const std::string& path, const CarmenLogOptions& options)
    : impl_(new Impl(path, options)) {
  if (!options.saturation.enabled) return;
  impl_->saturation = detectSaturation(path, options.saturation);
  impl_->options.max_range = std::min(options.max_range, impl_->saturation.value);
}

CarmenLogReader::~CarmenLogReader() = default;
CarmenLogReader::CarmenLogReader(CarmenLogReader&&) noexcept = default;
CarmenLogReader& CarmenLogReader::operator=(CarmenLogReader&&) noexcept = default;

bool CarmenLogReader::next(CarmenRecord& record) {
  Impl& d = *impl_;
  if (d.read_error) return false;
  while (std::getline(d.log.in, d.text)) {
    ++d.line;
    if (parseCarmenLine(d.text, record, d.options, d.path, d.line)) return true;
  }
  // The gzip filter reports a truncated or corrupt stream by setting badbit, not by an exception.
  if (d.log.in.bad()) {
    d.read_error = true;
    throw FormatError(d.path, d.line + 1, "read error: truncated or corrupt gzip data");
  }
  return false;
}

const Saturation& CarmenLogReader::saturation() const { return impl_->saturation; }
const std::string& CarmenLogReader::path() const { return impl_->path; }
std::size_t CarmenLogReader::lineNumber() const { return impl_->line; }

}  // namespace io
}  // namespace polarscan
