// AtomicFile and the PCD writer: a file appears complete or not at all.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <pcl/point_types.h>

#include <polarscan/io/atomic_file.h>
#include <polarscan/io/scan_pcd.h>

namespace polarscan {
namespace io {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("polarscan_atomic_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {})); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, NothingAtThePathUntilCommitted) {
  const fs::path path = dir_ / "out.tsv";
  {
    AtomicFile file(path.string());
    file.stream() << "a\tb\n";
    EXPECT_FALSE(fs::exists(path));
    EXPECT_EQ(entries(), 1u);  // the temporary file
    file.commit();
  }
  EXPECT_EQ(read(path), "a\tb\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, AnUncommittedFileLeavesNothingAndKeepsTheOldContent) {
  const fs::path path = dir_ / "out.tsv";
  std::ofstream(path) << "old\n";
  {
    AtomicFile file(path.string());
    file.stream() << "half a ta";
  }  // an exception unwinding past it, say
  EXPECT_EQ(read(path), "old\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, UnwritableDirectoryIsAFormatErrorNamingThePath) {
  const std::string path = (dir_ / "missing" / "out.tsv").string();
  try {
    AtomicFile file(path);
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), path);
  }
}

TEST_F(AtomicFileTest, FailedPcdWriteLeavesNoFile) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back(pcl::PointXYZ(1.f, 0.f, 0.f));
  cloud.push_back(pcl::PointXYZ(0.f, 1.f, 0.f));
  const ScanGeometry bad;  // invalid grid: rejected before anything is written
  EXPECT_THROW(saveScanPCD((dir_ / "a.pcd").string(), cloud, bad), ScanModelError);
  EXPECT_EQ(entries(), 0u);
  ScanGeometry g;
  g.angle_min = 0.0;
  g.angle_increment = M_PI / 2;
  g.beam_count = 2;
  saveScanPCD((dir_ / "a.pcd").string(), cloud, g);
  EXPECT_EQ(entries(), 1u);  // no temporary file left next to it
  pcl::PointCloud<pcl::PointXYZ> back;
  EXPECT_EQ(loadScanPCD((dir_ / "a.pcd").string(), back), g);
}

}  // namespace
}  // namespace io
}  // namespace polarscan
