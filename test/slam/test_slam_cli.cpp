// `polarscan odometry`, `polarscan slam` and `polarscan eval --trajectory` as a user runs them: the files they
// write, what eval reads back, and clear errors for bad input.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include <polarscan/slam/trajectory.h>

namespace fs = std::filesystem;

namespace {

const std::string kData = POLARSCAN_DATA_DIR;

struct CliRun {
  int status = -1;
  std::string output;  ///< stdout and stderr
};

/** \brief Runs `polarscan ARGS` through the shell, stderr into stdout. */
CliRun polarscan(const std::string& args) {
  CliRun r;
  FILE* pipe = ::popen((std::string(POLARSCAN_CLI) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = ::pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("polarscan_test_slam_cli_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SlamCli, SlamWritesTrajectoriesAndMapsThatEvalReads) {
  const fs::path out = scratch("mit");
  const CliRun r = polarscan("slam " + kData + "/mit-csail/mit-csail_extract.clf --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("loop search"), std::string::npos) << r.output;
  const polarscan::slam::Trajectory t = polarscan::slam::readTrajectoryTsv((out / "trajectory.tsv").string());
  ASSERT_EQ(t.poses.size(), 60u);
  // The first scan sits at the log's first odometry pose (FLASER line 605 of the log).
  EXPECT_NEAR(t.times.front(), 1134864758.137, 1e-3);
  for (const char* file : {"trajectory.tum", "map.pgm", "map.yaml", "map.png", "map.svg"})
    EXPECT_GT(fs::file_size(out / file), 0u) << file;
  EXPECT_EQ(slurp(out / "map.pgm").substr(0, 3), "P5\n");
  EXPECT_NE(slurp(out / "map.yaml").find("image: map.pgm"), std::string::npos);
  EXPECT_NE(slurp(out / "map.svg").find("<svg"), std::string::npos);

  const CliRun e = polarscan("eval --trajectory " + (out / "trajectory.tsv").string() + " --relations " + kData +
                          "/mit-csail/mit-csail_extract.relations --json");
  ASSERT_EQ(e.status, 0) << e.output;
  EXPECT_NE(e.output.find("\"count\":31"), std::string::npos) << e.output;
}

TEST(SlamCli, OdometryOnAKeyframeLogAndItsAte) {
  const fs::path out = scratch("radish");
  const std::string log = kData + "/radish-corrected/csail-corrected_extract.log.gz";
  const CliRun r = polarscan("odometry --keyframes " + log + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
  const CliRun e = polarscan("eval --trajectory " + (out / "trajectory.tsv").string() + " --keyframes " + log);
  ASSERT_EQ(e.status, 0) << e.output;
  EXPECT_NE(e.output.find("ate_rmse_m"), std::string::npos) << e.output;
  EXPECT_NE(e.output.find("20 of 20 keyframes"), std::string::npos) << e.output;
}

TEST(SlamCli, BadInputIsNamed) {
  const fs::path out = scratch("bad");
  CliRun r = polarscan("slam " + (out / "absent.clf").string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("absent.clf"), std::string::npos) << r.output;
  r = polarscan("odometry " + kData + "/mit-csail/mit-csail_extract.clf --bag x.bag --topic /scan --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("exactly one of"), std::string::npos) << r.output;
  r = polarscan("odometry " + kData + "/mit-csail/mit-csail_extract.clf --keyframe-distance -1 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("keyframe_distance"), std::string::npos) << r.output;
  r = polarscan("odometry " + kData + "/mit-csail/mit-csail_extract.clf");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;

  const fs::path bad = out / "bad.tsv";
  std::ofstream(bad) << "# t x y theta\n1 0 0 0\n2 0 zero 0\n";
  r = polarscan("eval --trajectory " + bad.string() + " --relations " + kData + "/mit-csail/mit-csail_extract.relations");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(bad.string() + ":3"), std::string::npos) << r.output;
  r = polarscan("eval --trajectory " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--relations"), std::string::npos) << r.output;
}

}  // namespace
