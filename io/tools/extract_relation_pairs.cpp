// Writes scan pairs of a CARMEN log that a Kümmerle relation file relates, in the simulator's pair format:
// OUTDIR/<id>_ref.pcd (scan at t1), OUTDIR/<id>_cur.pcd (scan at t2) and OUTDIR/truth.tsv (the relation).
// It made data/mit-csail/pairs (see data/README.md).
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <pcl/point_types.h>

#include <polarscan/io/carmen_log.h>
#include <polarscan/io/relations.h>
#include <polarscan/io/scan_pcd.h>
#include <polarscan/simulation/truth_table.h>

namespace {

int usage() {
  std::cerr << "usage: polarscan_extract_pairs LOG RELATIONS OUTDIR FAMILY [COUNT]\n"
               "  Writes COUNT (default: all) relations of RELATIONS, evenly spread over the file, whose both\n"
               "  timestamps match a scan of LOG within 1 ms, as OUTDIR/<FAMILY>_<relation line>_{ref,cur}.pcd\n"
               "  (ASCII, one point per beam) and OUTDIR/truth.tsv (movers = 0: not annotated).\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5 || argc > 6) return usage();
  const std::string log = argv[1], relations_path = argv[2], out_dir = argv[3], family = argv[4];
  try {
    std::vector<polarscan::io::CarmenRecord> scans;
    polarscan::io::CarmenLogReader reader(log);
    for (polarscan::io::CarmenRecord r; reader.next(r);)
      if (r.hasScan()) scans.push_back(r);

    struct Match {
      polarscan::io::Relation relation;
      long ref, cur;
    };
    std::vector<Match> matches;
    for (const polarscan::io::Relation& rel : polarscan::io::readRelations(relations_path)) {
      const long ref = polarscan::io::findNearestRecord(scans, rel.t1);
      const long cur = polarscan::io::findNearestRecord(scans, rel.t2);
      if (ref >= 0 && cur >= 0) matches.push_back({rel, ref, cur});
    }
    const std::size_t count = argc == 6 ? std::strtoul(argv[5], nullptr, 10) : matches.size();
    if (matches.empty() || count == 0) {
      std::cerr << "polarscan_extract_pairs: no relation of " << relations_path << " matches scans of " << log << "\n";
      return 2;
    }
    std::vector<polarscan::simulation::TruthRow> rows;
    for (std::size_t k = 0; k < count && k < matches.size(); ++k) {
      const Match& m = matches[k * matches.size() / std::min(count, matches.size())];
      char id[64];
      std::snprintf(id, sizeof id, "%s_%05zu", family.c_str(), m.relation.line);
      for (const auto& [index, suffix] : {std::pair<long, const char*>{m.ref, "_ref.pcd"}, {m.cur, "_cur.pcd"}}) {
        pcl::PointCloud<pcl::PointXYZ> cloud;
        polarscan::io::toPointCloud(scans[static_cast<std::size_t>(index)].scan, cloud);
        polarscan::io::saveScanPCD(out_dir + "/" + id + suffix, cloud,
                                   scans[static_cast<std::size_t>(index)].scan.geometry());
      }
      rows.push_back({id, family, m.relation.x, m.relation.y, m.relation.yaw, 0});
    }
    std::ofstream truth(out_dir + "/truth.tsv");
    polarscan::simulation::writeTruthTable(truth, rows);
    if (!truth) throw polarscan::io::FormatError(out_dir + "/truth.tsv", 0, "cannot write file");
    std::cout << "wrote " << rows.size() << " pairs to " << out_dir << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "polarscan_extract_pairs: " << e.what() << "\n";
    return 2;
  }
}
