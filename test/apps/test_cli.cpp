// Runs the `polarscan` binary as a user would and checks exit codes, messages, JSON and written files.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

// property_tree pulls in boost/bind.hpp, whose deprecated global placeholders warn unless this is set.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <gtest/gtest.h>

#include <polarscan/io/scan_pcd.h>

#include "../shared_data.h"

namespace fs = std::filesystem;

namespace {

struct CliResult {
  int status = -1;  ///< exit status, or -1 when the process did not exit normally (a crash)
  std::string out;
  std::string err;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/** \brief An ASCII scan PCD with the polarscan geometry line; NaN ranges become NaN points. */
std::string scanPcd(const std::vector<double>& ranges, double angle_min, double increment) {
  std::ostringstream s;
  s.precision(17);
  s << "# .PCD v0.7 - Point Cloud Data file format\n# polarscan angle_min=" << angle_min
    << " angle_increment=" << increment << " beams=" << ranges.size()
    << "\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << ranges.size()
    << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << ranges.size() << "\nDATA ascii\n";
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double b = angle_min + static_cast<double>(i) * increment;
    if (std::isnan(ranges[i]))
      s << "nan nan nan\n";
    else
      s << ranges[i] * std::cos(b) << " " << ranges[i] * std::sin(b) << " 0\n";
  }
  return s.str();
}

std::vector<fs::path> filesWithExtension(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

/** \brief Rows of a tab-separated file (header included), fields split at tabs. */
std::vector<std::vector<std::string>> readTsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::istringstream s(line);
    for (std::string f; std::getline(s, f, '\t');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("polarscan_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /** \brief Runs `polarscan ARGS` (ARGS as shell words) with stdout and stderr captured. */
  CliResult run(const std::string& args) const { return shell(std::string(POLARSCAN_CLI) + " " + args); }

  /** \brief Runs a shell command with stdout and stderr captured. */
  CliResult shell(const std::string& command_line) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = command_line + " >" + out.string() + " 2>" + err.string();
    const int raw = std::system(command.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readFile(out);
    r.err = readFile(err);
    return r;
  }

  /** \brief `polarscan simulate` into dir_/NAME; returns the truth rows (header first). */
  std::vector<std::vector<std::string>> simulate(const std::string& name, const std::string& options) const {
    const CliResult r = run("simulate --out " + (dir_ / name).string() + " " + options);
    EXPECT_EQ(r.status, 0) << r.err;
    return readTsv(dir_ / name / "truth.tsv");
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

/** \brief Parses one JSON object from the output; fails the test when it is not exactly one object. */
boost::property_tree::ptree parseJson(const std::string& text) {
  boost::property_tree::ptree tree;
  std::istringstream in(text);
  EXPECT_NO_THROW(boost::property_tree::read_json(in, tree)) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << "expected one line: " << text;
  return tree;
}

// --- usage -----------------------------------------------------------------------------------------

TEST_F(CliTest, NoArgumentsOrUnknownCommandIsBadUsage) {
  EXPECT_EQ(run("").status, 2);
  const CliResult r = run("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
}

TEST_F(CliTest, TopLevelHelpListsEveryCommand) {
  const CliResult r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* cmd : {"match", "convert", "restore", "simulate"})
    EXPECT_NE(r.out.find(std::string("  ") + cmd), std::string::npos) << cmd << " missing from:\n" << r.out;
}

TEST_F(CliTest, EveryCommandHasHelp) {
  for (const std::string cmd : {"match", "convert", "restore", "simulate"}) {
    const CliResult r = run(cmd + " --help");
    EXPECT_EQ(r.status, 0) << cmd << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: polarscan " + cmd + " ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("--help"), std::string::npos);
  }
}

TEST_F(CliTest, BadUsageExitsTwoWithMessage) {
  writeFile(dir_ / "a.pcd", scanPcd(std::vector<double>(11, 2.0), -0.5, 0.1));
  const std::string a = path("a.pcd");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"match " + a, "missing argument CUR"},
      {"match " + a + " " + a + " extra", "too many arguments"},
      {"match " + a + " " + a + " --bogus", "--bogus"},
      {"match " + a + " " + a + " --method sift", "sift"},
      {"match " + a + " " + a + " --restore spline", "spline"},
      {"match " + a + " " + a + " --guess 1,2", "--guess"},
      {"match " + a + " " + a + " --guess 1,x,2", "--guess"},
      {"simulate --out " + path("s") + " --pairs 0", "--pairs"},
      {"simulate --out " + path("s") + " --pairs 2 --scenes moon", "moon"},
      {"simulate --out " + path("s") + " --pairs 2 --sensor kinect", "kinect"},
      {"simulate --pairs 2", "--out"},
      {"convert --out " + path("c"), "INPUT"},
      {"convert " + a + " --out " + path("c") + " --from xml", "--from"},
      {"restore " + a, "OUT"},
  };
  for (const auto& c : cases) {
    const CliResult r = run(c.first);
    const std::string cmd = c.first.substr(0, c.first.find(' '));
    EXPECT_EQ(r.status, 2) << c.first;
    EXPECT_EQ(r.err.rfind("polarscan " + cmd + ": error: ", 0), 0u) << c.first << "\n" << r.err;
    EXPECT_NE(r.err.find(c.second), std::string::npos) << c.first << "\n" << r.err;
  }
}

// --- match -----------------------------------------------------------------------------------------

TEST_F(CliTest, MatchMissingFileExitsTwoNamingIt) {
  writeFile(dir_ / "a.pcd", scanPcd(std::vector<double>(11, 2.0), -0.5, 0.1));
  const CliResult r = run("match " + path("a.pcd") + " " + path("missing.pcd"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path("missing.pcd")), std::string::npos) << r.err;
}

TEST_F(CliTest, MatchMalformedPcdExitsTwoNamingIt) {
  const std::string good = scanPcd(std::vector<double>(11, 2.0), -0.5, 0.1);
  writeFile(dir_ / "a.pcd", good);
  std::size_t cut = good.size() - 1;  // drop the last three point lines
  for (int k = 0; k < 3; ++k) cut = good.rfind('\n', cut - 1);
  writeFile(dir_ / "missing_lines.pcd", good.substr(0, cut + 1));
  writeFile(dir_ / "text.pcd", "this is not a point cloud\n");
  writeFile(dir_ / "empty.pcd", "");
  for (const std::string bad : {"missing_lines.pcd", "text.pcd", "empty.pcd"}) {
    const CliResult r = run("match " + path("a.pcd") + " " + path(bad) + " --method icp");
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find(path(bad)), std::string::npos) << r.err;
  }
}

/** \brief The last point cut in the middle of its line: PCL's reader only warns and keeps a partial point. */
TEST_F(CliTest, MatchPcdTruncatedInsideALineExitsTwo) {
  const std::string good = scanPcd(std::vector<double>(11, 2.0), -0.5, 0.1);
  writeFile(dir_ / "a.pcd", good);
  writeFile(dir_ / "cut.pcd", good.substr(0, good.size() - 30));
  const CliResult r = run("match " + path("a.pcd") + " " + path("cut.pcd") + " --method icp");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(path("cut.pcd")), std::string::npos) << r.err;
}

