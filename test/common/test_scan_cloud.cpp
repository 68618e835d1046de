#include <gtest/gtest.h>

#include <pcl/point_types.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/simulation/ray_caster.h>

using namespace polarscan;

namespace {

PolarScan roomScan(std::size_t beams = 181, double fov = M_PI) {
  simulation::Scene room;
  room.walls = {{{-3, -2}, {4, -2}}, {{4, -2}, {4, 3}}, {{4, 3}, {-3, 3}}, {{-3, 3}, {-3, -2}}};
  simulation::RangeSensor sensor;
  sensor.geometry = ScanGeometry::centered(beams, fov);
  return simulation::castScan(room, {0.3, 0.2, 0.1}, sensor);
}

}  // namespace

TEST(ScanCloud, RoundTripKeepsOneBeamPerPoint) {
  PolarScan scan = roomScan();
  scan.ranges[10] = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  fromPolarScan(scan, cloud);
  ASSERT_EQ(cloud.size(), 181u);
  EXPECT_FALSE(std::isfinite(cloud[10].x));
  const ScanGeometry g = inferScanGeometry(cloud);
  EXPECT_EQ(g.beam_count, 181u);
  EXPECT_NEAR(g.angle_min, -M_PI / 2, 1e-6);
  EXPECT_NEAR(g.angle_increment, M_PI / 180, 1e-8);
  const PolarScan back = toPolarScan(cloud, g);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (std::isfinite(scan.ranges[i]))
      EXPECT_NEAR(back.ranges[i], scan.ranges[i], 1e-5) << i;
    else
      EXPECT_FALSE(std::isfinite(back.ranges[i])) << i;
  }
}

TEST(ScanCloud, RecoversBeamsOfACloudThatDroppedInvalidBeams) {
  PolarScan scan = roomScan(1081, 270 * M_PI / 180);
  for (std::size_t i : {3u, 4u, 5u, 500u, 900u}) scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<pcl::PointXYZ> full, dropped;
  fromPolarScan(scan, full);
  for (const auto& p : full)
    if (std::isfinite(p.x)) dropped.push_back(p);
  const PolarScan back = toPolarScan(dropped, scan.geometry);
  EXPECT_EQ(back.validCount(), scan.validCount());
  EXPECT_FALSE(std::isfinite(back.ranges[500]));
  EXPECT_NEAR(back.ranges[501], scan.ranges[501], 1e-5);
  const ScanGeometry inferred = inferScanGeometry(dropped);
  EXPECT_NEAR(inferred.angle_increment, scan.geometry.angle_increment, 1e-7);
  EXPECT_EQ(inferred.beam_count, 1081u);  // first and last beams are valid here
}

TEST(ScanCloud, ReturnsAFewMillimetresFromTheSensorAreNoReturnsNotAModelError) {
  // Dust on the window, or a reading below range_min written as a tiny (here even negative) range: the
  // point lands 3 mm from the origin, on the opposite side (bearing about -156 deg for beam 114).
  PolarScan scan = roomScan();
  pcl::PointCloud<pcl::PointXYZ> full;
  fromPolarScan(scan, full);
  for (std::size_t i : {113u, 114u}) {
    const double b = scan.geometry.bearing(i);
    full[i].x = static_cast<float>(-0.003 * std::cos(b));
    full[i].y = static_cast<float>(-0.003 * std::sin(b));
  }
  for (const bool drop_invalid : {false, true}) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    for (const auto& p : full)
      if (!drop_invalid || std::isfinite(p.x)) cloud.push_back(p);
    const ScanGeometry g = inferScanGeometry(cloud);  // from float points: equal to ~1e-7 rad
    EXPECT_EQ(g.beam_count, scan.geometry.beam_count) << (drop_invalid ? "dropped" : "one point per beam");
    EXPECT_NEAR(g.angle_min, scan.geometry.angle_min, 1e-6);
    EXPECT_NEAR(g.angle_increment, scan.geometry.angle_increment, 1e-8);
    const PolarScan back = toPolarScan(cloud, scan.geometry);
    EXPECT_FALSE(std::isfinite(back.ranges[113]));
    EXPECT_FALSE(std::isfinite(back.ranges[114]));
    EXPECT_NEAR(back.ranges[115], scan.ranges[115], 1e-5);
    EXPECT_EQ(back.validCount(), scan.validCount() - 2);
  }
  // With the check off (min_range 0) the same cloud breaks the bearing order, as it used to.
  ScanCloudOptions no_check;
  no_check.min_range = 0.0;
  pcl::PointCloud<pcl::PointXYZ> dropped;
  for (const auto& p : full)
    if (std::isfinite(p.x)) dropped.push_back(p);
  EXPECT_THROW(inferScanGeometry(dropped, no_check), ScanModelError);
}

TEST(ScanGeometry, MoreBeamsThanTheBoundAreRejectedWithAMessage) {
  ScanGeometry g = ScanGeometry::centered(ScanGeometry::kMaxBeamCount, M_PI);
  EXPECT_TRUE(g.isValid());
  EXPECT_NO_THROW(g.validate());
  g = ScanGeometry::centered(ScanGeometry::kMaxBeamCount + 1, M_PI);
  EXPECT_FALSE(g.isValid());
  try {
    g.validate();
    FAIL() << "expected ScanModelError";
  } catch (const ScanModelError& e) {
    EXPECT_NE(std::string(e.what()).find("100001 beams is more than the 100000"), std::string::npos) << e.what();
  }
  // A cloud whose bearings imply a finer grid than the bound is rejected, not expanded to millions of beams.
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (double a : {0.0, 1e-6, 2e-6, 1.0}) cloud.push_back({float(3 * std::cos(a)), float(3 * std::sin(a)), 0.f});
  EXPECT_THROW(inferScanGeometry(cloud), ScanModelError);
}

TEST(ScanCloud, RejectsInconsistentClouds) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (double a : {0.0, 0.1, 0.05, 0.2}) cloud.push_back({float(std::cos(a)), float(std::sin(a)), 0.f});
  EXPECT_THROW(inferScanGeometry(cloud), ScanModelError);  // not monotonic
  cloud.clear();
  for (double a : {0.0, 0.1, 0.2, 0.37}) cloud.push_back({float(std::cos(a)), float(std::sin(a)), 0.f});
  EXPECT_THROW(inferScanGeometry(cloud), ScanModelError);  // 0.17 is not a multiple of 0.1
  cloud.clear();
  cloud.push_back({1.f, 0.f, 0.f});
  EXPECT_THROW(inferScanGeometry(cloud), ScanModelError);  // a single point
  pcl::PointCloud<pcl::PointXYZ> nan_only;
  nan_only.resize(10, pcl::PointXYZ(NAN, NAN, NAN));
  EXPECT_THROW(toPolarScan(nan_only), ScanModelError);
}
