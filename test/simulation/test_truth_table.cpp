#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <polarscan/simulation/pair_generator.h>
#include <polarscan/simulation/truth_table.h>

using namespace polarscan::simulation;

namespace {

std::string errorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    parseTruthTable(in, "truth.tsv");
  } catch (const TruthTableError& e) {
    return e.what();
  }
  return "";
}

const std::string kHeader = "id\tfamily\tdx\tdy\tdtheta\tmovers\n";

}  // namespace

TEST(TruthTable, HeaderIsTheDatasetFormat) { EXPECT_EQ(truthTsvHeader(), "id\tfamily\tdx\tdy\tdtheta\tmovers"); }

TEST(TruthTable, RoundTripOfGeneratedPairs) {
  PairGeneratorConfig config;
  config.seed = 11;
  std::vector<TruthRow> rows;
  for (const ScanPair& pair : generatePairs(config, 10)) rows.push_back(truthRow(pair));
  std::stringstream buffer;
  writeTruthTable(buffer, rows);
  const std::vector<TruthRow> back = parseTruthTable(buffer, "memory");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].id, rows[i].id);
    EXPECT_EQ(back[i].family, rows[i].family);
    EXPECT_NEAR(back[i].dx, rows[i].dx, 1e-9);
    EXPECT_NEAR(back[i].dy, rows[i].dy, 1e-9);
    EXPECT_NEAR(back[i].dtheta, rows[i].dtheta, 1e-9);
    EXPECT_EQ(back[i].movers, rows[i].movers);
  }
}

TEST(TruthTable, ReadsFilesWithCrLfAndBlankLines) {
  const std::string path = ::testing::TempDir() + "/polarscan_truth_test.tsv";
  {
    std::ofstream out(path);
    out << "id\tfamily\tdx\tdy\tdtheta\tmovers\r\n\r\na\toffice\t0.1\t-0.2\t0.05\t2\r\nb\tstatic\t0\t0\t0\t0\r\n";
  }
  const std::vector<TruthRow> rows = readTruthTable(path);
  std::remove(path.c_str());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].id, "a");
  EXPECT_DOUBLE_EQ(rows[0].dy, -0.2);
  EXPECT_EQ(rows[0].movers, 2);
  EXPECT_EQ(rows[1].family, "static");
}

TEST(TruthTable, MalformedInputNamesFileLineAndField) {
  EXPECT_NE(errorOf("").find("truth.tsv:1:"), std::string::npos);
  EXPECT_NE(errorOf("id family dx dy dtheta movers\n").find("truth.tsv:1: expected the header"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0.1\t0.2\t0.3\n").find("truth.tsv:2: expected 6"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0.1\t0.2\t0.3\t1\t9\n").find("truth.tsv:2: expected 6"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0.1\t0.2\t0.3\t1\nb\thall\tx\t0.2\t0.3\t1\n").find("truth.tsv:3: field 'dx'"),
            std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0.1\t0.2\tnan\t1\n").find("truth.tsv:2: field 'dtheta'"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0.1\t0.2m\t0.3\t1\n").find("truth.tsv:2: field 'dy'"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0.1\t0.2\t0.3\t-1\n").find("truth.tsv:2: field 'movers'"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0.1\t0.2\t0.3\t1.5\n").find("truth.tsv:2: field 'movers'"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "\toffice\t0.1\t0.2\t0.3\t1\n").find("truth.tsv:2: field 'id' is empty"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a b\toffice\t0.1\t0.2\t0.3\t1\n").find("truth.tsv:2: field 'id'"), std::string::npos);
  EXPECT_NE(errorOf(kHeader + "a\toffice\t0\t0\t0\t1\na\thall\t0\t0\t0\t1\n").find("truth.tsv:3: duplicate id 'a'"),
            std::string::npos);
  EXPECT_EQ(errorOf(kHeader + "a\toffice\t0.1\t0.2\t0.3\t1\n"), "");
}

TEST(TruthTable, MissingFileIsAnError) {
  EXPECT_THROW(readTruthTable("/nonexistent/polarscan/truth.tsv"), TruthTableError);
}