TEST_F(CliTest, NanOnlyPairDoesNotConverge) {
  const double nan = std::nan("");
  writeFile(dir_ / "nan.pcd", scanPcd(std::vector<double>(181, nan), -M_PI / 2, M_PI / 180));
  for (const std::string method : {"psm", "icp"}) {
    const CliResult r = run("match " + path("nan.pcd") + " " + path("nan.pcd") + " --json --method " + method);
    EXPECT_EQ(r.status, 1) << method << ": " << r.err;
    const auto json = parseJson(r.out);
    EXPECT_EQ(json.get<std::string>("converged"), "false");
    EXPECT_FALSE(json.get<std::string>("reason", "").empty()) << r.out;
    EXPECT_TRUE(std::isfinite(json.get<double>("x")) && std::isfinite(json.get<double>("theta"))) << r.out;
  }
}

/** \brief Two walls 1 m either side, no end in view: the translation along the corridor is unobservable. */
TEST_F(CliTest, FeaturelessCorridorDoesNotConvergeWithPsm) {
  std::vector<double> ranges(181);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double s = std::sin(-M_PI / 2 + static_cast<double>(i) * M_PI / 180);
    ranges[i] = std::abs(s) > 0.125 ? 1.0 / std::abs(s) : std::nan("");  // beyond 8 m: no return
  }
  writeFile(dir_ / "corridor.pcd", scanPcd(ranges, -M_PI / 2, M_PI / 180));
  const CliResult r = run("match " + path("corridor.pcd") + " " + path("corridor.pcd") + " --json --method psm");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto json = parseJson(r.out);
  EXPECT_EQ(json.get<std::string>("converged"), "false");
  EXPECT_FALSE(json.get<std::string>("reason", "").empty()) << r.out;
}

/** \brief A noise-free static simulated pair: exit 0, every JSON key, the pose of CUR in REF's frame. */
TEST_F(CliTest, GoodPairConvergesWithJsonKeysAndTruePose) {
  const auto truth = simulate("sim", "--pairs 1 --seed 11 --scenes static --noise 0");
  ASSERT_EQ(truth.size(), 2u);
  const std::string id = truth[1][0];
  const double dx = std::stod(truth[1][2]), dy = std::stod(truth[1][3]), dth = std::stod(truth[1][4]);
  const std::string pair = path("sim/" + id + "_ref.pcd") + " " + path("sim/" + id + "_cur.pcd");
  std::ostringstream guess;
  guess.precision(17);
  guess << dx << "," << dy << "," << dth;
  // PSM from no guess (it converges from offsets of 0.5 m / 15 deg); ICP from the truth, which it must keep.
  for (const std::string& options : std::vector<std::string>{"--method psm", "--method icp --guess " + guess.str()}) {
    const CliResult r = run("match " + pair + " --json " + options);
    EXPECT_EQ(r.status, 0) << options << ": " << r.out << r.err;
    const auto json = parseJson(r.out);
    for (const char* key : {"method", "x", "y", "theta", "converged", "iterations", "match_us"})
      EXPECT_EQ(json.count(key), 1u) << key << " missing: " << r.out;
    EXPECT_EQ(json.count("reason"), 0u) << r.out;
    EXPECT_EQ(json.count("restore"), 0u) << r.out;
    EXPECT_EQ(json.get<std::string>("method"), options.substr(9, 3));
    EXPECT_EQ(json.get<std::string>("converged"), "true");
    EXPECT_NEAR(json.get<double>("x"), dx, 0.02) << options;
    EXPECT_NEAR(json.get<double>("y"), dy, 0.02) << options;
    EXPECT_NEAR(json.get<double>("theta"), dth, 0.5 * M_PI / 180) << options;
    EXPECT_GE(json.get<int>("iterations"), 1);
    EXPECT_GT(json.get<double>("match_us"), 0.0);
  }
  const CliResult text = run("match " + pair);
  EXPECT_EQ(text.status, 0);
  for (const char* label : {"method ", "x ", "y ", "theta ", "converged ", "iterations ", "match_us "})
    EXPECT_NE(("\n" + text.out).find(std::string("\n") + label), std::string::npos)
        << label << " missing from:\n" << text.out;
}

