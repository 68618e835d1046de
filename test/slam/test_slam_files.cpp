// Trajectory files, trajectory metrics, the occupancy grid and its map files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>
#include <zlib.h>

#include <polarscan/io/format_error.h>
#include <polarscan/slam/map_files.h>
#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/trajectory.h>
#include <polarscan/slam/trajectory_metrics.h>

namespace polarscan {
namespace slam {
namespace {

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("polarscan_test_slam_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Trajectory sample() {
  Trajectory t;
  for (int i = 0; i < 5; ++i) {
    t.times.push_back(100.0 + 0.25 * i);
    t.poses.emplace_back(0.1 * i, -0.05 * i * i, 0.3 * i - 0.5);
  }
  return t;
}

TEST(TrajectoryFiles, TsvRoundTripAndTum) {
  const Trajectory t = sample();
  writeTrajectoryTsv(scratch("t.tsv"), t);
  const Trajectory back = readTrajectoryTsv(scratch("t.tsv"));
  ASSERT_EQ(back.poses.size(), t.poses.size());
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    EXPECT_NEAR(back.times[i], t.times[i], 1e-6);
    EXPECT_TRUE(back.poses[i].isApprox(t.poses[i], 1e-9));
  }
  writeTrajectoryTum(scratch("t.tum"), t);
  std::istringstream tum(slurp(scratch("t.tum")));
  std::string header;
  std::getline(tum, header);
  EXPECT_EQ(header[0], '#');
  double ts, x, y, z, qx, qy, qz, qw;
  tum >> ts >> x >> y >> z >> qx >> qy >> qz >> qw;
  EXPECT_NEAR(ts, 100.0, 1e-9);
  EXPECT_NEAR(2.0 * std::atan2(qz, qw), -0.5, 1e-9);
  EXPECT_EQ(qx, 0.0);
}

TEST(TrajectoryFiles, BadLinesNameFileAndLine) {
  const std::string path = scratch("bad.tsv");
  for (const std::string& body :
       {std::string("# t x y theta\n1 2 3\n"), std::string("1 0 nan 0\n"), std::string("# nothing\n"),
        std::string("1 0 0 0 0.5\n"), std::string("1 0 0 0 -1\n"), std::string("1 0 0 0 3\n2 0 0 0 3\n"),
        std::string("1 0 0 0 3\n2 0 0 0\n")}) {
    std::ofstream(path) << body;
    try {
      readTrajectoryTsv(path);
      ADD_FAILURE() << "no error for: " << body;
    } catch (const io::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  std::ofstream(path) << "1 0 0 0\n2 0 0 0 extra\n";
  EXPECT_THROW(readTrajectoryTsv(path), io::FormatError);
  try {
    readTrajectoryTsv(path);
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.line(), 2u);
  }
  EXPECT_THROW(readTrajectoryTsv(scratch("absent.tsv")), io::FormatError);
}

TEST(TrajectoryFiles, ScanIndexColumnAndTimesThatRepeatOrGoBack) {
  // A log's own times may repeat (6 significant digits) or go back: written as they are, read back, never
  // refused; the scan index keys each pose, and TUM, which needs increasing times, is timed by it.
  Trajectory t = sample();
  t.times = {7.0, 7.0, 6.5, 6.5, 8.0};
  t.scans = {0, 2, 3, 7, 8};
  writeTrajectoryTsv(scratch("repeat.tsv"), t);
  const Trajectory back = readTrajectoryTsv(scratch("repeat.tsv"));
  EXPECT_EQ(back.times, t.times);
  EXPECT_EQ(back.scans, t.scans);
  writeTrajectoryTum(scratch("repeat.tum"), t);
  std::istringstream tum(slurp(scratch("repeat.tum")));
  std::string header;
  std::getline(tum, header);
  EXPECT_NE(header.find("timestamp = the scan index"), std::string::npos) << header;
  for (std::size_t scan : t.scans) {
    double ts, rest[7];
    tum >> ts >> rest[0] >> rest[1] >> rest[2] >> rest[3] >> rest[4] >> rest[5] >> rest[6];
    EXPECT_EQ(ts, static_cast<double>(scan));
  }
  // A file of before the column (t x y theta), with a time that goes back: read, without scan indices.
  const std::string old = scratch("old.tsv");
  std::ofstream(old) << "# t x y theta\n1 0 0 0\n0.5 0 0 0\n";
  const Trajectory o = readTrajectoryTsv(old);
  EXPECT_EQ(o.times, (std::vector<double>{1.0, 0.5}));
  EXPECT_TRUE(o.scans.empty());
  EXPECT_EQ(o.scan(1), 1u) << "line order";
}

TEST(TrajectoryMetrics, ScansPairedByTimeElseScanIndexElseLineOrder) {
  Trajectory t = sample();  // times 100, 100.25, ... 101
  const std::vector<double> timed{100.0, 100.1, 100.5, 101.0};
  ScanPoses p = associateScans(t, timed);
  EXPECT_EQ(p.by, ScanAssociation::kTime);
  EXPECT_EQ(p.pose, (std::vector<long>{0, -1, 2, 4}));
  // A log stamped all alike: time pairs nothing, the scan index does.
  const std::vector<double> alike(9, 1.13486e9);
  t.scans = {0, 2, 3, 7, 8};
  p = associateScans(t, alike);
  EXPECT_EQ(p.by, ScanAssociation::kScanIndex);
  EXPECT_EQ(p.pose, (std::vector<long>{0, -1, 1, 2, -1, -1, -1, 3, 4}));
  EXPECT_NE(p.reason.find("8 of 9 scans repeat"), std::string::npos) << p.reason;
  EXPECT_THROW(associateScans(t, std::vector<double>(8, 1.0)), std::invalid_argument) << "index 8 beyond 8 scans";
  // Without the column: line order, when there is one pose per scan.
  t.scans.clear();
  p = associateScans(t, std::vector<double>(5, 1.0));
  EXPECT_EQ(p.by, ScanAssociation::kLineOrder);
  EXPECT_EQ(p.pose, (std::vector<long>{0, 1, 2, 3, 4}));
  EXPECT_THROW(associateScans(t, alike), std::invalid_argument);
  // The trajectory's own times going back rule time out too, and relations (keyed by time) cannot be paired.
  t.times[3] = 99.0;
  EXPECT_EQ(associateScans(t, {100.0, 100.25, 100.5, 100.75, 101.0}).by, ScanAssociation::kLineOrder);
  EXPECT_THROW(evaluateRelations(t, {}), std::invalid_argument);
}

TEST(TrajectoryMetrics, AteIgnoresARigidMotionAndRelationsMatchByTime) {
  const Trajectory t = sample();
  std::vector<Pose2> moved;
  for (const Pose2& p : t.poses) moved.push_back(compose(Pose2(3.0, -1.0, 1.2), p));
  const AbsoluteTrajectoryError ate = absoluteTrajectoryError(moved, t.poses);
  EXPECT_LT(ate.rmse, 1e-9);
  std::vector<Pose2> off = t.poses;
  off[2].x() += 0.1;
  EXPECT_GT(absoluteTrajectoryError(off, t.poses).rmse, 0.01);
  EXPECT_LT(relativePoseError(moved, t.poses).mean_translation, 1e-9);
  EXPECT_THROW(absoluteTrajectoryError(moved, {}), std::invalid_argument);

  io::Relation r;
  r.t1 = 100.25;
  r.t2 = 100.75;
  const Pose2 truth = between(t.poses[1], t.poses[3]);
  r.x = truth.x() + 0.03;
  r.y = truth.y() - 0.04;
  r.yaw = truth.z() + 0.01;
  io::Relation missing = r;
  missing.t2 = 101.6;
  const RelationEvaluation e = evaluateRelations(t, {missing, r});
  ASSERT_EQ(e.errors.size(), 1u);
  EXPECT_EQ(e.relation_index, std::vector<std::size_t>{1}) << "the error is the second relation's";
  EXPECT_EQ(e.missing, 1u);
  EXPECT_NEAR(e.statistics.mean_rotation, 0.01, 1e-9);
  EXPECT_NEAR(e.statistics.mean_translation, 0.05, 1e-9);  // |(0.03, -0.04)|
}

/** \brief One scan facing a wall 3 m ahead, beams +-30 deg. */
PolarScan wallScan() {
  PolarScan s;
  s.geometry = ScanGeometry::centered(61, 60.0 * M_PI / 180.0);
  for (std::size_t i = 0; i < 61; ++i) s.ranges.push_back(static_cast<float>(3.0 / std::cos(s.geometry.bearing(i))));
  s.ranges[30] = NAN;  // no return: not cast
  return s;
}

TEST(OccupancyGrid, RayCastingMarksTheWallAndTheFreeSpace) {
  OccupancyGrid grid;
  grid.build(std::vector<PolarScan>(4, wallScan()), std::vector<Pose2>(4, Pose2::Zero()));  // 4 misses: p < 0.196
  const Eigen::Vector2i wall = grid.cellOf(Eigen::Vector2d(3.0, 0.5));
  const Eigen::Vector2i free = grid.cellOf(Eigen::Vector2d(1.5, 0.5));
  const Eigen::Vector2i behind = grid.cellOf(Eigen::Vector2d(3.6, 0.5));
  EXPECT_GT(grid.probability(wall.x(), wall.y()), 0.65);
  EXPECT_LT(grid.probability(free.x(), free.y()), 0.196);
  EXPECT_FALSE(grid.observed(behind.x(), behind.y()));
  const std::vector<std::uint8_t> image = grid.image();
  const auto pixel = [&](const Eigen::Vector2i& c) { return image[(grid.height() - 1 - c.y()) * grid.width() + c.x()]; };
  EXPECT_EQ(pixel(wall), 0);
  EXPECT_EQ(pixel(free), 254);
  EXPECT_EQ(pixel(behind), 205);
  EXPECT_THROW(grid.build({wallScan()}, {}), std::invalid_argument);
  OccupancyGridConfig bad;
  bad.miss_log_odds = 0.1;
  EXPECT_THROW(OccupancyGrid{bad}, std::invalid_argument);
}

TEST(MapFiles, PgmYamlAndAPngThatDecodesToTheSamePixels) {
  OccupancyGrid grid;
  grid.build({wallScan()}, {Pose2(1.0, 2.0, 0.3)});
  const std::vector<std::uint8_t> image = grid.image();
  writeMapPgm(scratch("map.pgm"), grid);
  const std::string pgm = slurp(scratch("map.pgm"));
  const std::string header = "P5\n" + std::to_string(grid.width()) + " " + std::to_string(grid.height()) + "\n255\n";
  ASSERT_EQ(pgm.substr(0, header.size()), header);
  EXPECT_EQ(pgm.substr(header.size()), std::string(image.begin(), image.end()));

  writeMapYaml(scratch("map.yaml"), "map.pgm", grid);
  const std::string yaml = slurp(scratch("map.yaml"));
  EXPECT_NE(yaml.find("image: map.pgm"), std::string::npos);
  EXPECT_NE(yaml.find("resolution: 0.050000"), std::string::npos);
  char origin[96];
  std::snprintf(origin, sizeof origin, "origin: [%.6f, %.6f, 0.0]", grid.origin().x(), grid.origin().y());
  EXPECT_NE(yaml.find(origin), std::string::npos);

  writeMapPng(scratch("map.png"), grid);
  const std::string png = slurp(scratch("map.png"));
  ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // Walk the chunks, check each CRC, inflate IDAT and compare with the image (filter byte 0 per row).
  std::size_t at = 8;
  std::string idat;
  const auto u32 = [&](std::size_t i) {
    return (std::uint32_t(std::uint8_t(png[i])) << 24) | (std::uint32_t(std::uint8_t(png[i + 1])) << 16) |
           (std::uint32_t(std::uint8_t(png[i + 2])) << 8) | std::uint32_t(std::uint8_t(png[i + 3]));
  };
  while (at + 12 <= png.size()) {
    const std::uint32_t length = u32(at);
    const std::string type = png.substr(at + 4, 4);
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(png.data() + at + 4), length + 4);
    EXPECT_EQ(crc, u32(at + 8 + length)) << type;
    if (type == "IHDR") {
      EXPECT_EQ(u32(at + 8), static_cast<std::uint32_t>(grid.width()));
      EXPECT_EQ(u32(at + 12), static_cast<std::uint32_t>(grid.height()));
    }
    if (type == "IDAT") idat += png.substr(at + 8, length);
    at += 12 + length;
  }
  EXPECT_EQ(at, png.size());
  std::vector<std::uint8_t> raw((grid.width() + 1) * grid.height());
  uLongf size = raw.size();
  ASSERT_EQ(uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()), Z_OK);
  ASSERT_EQ(size, raw.size());
  for (int y = 0; y < grid.height(); ++y) {
    EXPECT_EQ(raw[y * (grid.width() + 1)], 0);
    ASSERT_TRUE(std::equal(image.begin() + y * grid.width(), image.begin() + (y + 1) * grid.width(),
                           raw.begin() + y * (grid.width() + 1) + 1));
  }
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
