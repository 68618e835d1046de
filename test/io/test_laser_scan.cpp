#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <pcl/point_types.h>

#include <polarscan/io/laser_scan.h>

#include "io_test_util.h"

using namespace polarscan;

namespace {

io::LaserScan hokuyoLikeScan() {
  io::LaserScan s;
  s.angle_min = -2.0;
  s.angle_increment = 0.01;
  s.range_min = 0.05f;
  s.range_max = 5.6f;
  for (int i = 0; i < 401; ++i) s.ranges.push_back(1.0f + 0.004f * static_cast<float>(i));
  return s;
}

}  // namespace

TEST(LaserScan, ProjectsLikeLaserGeometry) {
  const io::LaserScan s = hokuyoLikeScan();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  io::toPointCloud(s, cloud);
  ASSERT_EQ(cloud.size(), s.ranges.size());
  EXPECT_EQ(cloud.width, s.ranges.size());
  EXPECT_EQ(cloud.height, 1u);
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const double a = s.angle_min + static_cast<double>(i) * s.angle_increment;
    EXPECT_FLOAT_EQ(cloud[i].x, static_cast<float>(s.ranges[i] * std::cos(a))) << i;
    EXPECT_FLOAT_EQ(cloud[i].y, static_cast<float>(s.ranges[i] * std::sin(a))) << i;
    EXPECT_EQ(cloud[i].z, 0.0f);
  }
}

TEST(LaserScan, NoReturnsBecomePlaceholders) {
  io::LaserScan s = hokuyoLikeScan();
  const float inf = std::numeric_limits<float>::infinity();
  s.ranges[0] = inf;
  s.ranges[1] = std::numeric_limits<float>::quiet_NaN();
  s.ranges[2] = 5.6f;   // == range_max: laser_geometry keeps only r < range_max
  s.ranges[3] = 0.04f;  // below range_min
  s.ranges[4] = 0.05f;  // == range_min: a return
  pcl::PointCloud<pcl::PointXYZI> cloud;
  io::toPointCloud(s, cloud);
  ASSERT_EQ(cloud.size(), s.ranges.size());
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isnan(cloud[i].x) && std::isnan(cloud[i].y)) << i;
  EXPECT_TRUE(std::isfinite(cloud[4].x));
  EXPECT_FALSE(cloud.is_dense);
  const PolarScan polar = io::toPolarScan(s);
  EXPECT_EQ(polar.validCount(), s.ranges.size() - 4);
}

TEST(LaserScan, CloudRoundTripRecoversRangesAndDroppedBeams) {
  io::LaserScan s = hokuyoLikeScan();
  s.ranges[17] = std::numeric_limits<float>::infinity();
  pcl::PointCloud<pcl::PointXYZ> cloud, dropped;
  io::toPointCloud(s, cloud);
  for (const auto& p : cloud)
    if (std::isfinite(p.x)) dropped.push_back(p);
  for (const auto* c : {&cloud, &dropped}) {
    const io::LaserScan back = io::toLaserScan(*c, s.geometry(), s.range_min, s.range_max);
    ASSERT_EQ(back.ranges.size(), s.ranges.size());
    EXPECT_EQ(back.angle_min, s.angle_min);
    EXPECT_EQ(back.angle_increment, s.angle_increment);
    EXPECT_TRUE(std::isnan(back.ranges[17]));
    for (std::size_t i = 0; i < s.ranges.size(); ++i)
      if (i != 17) {
        EXPECT_NEAR(back.ranges[i], s.ranges[i], 2e-6) << i;
      }
  }
  const io::LaserScan inferred = io::toLaserScan(cloud);
  EXPECT_NEAR(inferred.angle_min, s.angle_min, 1e-6);
  EXPECT_NEAR(inferred.angle_increment, s.angle_increment, 1e-8);
}

TEST(LaserScan, PolarScanRoundTrip) {
  const PolarScan polar = polarscan_io_test::roomScan();
  const io::LaserScan s = io::toLaserScan(polar, 0.1f, 30.0f, 12.5);
  EXPECT_EQ(s.timestamp, 12.5);
  EXPECT_EQ(s.geometry(), polar.geometry);
  const PolarScan back = io::toPolarScan(s);
  for (std::size_t i = 0; i < polar.ranges.size(); ++i)
    if (std::isfinite(polar.ranges[i])) {
      EXPECT_EQ(back.ranges[i], polar.ranges[i]) << i;
    } else {
      EXPECT_TRUE(std::isnan(back.ranges[i])) << i;
    }
}

TEST(LaserScan, InvalidGridIsRejected) {
  io::LaserScan s = hokuyoLikeScan();
  s.angle_increment = 0.0;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_THROW(io::toPointCloud(s, cloud), ScanModelError);
  s = hokuyoLikeScan();
  s.ranges.resize(1);
  EXPECT_THROW(io::toPolarScan(s), ScanModelError);
}
