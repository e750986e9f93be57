#include "core/h5_util.h"

#include <cmath>
#include <stdexcept>

#include "core/errors.h"
#include "core/output.h"

namespace granlab::h5 {

namespace {

herr_t keep_innermost(unsigned n, const H5E_error2_t* e, void* out) {
  if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
  return 0;
}

std::string because(const std::string& why) { return why.empty() ? "" : " (" + why + ")"; }

// "FILE: HDF5: what (reason)". The reason is read first: naming the file is an HDF5 call,
// and every HDF5 call clears the error stack.
[[noreturn]] void fail(hid_t loc, const std::string& what) {
  const std::string why = innermost_error();
  std::string file;
  const ssize_t n = H5Fget_name(loc, nullptr, 0);
  if (n > 0) {
    file.resize(std::size_t(n) + 1);
    H5Fget_name(loc, file.data(), file.size());
    file.resize(std::size_t(n));
  }
  throw std::runtime_error((file.empty() ? "" : file + ": ") + "HDF5: " + what + because(why));
}

}  // namespace

std::string innermost_error() {
  std::string why;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &why);
  return why;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed" + because(innermost_error()));
}

hid_t make_group(hid_t loc, const std::string& name) {
  const QuietErrors quiet;
  const hid_t g = H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail(loc, "cannot create group " + name);
  return g;
}

hid_t open_group(hid_t loc, const std::string& name) {
  const QuietErrors quiet;
  const hid_t g = H5Gopen2(loc, name.c_str(), H5P_DEFAULT);
  if (g < 0) fail(loc, "no group " + name);
  return g;
}

template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template <> hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

template <typename T>
void write(hid_t loc, const std::string& name, const T* data, hsize_t rows, hsize_t cols, const Meaning& m) {
  const QuietErrors quiet;
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(loc, name.c_str(), native_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {
    const std::string why = innermost_error();
    H5Sclose(space);
    throw std::runtime_error("HDF5: cannot create dataset " + name + because(why));
  }
  const herr_t st = (rows == 0) ? 0 : H5Dwrite(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  const std::string why = st < 0 ? innermost_error() : "";
  write_attr(set, "units", m.units);
  write_attr(set, "description", m.description);
  H5Dclose(set);
  H5Sclose(space);
  if (st < 0) throw std::runtime_error("HDF5: writing " + name + " failed" + because(why));
}

template <typename T>
std::vector<T> read(hid_t loc, const std::string& name, hsize_t* rows) {
  const QuietErrors quiet;
  const hid_t set = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  if (set < 0) fail(loc, "no dataset " + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (rows) *rows = dims[0];
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<T> out(std::size_t(n > 0 ? n : 0));
  const herr_t st = n > 0 ? H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) : 0;
  const std::string why = st < 0 ? innermost_error() : "";
  H5Sclose(space);
  H5Dclose(set);
  if (st < 0) throw std::runtime_error("HDF5: reading " + name + " failed" + because(why));
  return out;
}

template void write<double>(hid_t, const std::string&, const double*, hsize_t, hsize_t, const Meaning&);
template void write<std::int32_t>(hid_t, const std::string&, const std::int32_t*, hsize_t, hsize_t, const Meaning&);
template void write<std::uint64_t>(hid_t, const std::string&, const std::uint64_t*, hsize_t, hsize_t, const Meaning&);
template void write<std::uint8_t>(hid_t, const std::string&, const std::uint8_t*, hsize_t, hsize_t, const Meaning&);
template std::vector<double> read<double>(hid_t, const std::string&, hsize_t*);
template std::vector<std::int32_t> read<std::int32_t>(hid_t, const std::string&, hsize_t*);
template std::vector<std::uint64_t> read<std::uint64_t>(hid_t, const std::string&, hsize_t*);
template std::vector<std::uint8_t> read<std::uint8_t>(hid_t, const std::string&, hsize_t*);

void write_attr(hid_t loc, const std::string& name, const std::string& value) {
  const QuietErrors quiet;
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

void write_attr(hid_t loc, const std::string& name, double value) {
  const QuietErrors quiet;
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(a);
  H5Sclose(space);
}

std::string read_text_attr(hid_t loc, const std::string& name) {
  const QuietErrors quiet;
  if (H5Aexists(loc, name.c_str()) <= 0) return "";
  const hid_t a = H5Aopen(loc, name.c_str(), H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(a, type, value.data());
  H5Tclose(type);
  H5Aclose(a);
  return value.c_str();  // up to the terminating NUL
}

double read_number_attr(hid_t loc, const std::string& name) {
  const QuietErrors quiet;
  if (H5Aexists(loc, name.c_str()) <= 0) return std::nan("");
  double v = std::nan("");
  const hid_t a = H5Aopen(loc, name.c_str(), H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

void write_atomically(const std::string& path, const std::function<void(hid_t)>& body) {
  output::TempFile tmp(path);
  const QuietErrors quiet;
  {
    File f{H5Fcreate(tmp.path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)};
    if (f.id < 0) throw std::runtime_error("cannot create " + tmp.path() + because(innermost_error()));
    body(f.id);
  }
  tmp.commit();
}

hid_t open_read(const std::string& path) {
  const QuietErrors quiet;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError("cannot open " + path + " as HDF5" + because(innermost_error()));
  return f;
}

}  // namespace granlab::h5
