#include "python/convert.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace granlab::python {

using namespace pybind11::literals;

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& e : j) out.append(to_python(e));
      return std::move(out);
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return std::move(out);
    }
    default:  // binary and discarded values: no result document holds them
      throw std::logic_error("a JSON value of type " + std::string(j.type_name()) + " has no Python form here");
  }
}

namespace {
template <typename T, typename U>
py::array_t<T> copy(const std::vector<U>& v) {
  py::array_t<T> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}
}  // namespace

py::array_t<double> array(const std::vector<double>& v) { return copy<double>(v); }
py::array_t<std::int32_t> array(const std::vector<std::int32_t>& v) { return copy<std::int32_t>(v); }
py::array_t<bool> bool_array(const std::vector<std::uint8_t>& v) {
  py::array_t<bool> a(py::ssize_t(v.size()));
  bool* out = a.mutable_data();
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[k] != 0;
  return a;
}

py::array text_array(const std::vector<std::string>& v) {
  py::list items;
  for (const std::string& s : v) items.append(py::str(s));
  return py::module_::import("numpy").attr("array")(items, "dtype"_a = "str");
}

py::array_t<double> matrix(const std::vector<std::vector<double>>& rows) {
  const std::size_t n = rows.empty() ? 0 : rows.front().size();
  py::array_t<double> a({py::ssize_t(rows.size()), py::ssize_t(n)});
  double* out = a.mutable_data();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != n) throw std::logic_error("matrix: row " + std::to_string(r) + " has another length");
    std::copy(rows[r].begin(), rows[r].end(), out + r * n);
  }
  return a;
}

}  // namespace granlab::python