TEST_F(CliTest, MatchWithRestoreReportsRestoration) {
  const auto truth = simulate("sim", "--pairs 1 --seed 2 --scenes corridor");
  ASSERT_EQ(truth.size(), 2u);
  const std::string id = truth[1][0];
  const double x = std::stod(truth[1][2]), y = std::stod(truth[1][3]), theta = std::stod(truth[1][4]);
  for (const std::string targets : {"paper", "moved"})
    for (const std::string interpolation : {"linear", "nearest", "polynomial", "cartesian"}) {
      const CliResult r = run("match " + path("sim/" + id + "_ref.pcd") + " " + path("sim/" + id + "_cur.pcd") +
                              " --json --restore " + interpolation + " --targets " + targets);
      ASSERT_EQ(r.status, 0) << targets << " " << interpolation << ": " << r.err << r.out;
      const auto json = parseJson(r.out);
      EXPECT_EQ(json.get<std::string>("restore", ""), interpolation) << r.out;
      EXPECT_EQ(json.get<std::string>("targets", ""), targets) << r.out;
      EXPECT_GE(json.get<double>("restore_us", -1.0), 0.0) << r.out;
      EXPECT_EQ(json.count("reason"), 0u) << r.out;
      // Scored against the simulator's truth with the evaluation's success bounds, 5 cm and 1 deg.
      EXPECT_LT(std::hypot(json.get<double>("x") - x, json.get<double>("y") - y), 0.05) << r.out;
      EXPECT_LT(std::abs(json.get<double>("theta") - theta), M_PI / 180) << r.out;
    }
}

// --- simulate --------------------------------------------------------------------------------------

TEST_F(CliTest, SimulateIsDeterministicPerSeed) {
  const std::string options = "--pairs 6 --seed 42 --noise 0.01";
  const auto truth_a = simulate("a", options);
  simulate("b", options);
  const auto truth_c = simulate("c", "--pairs 6 --seed 43 --noise 0.01");

  ASSERT_EQ(truth_a.size(), 7u);
  EXPECT_EQ(truth_a[0], (std::vector<std::string>{"id", "family", "dx", "dy", "dtheta", "movers"}));
  std::set<std::string> families;
  for (std::size_t i = 1; i < truth_a.size(); ++i) {
    ASSERT_EQ(truth_a[i].size(), 6u);
    families.insert(truth_a[i][1]);
    for (const char* side : {"_ref.pcd", "_cur.pcd"}) {
      const fs::path file = dir_ / "a" / (truth_a[i][0] + side);
      ASSERT_TRUE(fs::exists(file)) << file;
      pcl::PointCloud<pcl::PointXYZ> cloud;
      EXPECT_EQ(polarscan::io::loadScanPCD(file.string(), cloud).beam_count, 181u);
    }
  }
  EXPECT_EQ(families.size(), 5u) << "six pairs should cover all five default families";

  std::size_t compared = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "a")) {
    EXPECT_EQ(readFile(e.path()), readFile(dir_ / "b" / e.path().filename())) << e.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, 13u);
  EXPECT_NE(readFile(dir_ / "a" / "truth.tsv"), readFile(dir_ / "c" / "truth.tsv"));
}

TEST_F(CliTest, SimulateFollowsSensorAndGridOptions) {
  const std::vector<std::pair<std::string, std::size_t>> cases = {
      {"--sensor utm30lx", 1081}, {"--sensor lms200-361", 361}, {"--beams 91 --fov 90", 91}};
  for (const auto& c : cases) {
    const std::string name = "s" + std::to_string(c.second);
    const auto truth = simulate(name, "--pairs 1 --seed 1 --scenes office --binary " + c.first);
    ASSERT_EQ(truth.size(), 2u) << c.first;
    EXPECT_EQ(truth[1][1], "office");
    pcl::PointCloud<pcl::PointXYZ> cloud;
    const auto geometry = polarscan::io::loadScanPCD(path(name + "/" + truth[1][0] + "_ref.pcd"), cloud);
    EXPECT_EQ(geometry.beam_count, c.second) << c.first;
    EXPECT_NE(readFile(dir_ / name / (truth[1][0] + "_ref.pcd")).find("DATA binary"), std::string::npos);
  }
}

// --- convert ---------------------------------------------------------------------------------------

TEST_F(CliTest, ConvertCarmenExtractWritesOnePcdPerScan) {
  const fs::path log = fs::path(POLARSCAN_DATA_DIR) / "mit-csail" / "mit-csail_extract.clf";
  ASSERT_TRUE(fs::exists(log)) << log;
  std::size_t scans = 0;
  {
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);)
      for (const char* type : {"FLASER ", "ROBOTLASER1 ", "LASER_READING "}) scans += line.rfind(type, 0) == 0;
  }
  ASSERT_GT(scans, 0u);
  const CliResult r = run("convert " + log.string() + " --out " + path("out"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto pcds = filesWithExtension(dir_ / "out", ".pcd");
  EXPECT_EQ(pcds.size(), scans);
  const auto index = readTsv(dir_ / "out" / "scans.tsv");
  ASSERT_EQ(index.size(), scans + 1);
  EXPECT_EQ(index[0][0], "file");
  EXPECT_EQ(index[1][0], pcds.front().filename().string());
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_EQ(polarscan::io::loadScanPCD(pcds.front().string(), cloud).beam_count, 361u);
}

TEST_F(CliTest, ConvertRangesTextKeepsBeamsAndNoReturns) {
  writeFile(dir_ / "scans.txt",
            "# two scans of 5 beams, 45 degrees apart\n-1.5707963267948966 0.78539816339744828 0.1 10\n"
            "1 2 nan 3 inf\n\n1 0.05 1 1 12\n");
  const CliResult r = run("convert " + path("scans.txt") + " --out " + path("out"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto pcds = filesWithExtension(dir_ / "out", ".pcd");
  ASSERT_EQ(pcds.size(), 2u);
  const std::vector<std::vector<bool>> returns = {{true, true, false, true, false}, {true, false, true, true, false}};
  for (std::size_t s = 0; s < 2; ++s) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    const auto geometry = polarscan::io::loadScanPCD(pcds[s].string(), cloud);
    ASSERT_EQ(geometry.beam_count, 5u);
    EXPECT_NEAR(geometry.angle_min, -M_PI / 2, 1e-12);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(std::isfinite(cloud[i].x), returns[s][i]) << s << "," << i;
  }
  pcl::PointCloud<pcl::PointXYZ> first;
  polarscan::io::loadScanPCD(pcds[0].string(), first);
  EXPECT_NEAR(first[1].x, 2.0 * std::cos(-M_PI / 4), 1e-5);
  EXPECT_NEAR(first[1].y, 2.0 * std::sin(-M_PI / 4), 1e-5);
}

TEST_F(CliTest, ConvertRangesTextRejectsMalformedLines) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"-1.5 0.5 0.1\n1 2 3\n", ":1: header"},
      {"-1.5 0.5 0.1 10\n1 2 3\n1 2\n", ":3: scan 1: expected 3 ranges"},
      {"-1.5 0.5 0.1 10\n1 two 3\n", ":2: field 2"},
      {"-1.5 -0.5 0.1 10\n1 2 3\n", ":1: header: angle_increment"},
      // Fuzz findings: a NUL inside a number ended it for strtod; 9 beams of 0.8 rad span more than 360 deg.
      {std::string("-3.14\0\0" "159 0.795398 0 inf\n1 1\n", 30), ":1: field 1: expected a number"},
      {"-3.14159 0.795398 0 inf\n1 1 1 1 1 1 1 1 1\n", ":2: scan 0: 9 ranges on the header's grid"},
  };
  for (const auto& c : cases) {
    writeFile(dir_ / "bad.txt", c.first);
    const CliResult r = run("convert " + path("bad.txt") + " --out " + path("out"));
    EXPECT_EQ(r.status, 2) << c.first;
    EXPECT_NE(r.err.find(path("bad.txt") + c.second), std::string::npos) << r.err;
  }
}

