// GMapping keyframe logs as `polarscan eval --keyframes` reads them: bad lines skipped, keyframes with
// finite poses and FLASER scans on their grid, and the evaluation pairs built from them.
#include <cmath>

#include <polarscan/evaluation/datasets.h>
#include <polarscan/io/keyframes.h>

#include "fuzz_support.h"

using namespace polarscan;

namespace {
bool finite(const io::Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }
bool bounded(const io::Pose2D& p) { return std::abs(p.x) < 1e12 && std::abs(p.y) < 1e12 && std::abs(p.theta) < 1e12; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeInputFile(data, size, ".gfs");
  try {
    io::KeyframeReader reader(path);
    io::Keyframe keyframe;
    std::vector<io::Keyframe> keyframes;
    std::size_t errors = 0;
    for (bool more = true; more && keyframes.size() < 64;) {
      try {
        more = reader.next(keyframe);
        if (more) keyframes.push_back(keyframe);
      } catch (const io::FormatError& e) {
        POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
        POLARSCAN_FUZZ_CHECK(++errors <= size + 1, "the reader moves on after a bad line");
      }
    }
    evaluation::LoadStats stats;
    const auto pairs = evaluation::keyframePairs(keyframes, 0, &stats);
    POLARSCAN_FUZZ_CHECK(pairs.size() == (keyframes.empty() ? 0 : keyframes.size() - 1), "one pair per step");
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      fuzz::checkBeamLayout(*pairs[k].current, keyframes[k + 1].scan.scan.ranges.size());
      POLARSCAN_FUZZ_CHECK(finite(keyframes[k + 1].corrected) && finite(keyframes[k + 1].odometry),
                           "the reader rejects non-finite poses");
      POLARSCAN_FUZZ_CHECK(pairs[k].truth.allFinite() || !bounded(keyframes[k].corrected) ||
                               !bounded(keyframes[k + 1].corrected),
                           "finite truth between bounded poses");
    }
  } catch (const io::FormatError&) {  // empty file
  }
  return 0;
}
