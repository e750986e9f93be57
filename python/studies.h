// The studies as Python functions (docs/python.md): the network model, Table 1, sweeps and the
// DEM-against-continuum comparison. Each makes the library calls of its command with the GIL
// released, checks the result as the command does, and returns the command's --json dict;
// sweep adds its table's columns as numpy arrays.
#pragma once
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "compare/compare.h"
#include "lab/table1_request.h"
#include "python/call.h"
#include "sweep/sweep.h"

namespace granlab::python {

py::object network(const py::object& scene_or_path, const Sets& overrides, const std::string& window, bool uniaxial);
py::object table1(const lab::Table1Request& request);
py::dict sweep(const granlab::sweep::SweepRequest& request);
// large_cracks: the command's --large-cracks list ("1:4,6,9"), absent for the default sweep.
py::object compare(granlab::compare::CompareOptions options, const std::optional<std::string>& large_cracks);

}  // namespace granlab::python