TEST_F(CliTest, ConvertPcdAsciiBinaryRoundTripIsExact) {
  const auto truth = simulate("sim", "--pairs 1 --seed 5");
  const std::string ascii = path("sim/" + truth[1][0] + "_cur.pcd");
  ASSERT_EQ(run("convert " + ascii + " --out " + path("b.pcd") + " --binary").status, 0);
  ASSERT_EQ(run("convert " + path("b.pcd") + " --out " + path("a.pcd")).status, 0);
  EXPECT_NE(readFile(dir_ / "b.pcd").find("DATA binary"), std::string::npos);
  EXPECT_EQ(readFile(dir_ / "a.pcd"), readFile(ascii));
}

TEST_F(CliTest, ConvertBagWritesOnePcdPerLaserScan) {
  const fs::path bag = fs::path(POLARSCAN_SHARED_DATA_DIR) / "leg_tracker_people" / "demo_stationary_simple_environment.bag";
  POLARSCAN_REQUIRE_SHARED_FILE(bag);
  const CliResult r = run("convert --bag " + bag.string() + " --topic /scan --limit 3 --out " + path("out"));
  if (r.status == 2 && r.err.find("cannot read ROS bags") != std::string::npos)
    GTEST_SKIP() << "this build has no ROS bag support";
  ASSERT_EQ(r.status, 0) << r.err;
  const auto pcds = filesWithExtension(dir_ / "out", ".pcd");
  ASSERT_EQ(pcds.size(), 3u);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_EQ(polarscan::io::loadScanPCD(pcds[0].string(), cloud).beam_count, 512u);  // the bag's README
  EXPECT_EQ(readTsv(dir_ / "out" / "scans.tsv").size(), 4u);

  const CliResult wrong = run("convert --bag " + bag.string() + " --topic /nothing --out " + path("out2"));
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("/nothing"), std::string::npos) << wrong.err;
}

TEST_F(CliTest, ConvertEvalAndOdometrySayWhatTheLogSaturatesAt) {
  // A keyframe log of a corridor whose ends are out of range, where the scanner writes 30.0 (no listed code).
  std::ostringstream log;
  int saturated = 0;
  for (int k = 0; k < 12; ++k) {
    const std::string pose = std::to_string(0.5 * k) + " " + std::to_string(0.1 * std::sin(k)) + " 0";
    log << "ODOM " << pose << " 0 0 0 " << k << " host " << k << "\nFLASER 181";
    for (int i = 0; i < 181; ++i) {
      const double b = (i - 90) * M_PI / 180.0, wall = (b < 0 ? 2.0 : 3.0) / std::abs(std::sin(b));
      const bool open = std::abs(b) < 0.35 || wall > 29.0;
      saturated += open;
      log << ' ' << (open ? 30.0 : std::round(wall * 100.0) / 100.0);
    }
    log << ' ' << pose << ' ' << pose << ' ' << k << " host " << k << "\n";
  }
  writeFile(dir_ / "corridor.log", log.str());
  const std::string said = "30 m, a cluster of " + std::to_string(saturated) + " readings of 2172 at 30 m";

  const CliResult c = run("convert " + path("corridor.log") + " --out " + path("out"));
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("saturation: " + said), std::string::npos) << c.out;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  polarscan::io::loadScanPCD(path("out/scan_00000.pcd"), cloud);
  ASSERT_EQ(cloud.size(), 181u);
  EXPECT_TRUE(std::isnan(cloud[90].x));     // the open end: no return
  EXPECT_NEAR(cloud[0].y, -2.0, 1e-4);      // the right wall

  const CliResult e = run("eval --keyframes " + path("corridor.log") + " --methods psm");
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("\n# saturation: " + said), std::string::npos) << e.out;
  const auto json = parseJson(run("eval --keyframes " + path("corridor.log") + " --methods psm --json").out);
  EXPECT_EQ(json.get<std::string>("saturation.source"), "cluster");
  EXPECT_EQ(json.get<double>("saturation.value"), 30.0);

  const CliResult o = run("odometry --keyframes " + path("corridor.log") + " --out " + path("odometry"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("\nsaturation   " + said), std::string::npos) << o.out;
}

