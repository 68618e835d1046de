#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/io/scan_pcd.h>

#include "io_test_util.h"

using namespace polarscan;
using polarscan_io_test::roomScan;
using polarscan_io_test::TempFile;

namespace {

/** \brief Point-by-point bit equality of x, y, z (NaN placeholders must stay NaN at the same beam). */
template <typename PointT>
void expectSamePoints(const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::isnan(a[i].x), std::isnan(b[i].x)) << "beam " << i;
    if (!std::isnan(a[i].x)) {
      EXPECT_EQ(a[i].x, b[i].x) << "beam " << i;
      EXPECT_EQ(a[i].y, b[i].y) << "beam " << i;
      EXPECT_EQ(a[i].z, b[i].z) << "beam " << i;
    }
  }
}

/** \brief The cloud a ROS-style tool would write: invalid beams dropped. */
pcl::PointCloud<pcl::PointXYZ> withoutPlaceholders(const pcl::PointCloud<pcl::PointXYZ>& full) {
  pcl::PointCloud<pcl::PointXYZ> dropped;
  for (const auto& p : full)
    if (std::isfinite(p.x)) dropped.push_back(p);
  return dropped;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <typename PointT>
void roundTrip(bool binary) {
  const PolarScan scan = roomScan(361, M_PI);
  ASSERT_LT(scan.validCount(), scan.ranges.size());  // the scan has no-return beams
  pcl::PointCloud<PointT> cloud, back;
  fromPolarScan(scan, cloud);
  TempFile file(".pcd");
  io::saveScanPCD(file.path(), cloud, scan.geometry, binary);
  const ScanGeometry g = io::loadScanPCD(file.path(), back);
  EXPECT_EQ(g.beam_count, scan.geometry.beam_count);
  EXPECT_EQ(g.angle_min, scan.geometry.angle_min);              // bit-identical, not just close
  EXPECT_EQ(g.angle_increment, scan.geometry.angle_increment);
  expectSamePoints(cloud, back);
  EXPECT_EQ(back.width, 361u);
  EXPECT_EQ(back.height, 1u);
  EXPECT_FALSE(back.is_dense);
}

}  // namespace

TEST(ScanPCD, AsciiRoundTripKeepsPlaceholdersAndGeometry) { roundTrip<pcl::PointXYZ>(false); }
TEST(ScanPCD, BinaryRoundTripKeepsPlaceholdersAndGeometry) { roundTrip<pcl::PointXYZ>(true); }
TEST(ScanPCD, RoundTripOfIntensityCloud) {
  roundTrip<pcl::PointXYZI>(false);
  roundTrip<pcl::PointXYZI>(true);
}

