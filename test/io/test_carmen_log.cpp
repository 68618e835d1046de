#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <gtest/gtest.h>
#include <pcl/point_types.h>

#include <polarscan/io/carmen_log.h>
#include <polarscan/io/keyframes.h>

#include "../shared_data.h"
#include "io_test_util.h"

using namespace polarscan;
using polarscan_io_test::TempFile;

namespace {

const std::string kExtract = std::string(POLARSCAN_DATA_DIR) + "/mit-csail/mit-csail_extract.clf";
const std::string kKeyframes = std::string(POLARSCAN_DATA_DIR) + "/radish-corrected/csail-corrected_extract.log.gz";
constexpr double kDeg = M_PI / 180.0;

std::vector<io::CarmenRecord> readAll(const std::string& path, const io::CarmenLogOptions& options = {}) {
  std::vector<io::CarmenRecord> out;
  io::CarmenLogReader reader(path, options);
  for (io::CarmenRecord r; reader.next(r);) out.push_back(r);
  return out;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

/** \brief A FLASER line with n ranges r_i = 1 + i/100, laser pose (1,2,0.5), odometry (3,4,-0.5), time 100.25. */
std::string flaserLine(std::size_t n) {
  std::ostringstream s;
  s << "FLASER " << n;
  for (std::size_t i = 0; i < n; ++i) s << ' ' << 1.0 + 0.01 * static_cast<double>(i);
  s << " 1 2 0.5 3 4 -0.5 100.25 host 100.5";
  return s.str();
}

/** \brief Expects parseCarmenLine(text) to throw a FormatError whose message contains `needle`. */
void expectMalformed(const std::string& text, const std::string& needle) {
  io::CarmenRecord r;
  try {
    io::parseCarmenLine(text, r, io::CarmenLogOptions(), "test.clf", 17);
    ADD_FAILURE() << "no error for: " << text.substr(0, 80);
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.line(), 17u);
    EXPECT_EQ(std::string(e.what()).rfind("test.clf:17: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

std::string gzip(const std::string& text) {
  std::ostringstream packed;
  {
    boost::iostreams::filtering_ostream out;
    out.push(boost::iostreams::gzip_compressor());
    out.push(packed);
    out << text;
  }
  return packed.str();
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(CarmenLog, FlaserFieldOfViewConvention) {
  struct Case {
    std::size_t n;
    double step_deg;
    double last_deg;
  };
  for (const Case& c : {Case{180, 1.0, 89.0}, Case{181, 1.0, 90.0}, Case{360, 0.5, 89.5}, Case{361, 0.5, 90.0}}) {
    const ScanGeometry g = io::flaserGeometry(c.n);
    EXPECT_EQ(g.beam_count, c.n);
    EXPECT_NEAR(g.angle_min, -90.0 * kDeg, 1e-12) << c.n;
    EXPECT_NEAR(g.angle_increment, c.step_deg * kDeg, 1e-12) << c.n;
    EXPECT_NEAR(g.angleMax(), c.last_deg * kDeg, 1e-12) << c.n;
    io::CarmenRecord r;
    ASSERT_TRUE(io::parseCarmenLine(flaserLine(c.n), r));
    EXPECT_EQ(r.scan.geometry(), g);
  }
  EXPECT_THROW(io::flaserGeometry(1), ScanModelError);
}

TEST(CarmenLog, ParsesFlaserFields) {
  io::CarmenRecord r;
  ASSERT_TRUE(io::parseCarmenLine(flaserLine(181), r));
  EXPECT_EQ(r.type, io::CarmenMessage::kFlaser);
  ASSERT_EQ(r.scan.ranges.size(), 181u);
  EXPECT_FLOAT_EQ(r.scan.ranges[0], 1.0f);
  EXPECT_FLOAT_EQ(r.scan.ranges[180], 2.8f);
  EXPECT_EQ(r.laser.x, 1.0);
  EXPECT_EQ(r.laser.y, 2.0);
  EXPECT_EQ(r.laser.theta, 0.5);
  EXPECT_EQ(r.odom.x, 3.0);
  EXPECT_EQ(r.odom.y, 4.0);
  EXPECT_EQ(r.odom.theta, -0.5);
  EXPECT_EQ(r.timestamp, 100.25);
  EXPECT_EQ(r.scan.timestamp, 100.25);
  EXPECT_EQ(r.logger_timestamp, 100.5);
  EXPECT_EQ(r.host, "host");
}

TEST(CarmenLog, NoReturnReadingsBecomeNaN) {
  const std::vector<std::string> codes{"81.91", "51.16", "51.25", "51.1", "50.0", "32.767", "0", "-1", "nan", "inf"};
  std::string line = "FLASER " + std::to_string(codes.size() + 2) + " 1.5";
  for (const std::string& c : codes) line += " " + c;
  line += " 32.76 0 0 0 0 0 0 1 h 1";
  io::CarmenRecord r;
  ASSERT_TRUE(io::parseCarmenLine(line, r));
  EXPECT_FLOAT_EQ(r.scan.ranges.front(), 1.5f);
  for (std::size_t i = 1; i <= codes.size(); ++i) EXPECT_TRUE(std::isnan(r.scan.ranges[i])) << codes[i - 1];
  EXPECT_FLOAT_EQ(r.scan.ranges.back(), 32.76f);  // close to a code but a real reading

  io::CarmenLogOptions capped;
  capped.max_range = 30.0f;
  capped.no_return_values.clear();
  ASSERT_TRUE(io::parseCarmenLine(line, r, capped));
  EXPECT_TRUE(std::isnan(r.scan.ranges.back()));  // >= max_range
  EXPECT_FLOAT_EQ(r.scan.ranges[0], 1.5f);
  EXPECT_EQ(r.scan.range_max, 30.0f);
}

TEST(CarmenLog, ParsesOdomRobotLaserAndGfsLaserReading) {
  io::CarmenRecord r;
  ASSERT_TRUE(io::parseCarmenLine("ODOM 1.5 -2 0.25 0.3 0.1 0 1134864629.895182 b21 0.086295", r));
  EXPECT_EQ(r.type, io::CarmenMessage::kOdom);
  EXPECT_FALSE(r.hasScan());
  EXPECT_EQ(r.odom.x, 1.5);
  EXPECT_EQ(r.odom.y, -2.0);
  EXPECT_EQ(r.odom.theta, 0.25);
  EXPECT_EQ(r.timestamp, 1134864629.895182);
  EXPECT_TRUE(r.scan.ranges.empty());

  // ROBOTLASER1 with 5 beams over 40 deg from -20 deg, max 8 m, 2 remissions.
  ASSERT_TRUE(io::parseCarmenLine("ROBOTLASER1 0 -0.3490658 0.6981317 0.1745329 8.0 0.01 0 5 1 2 8.0 3 4 2 0.5 0.6 "
                                  "10 11 0.1 12 13 0.2 0.3 0.01 1 0.5 0.6 55.5 myhost 55.6",
                                  r));
  EXPECT_EQ(r.type, io::CarmenMessage::kRobotLaser1);
  ASSERT_EQ(r.scan.ranges.size(), 5u);
  EXPECT_NEAR(r.scan.angle_min, -20 * kDeg, 1e-7);
  EXPECT_NEAR(r.scan.angle_increment, 10 * kDeg, 1e-7);
  EXPECT_TRUE(std::isnan(r.scan.ranges[2]));  // == maximum_range
  EXPECT_FLOAT_EQ(r.scan.ranges[4], 4.0f);
  EXPECT_EQ(r.laser.x, 10.0);
  EXPECT_EQ(r.laser.theta, 0.1);
  EXPECT_EQ(r.odom.x, 12.0);
  EXPECT_EQ(r.odom.theta, 0.2);
  EXPECT_EQ(r.timestamp, 55.5);
  EXPECT_EQ(r.host, "myhost");

  ASSERT_TRUE(io::parseCarmenLine("LASER_READING 3 1 81.91 2 576.48 -0.103 -1.487 1134864642.914187", r));
  EXPECT_EQ(r.type, io::CarmenMessage::kLaserReading);
  EXPECT_TRUE(std::isnan(r.scan.ranges[1]));
  EXPECT_EQ(r.laser.x, 576.48);
  EXPECT_EQ(r.odom.theta, -1.487);
  EXPECT_EQ(r.timestamp, 1134864642.914187);
  EXPECT_EQ(r.scan.geometry(), io::flaserGeometry(3));

  EXPECT_FALSE(io::parseCarmenLine("# FLASER 3 1 2 3", r));
  EXPECT_FALSE(io::parseCarmenLine("PARAM robot_use_laser on 1 b21 1", r));
  EXPECT_FALSE(io::parseCarmenLine("   ", r));
  EXPECT_FALSE(io::parseCarmenLine("\v", r));  // fuzz finding: read the first field of an empty line
  EXPECT_FALSE(io::parseCarmenLine(" \f\v\t", r));
}

TEST(CarmenLog, MalformedLinesNameFileLineAndExpectation) {
  std::string full = flaserLine(361);
  expectMalformed(full.substr(0, full.size() / 3), "FLASER: expected 361 ranges followed by 9 fields");  // truncated
  std::string wrong = flaserLine(12);
  wrong.replace(0, 9, "FLASER 361");
  expectMalformed(wrong, "expected 361 ranges followed by 9 fields (x y theta odom_x odom_y odom_theta ipc_timestamp "
                         "ipc_hostname logger_timestamp), got 12 ranges");
  std::string bad = flaserLine(181);
  bad.replace(bad.find(" 1.05 "), 6, " 1.o5 ");
  expectMalformed(bad, "field 7 (range): expected a number, got '1.o5'");
  expectMalformed("FLASER abc 1 2", "field 1 (num_readings): expected a count");
  expectMalformed("FLASER", "expected the number of readings");
  expectMalformed("ODOM 1 2 3", "ODOM: expected 10 fields");
  expectMalformed("ODOM 1 2 3 4 5 6", "ODOM: expected 10 fields");
  expectMalformed("ODOM 1 2 x 0 0 0 1 h 1", "field 3 (pose): expected a number, got 'x'");
  expectMalformed(std::string("ODOM 1 2 3\0x 0 0 0 1 h 1", 24), "field 3 (pose): expected a number");  // NUL inside
  expectMalformed("ROBOTLASER1 0 0 1 0.1", "ROBOTLASER1: expected laser_type");
  expectMalformed("LASER_READING 3 1 2 3 0 0", "LASER_READING: expected 3 ranges followed by 4 fields");
}

TEST(CarmenLog, ReaderReportsTheLineOfAMalformedMessage) {
  const std::string good = flaserLine(180) + "\n";
  TempFile file(".clf");
  file.write("# comment\n" + good + "PARAM x 1\n" + good + "FLASER 180 1 2 3\n" + good);
  io::CarmenLogReader reader(file.path());
  io::CarmenRecord r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.line, 2u);
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.line, 4u);
  try {
    reader.next(r);
    FAIL() << "expected FormatError";
  } catch (const io::FormatError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.path() + ":5: FLASER: expected 180 ranges", 0), 0u) << e.what();
  }
  // The bad line is consumed: a caller that skips it (polarscan eval) reads on.
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.line, 6u);
  EXPECT_FALSE(reader.next(r));
}

TEST(CarmenLog, NonFinitePosesAndTimestampsAreMalformed) {
  // nan and inf mean "no return" for a range, but a pose or a timestamp that strtod reads as nan would
  // become a silent NaN guess or truth.
  expectMalformed("ODOM 1 2 nan 0 0 0 1 h 1", "field 3 (pose): expected a finite number, got 'nan'");
  std::string line = flaserLine(4);
  line.replace(line.rfind(' '), std::string::npos, " inf");
  expectMalformed(line, "(logger_timestamp): expected a finite number, got 'inf'");
}

TEST(CarmenLog, MissingAndEmptyFiles) {
  try {
    io::CarmenLogReader reader("/nonexistent/log.clf");
    FAIL();
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/log.clf: cannot open"), std::string::npos) << e.what();
  }
  TempFile empty(".clf");
  empty.write("");
  EXPECT_THROW(io::CarmenLogReader reader(empty.path()), io::FormatError);
  TempFile comments(".clf");
  comments.write("# only comments\n\n");
  io::CarmenLogReader reader(comments.path());
  io::CarmenRecord r;
  EXPECT_FALSE(reader.next(r));
  EXPECT_EQ(reader.lineNumber(), 2u);
}

TEST(CarmenLog, ReadsTheRepositoryExtractOfMitCsail) {
  const std::vector<io::CarmenRecord> records = readAll(kExtract);
  ASSERT_EQ(records.size(), 60u);
  std::ifstream text(kExtract);
  std::string first_line;
  std::getline(text, first_line);
  const std::vector<std::string> w = words(first_line);
  ASSERT_EQ(w.size(), 361u + 11u);
  const io::CarmenRecord& r = records.front();
  EXPECT_EQ(r.type, io::CarmenMessage::kFlaser);
  EXPECT_EQ(r.scan.geometry(), io::flaserGeometry(361));
  for (std::size_t i = 0; i < 361; ++i) {
    if (w[2 + i] == "81.91") {
      EXPECT_TRUE(std::isnan(r.scan.ranges[i])) << i;
    } else {
      EXPECT_FLOAT_EQ(r.scan.ranges[i], std::stof(w[2 + i])) << i;
    }
  }
  EXPECT_EQ(r.laser.x, std::stod(w[363]));
  EXPECT_EQ(r.odom.theta, std::stod(w[368]));
  EXPECT_EQ(r.timestamp, std::stod(w[369]));
  for (std::size_t k = 1; k < records.size(); ++k) {
    EXPECT_GT(records[k].timestamp, records[k - 1].timestamp);
    EXPECT_EQ(records[k].line, k + 1);
  }
}

TEST(CarmenLog, GzipAndPlainGiveTheSameRecords) {
  TempFile gz(".clf.gz");
  gz.write(gzip(fileText(kExtract)));
  const std::vector<io::CarmenRecord> plain = readAll(kExtract), packed = readAll(gz.path());
  ASSERT_EQ(packed.size(), plain.size());
  for (std::size_t k = 0; k < plain.size(); ++k) {
    EXPECT_EQ(packed[k].timestamp, plain[k].timestamp);
    EXPECT_EQ(packed[k].line, plain[k].line);
    ASSERT_EQ(packed[k].scan.ranges.size(), plain[k].scan.ranges.size());
    for (std::size_t i = 0; i < plain[k].scan.ranges.size(); ++i)
      EXPECT_TRUE(packed[k].scan.ranges[i] == plain[k].scan.ranges[i] ||
                  (std::isnan(packed[k].scan.ranges[i]) && std::isnan(plain[k].scan.ranges[i])));
  }
  // A truncated gzip file is an error naming the file, not a silent short log.
  TempFile cut(".clf.gz");
  const std::string bytes = fileText(gz.path());
  cut.write(bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(readAll(cut.path()), io::FormatError);
  // The read error is reported once; the log then ends (a skipping caller does not loop on it).
  io::CarmenLogReader reader(cut.path());
  io::CarmenRecord r;
  std::size_t errors = 0, records = 0;
  for (bool more = true; more && errors < 3;) {
    try {
      more = reader.next(r);
      records += more;
    } catch (const io::FormatError&) {
      ++errors;
    }
  }
  EXPECT_EQ(errors, 1u);
  EXPECT_LT(records, plain.size());
}

TEST(CarmenLog, ReadsGmappingKeyframesFromGzip) {
  const std::vector<io::CarmenRecord> records = readAll(kKeyframes);
  std::size_t flaser = 0, odom = 0;
  for (const io::CarmenRecord& r : records) {
    if (r.type == io::CarmenMessage::kOdom) ++odom;
    if (r.type != io::CarmenMessage::kFlaser) continue;
    ++flaser;
    EXPECT_EQ(r.scan.ranges.size(), 361u);
    // Keyframes: the laser pose is the corrected pose and equals the odometry fields.
    EXPECT_EQ(r.laser.x, r.odom.x);
    EXPECT_EQ(r.laser.y, r.odom.y);
    EXPECT_EQ(r.laser.theta, r.odom.theta);
    EXPECT_NEAR(r.timestamp, 1.13486e9, 1.0);  // 6 significant digits
  }
  EXPECT_EQ(flaser, 20u);
  EXPECT_EQ(odom, 172u);
}

TEST(CarmenLog, WriterRoundTrip) {
  const std::vector<io::CarmenRecord> records = readAll(kExtract);
  std::ostringstream out;
  for (const io::CarmenRecord& r : records) io::writeFlaserLine(out, r);
  std::istringstream in(out.str());
  std::string line;
  for (const io::CarmenRecord& r : records) {
    ASSERT_TRUE(std::getline(in, line));
    io::CarmenRecord back;
    ASSERT_TRUE(io::parseCarmenLine(line, back));
    EXPECT_NEAR(back.timestamp, r.timestamp, 1e-6);
    EXPECT_NEAR(back.laser.theta, r.laser.theta, 1e-6);
    EXPECT_EQ(back.host, r.host);
    ASSERT_EQ(back.scan.ranges.size(), r.scan.ranges.size());
    for (std::size_t i = 0; i < r.scan.ranges.size(); ++i)
      EXPECT_TRUE(back.scan.ranges[i] == r.scan.ranges[i] || (std::isnan(back.scan.ranges[i]) && std::isnan(r.scan.ranges[i])));
  }
  io::CarmenRecord off_convention = records.front();
  off_convention.scan.angle_min = 0.0;
  EXPECT_THROW(io::writeFlaserLine(out, off_convention), ScanModelError);
}

TEST(CarmenLogSharedData, FullLogsMatchTheDataReadme) {
  const std::string mit = polarscan_io_test::sharedData("mit-csail/mit-csail_FLASER.clf");
  if (mit.empty()) POLARSCAN_REQUIRE_SHARED_FILE("../shared/data/mit-csail/mit-csail_FLASER.clf");
  EXPECT_EQ(readAll(mit).size(), 1988u);
  EXPECT_EQ(io::CarmenLogReader(mit).saturation().value, 81.91f);

  struct Log {
    const char* name;
    std::size_t scans, beams;
    float saturation;  ///< the lowest reading of the cluster at the top (docs/file-formats.md)
  };
  for (const Log& log : {Log{"acapulco", 861, 181, 51.1f}, Log{"belgioioso", 395, 361, 81.91f},
                         Log{"csail", 406, 361, 81.91f}, Log{"edmonton", 340, 180, 51.1f}, Log{"fhw", 488, 180, 51.05f},
                         Log{"freiburg-campus", 2008, 360, 81.83f}, Log{"infinite-corridor", 1941, 180, 51.05f},
                         Log{"orebro", 237, 181, 32.759f}}) {
    const std::string path = polarscan_io_test::sharedData(std::string("radish-corrected/") + log.name + "-corrected.log.gz");
    ASSERT_FALSE(path.empty()) << log.name;
    std::size_t scans = 0, finite = 0;
    io::CarmenLogReader reader(path);
    EXPECT_EQ(reader.saturation().source, io::SaturationSource::kCluster) << log.name;
    EXPECT_EQ(reader.saturation().value, log.saturation) << log.name << ": " << io::describe(reader.saturation());
    for (io::CarmenRecord r; reader.next(r);) {
      if (r.type != io::CarmenMessage::kFlaser) continue;
      ++scans;
      EXPECT_EQ(r.scan.ranges.size(), log.beams) << log.name;
      for (float x : r.scan.ranges) {
        finite += std::isfinite(x);
        EXPECT_FALSE(x >= log.saturation) << log.name;  // no phantom wall at the scanner's maximum
      }
    }
    EXPECT_EQ(scans, log.scans) << log.name;
    EXPECT_GT(finite, 0u) << log.name;
  }
}

TEST(CarmenLogSharedData, ReadsGmappingGfsLaserReadings) {
  const std::string gfs = polarscan_io_test::sharedData("mit-csail/csail.corrected.gfs");
  if (gfs.empty()) POLARSCAN_REQUIRE_SHARED_FILE("../shared/data/mit-csail/csail.corrected.gfs");
  std::size_t readings = 0, odom = 0;
  io::CarmenLogReader reader(gfs);
  for (io::CarmenRecord r; reader.next(r);) {
    readings += r.type == io::CarmenMessage::kLaserReading;
    odom += r.type == io::CarmenMessage::kOdom;
  }
  EXPECT_EQ(readings, 406u);
  EXPECT_EQ(odom, 1988u);
}

TEST(CarmenLog, NanOnlyAndSinglePointScansKeepTheirBeams) {
  for (int valid : {0, 1}) {
    std::string line = "FLASER 181";
    for (int i = 0; i < 181; ++i) line += (valid && i == 45) ? " 2.5" : " 81.91";
    line += " 0 0 0 0 0 0 7 h 7";
    io::CarmenRecord r;
    ASSERT_TRUE(io::parseCarmenLine(line, r));
    ASSERT_EQ(r.scan.ranges.size(), 181u);
    const PolarScan polar = io::toPolarScan(r.scan);
    EXPECT_EQ(polar.validCount(), static_cast<std::size_t>(valid));
    pcl::PointCloud<pcl::PointXYZ> cloud;
    io::toPointCloud(r.scan, cloud);
    ASSERT_EQ(cloud.size(), 181u);
    if (valid) {
      EXPECT_NEAR(cloud[45].x, 2.5 * std::cos(-45 * kDeg), 1e-6);
      EXPECT_NEAR(cloud[45].y, 2.5 * std::sin(-45 * kDeg), 1e-6);
    }
  }
}

TEST(Keyframes, PairEachKeyframeWithTheOdometryBeforeIt) {
  // Independent reading of the extract: the last ODOM pose before each FLASER line.
  std::vector<io::Pose2D> expected_odometry;
  {
    io::CarmenLogReader reader(kKeyframes);
    io::Pose2D last;
    for (io::CarmenRecord r; reader.next(r);) {
      if (r.type == io::CarmenMessage::kOdom) last = r.odom;
      if (r.type == io::CarmenMessage::kFlaser) expected_odometry.push_back(last);
    }
  }
  ASSERT_EQ(expected_odometry.size(), 20u);
  io::KeyframeReader reader(kKeyframes);
  io::Keyframe k;
  std::size_t n = 0;
  while (reader.next(k)) {
    ASSERT_LT(n, expected_odometry.size());
    EXPECT_TRUE(k.has_odometry);
    EXPECT_EQ(k.scan.type, io::CarmenMessage::kFlaser);
    EXPECT_EQ(k.corrected.x, k.scan.laser.x);
    EXPECT_EQ(k.corrected.theta, k.scan.laser.theta);
    EXPECT_EQ(k.odometry.x, expected_odometry[n].x);
    EXPECT_EQ(k.odometry.y, expected_odometry[n].y);
    EXPECT_EQ(k.odometry.theta, expected_odometry[n].theta);
    ++n;
  }
  EXPECT_EQ(n, 20u);
  // Hand-made: keyframe 1 at (1, 0, 90 deg); odometry then says (1, 2, 90 deg + 0.1) before keyframe 2, whose
  // corrected pose differs. The guess is the odometry seen from keyframe 1: 2 m ahead, 0.1 rad to the left.
  TempFile log(".log");
  log.write("ODOM 5 5 0 0 0 0 0.5 h 0.5\nFLASER 3 1 2 3 1 0 1.5707963267948966 1 0 1.5707963267948966 1 h 1\n"
            "ODOM 1 0 1.5707963267948966 0 0 0 0 h 0\nNEFF 3\nODOM 1 2 1.6707963267948966 0 0 0 2 h 2\n"
            "FLASER 3 1 2 3 1.1 2 1.69 1.1 2 1.69 2 h 2\n");
  io::KeyframeReader small(log.path());
  ASSERT_TRUE(small.next(k));
  EXPECT_EQ(k.odometry_delta.x, 0.0);
  EXPECT_EQ(k.odometry_delta.theta, 0.0);
  ASSERT_TRUE(small.next(k));
  EXPECT_TRUE(k.has_odometry);
  EXPECT_EQ(k.corrected.x, 1.1);
  EXPECT_EQ(k.odometry.y, 2.0);
  EXPECT_NEAR(k.odometry_delta.x, 2.0, 1e-12);
  EXPECT_NEAR(k.odometry_delta.y, 0.0, 1e-12);
  EXPECT_NEAR(k.odometry_delta.theta, 0.1, 1e-12);
  EXPECT_FALSE(small.next(k));
}
