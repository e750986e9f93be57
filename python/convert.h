// Conversions between the library's results and Python objects: JSON documents become dicts,
// lists and numbers (what json.loads would give for the command line's --json output), and
// sampled histories become numpy arrays.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace granlab::python {

namespace py = pybind11;

// null -> None, booleans, integers (signed or not) -> int, doubles -> float, strings, arrays ->
// list, objects -> dict in the document's key order.
py::object to_python(const nlohmann::json& j);

// Copies into new arrays owned by Python (the C++ result is gone once the call returns).
py::array_t<double> array(const std::vector<double>& v);
py::array_t<std::int32_t> array(const std::vector<std::int32_t>& v);
py::array_t<bool> bool_array(const std::vector<std::uint8_t>& v);
// A numpy array of str (dtype '<U', as numpy.array(v, dtype=str) makes it).
py::array text_array(const std::vector<std::string>& v);
// rows[r][k] -> a (rows, samples) array; ragged rows are a std::logic_error (the probes sample
// every row at once, so it cannot happen but would otherwise read past an end).
py::array_t<double> matrix(const std::vector<std::vector<double>>& rows);

}  // namespace granlab::python
