// The laboratories as Python functions (docs/python.md): each reads its inputs, runs the same
// library function as its `granlab` command with the GIL released, checks the result the way
// the command does, and returns a dict.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "lab/griffith_sweep.h"
#include "python/call.h"

namespace granlab::python {

// A Scene object (with `overrides` applied on top of its own) or a path to a scene file.
py::dict run(const py::object& scene_or_path, const Sets& overrides, bool progress);
py::dict wave(const py::object& scene_or_path, const Sets& overrides, bool progress);
py::object griffith(const lab::GriffithSweepOptions& options);
py::object calibrate_elastic(const std::filesystem::path& csv);
py::object calibrate_lattice(const std::filesystem::path& csv);
py::object calibrate_griffith(const std::filesystem::path& csv, std::optional<double> width_m,
                              const std::string& loss, double loss_scale, double regime_tolerance);
py::object continuum(const std::filesystem::path& law, const std::filesystem::path& scene, const Sets& overrides);
py::object inverse(const std::filesystem::path& study, const std::optional<std::filesystem::path>& log, bool fresh,
                   bool verify, bool predict_table1);

}  // namespace granlab::python
