// The project's claims as tests (issue 7): on a fixed, seeded simulated set that the README's tables do
// not use (seed 3), the robust pipeline beats PSM alone on the dynamic pairs and loses no static pair; in
// front of PCL's ICP it beats ICP alone on the dynamic pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/evaluation/method_runner.h>
#include <polarscan/simulation/pair_generator.h>

namespace polarscan {
namespace evaluation {
namespace {

// The evaluation's success bounds.
constexpr double kSuccessTranslation = 0.05;
constexpr double kSuccessRotation = M_PI / 180.0;
// Pairs per family: 24 x 5 families, so that one pair is about 1 % of the dynamic ones.
constexpr std::size_t kPairsPerFamily = 24;

struct Score {
  int dynamic_ok = 0, static_ok = 0;
  std::map<std::string, bool> ok;  ///< per pair id
};

/** Runs `method` on the first 5 x kPairsPerFamily pairs of seed 3 (181 beams over 180 deg, 1 cm noise). */
Score score(const std::string& method) {
  simulation::PairGeneratorConfig config;
  config.seed = 3;
  const simulation::PairGenerator generator(config);
  MethodRunner runner(parseMethod(method));
  Score s;
  for (std::size_t i = 0; i < 5 * kPairsPerFamily; ++i) {
    const simulation::ScanPair pair = generator.generate(i);
    ScanCloud reference, current;
    fromPolarScan(pair.reference, reference);
    fromPolarScan(pair.current, current);
    const MatchOutcome outcome = runner.match(reference, current, Eigen::Vector3d::Zero());
    const bool ok = outcome.converged &&
                    std::hypot(outcome.pose.x() - pair.truth.x, outcome.pose.y() - pair.truth.y) < kSuccessTranslation &&
                    std::abs(std::remainder(outcome.pose.z() - pair.truth.theta, 2.0 * M_PI)) < kSuccessRotation;
    s.ok[pair.id] = ok;
    (pair.family == simulation::SceneFamily::kStatic ? s.static_ok : s.dynamic_ok) += ok;
  }
  return s;
}

TEST(SystemClaims, TheRobustPipelineBeatsPsmOnDynamicPairsAndLosesNoStaticPair) {
  const Score psm = score("psm");
  for (const std::string method : {"psm+moved", "psm+linear+moved"}) {
    const Score robust = score(method);
    std::printf("dynamic %d -> %d, static %d -> %d of %zu each (psm -> %s)\n", psm.dynamic_ok, robust.dynamic_ok,
                psm.static_ok, robust.static_ok, 4 * kPairsPerFamily, method.c_str());
    // Beats: strictly more dynamic pairs within 5 cm / 1 deg than PSM alone.
    EXPECT_GT(robust.dynamic_ok, psm.dynamic_ok) << method;
    // Loses no static pair: every static pair PSM solves, the pipeline solves.
    for (const auto& [id, ok] : psm.ok)
      if (ok && id.rfind("static", 0) == 0) {
        EXPECT_TRUE(robust.ok.at(id)) << method << " lost " << id;
      }
  }
}

TEST(SystemClaims, InFrontOfIcpTheDetectionBeatsIcpAloneOnDynamicPairs) {
  const Score icp = score("icp");
  const Score robust = score("icp+moved");
  std::printf("dynamic %d -> %d, static %d -> %d (icp -> icp+moved)\n", icp.dynamic_ok, robust.dynamic_ok,
              icp.static_ok, robust.static_ok);
  EXPECT_GT(robust.dynamic_ok, icp.dynamic_ok);
}

}  // namespace
}  // namespace evaluation
}  // namespace polarscan
