// `polarscan odometry`, `polarscan slam` and `polarscan eval --trajectory` as a user runs them: the files they
// write, what eval reads back, and clear errors for bad input.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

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
  EXPECT_EQ(r.output.find("scans/s"), std::string::npos) << "--quiet: no summary";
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

/** \brief The bundled csail keyframe extract (20 keyframes, every timestamp 1.13486e+09) as a plain log, the
  * FLASER timestamps replaced by `time(k)` for keyframe k (ODOM lines as they are). */
fs::path keyframeLogTimed(const fs::path& dir, const std::string& name, double (*time)(std::size_t)) {
  gzFile in = gzopen((kData + "/radish-corrected/csail-corrected_extract.log.gz").c_str(), "rb");
  EXPECT_NE(in, nullptr);
  const fs::path path = dir / name;
  std::ofstream out(path);
  std::vector<char> buffer(1 << 16);
  std::size_t keyframe = 0;
  while (in && gzgets(in, buffer.data(), static_cast<int>(buffer.size()))) {
    std::istringstream line(buffer.data());
    std::vector<std::string> fields{std::istream_iterator<std::string>(line), std::istream_iterator<std::string>()};
    if (!fields.empty() && fields[0] == "FLASER") {
      // FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp
      const std::size_t n = std::stoul(fields[1]);
      fields[n + 8] = fields[n + 10] = std::to_string(time(keyframe++));
      for (const std::string& f : fields) out << f << ' ';
      out << '\n';
    } else {
      out << buffer.data();
    }
  }
  if (in) gzclose(in);
  EXPECT_EQ(keyframe, 20u);
  return path;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/** \brief The data lines of a trajectory file, each split into its numbers. */
std::vector<std::vector<double>> numbers(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string text;
  while (std::getline(in, text)) {
    if (text.empty() || text[0] == '#') continue;
    std::istringstream line(text);
    rows.emplace_back(std::istream_iterator<double>(line), std::istream_iterator<double>());
  }
  return rows;
}

TEST(SlamCli, KeyframeLogWhoseTimestampsAreAllEqual) {
  // Each of the extract's 20 keyframes is stamped 1.13486e+09: time says nothing, scan order is the key.
  const fs::path out = scratch("equal");
  const std::string log = kData + "/radish-corrected/csail-corrected_extract.log.gz";
  const CliRun r = polarscan("odometry --keyframes " + log + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count(r.output, "scan order is used"), 1u) << "said once: " << r.output;
  EXPECT_NE(r.output.find("19 of 20 scans repeat"), std::string::npos) << r.output;
  const auto tsv = numbers(out / "trajectory.tsv");
  ASSERT_EQ(tsv.size(), 20u);
  for (std::size_t i = 0; i < tsv.size(); ++i) {
    ASSERT_EQ(tsv[i].size(), 5u) << "t x y theta scan";
    EXPECT_NEAR(tsv[i][0], 1.13486e9, 1e-3) << "the log's own time";
    EXPECT_EQ(tsv[i][4], static_cast<double>(i)) << "the scan index";
  }
  // TUM readers need strictly increasing times: the scan index stands in, and the header says so.
  const auto tum = numbers(out / "trajectory.tum");
  ASSERT_EQ(tum.size(), 20u);
  for (std::size_t i = 0; i < tum.size(); ++i) EXPECT_EQ(tum[i][0], static_cast<double>(i));
  EXPECT_NE(slurp(out / "trajectory.tum").find("timestamp = the scan index"), std::string::npos);

  const CliRun e = polarscan("eval --trajectory " + (out / "trajectory.tsv").string() + " --keyframes " + log);
  ASSERT_EQ(e.status, 0) << e.output;
  EXPECT_NE(e.output.find("20 of 20 keyframes, paired by scan index"), std::string::npos) << e.output;
}

TEST(SlamCli, KeyframeLogWhoseTimestampsStepBack) {
  // Distinct times that go back twice: slam must run in scan order, write a trajectory that eval reads
  // (it once refused its own output: "time ... is before the previous line's") and pair it by scan index.
  const fs::path out = scratch("back");
  const fs::path log = keyframeLogTimed(out, "back.log", [](std::size_t k) {
    return 500.0 + static_cast<double>(k) - (k >= 7 ? 10.0 : 0.0) - (k >= 14 ? 10.0 : 0.0);
  });
  const CliRun r = polarscan("slam --keyframes " + log.string() + " --out " + (out / "slam").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count(r.output, "scan order is used"), 1u) << r.output;
  EXPECT_NE(r.output.find("2 go back"), std::string::npos) << r.output;
  const CliRun e = polarscan("eval --trajectory " + (out / "slam/trajectory.tsv").string() + " --keyframes " +
                             log.string() + " --json");
  ASSERT_EQ(e.status, 0) << e.output;
  EXPECT_NE(e.output.find("\"poses\":20"), std::string::npos) << e.output;
  EXPECT_NE(e.output.find("by scan index"), std::string::npos) << e.output;

  // The same keyframes stamped all alike give the same trajectory: the times no longer enter it.
  const CliRun same = polarscan("slam --keyframes " + kData + "/radish-corrected/csail-corrected_extract.log.gz --out " +
                                (out / "equal").string());
  ASSERT_EQ(same.status, 0) << same.output;
  const auto back = numbers(out / "slam/trajectory.tsv"), equal = numbers(out / "equal/trajectory.tsv");
  ASSERT_EQ(back.size(), equal.size());
  for (std::size_t i = 0; i < back.size(); ++i)
    for (std::size_t c = 1; c < 5; ++c) EXPECT_EQ(back[i][c], equal[i][c]) << "line " << i << " column " << c;
  // A trajectory file of before the scan index column, with those times, is read and paired by line order.
  const fs::path old = out / "old.tsv";
  std::ofstream file(old);
  file << "# t x y theta\n";
  for (const auto& row : back) file << row[0] << ' ' << row[1] << ' ' << row[2] << ' ' << row[3] << '\n';
  file.close();
  const CliRun o = polarscan("eval --trajectory " + old.string() + " --keyframes " + log.string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("paired by line order"), std::string::npos) << o.output;
}

}  // namespace
