// The bundled MIT CSAIL pairs (data/mit-csail/pairs) must be exactly the extract's scans the relations name.
#include <cmath>

#include <gtest/gtest.h>
#include <pcl/point_types.h>

#include <polarscan/io/carmen_log.h>
#include <polarscan/io/relations.h>
#include <polarscan/io/scan_pcd.h>
#include <polarscan/simulation/truth_table.h>

using namespace polarscan;

namespace {
const std::string kDir = std::string(POLARSCAN_DATA_DIR) + "/mit-csail/";
}

TEST(RepositoryPairs, AreTheExtractScansTheRelationsName) {
  std::vector<io::CarmenRecord> scans;
  io::CarmenLogReader reader(kDir + "mit-csail_extract.clf");
  for (io::CarmenRecord r; reader.next(r);) scans.push_back(r);
  std::vector<io::Relation> relations = io::readRelations(kDir + "mit-csail_extract.relations");
  const std::vector<simulation::TruthRow> rows = simulation::readTruthTable(kDir + "pairs/truth.tsv");
  ASSERT_GE(rows.size(), 4u);
  for (const simulation::TruthRow& row : rows) {
    SCOPED_TRACE(row.id);
    EXPECT_EQ(row.family, "mit-csail");
    // The id ends with the relation's line in mit-csail_extract.relations.
    const std::size_t line = std::stoul(row.id.substr(row.id.rfind('_') + 1));
    const io::Relation* rel = nullptr;
    for (const io::Relation& r : relations)
      if (r.line == line) rel = &r;
    ASSERT_NE(rel, nullptr);
    EXPECT_NEAR(row.dx, rel->x, 1e-9);
    EXPECT_NEAR(row.dy, rel->y, 1e-9);
    EXPECT_NEAR(row.dtheta, rel->yaw, 1e-9);
    for (const auto& [t, suffix] : {std::pair<double, const char*>{rel->t1, "_ref.pcd"}, {rel->t2, "_cur.pcd"}}) {
      pcl::PointCloud<pcl::PointXYZ> cloud;
      const ScanGeometry g = io::loadScanPCD(kDir + "pairs/" + row.id + suffix, cloud);
      EXPECT_EQ(g, io::flaserGeometry(361));
      const long k = io::findNearestRecord(scans, t);
      ASSERT_GE(k, 0);
      const std::vector<float>& ranges = scans[static_cast<std::size_t>(k)].scan.ranges;
      for (std::size_t i = 0; i < ranges.size(); ++i) {
        ASSERT_EQ(std::isnan(ranges[i]), std::isnan(cloud[i].x)) << suffix << " beam " << i;
        if (!std::isnan(ranges[i])) {
          EXPECT_NEAR(std::hypot(cloud[i].x, cloud[i].y), ranges[i], 1e-5) << i;
        }
      }
    }
  }
}
