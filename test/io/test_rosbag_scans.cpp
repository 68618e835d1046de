#include <cmath>
#include <fstream>
#include <iterator>
#include <utility>

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

#include <polarscan/io/rosbag_scans.h>

#include "../shared_data.h"
#include "io_test_util.h"

using namespace polarscan;

namespace {
std::string demoBag() { return polarscan_io_test::sharedData("leg_tracker_people/demo_stationary_simple_environment.bag"); }

/** \brief `count` LaserScans of 181 beams on /scan, the i-th at range 1 + 0.01 i, written by rosbag. */
void writeScanBag(const std::string& path, rosbag::compression::CompressionType compression, int count) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.setCompression(compression);
  for (int i = 0; i < count; ++i) {
    sensor_msgs::LaserScan m;
    m.header.stamp = ros::Time(100 + i, 0);
    m.angle_min = static_cast<float>(-M_PI / 2);
    m.angle_max = static_cast<float>(M_PI / 2);
    m.angle_increment = static_cast<float>(M_PI / 180);
    m.range_min = 0.1f;
    m.range_max = 30.0f;
    m.ranges.assign(181, 1.0f + 0.01f * static_cast<float>(i));
    bag.write("/scan", m.header.stamp, m);
  }
  bag.close();
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(RosbagScans, StreamsTheLaserScansOfATopic) {
  const std::string bag = demoBag();
  if (bag.empty()) POLARSCAN_REQUIRE_SHARED_FILE("../shared/data/leg_tracker_people/demo_stationary_simple_environment.bag");
  EXPECT_EQ(io::laserScanTopics(bag), std::vector<std::string>{"/scan"});
  io::RosbagScanReader reader(bag, "/scan");
  EXPECT_EQ(reader.size(), 1265u);
  io::LaserScan scan;
  std::size_t count = 0, finite = 0, no_return = 0;
  double previous = -1.0;
  while (reader.next(scan)) {
    ++count;
    ASSERT_EQ(scan.ranges.size(), 512u);
    EXPECT_NEAR(scan.angle_increment * 180 / M_PI, 0.3516, 1e-3);
    EXPECT_NEAR((scan.ranges.size() - 1) * scan.angle_increment * 180 / M_PI, 179.65, 0.05);
    EXPECT_NEAR(scan.range_min, 0.02, 1e-6);
    EXPECT_NEAR(scan.range_max, 5.6, 1e-6);
    EXPECT_GE(scan.timestamp, previous);
    previous = scan.timestamp;
    for (float r : scan.ranges) (scan.isReturn(r) ? finite : no_return) += 1;
  }
  EXPECT_EQ(count, 1265u);
  EXPECT_GT(finite, 0u);
  EXPECT_GT(no_return, 0u);  // inf marks no return in this bag
  EXPECT_EQ(io::toPolarScan(scan).validCount(), [&] {
    std::size_t n = 0;
    for (float r : scan.ranges) n += scan.isReturn(r);
    return n;
  }());
}

TEST(RosbagScans, CompressedBagsAreReadAndACorruptChunkIsRefused) {
  for (const auto& [compression, name] : {std::pair{rosbag::compression::BZ2, "bz2"}, std::pair{rosbag::compression::LZ4, "lz4"}}) {
    SCOPED_TRACE(name);
    polarscan_io_test::TempFile file(".bag");
    writeScanBag(file.path(), compression, 20);
    {
      io::RosbagScanReader reader(file.path(), "/scan");
      io::LaserScan scan;
      int i = 0;
      for (; reader.next(scan); ++i) {
        ASSERT_EQ(scan.ranges.size(), 181u);
        EXPECT_FLOAT_EQ(scan.ranges[90], 1.0f + 0.01f * static_cast<float>(i));
      }
      EXPECT_EQ(i, 20);
    }
    // Bytes in the middle of the compressed data changed (a damaged file): the chunk does not decompress to
    // its size, or its records break; either way the reader says where, before rosbag reads them.
    std::string bytes = readBytes(file.path());
    const std::size_t chunk = bytes.find(std::string("compression=") + name);
    ASSERT_NE(chunk, std::string::npos);
    for (std::size_t k = 0; k < 16; ++k) bytes[chunk + 200 + k] = static_cast<char>(~bytes[chunk + 200 + k]);
    file.write(bytes);
    try {
      io::RosbagScanReader reader(file.path(), "/scan");
      io::LaserScan scan;
      while (reader.next(scan)) {
      }
      ADD_FAILURE() << "expected FormatError";
    } catch (const io::FormatError& e) {
      EXPECT_EQ(e.file(), file.path());
      EXPECT_NE(std::string(e.what()).find(name + std::string(" chunk")), std::string::npos) << e.what();
    }
  }
}

TEST(RosbagScans, MissingTopicListsTheLaserScanTopics) {
  const std::string bag = demoBag();
  if (bag.empty()) POLARSCAN_REQUIRE_SHARED_FILE("../shared/data/leg_tracker_people/demo_stationary_simple_environment.bag");
  try {
    io::RosbagScanReader reader(bag, "/front_scan");
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("topic '/front_scan'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("LaserScan topics: /scan"), std::string::npos) << e.what();
  }
}

TEST(RosbagScans, MissingOrInvalidFileIsAFormatError) {
  EXPECT_THROW(io::RosbagScanReader("/nonexistent.bag", "/scan"), io::FormatError);
  polarscan_io_test::TempFile junk(".bag");
  junk.write("not a bag\n");
  try {
    io::RosbagScanReader reader(junk.path(), "/scan");
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.file(), junk.path());
  }
}

TEST(RosbagScans, RecordSizesBeyondTheFileAreRejectedBeforeRosbagAllocatesThem) {
  // Fuzz finding: a record header length of "E   " (538976325 bytes) in a 1 KB file made rosbag_storage
  // allocate half a gigabyte on open (2 s under ASan, a timeout when the machine was loaded).
  polarscan_io_test::TempFile bad(".bag");
  bad.write("#ROSBAG V2.0\nE" + std::string(1010, ' '));
  try {
    io::RosbagScanReader reader(bad.path(), "/scan");
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.file(), bad.path());
    EXPECT_NE(std::string(e.what()).find("at byte 13, the record header states 538976325 bytes, only 1007 follow"),
              std::string::npos)
        << e.what();
  }

