// What every harness shares: the input as a file (the readers take paths), and the invariant check.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <pcl/point_cloud.h>

namespace polarscan {
namespace fuzz {

/** \brief Aborts with a message when an invariant is broken: libFuzzer reports it as a crash. */
#define POLARSCAN_FUZZ_CHECK(condition, what)                                                   \
  do {                                                                                          \
    if (!(condition)) {                                                                         \
      std::fprintf(stderr, "invariant broken at %s:%d: %s (%s)\n", __FILE__, __LINE__, what,   \
                   #condition);                                                                 \
      std::abort();                                                                             \
    }                                                                                           \
  } while (0)

/** \brief A file of this process under /tmp, removed at exit. */
class ScratchFile {
 public:
  explicit ScratchFile(const char* extension)
      : path_("/tmp/polarscan_fuzz_" + std::to_string(::getpid()) + extension) {}
  ~ScratchFile() { std::remove(path_.c_str()); }
  /** \brief Writes `data` to the file (replacing it) and returns its path. */
  const std::string& write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::string path_;
};

/** \brief The fuzz input as a file (the readers take a path); one file per process and extension. */
inline const std::string& writeInputFile(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const ScratchFile file(extension);
  return file.write(data, size);
}

/** \brief The output layout of the scan model: one point per beam, width = N, height = 1. */
template <typename PointT>
void checkBeamLayout(const pcl::PointCloud<PointT>& cloud, std::size_t beams) {
  POLARSCAN_FUZZ_CHECK(cloud.size() == beams, "one point per beam");
  POLARSCAN_FUZZ_CHECK(cloud.width == beams && cloud.height == 1, "width = N, height = 1");
}

}  // namespace fuzz
}  // namespace polarscan
