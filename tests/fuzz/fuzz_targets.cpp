#include "fuzz_targets.hpp"

#include <unistd.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>

#include "../io/osim_tiny_model.hpp"
#include "cli/argument_checks.hpp"
#include "cli/setup_file.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/external_loads.hpp"
#include "io/force_set_reader.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/geometry_batch.hpp"
#include "model/simbody_model.hpp"

namespace musco::fuzz {
namespace {

/// A folder of this process for the readers that take a path.
const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const auto path = std::filesystem::temp_directory_path() /
                      ("musco-fuzz-" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(path);
    std::ofstream(path / "grf.mot") << "grf\nversion=1\nendheader\n"
                                       "time\tf_vx\tf_vy\tf_vz\tf_px\tf_py\tf_pz\tm_x\tm_y\tm_z\n"
                                       "0\t1\t2\t3\t0\t0\t0\t0\t0\t0\n"
                                       "0.1\t1\t2\t3\t0\t0\t0\t0\t0\t0\n";
    setQuiet(true);
    return path;
  }();
  return dir;
}

std::string writeScratch(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = (scratch() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

const ModelSpec& tinyModel() {
  static const ModelSpec spec = test::tinyModel();
  return spec;
}

template <typename F>
void rejectingInputErrors(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

}  // namespace

void fuzzTable(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rejectingInputErrors([&] { parseTable(text, "fuzz.sto"); });
}

void fuzzExternalLoads(const uint8_t* data, size_t size) {
  const std::string path = writeScratch("loads.xml", data, size);
  rejectingInputErrors([&] {
    ExternalLoads loads = readExternalLoads(path);
    std::vector<std::string> bodies;
    for (const BodySpec& body : tinyModel().bodies) bodies.push_back(body.name);
    validateBodies(loads, bodies);
  });
}

void fuzzOsimModel(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rejectingInputErrors([&] {
    const ModelSpec spec = readOsimString(text, "fuzz.osim");
    const SimbodyModel model(spec);
    const MuscleGeometry geometry(spec);
    Eigen::MatrixXd q(1, static_cast<Eigen::Index>(spec.coordinates.size()));
    for (size_t k = 0; k < spec.coordinates.size(); ++k)
      q(0, static_cast<Eigen::Index>(k)) = spec.coordinates[k].defaultValue;
    calcMuscleGeometry(model, geometry, {0.0}, q, Eigen::MatrixXd(), true);
  });
}

void fuzzForceSet(const uint8_t* data, size_t size) {
  const std::string path = writeScratch("forces.xml", data, size);
  rejectingInputErrors([&] {
    std::vector<std::string> skipped;
    readForceSetActuators(path, tinyModel(), skipped);
  });
}

void fuzzSetupFile(const uint8_t* data, size_t size) {
  const std::string path = writeScratch("setup.toml", data, size);
  rejectingInputErrors([&] {
    const std::vector<std::string> args = cli::expandSetupFile({path, "--quiet"});
    cli::rejectNaNValues(args);
  });
  // Again with a command's keys: an unknown key is named with its line and closest key.
  const cli::SetupKeys keys{"inverse", {"model", "kinematics", "mesh-interval", "weld", "quiet"}};
  rejectingInputErrors([&] { cli::expandSetupFile({path, "--quiet"}, &keys); });
}

FuzzBody fuzzBody(const std::string& target) {
  if (target == "table") return fuzzTable;
  if (target == "external_loads") return fuzzExternalLoads;
  if (target == "osim_model") return fuzzOsimModel;
  if (target == "force_set") return fuzzForceSet;
  if (target == "setup_file") return fuzzSetupFile;
  return nullptr;
}

}  // namespace musco::fuzz