TEST(ScanPCD, IntensityTravelsWithThePoint) {
  const PolarScan scan = roomScan();
  pcl::PointCloud<pcl::PointXYZI> cloud, back;
  fromPolarScan(scan, cloud);
  for (std::size_t i = 0; i < cloud.size(); ++i) cloud[i].intensity = static_cast<float>(i) * 0.5f;
  TempFile file(".pcd");
  io::saveScanPCD(file.path(), cloud, scan.geometry, true);
  io::loadScanPCD(file.path(), back);
  ASSERT_EQ(back.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (std::isfinite(cloud[i].x)) {
      EXPECT_EQ(back[i].intensity, cloud[i].intensity) << i;
    }
}

TEST(ScanPCD, GeometryLineIsACommentPclReadsPast) {
  for (bool binary : {false, true}) {
    const PolarScan scan = roomScan();
    pcl::PointCloud<pcl::PointXYZ> cloud, plain;
    fromPolarScan(scan, cloud);
    TempFile file(".pcd");
    io::saveScanPCD(file.path(), cloud, scan.geometry, binary);
    const std::string text = readAll(file.path());
    const std::size_t second_line = text.find('\n') + 1;
    EXPECT_EQ(text.compare(second_line, 22, "# polarscan angle_min="), 0) << text.substr(0, 200);
    // PCL's own reader ignores the line and keeps every placeholder (the binary writer does not drop NaN).
    ASSERT_EQ(pcl::io::loadPCDFile(file.path(), plain), 0);
    expectSamePoints(cloud, plain);
  }
}

TEST(ScanPCD, DroppedBeamCloudIsSavedOnItsBeams) {
  const PolarScan scan = roomScan();
  pcl::PointCloud<pcl::PointXYZ> full, back;
  fromPolarScan(scan, full);
  const pcl::PointCloud<pcl::PointXYZ> dropped = withoutPlaceholders(full);
  ASSERT_LT(dropped.size(), full.size());
  TempFile file(".pcd");
  io::saveScanPCD(file.path(), dropped, scan.geometry);
  EXPECT_EQ(io::loadScanPCD(file.path(), back), scan.geometry);
  expectSamePoints(full, back);
}

TEST(ScanPCD, PcdWithoutGeometryLineGetsItInferred) {
  const PolarScan scan = roomScan();
  pcl::PointCloud<pcl::PointXYZ> full, back;
  fromPolarScan(scan, full);
  const pcl::PointCloud<pcl::PointXYZ> dropped = withoutPlaceholders(full);
  TempFile per_beam(".pcd"), dense(".pcd");
  ASSERT_EQ(pcl::io::savePCDFileASCII(per_beam.path(), full), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(dense.path(), dropped), 0);

  ScanGeometry g = io::loadScanPCD(per_beam.path(), back);
  EXPECT_EQ(g.beam_count, scan.geometry.beam_count);
  EXPECT_NEAR(g.angle_min, scan.geometry.angle_min, 1e-6);
  EXPECT_NEAR(g.angle_increment, scan.geometry.angle_increment, 1e-8);
  EXPECT_EQ(back.size(), full.size());

  // A dense cloud is expanded onto the inferred grid, which spans its first to last valid point.
  g = io::loadScanPCD(dense.path(), back);
  EXPECT_EQ(back.size(), g.beam_count);
  EXPECT_NEAR(g.angle_increment, scan.geometry.angle_increment, 1e-7);
  const long first = scan.geometry.beamIndex(g.angle_min);
  ASSERT_GE(first, 0);
  for (std::size_t i = 0; i < back.size(); ++i)
    EXPECT_EQ(std::isnan(back[i].x), std::isnan(full[first + i].x)) << i;
}

TEST(ScanPCD, NanOnlyAndSinglePointScansNeedTheGeometryLine) {
  const ScanGeometry geometry = ScanGeometry::centered(181, M_PI);
  PolarScan scan{geometry, std::vector<float>(181, std::numeric_limits<float>::quiet_NaN())};
  for (int valid : {0, 1}) {
    if (valid) scan.ranges[90] = 2.5f;
    pcl::PointCloud<pcl::PointXYZ> cloud, back;
    fromPolarScan(scan, cloud);
    TempFile ours(".pcd"), theirs(".pcd");
    io::saveScanPCD(ours.path(), cloud, geometry);
    EXPECT_EQ(io::loadScanPCD(ours.path(), back), geometry);
    expectSamePoints(cloud, back);
    // Without the line there is nothing to infer a grid from: a clear error naming the file.
    ASSERT_EQ(pcl::io::savePCDFileASCII(theirs.path(), cloud), 0);
    try {
      io::loadScanPCD(theirs.path(), back);
      ADD_FAILURE() << "expected FormatError for " << valid << " valid point(s)";
    } catch (const io::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(theirs.path()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("valid points"), std::string::npos) << e.what();
    }
  }
}

TEST(ScanPCD, BadFilesGiveErrorsNamingFileAndProblem) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const auto expectError = [&](const std::string& path, const std::string& needle) {
    try {
      io::loadScanPCD(path, cloud);
      ADD_FAILURE() << "no error for " << path;
    } catch (const io::FormatError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("/nonexistent/scan.pcd", "cannot open");
  TempFile empty(".pcd"), garbage(".pcd"), bad_line(".pcd"), too_many(".pcd");
  empty.write("");
  expectError(empty.path(), "empty");
  garbage.write("this is not a point cloud\n");
  expectError(garbage.path(), garbage.path() + ":1: not a PCD file: expected a header keyword");

  const PolarScan scan = roomScan();
  pcl::PointCloud<pcl::PointXYZ> good;
  fromPolarScan(scan, good);
  io::saveScanPCD(bad_line.path(), good, scan.geometry);
  std::string text = readAll(bad_line.path());
  const std::size_t at = text.find("angle_increment=");
  bad_line.write(text.substr(0, at) + "angle_increment=x" + text.substr(text.find(' ', at)));
  expectError(bad_line.path(), bad_line.path() + ":2: angle_increment is not a number");

  io::saveScanPCD(too_many.path(), good, scan.geometry);
  text = readAll(too_many.path());
  const std::size_t beams = text.find("beams=");
  TempFile truncated(".pcd"), non_numeric(".pcd"), truncated_binary(".pcd");
  truncated.write(text.substr(0, text.size() / 2));
  expectError(truncated.path(), "not a readable PCD file");
  const std::size_t body = text.find("DATA ascii\n") + 11;
  const std::size_t third_point = text.find('\n', text.find('\n', body) + 1) + 1;
  non_numeric.write(text.substr(0, third_point) + "1.5 abc 0" + text.substr(text.find('\n', third_point)));
  expectError(non_numeric.path(), ":15: value 2 (y): expected a number, got 'abc'");
  io::saveScanPCD(truncated_binary.path(), good, scan.geometry, true);
  const std::string bytes = readAll(truncated_binary.path());
  truncated_binary.write(bytes.substr(0, bytes.size() - 100));
  // Checked before PCL reads it: PCL's reader read a short binary body past the file's end (a fuzz finding).
  expectError(truncated_binary.path(), "not a readable PCD file (truncated?): the header needs");
  too_many.write(text.substr(0, beams) + "beams=100" + text.substr(text.find('\n', beams)));
  expectError(too_many.path(), "181 points for 100 beams");
}

TEST(ScanPCD, CompressedBlockSizesMustMatchTheHeader) {
  // Fuzz finding: PCL allocates and clears the uncompressed size the block states (250 MB from 4 bytes).
  const PolarScan scan = roomScan();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  fromPolarScan(scan, cloud);
  TempFile good(".pcd"), corrupt(".pcd"), cut(".pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(good.path(), cloud), 0);
  pcl::PointCloud<pcl::PointXYZ> back;
  EXPECT_EQ(io::loadScanPCD(good.path(), back).beam_count, scan.geometry.beam_count);
  std::string bytes = readAll(good.path());
  const std::size_t block = bytes.find("DATA binary_compressed\n") + 23;
  std::string patched = bytes;
  const std::uint32_t huge = 0x0f0000c0u;
  patched.replace(block + 4, 4, reinterpret_cast<const char*>(&huge), 4);
  corrupt.write(patched);
  try {
    io::loadScanPCD(corrupt.path(), back);
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.file(), corrupt.path());
    EXPECT_NE(std::string(e.what()).find("251658432 bytes uncompressed"), std::string::npos) << e.what();
  }
  // PCL reads "binary_compressed<anything>" as compressed: so does the check (a second fuzz finding).
  std::string suffixed = patched;
  suffixed.insert(block - 1, "\xfe\xff");
  corrupt.write(suffixed);
  try {
    io::loadScanPCD(corrupt.path(), back);
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("251658432 bytes uncompressed"), std::string::npos) << e.what();
  }
  cut.write(bytes.substr(0, bytes.size() - 40));
  try {
    io::loadScanPCD(cut.path(), back);
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(ScanPCD, HeadersPclWouldMisreadAreRejectedBeforePclReadsPastItsBuffer) {
  // Fuzz findings of the scan_pcd harness, each a header PCL's reader takes as it is and then reads, or
  // converts, outside its buffer. Each must be a FormatError naming the line (0: the whole header) and
  // what is wrong, before PCL sees the file.
  struct Case {
    const char* header;  ///< the lines between VERSION and WIDTH
    std::size_t line;
    const char* expected;
  };
  const Case cases[] = {
      // COUNT 0 for z made pcl::fromPCLPointCloud2 read past the end of the data (ASan).
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 0\n", 6, "COUNT 0"},
      // A SIZE of -4, the next finding.
      {"FIELDS x y z\nSIZE 4 4 -4\nTYPE F F F\nCOUNT 1 1 1\n", 4, "SIZE -4"},
      // A TYPE PCL has no type for: its conversion bound a reference to a point of an empty cloud (UBSan).
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE T F F\nCOUNT 1 1 1\n", 5, "TYPE T of SIZE 4 (field x)"},
      // A line of only whitespace: PCL's reader ends its header there, a cloud of no points (UBSan).
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n \n", 6, "a header line of only whitespace"},
      // No points: PCL's conversion bound a reference to the first point of the empty cloud (UBSan).
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nPOINTS 0\n", 7, "POINTS 0: a scan has a point on every beam"},
      // DATA without its format: PCL's reader threw std::out_of_range from vector::at.
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nPOINTS 2\nDATA\n", 9, "DATA without its format"},
      // More FIELDS than SIZE and TYPE entries: PCL dereferenced null.
      {"FIELDS x y q y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n", 0, "FIELDS has 5 names, SIZE 3"}};
  TempFile bad(".pcd");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Case& c : cases) {
    bad.write(std::string("# .PCD v0.7\nVERSION 0.7\n") + c.header + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 0 0\n0 1 0\n");
    try {
      io::loadScanPCD(bad.path(), cloud);
      ADD_FAILURE() << c.expected << ": expected FormatError";
    } catch (const io::FormatError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(ScanPCD, HeaderLinesAfterDataAreRejectedButABodyStartingWithANewlineIsRead) {
  // Fuzz finding: PCL's header loop reads on after DATA and takes a later keyword line as header; a second
  // "COUNT [1 1 2" there set its field offsets from a failed read, and its reader then crashed (SEGV).
  const std::string header = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                             "WIDTH 16\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 16\nDATA binary\n";
  std::string body(16 * 12, '\0');
  // The first point's x, 0x3f80000a (1.0000012 m), begins with the byte '\n': PCL's loop sees an empty
  // line there and reads on, but the body is still where the DATA line ends. That file is a valid scan.
  const std::uint32_t first_x = 0x3f80000au;
  std::memcpy(&body[0], &first_x, 4);
  for (std::size_t i = 1; i < 16; ++i) {
    const float xy[2] = {std::cos(0.2f * static_cast<float>(i)), std::sin(0.2f * static_cast<float>(i))};
    std::memcpy(&body[12 * i], xy, sizeof xy);
  }
  TempFile good(".pcd"), bad(".pcd");
  good.write(header + body);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  io::loadScanPCD(good.path(), cloud);
  ASSERT_EQ(cloud.size(), 16u);
  EXPECT_FLOAT_EQ(cloud[0].x, 1.0000012f);

  bad.write(header + "\n# a comment PCL skips\nCOUNT [1 1 2\n" + body);
  try {
    io::loadScanPCD(bad.path(), cloud);
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.file(), bad.path());
    EXPECT_EQ(e.line(), 14u);
    EXPECT_NE(std::string(e.what()).find("a header line ('COUNT') after DATA"), std::string::npos) << e.what();
  }
}

TEST(ScanPCD, DustReturnInADroppedBeamCloudIsANoReturnOnItsBeam) {
  // Fuzz finding: a point 5 mm from the sensor, in a cloud with fewer points than beams, was counted as a
  // return when the points were put back on their beams, but not by the scan model (closer than min_range):
  // every later point went one beam too far, and the last past the end (ASan heap-buffer-overflow).
  TempFile file(".pcd");
  file.write("# .PCD v0.7\n# polarscan angle_min=0 angle_increment=0.5 beams=4\nVERSION 0.7\nFIELDS x y z\n"
             "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n"
             "DATA ascii\n0.005 0 0\n0.87758 0.47943 0\n0.54030 0.84147 0\n");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_EQ(io::loadScanPCD(file.path(), cloud).beam_count, 4u);
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_TRUE(std::isnan(cloud[0].x));  // the dust: no return
  EXPECT_FLOAT_EQ(cloud[1].x, 0.87758f);
  EXPECT_FLOAT_EQ(cloud[2].x, 0.54030f);
  EXPECT_TRUE(std::isnan(cloud[3].x));
}

TEST(ScanPCD, HugeScansAreRejectedBeforePclAllocatesThem) {
  // A header claiming two billion points would make PCL's reader allocate 24 GB before reading a byte.
  TempFile huge(".pcd");
  huge.write("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2000000000\n"
             "HEIGHT 1\nPOINTS 2000000000\nDATA binary\n");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  try {
    io::loadScanPCD(huge.path(), cloud);
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.line(), 7u);
    EXPECT_NE(std::string(e.what()).find("WIDTH 2000000000 is more than the 100000 beams"), std::string::npos)
        << e.what();
  }
  // The largest allowed scan reads back.
  ScanGeometry g = ScanGeometry::centered(ScanGeometry::kMaxBeamCount, 2.0 * M_PI - 1e-3);
  PolarScan scan;
  scan.geometry = g;
  scan.ranges.assign(g.beam_count, 5.0f);
  fromPolarScan(scan, cloud);
  io::saveScanPCD(huge.path(), cloud, g, true);
  pcl::PointCloud<pcl::PointXYZ> back;
  EXPECT_EQ(io::loadScanPCD(huge.path(), back).beam_count, ScanGeometry::kMaxBeamCount);
  EXPECT_EQ(back.size(), ScanGeometry::kMaxBeamCount);
}

TEST(ScanPCD, SaveRejectsInvalidGeometryAndOffGridPoints) {
  const PolarScan scan = roomScan();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  fromPolarScan(scan, cloud);
  TempFile file(".pcd");
  ScanGeometry bad = scan.geometry;
  bad.angle_increment = 0.0;
  EXPECT_THROW(io::saveScanPCD(file.path(), cloud, bad), ScanModelError);
  pcl::PointCloud<pcl::PointXYZ> off_grid;
  off_grid.push_back({1.0f, 0.0f, 0.0f});
  off_grid.push_back({static_cast<float>(std::cos(0.3 * M_PI / 180)), static_cast<float>(std::sin(0.3 * M_PI / 180)), 0});
  EXPECT_THROW(io::saveScanPCD(file.path(), off_grid, scan.geometry), ScanModelError);
  EXPECT_THROW(io::saveScanPCD("/nonexistent/dir/x.pcd", cloud, scan.geometry), io::FormatError);
}
