// `polarscan convert`: CARMEN logs, ranges text and ROS bags to one scan PCD per scan; PCD to PCD (issues 2, 4).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>

#include <polarscan/io/atomic_file.h>
#include <polarscan/io/carmen_log.h>
#include <polarscan/io/format_error.h>
#include <polarscan/io/scan_pcd.h>
#if POLARSCAN_WITH_ROSBAG
#include <polarscan/io/rosbag_scans.h>
#endif

#include "cli_options.h"
#include "command_registry.h"
#include "ranges_text.h"
#include "scan_files.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

/** \brief Where scans go: DIR/<prefix>NNNNN.pcd plus the index DIR/scans.tsv and companion tables such as
  * DIR/odometry.tsv. All or nothing: each scan is written atomically, the tables go to temporary files
  * that finish() renames into place, and a conversion that fails before finish() has its scans removed
  * by the destructor (and DIR too when it created it), so a failed convert leaves no partial output. */
class ScanDirectory {
 public:
  ScanDirectory(const std::string& dir, const std::string& prefix, bool binary, const std::string& index_header)
      : dir_(dir), prefix_(prefix), binary_(binary), created_dir_(!std::filesystem::exists(dir)) {
    makeOutputDirectory(dir);
    index_ = std::make_unique<io::AtomicFile>((std::filesystem::path(dir) / "scans.tsv").string());
    index_->stream() << "file\t" << index_header << "\n";
  }

  ~ScanDirectory() {
    if (finished_) return;
    companions_.clear();  // removes their temporary files
    index_.reset();
    std::error_code ignored;
    // The scans are numbered: their names are made again rather than kept (10^6 names cost 90 MB).
    for (std::size_t k = 0; k < written_; ++k) std::filesystem::remove(numberedScanPath(dir_, prefix_, k), ignored);
    if (created_dir_) std::filesystem::remove(dir_, ignored);  // only when empty
  }

  /** \brief Writes the next scan and its index row (`columns`, tab-separated, after the file name). */
  void add(const io::LaserScan& scan, const std::string& columns) {
    const std::string path = numberedScanPath(dir_, prefix_, written_);
    saveLaserScan(path, scan, binary_);
    ++written_;
    index_->stream() << std::filesystem::path(path).filename().string() << "\t" << columns << "\n";
  }

  /** \brief The table DIR/`name`, opened with `header` on first use; written by finish(). */
  std::ostream& companion(const std::string& name, const std::string& header) {
    auto& file = companions_[name];
    if (!file) {
      file = std::make_unique<io::AtomicFile>((std::filesystem::path(dir_) / name).string());
      file->stream() << header << "\n";
    }
    return file->stream();
  }

  /** \brief Puts the index and the companion tables in place and prints a summary.
    * \throws UsageError when a table cannot be written. */
  void finish() {
    try {
      for (auto& [name, file] : companions_) file->commit();
      index_->commit();
    } catch (const io::FormatError& e) {
      throw UsageError(e.what());
    }
    finished_ = true;
    std::cout << "wrote " << written_ << " scans to " << dir_ << " (index " << index_->path() << ")\n";
    for (const auto& [name, file] : companions_) std::cout << "wrote " << file->path() << "\n";
  }

  std::size_t count() const { return written_; }

 private:
  std::string dir_;
  std::string prefix_;
  bool binary_;
  bool created_dir_;
  bool finished_ = false;
  std::unique_ptr<io::AtomicFile> index_;
  std::map<std::string, std::unique_ptr<io::AtomicFile>> companions_;
  std::size_t written_ = 0;  ///< scans written so far: DIR/<prefix>00000.pcd and on
};

std::string formatFields(std::initializer_list<double> values) {
  std::string out;
  for (const double v : values) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6f", v);
    out += (out.empty() ? "" : "\t") + std::string(buf);
  }
  return out;
}

void convertCarmen(const std::string& log, const CommandLine& cl, ScanDirectory& out, std::size_t limit) {
  io::CarmenLogOptions options;
  if (cl.has("max-range")) options.max_range = cl.get<float>("max-range");
  io::CarmenLogReader reader(log, options);
  std::cout << "saturation: " << io::describe(reader.saturation()) << "\n";
  io::CarmenRecord r;
  while (out.count() < limit && reader.next(r)) {
    if (r.hasScan()) {
      out.add(r.scan, std::string(io::toString(r.type)) + "\t" + std::to_string(r.line) + "\t" +
                          formatFields({r.timestamp, r.laser.x, r.laser.y, r.laser.theta, r.odom.x, r.odom.y, r.odom.theta}));
      continue;
    }
    out.companion("odometry.tsv", "line\ttimestamp\tx\ty\ttheta")
        << r.line << "\t" << formatFields({r.timestamp, r.odom.x, r.odom.y, r.odom.theta}) << "\n";
  }
}

void convertRanges(const std::string& path, ScanDirectory& out, std::size_t limit) {
  RangesTextReader reader(path);
  io::LaserScan scan;
  while (out.count() < limit && reader.next(scan)) out.add(scan, std::to_string(reader.lineNumber()));
}

void convertBag(const std::string& bag, const std::string& topic, ScanDirectory& out, std::size_t limit) {
#if POLARSCAN_WITH_ROSBAG
  requireInputFile(bag, "BAG");
  io::RosbagScanReader reader(bag, topic);
  io::LaserScan scan;
  while (out.count() < limit && reader.next(scan)) out.add(scan, formatFields({scan.timestamp}));
#else
  (void)bag, (void)topic, (void)out, (void)limit;
  throw UsageError("this build of polarscan cannot read ROS bags (rebuild with librosbag-storage-dev and "
                   "libsensor-msgs-dev installed)");
#endif
}