// --- eval and render ------------------------------------------------------------------------------

TEST_F(CliTest, EvalPerPairErrorsAndSuccessRatesFollowTheTruth) {
  const auto truth = simulate("ev", "--pairs 4 --seed 3");
  ASSERT_EQ(truth.size(), 5u);
  const CliResult r = run("eval --pairs " + path("ev") + " --methods psm,icp --json --per-pair " + path("ev.tsv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = parseJson(r.out);
  EXPECT_EQ(json.get<int>("pairs"), 4);

  const auto rows = readTsv(dir_ / "ev.tsv");
  ASSERT_EQ(rows.size(), 1u + 2u * 4u);  // header, then every pair for both methods
  std::map<std::string, std::pair<int, int>> ok_of_method;  // successes at 5 cm / 1 deg, pairs
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];  // id method x y theta converged match_us restore_us err_t err_theta
    const auto t = std::find_if(truth.begin() + 1, truth.end(), [&](const auto& tr) { return tr[0] == row[0]; });
    ASSERT_NE(t, truth.end()) << row[0];
    const double err_t = std::hypot(std::stod(row[2]) - std::stod((*t)[2]), std::stod(row[3]) - std::stod((*t)[3]));
    double err_r = std::fabs(std::remainder(std::stod(row[4]) - std::stod((*t)[4]), 2 * M_PI));
    EXPECT_NEAR(std::stod(row[8]), err_t, 1e-6) << row[0] << " " << row[1];
    EXPECT_NEAR(std::stod(row[9]), err_r, 1e-6) << row[0] << " " << row[1];
    auto& counts = ok_of_method[row[1]];
    counts.first += row[5] == "1" && err_t <= 0.05 && err_r <= M_PI / 180;
    counts.second += 1;
  }
  std::size_t checked = 0;
  for (const auto& summary : json.get_child("summaries")) {
    if (!summary.second.get<std::string>("family").empty()) continue;
    const auto counts = ok_of_method.at(summary.second.get<std::string>("method"));
    EXPECT_DOUBLE_EQ(summary.second.get<double>("success_rate.5cm/1deg"),
                     static_cast<double>(counts.first) / counts.second)
        << summary.second.get<std::string>("method");
    ++checked;
  }
  EXPECT_EQ(checked, 2u);

  const CliResult fig = run("render --per-pair " + path("ev.tsv") + " --out " + path("errors.svg"));
  ASSERT_EQ(fig.status, 0) << fig.err;
  const std::string svg = readFile(dir_ / "errors.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  for (const char* method : {"psm", "icp"}) EXPECT_NE(svg.find(method), std::string::npos) << method;
}

// --- bad input never loses a run (issue 8, docs/reliability.md) ---------------------------------------

TEST_F(CliTest, NearZeroReturnIsANoReturnAndTheMatchConverges) {
  const auto truth = simulate("sim", "--pairs 1 --seed 11 --scenes static --noise 0");
  ASSERT_EQ(truth.size(), 2u);
  const std::string id = truth[1][0];
  const std::string cur = path("sim/" + id + "_cur.pcd");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const polarscan::ScanGeometry geometry = polarscan::io::loadScanPCD(cur, cloud);
  // Dust on the window: two returns 3 mm from the sensor, on the opposite side of their beams.
  std::size_t dusted = 0;
  for (std::size_t i = geometry.beam_count / 2; i < geometry.beam_count && dusted < 2; ++i) {
    if (!std::isfinite(cloud[i].x)) continue;
    const double b = geometry.bearing(i);
    cloud[i].x = static_cast<float>(-0.003 * std::cos(b));
    cloud[i].y = static_cast<float>(-0.003 * std::sin(b));
    ++dusted;
  }
  ASSERT_EQ(dusted, 2u);
  polarscan::io::saveScanPCD(cur, cloud, geometry);
  const CliResult r = run("match " + path("sim/" + id + "_ref.pcd") + " " + cur + " --json --method psm");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto json = parseJson(r.out);
  EXPECT_EQ(json.get<std::string>("converged"), "true") << r.out;
  EXPECT_NEAR(json.get<double>("x"), std::stod(truth[1][2]), 0.02);
  EXPECT_NEAR(json.get<double>("y"), std::stod(truth[1][3]), 0.02);
  EXPECT_NEAR(json.get<double>("theta"), std::stod(truth[1][4]), 0.5 * M_PI / 180);
}

TEST_F(CliTest, EvalSkipsAnUnreadablePairScoresTheOthersAndExitsThree) {
  const auto truth = simulate("set", "--pairs 200 --seed 8");
  ASSERT_EQ(truth.size(), 201u);
  const std::string bad_id = truth[132][0];
  const std::string bad = path("set/" + bad_id + "_cur.pcd");
  writeFile(bad, "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 1\nPOINTS 3\n"
                 "DATA ascii\n1 2 0\n1 two 0\n");
  const CliResult r = run("eval --pairs " + path("set") + " --methods psm --json --per-pair " + path("per.tsv"));
  EXPECT_EQ(r.status, 3) << r.err;
  const auto json = parseJson(r.out);
  EXPECT_EQ(json.get<int>("pairs"), 199);
  EXPECT_EQ(json.get<int>("skipped"), 1);
  const auto& skipped = json.get_child("skipped_inputs");
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_EQ(skipped.front().second.get<std::string>("item"), bad_id);
  EXPECT_NE(skipped.front().second.get<std::string>("reason").find(bad), std::string::npos) << r.out;
  EXPECT_EQ(readTsv(dir_ / "per.tsv").size(), 1u + 199u);  // header, every readable pair scored
  for (const auto& summary : json.get_child("summaries")) {
    if (summary.second.get<std::string>("family").empty()) {
      EXPECT_EQ(summary.second.get<int>("pairs"), 199);
    }
  }

  const CliResult table = run("eval --pairs " + path("set") + " --methods psm --limit 140");
  EXPECT_EQ(table.status, 3);
  EXPECT_NE(table.out.find("1 skipped"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("# skipped " + bad_id + ": " + bad), std::string::npos) << table.out;
}

TEST_F(CliTest, EvalOnRelationsSkipsBadRelationAndLogLines) {
  const fs::path data = fs::path(POLARSCAN_DATA_DIR) / "mit-csail";
  std::string log = readFile(data / "mit-csail_extract.clf");
  std::string relations = readFile(data / "mit-csail_extract.relations");
  log.insert(log.find("\nFLASER") + 1, "FLASER 3 1.0 oops\n");
  relations.insert(0, "1 2 three\n");
  writeFile(dir_ / "log.clf", log);
  writeFile(dir_ / "log.relations", relations);
  const CliResult r = run("eval --log " + path("log.clf") + " --relations " + path("log.relations") +
                          " --methods psm --json --limit 3");
  EXPECT_EQ(r.status, 3) << r.err;
  const auto json = parseJson(r.out);
  EXPECT_EQ(json.get<int>("pairs"), 3);
  EXPECT_EQ(json.get<int>("skipped"), 2);
  std::set<std::string> items;
  for (const auto& k : json.get_child("skipped_inputs")) items.insert(k.second.get<std::string>("item"));
  EXPECT_EQ(items, (std::set<std::string>{"scan", "relation"}));
}

TEST_F(CliTest, ConvertThatFailsLeavesNoPartialOutput) {
  const std::string good = "FLASER 4 1 1 1 1 0 0 0 0 0 0 1.0 host 1.0\n";
  writeFile(dir_ / "bad.clf", good + good + "ODOM 0 0 0 0 0 0 1.5 host 1.5\n" + good + "FLASER 4 1 1 x 1\n");
  const CliResult r = run("convert " + path("bad.clf") + " --out " + path("out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path("bad.clf") + ":5:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "the directory convert created is gone again";
  // Into an existing directory: what was there stays, nothing of the failed run does (no hidden files).
  fs::create_directories(dir_ / "keep");
  writeFile(dir_ / "keep" / "notes.txt", "mine");
  EXPECT_EQ(run("convert " + path("bad.clf") + " --out " + path("keep")).status, 2);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir_ / "keep")) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"notes.txt"});
  // The same log without its bad line converts completely.
  writeFile(dir_ / "good.clf", good + good + "ODOM 0 0 0 0 0 0 1.5 host 1.5\n" + good);
  ASSERT_EQ(run("convert " + path("good.clf") + " --out " + path("keep")).status, 0);
  EXPECT_EQ(filesWithExtension(dir_ / "keep", ".pcd").size(), 3u);
  EXPECT_EQ(readTsv(dir_ / "keep" / "scans.tsv").size(), 4u);
  EXPECT_EQ(readTsv(dir_ / "keep" / "odometry.tsv").size(), 2u);
  for (const auto& e : fs::directory_iterator(dir_ / "keep"))
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary file left: " << e.path();
}

