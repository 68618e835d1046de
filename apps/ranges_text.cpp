#include "ranges_text.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace polarscan {
namespace apps {

RangesTextReader::RangesTextReader(const std::string& path) : path_(path), in_(path) {
  if (!in_) throw io::FormatError(path, 0, "cannot open ranges text file");
  std::vector<double> header;
  if (!nextDataLine(header)) throw io::FormatError(path, 0, "empty ranges text file: expected a header line "
                                                            "'angle_min angle_increment range_min range_max'");
  if (header.size() != 4)
    throw io::FormatError(path, line_, "header: expected 4 numbers 'angle_min angle_increment range_min range_max', got " +
                                           std::to_string(header.size()));
  header_.angle_min = header[0];
  header_.angle_increment = header[1];
  header_.range_min = static_cast<float>(header[2]);
  header_.range_max = static_cast<float>(header[3]);
  if (!std::isfinite(header[0])) throw io::FormatError(path, line_, "header: angle_min must be finite");
  if (!(header[1] > 0.0) || !std::isfinite(header[1]))
    throw io::FormatError(path, line_, "header: angle_increment must be a finite number > 0 [rad]");
  if (!(header[2] >= 0.0) || !(header[3] > header[2]))
    throw io::FormatError(path, line_, "header: expected 0 <= range_min < range_max [m]");
}

bool RangesTextReader::nextDataLine(std::vector<double>& values) {
  values.clear();
  for (std::string text; std::getline(in_, text);) {
    ++line_;
    std::istringstream fields(text);
    std::string field;
    if (!(fields >> field) || field[0] == '#') continue;
    do {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (end != field.c_str() + field.size())  // a NUL inside the field is not its end
        throw io::FormatError(path_, line_, "field " + std::to_string(values.size() + 1) + ": expected a number, got '" +
                                                field + "'");
      values.push_back(v);
    } while (fields >> field);
    return true;
  }
  return false;
}

bool RangesTextReader::next(io::LaserScan& scan) {
  std::vector<double> ranges;
  if (!nextDataLine(ranges)) return false;
  const std::size_t expected = scans_ == 0 ? ranges.size() : beams_;
  if (ranges.size() < 2 || ranges.size() != expected)
    throw io::FormatError(path_, line_, "scan " + std::to_string(scans_) + ": expected " +
                                            (scans_ == 0 ? std::string("at least 2") : std::to_string(expected)) +
                                            " ranges, got " + std::to_string(ranges.size()));
  scan = header_;
  scan.ranges.assign(ranges.begin(), ranges.end());
  if (scans_ == 0) {  // the header's grid with this many beams: within 360 deg, at most kMaxBeamCount beams
    try {
      scan.geometry().validate();
    } catch (const ScanModelError& e) {
      throw io::FormatError(path_, line_, "scan 0: " + std::to_string(ranges.size()) + " ranges on the header's grid: " +
                                              e.what());
    }
  }
  scan.timestamp = static_cast<double>(scans_);
  beams_ = ranges.size();
  ++scans_;
  return true;
}

}  // namespace apps
}  // namespace polarscan