/** \brief The input format: --from, else the file name's extension. */
std::string inputFormat(const CommandLine& cl, const std::string& input) {
  const std::string from = cl.get<std::string>("from");
  requireChoice(from, {"auto", "carmen", "ranges", "pcd", "bag"}, "--from");
  if (cl.has("bag")) return "bag";
  if (from != "auto") return from;
  const std::string ext = std::filesystem::path(input).extension().string();
  if (ext == ".pcd") return "pcd";
  if (ext == ".bag") return "bag";
  if (ext == ".txt" || ext == ".ranges") return "ranges";
  return "carmen";
}

int runConvert(const std::vector<std::string>& args) {
  CommandLine cl(
      "convert", "INPUT --out OUT [options]   |   convert --bag BAG --topic T --out DIR",
      "Converts scans to polarscan's PCD files (one point per beam, NaN for no return, the bearing grid in a\n"
      "'# polarscan' header line). The input format comes from --from or INPUT's extension:\n"
      "  carmen (.clf, .log, .gfs, .gz or anything else): a CARMEN log, plain or gzip; every FLASER,\n"
      "      ROBOTLASER1 and LASER_READING message becomes OUT/scan_NNNNN.pcd; OUT/scans.tsv lists\n"
      "      file, message, line, timestamp, laser_x/y/theta and odom_x/y/theta (m, rad); ODOM messages\n"
      "      go to OUT/odometry.tsv (line, timestamp, x, y, theta).\n"
      "  ranges (.txt, .ranges): ranges text, '#' comments and blank lines skipped; the first line is\n"
      "      'angle_min angle_increment range_min range_max' [rad rad m m], then one scan per line:\n"
      "      N ranges [m], the same N on every line; nan, inf or a range outside [range_min, range_max)\n"
      "      is no return. Beam i lies at angle_min + i * angle_increment. Scans go to OUT/scan_NNNNN.pcd,\n"
      "      OUT/scans.tsv lists file and line.\n"
      "  pcd (.pcd): one scan PCD to another (OUT is a file): ASCII, or binary with --binary.\n"
      "  bag (.bag, or --bag BAG): every sensor_msgs/LaserScan on --topic becomes OUT/scan_NNNNN.pcd;\n"
      "      OUT/scans.tsv lists file and timestamp [s].\n"
      "All or nothing: on an error (a bad line names file and line) the scans written so far are removed and\n"
      "no scans.tsv is left; every file appears complete or not at all (written, then renamed).");
  cl.positional("INPUT", "the file to convert (omit with --bag)", false);
  cl.options()
      ("out", po::value<std::string>()->required(), "output directory (a file for pcd input); created if missing")
      ("from", po::value<std::string>()->default_value("auto"), "input format: auto|carmen|ranges|pcd|bag")
      ("bag", po::value<std::string>(), "ROS 1 bag to read (instead of INPUT)")
      ("topic", po::value<std::string>(), "sensor_msgs/LaserScan topic of the bag, e.g. /scan")
      ("binary", po::bool_switch(), "write binary PCD (default ASCII)")
      ("prefix", po::value<std::string>()->default_value("scan_"), "file name prefix of the scans")
      ("limit", po::value<std::size_t>(), "convert at most this many scans (default all)")
      ("max-range", po::value<float>(), "CARMEN: readings at or beyond this [m] are no return (default none)");
  if (!cl.parse(args)) return kExitOk;

  if (cl.has("bag") && cl.has("INPUT")) throw UsageError("give either INPUT or --bag, not both");
  if (!cl.has("bag") && !cl.has("INPUT")) throw UsageError("missing argument INPUT (or --bag BAG --topic T)");
  const std::string input = cl.has("bag") ? cl.get<std::string>("bag") : cl.get<std::string>("INPUT");
  const std::string format = inputFormat(cl, input);
  const std::string out = cl.get<std::string>("out");
  const bool binary = cl.get<bool>("binary");
  const std::size_t limit = cl.has("limit") ? cl.get<std::size_t>("limit") : std::numeric_limits<std::size_t>::max();
  if (format == "bag" && !cl.has("topic")) throw UsageError("--topic is required to read a bag");
  if (format != "bag" && cl.has("topic")) throw UsageError("--topic only applies to bags");
  if (cl.has("max-range") && format != "carmen") throw UsageError("--max-range only applies to CARMEN logs");

  if (format == "pcd") {
    const ScanFile scan = loadScanFile(input, "INPUT");
    io::saveScanPCD(out, scan.cloud, scan.geometry, binary);
    std::cout << "wrote " << out << " (" << scan.geometry.beam_count << " beams, " << (binary ? "binary" : "ascii")
              << ")\n";
    return kExitOk;
  }
  requireInputFile(input, format == "bag" ? "BAG" : "INPUT");
  if (format == "carmen") {
    ScanDirectory dir(out, cl.get<std::string>("prefix"), binary,
                      "message\tline\ttimestamp\tlaser_x\tlaser_y\tlaser_theta\todom_x\todom_y\todom_theta");
    convertCarmen(input, cl, dir, limit);
    dir.finish();
  } else if (format == "ranges") {
    ScanDirectory dir(out, cl.get<std::string>("prefix"), binary, "line");
    convertRanges(input, dir, limit);
    dir.finish();
  } else {
    ScanDirectory dir(out, cl.get<std::string>("prefix"), binary, "timestamp");
    convertBag(input, cl.get<std::string>("topic"), dir, limit);
    dir.finish();
  }
  return kExitOk;
}

}  // namespace

POLARSCAN_COMMAND(convert, "CARMEN logs, ranges text, ROS bags to scan PCDs; PCD to PCD", runConvert);

}  // namespace apps
}  // namespace polarscan
