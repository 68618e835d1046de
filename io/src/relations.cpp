#include <polarscan/io/relations.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace polarscan {
namespace io {

namespace {

/** \brief The relation on one line. \throws FormatError naming the line. */
Relation parseRelation(const std::string& text, const std::string& path, std::size_t line) {
  std::istringstream fields(text);
  std::vector<double> v;
  for (std::string f; fields >> f;) {
    char* end = nullptr;
    const double x = std::strtod(f.c_str(), &end);
    if (end != f.c_str() + f.size() || !std::isfinite(x))  // a NUL inside is not the end
      throw FormatError(path, line, "relation: field " + std::to_string(v.size() + 1) +
                                        " (of t1 t2 x y z roll pitch yaw): expected a number, got '" + f + "'");
    v.push_back(x);
  }
  if (v.size() != 8)
    throw FormatError(path, line, "relation: expected 8 numbers (t1 t2 x y z roll pitch yaw), got " +
                                      std::to_string(v.size()));
  Relation r;
  r.t1 = v[0];
  r.t2 = v[1];
  r.x = v[2];
  r.y = v[3];
  r.z = v[4];
  r.roll = v[5];
  r.pitch = v[6];
  r.yaw = v[7];
  r.line = line;
  return r;
}

}  // namespace

std::vector<Relation> readRelations(const std::string& path, std::vector<std::string>* skipped) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open file");
  std::vector<Relation> relations;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    const std::size_t start = text.find_first_not_of(" \t\r");
    if (start == std::string::npos || text[start] == '#') continue;
    try {
      relations.push_back(parseRelation(text, path, line));
    } catch (const FormatError& e) {
      if (!skipped) throw;
      skipped->push_back(e.what());
    }
  }
  if (relations.empty()) throw FormatError(path, 0, "no relation in file (expected lines 't1 t2 x y z roll pitch yaw')");
  return relations;
}

namespace {
template <typename It, typename Key>
long nearest(It begin, It end, double t, double tolerance, Key key) {
  const It hi = std::lower_bound(begin, end, t, [&](const auto& e, double v) { return key(e) < v; });
  long best = -1;
  double best_gap = tolerance;
  for (It it : {hi, hi == begin ? end : std::prev(hi)}) {
    if (it == end) continue;
    const double gap = std::abs(key(*it) - t);
    if (gap <= best_gap) {
      best_gap = gap;
      best = static_cast<long>(it - begin);
    }
  }
  return best;
}
}  // namespace

long findNearestTimestamp(const std::vector<double>& ascending, double t, double tolerance) {
  return nearest(ascending.begin(), ascending.end(), t, tolerance, [](double v) { return v; });
}

long findNearestRecord(const std::vector<CarmenRecord>& sorted, double t, double tolerance) {
  return nearest(sorted.begin(), sorted.end(), t, tolerance, [](const CarmenRecord& r) { return r.timestamp; });
}

}  // namespace io
}  // namespace polarscan