  const std::string bag = demoBag();
  if (bag.empty()) POLARSCAN_REQUIRE_SHARED_FILE("../shared/data/leg_tracker_people/demo_stationary_simple_environment.bag");
  std::ifstream in(bag, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Cut short (a download that stopped): the last record runs past the end.
  bad.write(bytes.substr(0, bytes.size() - 100));
  try {
    io::RosbagScanReader reader(bad.path(), "/scan");
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("(corrupt or truncated bag)"), std::string::npos) << e.what();
  }
  // The bag header's index position moved by one byte: no record starts there.
  const std::size_t field = bytes.find("index_pos=");
  ASSERT_NE(field, std::string::npos);
  std::string shifted = bytes;
  ++shifted[field + 10];
  bad.write(shifted);
  try {
    io::RosbagScanReader reader(bad.path(), "/scan");
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("is not the start of a record"), std::string::npos) << e.what();
  }
}

TEST(RosbagScans, FuzzFindingsInsideRosbagAreRefusedWithTheirPlace) {
  // Fuzz findings (their inputs are in the fuzz seed corpus), each a read outside its buffer inside
  // rosbag_storage: an index entry's offset past its chunk (SEGV in Bag::readHeaderFromBuffer), and a field
  // length in a connection record's data, which rosbag parses as a header unchecked (heap-buffer-overflow in
  // ros::Header::parse); and, read by next(), a LaserScan whose ranges count (10^9) ROS allocates before it
  // checks the bytes are there (4 GB cleared: a timeout); and index data of a connection the index does not
  // declare, whose entry of an invalid time rosbag logs through a null connection (SEGV).
  const std::string corpus = std::string(POLARSCAN_DATA_DIR) + "/../test/fuzz/corpus/rosbag_scans/";
  const std::pair<const char*, const char*> findings[] = {
      {"finding-index-entry-past-chunk", "of its chunk, where no message starts"},
      {"finding-connection-data-field-length", "at byte 7759, a header field of 395408 bytes in a block of 2269"},
      {"finding-laserscan-range-count", "a LaserScan stating more ranges than its message holds"},
      {"finding-index-data-of-undeclared-connection",
       "at byte 7486, index data of connection 0, which the bag's index does not declare"}};
  for (const auto& [name, expected] : findings) {
    const std::string finding = corpus + name;
    ASSERT_TRUE(std::ifstream(finding).good()) << finding;
    try {
      io::RosbagScanReader reader(finding, "/scan");
      io::LaserScan scan;
      while (reader.next(scan)) {
      }
      ADD_FAILURE() << name << ": expected FormatError";
    } catch (const io::FormatError& e) {
      EXPECT_EQ(e.file(), finding);
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}