// --- scripts/main-job.sh ----------------------------------------------------------------------------

TEST_F(CliTest, MainJobPrintsEveryRelationAndMethodBesideTheTruth) {
  const fs::path repo = fs::path(POLARSCAN_DATA_DIR).parent_path();
  std::ifstream relations(repo / "data" / "mit-csail" / "mit-csail_extract.relations");
  std::size_t relation_count = 0;
  for (std::string line; std::getline(relations, line);)
    if (!line.empty() && line[0] != '#') ++relation_count;
  ASSERT_GT(relation_count, 1u);
  const CliResult r = shell("POLARSCAN=" + std::string(POLARSCAN_CLI) + " bash " + (repo / "scripts" / "main-job.sh").string());
  ASSERT_EQ(r.status, 0) << r.err;
  // One row per relation: "<n> <t1>-<t2>" then "err_t / err_theta" for odometry, psm, psm+linear, icp.
  std::istringstream out(r.out);
  std::size_t rows = 0;
  for (std::string line; std::getline(out, line);) {
    std::istringstream row(line);
    std::size_t n = 0;
    std::string id;
    if (!(row >> n >> id) || id.find('-') == std::string::npos || n != rows + 1) continue;
    ++rows;
    for (int method = 0; method < 4; ++method) {
      double err_t = -1, err_r = -1;
      std::string slash;
      row >> err_t >> slash >> err_r;
      ASSERT_EQ(slash, "/") << line;
      EXPECT_GE(err_t, 0.0) << line;
      EXPECT_GE(err_r, 0.0) << line;
      row >> std::ws;
      if (row.peek() == '*') row.get();
    }
  }
  EXPECT_EQ(rows, relation_count) << r.out;
  for (const std::string method : {"odometry", "psm ", "psm+linear", "icp "})
    EXPECT_NE(r.out.find("\n" + method), std::string::npos) << method << " summary row missing:\n" << r.out;
}

// --- restore ---------------------------------------------------------------------------------------

/** \brief A wall 2 m ahead with a person's leg (a 7 cm half-width bump at 1.2 m) in front of it. */
/** Half the bearing span of the person in occludedWall() [rad]: 0.14 rad covers 8 beams of 1 deg, inside
  * the paper's Eq. (13) bounds c1 N = 6.3 and c2 N = 11.2 at 181 beams, so the person is a target. */
constexpr double kPersonHalfSpan = 0.07;

/** The wall x = 2 m seen over 181 beams of 1 deg from -90 deg, a person at 1.2 m around bearing 0.2 rad. */
std::vector<double> occludedWall(std::size_t beams, double increment, bool person = true) {
  std::vector<double> ranges(beams);
  for (std::size_t i = 0; i < beams; ++i) {
    const double b = -M_PI / 2 + static_cast<double>(i) * increment;
    ranges[i] = std::abs(std::cos(b)) > 0.3 ? 2.0 / std::cos(b) : std::nan("");
    if (ranges[i] > 8.0) ranges[i] = std::nan("");
    if (person && std::abs(b - 0.2) < kPersonHalfSpan) ranges[i] = 1.2;
  }
  return ranges;
}

