// `polarscan simulate`: ray-cast scan pairs of dynamic indoor scenes with known relative poses (issue 4).
#include <cmath>
#include <filesystem>
#include <iostream>

#include <polarscan/io/atomic_file.h>
#include <polarscan/io/format_error.h>
#include <polarscan/simulation/pair_generator.h>
#include <polarscan/simulation/truth_table.h>

#include "cli_options.h"
#include "command_registry.h"
#include "scan_files.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

/** \brief The generator config of the command line; \throws UsageError naming the bad option. */
simulation::PairGeneratorConfig simulationConfig(const CommandLine& cl) {
  simulation::PairGeneratorConfig config;
  const std::string sensor_name = cl.get<std::string>("sensor");
  SensorModel model;
  try {
    model = parseSensorModel(sensor_name);
  } catch (const ScanModelError& e) {
    throw UsageError(std::string("--sensor: ") + e.what());
  }
  const double noise = cl.get<double>("noise");
  if (!(noise >= 0.0) || !std::isfinite(noise)) throw UsageError("--noise: must be a finite range noise >= 0 m");
  config.sensor = simulation::RangeSensor::fromModel(model, noise);

  if (cl.has("beams") || cl.has("fov")) {
    const long beams = cl.has("beams") ? cl.get<long>("beams") : static_cast<long>(config.sensor.geometry.beam_count);
    const double fov_deg = cl.has("fov") ? cl.get<double>("fov") : config.sensor.geometry.fieldOfView() * 180.0 / M_PI;
    if (beams < 2 || beams > 100000) throw UsageError("--beams: must be in [2, 100000], got " + std::to_string(beams));
    if (!(fov_deg > 0.0 && fov_deg <= 360.0)) throw UsageError("--fov: must be in (0, 360] degrees");
    config.sensor.geometry = ScanGeometry::centered(static_cast<std::size_t>(beams), fov_deg * M_PI / 180.0);
  }
  if (cl.has("max-range")) {
    const double range = cl.get<double>("max-range");
    if (!(range > config.sensor.range_min) || !std::isfinite(range))
      throw UsageError("--max-range: must be finite and above the sensor's minimum range " +
                       std::to_string(config.sensor.range_min) + " m");
    config.sensor.range_max = range;
  }
  try {
    config.families = simulation::parseSceneFamilies(cl.get<std::string>("scenes"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--scenes: ") + e.what());
  }
  const std::string seed = cl.get<std::string>("seed");
  if (seed.empty() || seed.size() > 19 || seed.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError("--seed: expected a whole number in [0, 10^19), got '" + seed + "'");
  config.seed = std::stoull(seed);
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return config;
}

int runSimulate(const std::vector<std::string>& args) {
  CommandLine cl("simulate", "--out DIR --pairs N [--seed S] [options]",
                 "Ray-casts N scan pairs of indoor scenes (corridors with door recesses, offices with a moving door,\n"
                 "halls with pillars and crowds, corridor junctions, static control scenes) where people walk\n"
                 "between the two scans. Writes DIR/<id>_ref.pcd, DIR/<id>_cur.pcd (one point per beam, NaN for\n"
                 "no return) and DIR/truth.tsv (tab-separated: id family dx dy dtheta movers; the current sensor's\n"
                 "pose in the reference sensor's frame in m, m, rad, and the number of moving objects).\n"
                 "The output is a function of the options alone: the same seed gives the same files.");
  cl.options()
      ("out", po::value<std::string>()->required(), "output directory (created if missing)")
      ("pairs", po::value<long>()->required(), "number of pairs N, >= 1")
      ("seed", po::value<std::string>()->default_value("1"), "seed of the whole set, a whole number >= 0")
      ("sensor", po::value<std::string>()->default_value("utm30lx-181"),
       "sensor preset: utm30lx-181 (181 beams/180 deg, the paper's), utm30lx (1081/270 deg), lms200-361 (361/180 deg)")
      ("beams", po::value<long>(), "beam count, overriding the preset's (the grid is centred on +x)")
      ("fov", po::value<double>(), "field of view [deg], overriding the preset's, in (0, 360]")
      ("noise", po::value<double>()->default_value(0.01), "range noise standard deviation [m], >= 0")
      ("max-range", po::value<double>(), "maximum range [m] (default: the preset's)")
      ("scenes", po::value<std::string>()->default_value("corridor,office,hall,junction,static"),
       "scene families drawn round-robin: comma-separated list of corridor, office, hall, junction, static, or all")
      ("binary", po::bool_switch(), "write binary PCD (default ASCII)");
  if (!cl.parse(args)) return kExitOk;

  const long pairs = cl.get<long>("pairs");
  if (pairs < 1) throw UsageError("--pairs: must be >= 1, got " + std::to_string(pairs));
  const simulation::PairGeneratorConfig config = simulationConfig(cl);
  const std::string dir = cl.get<std::string>("out");
  const bool binary = cl.get<bool>("binary");
  makeOutputDirectory(dir);

  const simulation::PairGenerator generator(config);
  std::vector<simulation::TruthRow> rows;
  for (long i = 0; i < pairs; ++i) {
    const simulation::ScanPair pair = generator.generate(static_cast<std::size_t>(i));
    const std::filesystem::path base(dir);
    savePolarScan((base / (pair.id + "_ref.pcd")).string(), pair.reference, binary);
    savePolarScan((base / (pair.id + "_cur.pcd")).string(), pair.current, binary);
    rows.push_back(simulation::truthRow(pair));
  }
  const std::string truth_path = (std::filesystem::path(dir) / "truth.tsv").string();
  io::AtomicFile truth(truth_path);
  simulation::writeTruthTable(truth.stream(), rows);
  try {
    truth.commit();
  } catch (const io::FormatError&) {
    throw UsageError("cannot write '" + truth_path + "'");
  }
  std::cout << "wrote " << pairs << " pairs (" << config.sensor.geometry.beam_count << " beams) and " << truth_path
            << "\n";
  return kExitOk;
}

}  // namespace

POLARSCAN_COMMAND(simulate, "ray-cast scan pairs of dynamic indoor scenes with ground truth", runSimulate);

}  // namespace apps
}  // namespace polarscan
