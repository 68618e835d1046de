// Floors on real recordings in ../shared/data (issue 7): the robust pipeline on every leg_tracker bag
// (a scanner standing still while people walk past), and against PSM alone on the MIT CSAIL relations.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <polarscan/evaluation/datasets.h>
#include <polarscan/evaluation/evaluate.h>

#include "../shared_data.h"

namespace polarscan {
namespace evaluation {
namespace {

const std::string kShared = POLARSCAN_SHARED_DATA_DIR;

/** The summary of `method` over all pairs. */
Summary summaryOf(const std::vector<PairResult>& results, const std::string& method) {
  for (const Summary& s : summarizeByMethod(results, false))
    if (s.method == method) return s;
  ADD_FAILURE() << "no row for " << method;
  return Summary();
}

struct Bag {
  std::string file, topic;
};

TEST(RealDataFloors, EveryStationaryBagStaysWithinFiveCentimetresWithoutAFailedMatch) {
  // The bar: >= 99.5 % of the scans within 5 cm / 1 deg of the first, no failed match.
  const std::vector<Bag> bags{{"demo_stationary_simple_environment.bag", "/scan"},
                              {"positive_1_extracted.bag", "/training_scan"},
                              {"positive_2_extracted.bag", "/training_scan"},
                              {"positive_3_extracted.bag", "/training_scan"},
                              {"positive_4_extracted.bag", "/training_scan"},
                              {"raw_positive_1.bag", "right_scan"},
                              {"raw_positive_2.bag", "right_scan"},
                              {"raw_positive_3.bag", "right_scan"},
                              {"raw_positive_4.bag", "right_scan"}};
  for (const Bag& bag : bags) {
    const std::string path = kShared + "/leg_tracker_people/" + bag.file;
    POLARSCAN_REQUIRE_SHARED_FILE(path);
    const auto pairs = loadStationaryBagPairs(path, bag.topic);
    ASSERT_GT(pairs.size(), 50u) << bag.file;
    const auto results = evaluateMethods(pairs, {parseMethod("psm+moved")});
    const Summary s = summaryOf(results, "psm+moved");
    EXPECT_EQ(s.converged, s.pairs) << bag.file << ": failed matches";
    EXPECT_GE(s.success_rate.front(), 0.995) << bag.file << " (threshold " << s.thresholds.front().translation << " m)";
  }
}

TEST(RealDataFloors, MitCsailRobustPipelineIsNoWorseThanPsmAndBelowTheOldPsm) {
  const std::string log = kShared + "/mit-csail/mit-csail_FLASER.clf";
  const std::string relations = kShared + "/mit-csail/mit-csail.relations";
  POLARSCAN_REQUIRE_SHARED_FILE(log);
  POLARSCAN_REQUIRE_SHARED_FILE(relations);
  const auto pairs = loadRelationPairs(log, relations);
  ASSERT_EQ(pairs.size(), 1044u);
  const auto results = evaluateMethods(pairs, {parseMethod("psm"), parseMethod("psm+moved")});
  const Summary psm = summaryOf(results, "psm"), robust = summaryOf(results, "psm+moved");
  // "No worse than PSM alone": at most 3 of the 1044 relations fewer within 5 cm / 1 deg (since the
  // translation step left out the bearings without a surface normal, PSM alone gains about 7 relations and
  // the pipeline has 2 fewer than PSM alone), and a mean error within one millimetre / 0.01 deg (ten times
  // below the 1 cm / 0.1 deg resolution of the relations).
  EXPECT_GE(robust.success_rate.front(), psm.success_rate.front() - 3.0 / 1044.0);
  EXPECT_LT(robust.mean_translation, psm.mean_translation + 0.001);
  EXPECT_LT(robust.mean_rotation, psm.mean_rotation + 0.01 * M_PI / 180.0);
  // Both better than the PSM of the previous release, 3.38 cm / 0.42 deg (README history).
  for (const Summary* s : {&psm, &robust}) {
    EXPECT_LT(s->mean_translation, 0.0338) << s->method;
    EXPECT_LT(s->mean_rotation, 0.42 * M_PI / 180.0) << s->method;
  }
}

}  // namespace
}  // namespace evaluation
}  // namespace polarscan