TEST_F(CliTest, RestoreWritesScanWithSameBeamsAndSvg) {
  const std::size_t beams = 181;
  const double increment = M_PI / 180;
  const std::vector<double> with_person = occludedWall(beams, increment);
  const std::vector<double> wall = occludedWall(beams, increment, false);
  writeFile(dir_ / "in.pcd", scanPcd(with_person, -M_PI / 2, increment));
  for (const std::string options : {"", "--interpolation cartesian --segmentation distance", "--interpolation polynomial"}) {
    const CliResult r = run("restore " + path("in.pcd") + " " + path("out.pcd") + " --svg " + path("fig.svg") + " " + options);
    ASSERT_EQ(r.status, 0) << options << ": " << r.err;
    pcl::PointCloud<pcl::PointXYZ> cloud;
    const auto geometry = polarscan::io::loadScanPCD(path("out.pcd"), cloud);
    EXPECT_EQ(geometry.beam_count, beams);
    ASSERT_EQ(cloud.size(), beams);
    // The person's 8 beams are one size target (Eq. 13), restored onto the wall: on a straight wall every
    // interpolation is exact up to the PCD's text precision (1e-4 m is generous for 8 digits); every other
    // beam keeps its measurement.
    EXPECT_NE(r.out.find("targets 1\n"), std::string::npos) << options << ": " << r.out;
    EXPECT_NE(r.out.find("restored points 8\n"), std::string::npos) << options << ": " << r.out;
    for (std::size_t i = 0; i < beams; ++i) {
      if (std::isnan(wall[i])) continue;
      EXPECT_NEAR(std::hypot(cloud[i].x, cloud[i].y), wall[i], 1e-4)
          << options << ": beam " << i << (with_person[i] != wall[i] ? " (person)" : "");
    }
    const std::string svg = readFile(dir_ / "fig.svg");
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    fs::remove(dir_ / "out.pcd");
    fs::remove(dir_ / "fig.svg");
  }
}

