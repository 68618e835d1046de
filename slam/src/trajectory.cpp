#include <polarscan/slam/trajectory.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <polarscan/io/format_error.h>

namespace polarscan {
namespace slam {

namespace {
void writeLines(const std::string& path, const Trajectory& trajectory, const char* header,
                void (*line)(char*, std::size_t, double, const Pose2&)) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write trajectory '" + path + "'");
  out << header << '\n';
  char buffer[256];
  for (std::size_t i = 0; i < trajectory.poses.size(); ++i) {
    line(buffer, sizeof buffer, trajectory.times[i], trajectory.poses[i]);
    out << buffer << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write trajectory '" + path + "'");
}
}  // namespace

void writeTrajectoryTsv(const std::string& path, const Trajectory& trajectory) {
  writeLines(path, trajectory, "# t x y theta  [s, m, m, rad]", [](char* b, std::size_t n, double t, const Pose2& p) {
    std::snprintf(b, n, "%.6f\t%.9f\t%.9f\t%.9f", t, p.x(), p.y(), p.z());
  });
}

void writeTrajectoryTum(const std::string& path, const Trajectory& trajectory) {
  writeLines(path, trajectory, "# timestamp tx ty tz qx qy qz qw", [](char* b, std::size_t n, double t, const Pose2& p) {
    std::snprintf(b, n, "%.6f %.9f %.9f 0 0 0 %.9f %.9f", t, p.x(), p.y(), std::sin(0.5 * p.z()), std::cos(0.5 * p.z()));
  });
}

Trajectory readTrajectoryTsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw io::FormatError(path, 0, "cannot open trajectory");
  Trajectory t;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    std::istringstream fields(text);
    double v[4];
    std::string extra;
        if (!(fields >> v[0] >> v[1] >> v[2] >> v[3]) || (fields >> extra))
      throw io::FormatError(path, line, "trajectory: expected 4 numbers (t x y theta), got '" + text + "'");
    for (double x : v)
      if (!std::isfinite(x)) throw io::FormatError(path, line, "trajectory: a value is not finite: '" + text + "'");
    if (!t.times.empty() && v[0] < t.times.back())
      throw io::FormatError(path, line, "trajectory: time " + std::to_string(v[0]) + " is before the previous line's");
    t.times.push_back(v[0]);
    t.poses.emplace_back(v[1], v[2], v[3]);
  }
  if (t.poses.empty()) throw io::FormatError(path, 0, "trajectory holds no pose");
  return t;
}

}  // namespace slam
}  // namespace polarscan
