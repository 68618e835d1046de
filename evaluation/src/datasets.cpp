#include <polarscan/evaluation/datasets.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <polarscan/io/laser_scan.h>
#include <polarscan/io/scan_pcd.h>
#include <polarscan/simulation/ray_caster.h>
#include <polarscan/simulation/truth_table.h>
#if POLARSCAN_EVALUATION_HAS_ROSBAG
#include <polarscan/io/rosbag_scans.h>
#endif

namespace polarscan {
namespace evaluation {

namespace {

simulation::Pose2 toPose2(const io::Pose2D& p) { return {p.x, p.y, p.theta}; }

Eigen::Vector3d between(const io::Pose2D& from, const io::Pose2D& to) {
  const simulation::Pose2 r = simulation::relativePose(toPose2(from), toPose2(to));
  return {r.x, r.y, r.theta};
}

std::string formatStamp(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", t);
  return buffer;
}

bool samePose(const io::Pose2D& a, const io::Pose2D& b) {
  constexpr double kTolerance = 1e-6;
  return std::abs(a.x - b.x) < kTolerance && std::abs(a.y - b.y) < kTolerance &&
         std::abs(a.theta - b.theta) < kTolerance;
}

bool full(const std::vector<EvalPair>& pairs, std::size_t limit) { return limit > 0 && pairs.size() >= limit; }

/** \brief Runs `read`; when it throws, records the error as a skipped `item` and returns false, or without
  * `skipped` rethrows it (the bad-input policy of docs/reliability.md). */
template <typename Read>
bool readOrSkip(std::vector<SkippedInput>* skipped, const std::string& item, Read&& read) {
  try {
    read();
    return true;
  } catch (const std::exception& e) {
    if (!skipped) throw;
    skipped->push_back({item, e.what()});
    return false;
  }
}

std::vector<SkippedInput>* skippedOf(LoadStats* stats) { return stats ? &stats->skipped : nullptr; }

}  // namespace

ScanCloud::Ptr scanCloud(const io::LaserScan& scan) {
  auto cloud = std::make_shared<ScanCloud>();
  io::toPointCloud(scan, *cloud);
  return cloud;
}

std::vector<EvalPair> loadPairDirectory(const std::string& dir, std::size_t limit, LoadStats* stats) {
  if (stats) *stats = LoadStats();
  std::vector<EvalPair> pairs;
  for (const auto& row : simulation::readTruthTable(dir + "/truth.tsv")) {
    if (full(pairs, limit)) break;
    if (stats) ++stats->candidates;
    EvalPair pair;
    pair.id = row.id;
    pair.family = row.family;
    pair.truth = {row.dx, row.dy, row.dtheta};
    auto reference = std::make_shared<ScanCloud>();
    auto current = std::make_shared<ScanCloud>();
    const bool read = readOrSkip(skippedOf(stats), row.id, [&] {
      io::loadScanPCD(dir + "/" + row.id + "_ref.pcd", *reference);
      io::loadScanPCD(dir + "/" + row.id + "_cur.pcd", *current);
    });
    if (!read) continue;
    pair.reference = reference;
    pair.current = current;
    pairs.push_back(std::move(pair));
  }
  if (stats) stats->kept = pairs.size();
  return pairs;
}

std::vector<EvalPair> relationPairs(const std::vector<io::CarmenRecord>& scans,
                                    const std::vector<io::Relation>& relations, double max_gap, std::size_t limit,
                                    LoadStats* stats) {
  if (!(max_gap > 0.0)) throw std::invalid_argument("max_gap must be > 0 s, got " + std::to_string(max_gap));
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  std::vector<SkippedInput> skipped = std::move(s.skipped);  // what the caller's reading skipped stays
  s = LoadStats();
  s.skipped = std::move(skipped);
  std::vector<EvalPair> pairs;
  std::vector<ScanCloud::ConstPtr> clouds(scans.size());
  auto cloudOf = [&](long i) {
    if (!clouds[i]) clouds[i] = scanCloud(scans[i].scan);
    return clouds[i];
  };
  for (const auto& relation : relations) {
    if (full(pairs, limit)) break;
    ++s.candidates;
    if (std::abs(relation.t2 - relation.t1) > max_gap) {
      ++s.too_far_apart;
      continue;
    }
    const long i1 = io::findNearestRecord(scans, relation.t1);
    const long i2 = io::findNearestRecord(scans, relation.t2);
    if (i1 < 0 || i2 < 0) {
      ++s.scan_not_found;
      continue;
    }
    EvalPair pair;
    pair.id = formatStamp(relation.t1) + "-" + formatStamp(relation.t2);
    const bool read = readOrSkip(skippedOf(stats), "pair " + pair.id, [&] {
      pair.reference = cloudOf(i1);
      pair.current = cloudOf(i2);
    });
    if (!read) continue;
    pair.guess = between(scans[i1].odom, scans[i2].odom);
    pair.truth = {relation.x, relation.y, relation.yaw};
    pairs.push_back(std::move(pair));
  }
  s.kept = pairs.size();
  return pairs;
}

std::vector<EvalPair> loadRelationPairs(const std::string& log, const std::string& relations, double max_gap,
                                        std::size_t limit, LoadStats* stats) {
  if (stats) *stats = LoadStats();
  std::vector<SkippedInput>* skipped = skippedOf(stats);
  std::vector<std::string> bad_relations;
  const std::vector<io::Relation> read_relations = io::readRelations(relations, stats ? &bad_relations : nullptr);
  for (const std::string& reason : bad_relations) stats->skipped.push_back({"relation", reason});
  // The log streams past: only scans a relation may use are kept, so memory grows with the relations, not
  // with the log (a log of 10^6 scans, docs/reliability.md).
  std::vector<double> wanted;
  for (const io::Relation& r : read_relations) wanted.insert(wanted.end(), {r.t1, r.t2});
  std::sort(wanted.begin(), wanted.end());
  std::vector<io::CarmenRecord> scans;
  io::CarmenLogReader reader(log);
  io::CarmenRecord record;
  for (bool more = true; more;) {
    readOrSkip(skipped, "scan", [&] {
      more = reader.next(record);
      if (more && record.hasScan() && io::findNearestTimestamp(wanted, record.timestamp) >= 0)
        scans.push_back(record);
    });
  }
  std::stable_sort(scans.begin(), scans.end(),
                   [](const io::CarmenRecord& a, const io::CarmenRecord& b) { return a.timestamp < b.timestamp; });
  std::vector<EvalPair> pairs = relationPairs(scans, read_relations, max_gap, limit, stats);
  if (stats) stats->saturation = reader.saturation();
  return pairs;
}

std::vector<EvalPair> keyframePairs(const std::vector<io::Keyframe>& keyframes, std::size_t limit, LoadStats* stats) {
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  std::vector<SkippedInput> skipped = std::move(s.skipped);  // what the caller's reading skipped stays
  s = LoadStats();
  s.skipped = std::move(skipped);
  std::vector<EvalPair> pairs;
  ScanCloud::ConstPtr reference;
  for (std::size_t k = 1; k < keyframes.size() && !full(pairs, limit); ++k) {
    ++s.candidates;
    const io::Keyframe& a = keyframes[k - 1];
    const io::Keyframe& b = keyframes[k];
    EvalPair pair;
    pair.id = std::to_string(k);
    pair.reference = reference ? reference : scanCloud(a.scan.scan);
    pair.current = scanCloud(b.scan.scan);
    reference = pair.current;
    pair.truth = between(a.corrected, b.corrected);
    // The last ODOM before b is GMapping's echo of a's corrected pose when no odometry arrived in between.
    if (b.has_odometry && !samePose(b.odometry, a.corrected))
      pair.guess = {b.odometry_delta.x, b.odometry_delta.y, b.odometry_delta.theta};
    else
      ++s.without_odometry;
    pairs.push_back(std::move(pair));
  }
  s.kept = pairs.size();
  return pairs;
}

std::vector<EvalPair> loadKeyframePairs(const std::string& log, std::size_t limit, LoadStats* stats) {
  if (stats) *stats = LoadStats();
  std::vector<io::Keyframe> keyframes;
  io::KeyframeReader reader(log);
  io::Keyframe keyframe;
  for (bool more = true; more && (limit == 0 || keyframes.size() <= limit);) {
    readOrSkip(skippedOf(stats), "scan", [&] {
      more = reader.next(keyframe);
      if (more) keyframes.push_back(keyframe);
    });
  }
  std::vector<EvalPair> pairs = keyframePairs(keyframes, limit, stats);
  if (stats) stats->saturation = reader.saturation();
  return pairs;
}

std::vector<EvalPair> loadStationaryBagPairs(const std::string& bag, const std::string& topic, std::size_t limit,
                                             LoadStats* stats) {
#if POLARSCAN_EVALUATION_HAS_ROSBAG
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  s = LoadStats();
  io::RosbagScanReader reader(bag, topic);
  io::LaserScan scan;
  std::vector<EvalPair> pairs;
  ScanCloud::ConstPtr first;
  bool more = true;
  for (std::size_t index = 0; more && !full(pairs, limit); ++index) {
    ScanCloud::ConstPtr cloud;
    readOrSkip(skippedOf(stats), "scan " + std::to_string(index), [&] {
      more = reader.next(scan);
      if (more) cloud = scanCloud(scan);
    });
    if (!cloud) continue;
    if (!first) {
      first = cloud;
      continue;
    }
    ++s.candidates;
    EvalPair pair;
    pair.id = std::to_string(index);
    pair.reference = first;
    pair.current = cloud;
    pairs.push_back(std::move(pair));
  }
  s.kept = pairs.size();
  return pairs;
#else
  (void)limit;
  (void)stats;
  throw std::runtime_error("cannot read " + bag + " (topic " + topic +
                           "): polarscan was built without ROS bag support (POLARSCAN_WITH_ROSBAG=OFF)");
#endif
}

}  // namespace evaluation
}  // namespace polarscan
