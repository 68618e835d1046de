#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <polarscan/io/relations.h>

#include "io_test_util.h"

using namespace polarscan;
using polarscan_io_test::TempFile;

namespace {
const std::string kLog = std::string(POLARSCAN_DATA_DIR) + "/mit-csail/mit-csail_extract.clf";
const std::string kRelations = std::string(POLARSCAN_DATA_DIR) + "/mit-csail/mit-csail_extract.relations";

void expectBad(const std::string& content, const std::string& needle) {
  TempFile file(".relations");
  file.write(content);
  try {
    io::readRelations(file.path());
    ADD_FAILURE() << "no error for: " << content;
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(file.path() + needle), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(Relations, ParsesFields) {
  TempFile file(".relations");
  file.write("# t1 t2 x y z roll pitch yaw\n\n1134864645.90321 1134864646.32420 0.31293 0.02935 0.00000  0.00000 "
             "0.00000 0.24198\r\n10 11 -1 2 0.5 0.1 0.2 -3\n");
  const std::vector<io::Relation> r = io::readRelations(file.path());
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].t1, 1134864645.90321);
  EXPECT_EQ(r[0].t2, 1134864646.32420);
  EXPECT_EQ(r[0].x, 0.31293);
  EXPECT_EQ(r[0].y, 0.02935);
  EXPECT_EQ(r[0].yaw, 0.24198);
  EXPECT_EQ(r[0].line, 3u);
  EXPECT_EQ(r[1].z, 0.5);
  EXPECT_EQ(r[1].roll, 0.1);
  EXPECT_EQ(r[1].pitch, 0.2);
  EXPECT_EQ(r[1].yaw, -3.0);
}

TEST(Relations, MalformedFilesNameLineAndField) {
  expectBad("1 2 3 4 5 6 7\n", ":1: relation: expected 8 numbers (t1 t2 x y z roll pitch yaw), got 7");
  expectBad("1 2 3 4 5 6 7 8\n1 2 3 x 5 6 7 8\n", ":2: relation: field 4 (of t1 t2 x y z roll pitch yaw): expected a number, got 'x'");
  expectBad("1 2 3 4 5 6 7 8 9\n", ":1: relation: expected 8 numbers");
  expectBad("", ": no relation in file");
  EXPECT_THROW(io::readRelations("/nonexistent.relations"), io::FormatError);
}

TEST(Relations, EveryRepositoryRelationMatchesAScanOfTheExtract) {
  std::vector<io::CarmenRecord> scans;
  io::CarmenLogReader reader(kLog);
  for (io::CarmenRecord r; reader.next(r);) scans.push_back(r);
  const std::vector<io::Relation> relations = io::readRelations(kRelations);
  ASSERT_EQ(relations.size(), 31u);
  for (const io::Relation& rel : relations) {
    const long a = io::findNearestRecord(scans, rel.t1), b = io::findNearestRecord(scans, rel.t2);
    ASSERT_GE(a, 0) << rel.line;
    ASSERT_GE(b, 0) << rel.line;
    EXPECT_LT(a, b) << rel.line;
    EXPECT_LE(std::abs(scans[a].timestamp - rel.t1), 1e-3);
    EXPECT_LE(std::abs(scans[b].timestamp - rel.t2), 1e-3);
  }
}

TEST(Relations, FindNearestTimestampRespectsTolerance) {
  const std::vector<double> t{1.0, 2.0, 3.0, 10.0};
  EXPECT_EQ(io::findNearestTimestamp(t, 2.0004), 1);
  EXPECT_EQ(io::findNearestTimestamp(t, 1.9996), 1);
  EXPECT_EQ(io::findNearestTimestamp(t, 2.5), -1);
  EXPECT_EQ(io::findNearestTimestamp(t, 2.6, 0.5), 2);
  EXPECT_EQ(io::findNearestTimestamp(t, 0.0, 5.0), 0);
  EXPECT_EQ(io::findNearestTimestamp(t, 50.0, 100.0), 3);
  EXPECT_EQ(io::findNearestTimestamp(t, 10.0, 0.0), 3);
  EXPECT_EQ(io::findNearestTimestamp({}, 1.0, 1.0), -1);
}
