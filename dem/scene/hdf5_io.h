// HDF5 output of a run: probe time series, the energy ledger, and the initial and final
// particle and bond state. Written to a temporary file and renamed, so a failed run leaves
// no partial file.
#pragma once
#include <string>
#include <vector>

#include "dem/crack_growth.h"
#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/world.h"

namespace granlab::dem {

struct H5Attributes {
  std::vector<std::pair<std::string, std::string>> text;
  std::vector<std::pair<std::string, double>> numbers;
};

// What an output records of the scene it came from (root attributes): the scene's path and
// text as read, the --set overrides one per line, the SHA-256 of text and overrides, the
// version and the command line.
H5Attributes scene_provenance(const Scene& scene);

// `breaks`, when given, is written as /breaks (time, bond, position, mode: 0 tension, 1 mixed).
void write_run_h5(const std::string& path, const World& initial, const World& final, const RunResult& result,
                  const H5Attributes& attributes, const CrackLog* breaks = nullptr);

// Reads one 1D double dataset (tests and caches).
std::vector<double> read_h5_vector(const std::string& path, const std::string& dataset);
// A string attribute of the object at `object` ("/" for the file), "" when absent.
std::string read_h5_text_attribute(const std::string& path, const std::string& object, const std::string& name);
// The paths of every dataset in the file ("probes/time_s", ...).
std::vector<std::string> h5_dataset_paths(const std::string& path);

// Sample cache: the particles of a generated sample, keyed by the caller's key string.
void write_sample_h5(const std::string& path, const Particles& p, const std::string& key, double width_m);
bool read_sample_h5(const std::string& path, const std::string& key, Particles& p, double& width_m);

}  // namespace granlab::dem