TEST_F(CliTest, RestoreMovedTargetsPutsTheWallBackBehindThePerson) {
  // IN: the wall x = 2 m with a person at 1.2 m in front of it (bearings 0.2 +- 0.07 rad); OTHER: the same
  // place a moment later, the person gone. The person's beams are the moved targets, restored onto the wall.
  const std::size_t beams = 181;
  const double increment = M_PI / 180;
  const std::vector<double> with_person = occludedWall(beams, increment);
  const std::vector<double> wall = occludedWall(beams, increment, false);
  writeFile(dir_ / "in.pcd", scanPcd(with_person, -M_PI / 2, increment));
  writeFile(dir_ / "other.pcd", scanPcd(wall, -M_PI / 2, increment));
  const CliResult r = run("restore " + path("in.pcd") + " " + path("out.pcd") + " --targets moved --other " +
                          path("other.pcd") + " --interpolation cartesian --svg " + path("fig.svg"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("moved"), std::string::npos) << r.out;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  polarscan::io::loadScanPCD(path("out.pcd"), cloud);
  ASSERT_EQ(cloud.size(), beams);
  std::size_t person = 0;
  for (std::size_t i = 0; i < beams; ++i) {
    if (std::isnan(with_person[i])) continue;
    const double range = std::hypot(cloud[i].x, cloud[i].y);
    person += with_person[i] != wall[i];
    // Person beams go back onto the wall (Cartesian chord of a straight wall: exact up to float PCD text);
    // every other beam keeps its measurement.
    EXPECT_NEAR(range, wall[i], 1e-4) << "beam " << i << (with_person[i] != wall[i] ? " (person)" : "");
  }
  EXPECT_GE(person, 6u);
  EXPECT_NE(readFile(dir_ / "fig.svg").find("#c000c0"), std::string::npos) << "moved returns not drawn";
  // --targets moved needs the other scan; --other without it is a usage error.
  EXPECT_EQ(run("restore " + path("in.pcd") + " " + path("out2.pcd") + " --targets moved").status, 2);
  EXPECT_EQ(run("restore " + path("in.pcd") + " " + path("out2.pcd") + " --other " + path("other.pcd")).status, 2);
  EXPECT_EQ(run("restore " + path("in.pcd") + " " + path("out2.pcd") + " --targets all").status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out2.pcd"));
}

TEST_F(CliTest, MatchMovedTargetsOnAHallPairIsScoredAgainstTheTruth) {
  const auto truth = simulate("sim", "--pairs 3 --seed 5 --scenes hall");
  ASSERT_EQ(truth.size(), 4u);
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const std::string id = truth[k][0];
    const CliResult r = run("match " + path("sim/" + id + "_ref.pcd") + " " + path("sim/" + id + "_cur.pcd") +
                            " --json --method psm+moved");
    ASSERT_EQ(r.status, 0) << id << ": " << r.err << r.out;
    const auto json = parseJson(r.out);
    EXPECT_EQ(json.get<std::string>("targets", ""), "moved") << r.out;
    // The evaluation's success bounds, 5 cm and 1 deg, against the simulator's truth.
    const double dx = json.get<double>("x") - std::stod(truth[k][2]), dy = json.get<double>("y") - std::stod(truth[k][3]);
    EXPECT_LT(std::hypot(dx, dy), 0.05) << id << ": " << r.out;
    EXPECT_LT(std::abs(json.get<double>("theta") - std::stod(truth[k][4])), M_PI / 180) << id << ": " << r.out;
  }
}

TEST_F(CliTest, MatchRangeAndSensorOptionsAreCheckedByName) {
  const auto truth = simulate("sim", "--pairs 1 --seed 3 --scenes static");
  const std::string pair = path("sim/" + truth[1][0] + "_ref.pcd") + " " + path("sim/" + truth[1][0] + "_cur.pcd");
  for (const std::string ok : {"--max-range reference", "--max-range none", "--max-range 12.5", "--sensor utm30lx-181"})
    EXPECT_EQ(run("match " + pair + " " + ok).status, 0) << ok;
  for (const std::string bad : {"--max-range far", "--max-range 0.05", "--sensor lidar", "--targets some"}) {
    const CliResult r = run("match " + pair + " " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
  }
}

TEST_F(CliTest, RestoreBadInputExitsTwo) {
  writeFile(dir_ / "in.pcd", scanPcd(occludedWall(181, M_PI / 180), -M_PI / 2, M_PI / 180));
  EXPECT_EQ(run("restore " + path("missing.pcd") + " " + path("out.pcd")).status, 2);
  EXPECT_EQ(run("restore " + path("in.pcd") + " " + path("out.pcd") + " --interpolation cubic").status, 2);
  EXPECT_EQ(run("restore " + path("in.pcd") + " " + path("out.pcd") + " --segmentation kmeans").status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out.pcd"));
}

// --- parameters: flags, --config, `polarscan params` (issue 10) ------------------------------------

/** \brief The per-pair TSV without its time columns (match_us, restore_us). */
std::vector<std::vector<std::string>> withoutTimes(std::vector<std::vector<std::string>> rows) {
  for (auto& row : rows) row.erase(row.begin() + 6, row.begin() + 8);
  return rows;
}

TEST_F(CliTest, ParamsOutputFedBackAsConfigGivesTheSameResults) {
  const std::string flags =
      "--sensor lms200-361 --max-range 12 --stop-count 2 --breakpoint-distance 0.2 --c1 0.02 --moved-min-margin 0.15";
  const CliResult params = run("params " + flags);
  ASSERT_EQ(params.status, 0) << params.err;
  EXPECT_NE(params.out.find("  max_range: 12 "), std::string::npos) << params.out;
  EXPECT_NE(params.out.find("  orientation_window: 40 "), std::string::npos) << params.out;  // preset, resolved
  writeFile(dir_ / "p.yaml", params.out);
  const CliResult again = run("params --config " + path("p.yaml"));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.out, params.out);

  const std::string data = POLARSCAN_DATA_DIR "/mit-csail/pairs";
  const std::string pair = data + "/mit-csail_00008_ref.pcd " + data + "/mit-csail_00008_cur.pcd";
  const CliResult by_flags = run("match " + pair + " --json " + flags);
  const CliResult by_file = run("match " + pair + " --json --config " + path("p.yaml"));
  const CliResult by_default = run("match " + pair + " --json");
  ASSERT_EQ(by_flags.status, 0) << by_flags.err;
  ASSERT_EQ(by_file.status, 0) << by_file.err;
  const auto a = parseJson(by_flags.out), b = parseJson(by_file.out), c = parseJson(by_default.out);
  for (const char* key : {"x", "y", "theta", "converged", "iterations"})
    EXPECT_EQ(a.get<std::string>(key), b.get<std::string>(key)) << key;
  EXPECT_NE(a.get<std::string>("x"), c.get<std::string>("x"));  // the parameters did change the match

  ASSERT_EQ(run("eval --pairs " + data + " --methods psm,psm+linear,psm+moved --per-pair " + path("f.tsv") + " " + flags).status, 0);
  ASSERT_EQ(run("eval --pairs " + data + " --methods psm,psm+linear,psm+moved --per-pair " + path("c.tsv") + " --config " +
                path("p.yaml")).status, 0);
  EXPECT_EQ(withoutTimes(readTsv(dir_ / "f.tsv")), withoutTimes(readTsv(dir_ / "c.tsv")));
}

TEST_F(CliTest, FlagsWinOverTheConfigFile) {
  writeFile(dir_ / "c.yaml", "psm:\n  max_range: 12\nrestoration:\n  interpolation: cartesian\n");
  const CliResult r = run("params --config " + path("c.yaml") + " --max-range 20");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("  max_range: 20 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  interpolation: cartesian "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  orientation_window: 0 "), std::string::npos) << r.out;  // no sensor: preset stays 0
}

TEST_F(CliTest, BadParametersNameTheKeyUnitAndRange) {
  writeFile(dir_ / "in.pcd", scanPcd(occludedWall(181, M_PI / 180), -M_PI / 2, M_PI / 180));
  writeFile(dir_ / "key.yaml", "psm:\n  max_range: 12\n  stop_cout: 2\n");
  writeFile(dir_ / "value.yaml", "restoration:\n  gradient_threshold: 4\n");
  const std::string in = path("in.pcd");
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"match " + in + " " + in + " --max-error -1", {"--max-error", "psm.max_error", "unit m", "> 0"}},
      {"match " + in + " " + in + " --median-window 4", {"--median-window", "unit beams", "odd, 1 to 15"}},
      {"eval --pairs " POLARSCAN_DATA_DIR "/mit-csail/pairs --stop-rotation x", {"--stop-rotation", "not a number", "unit rad"}},
      {"restore " + in + " " + path("o.pcd") + " --range-noise -1", {"--range-noise", "unit m", ">= 0"}},
      {"match " + in + " " + in + " --config " + path("key.yaml"), {"key.yaml:3", "psm.stop_cout", "stop_count"}},
      {"restore " + in + " " + path("o.pcd") + " --config " + path("value.yaml"),
       {"value.yaml:2", "restoration.gradient_threshold", "unit rad", "(0, pi]"}},
      {"params --config " + path("missing.yaml"), {"missing.yaml"}},
      {"params --sensor kinect", {"--sensor", "utm30lx-181"}}};
  for (const auto& [command, words] : cases) {
    const CliResult r = run(command);
    EXPECT_EQ(r.status, 2) << command;
    for (const auto& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << command << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o.pcd"));
}

}  // namespace
