// The HDF5 calls granlab's outputs share (dem/hdf5_io.cc, dem/checkpoint.cc, dem/frames.cc, continuum/frames.cc): RAII handles,
// typed 1D and 2D datasets with their units and description, string and number attributes,
// and the write-to-a-temporary-then-rename of every output file (core/output.h).
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace granlab::h5 {

struct File {
  hid_t id;
  ~File() {
    if (id >= 0) H5Fclose(id);
  }
};
struct Group {
  hid_t id;
  ~Group() {
    if (id >= 0) H5Gclose(id);
  }
};

// Every dataset carries its unit and what it is: `h5dump -A` tells a stranger what every
// number is.
struct Meaning {
  const char* units;        // SI, per metre of thickness where extensive; "1" for pure numbers
  const char* description;
};

void check(herr_t status, const std::string& what);
hid_t make_group(hid_t loc, const std::string& name);
hid_t open_group(hid_t loc, const std::string& name);  // throws when absent

template <typename T>
hid_t native_type();

// A rows x cols dataset (cols 0: 1D of rows values).
template <typename T>
void write(hid_t loc, const std::string& name, const T* data, hsize_t rows, hsize_t cols, const Meaning& m);
template <typename T>
void write(hid_t loc, const std::string& name, const std::vector<T>& v, const Meaning& m) {
  write(loc, name, v.data(), v.size(), 0, m);
}
// All values of a dataset, flattened; `count` gets its first dimension.
template <typename T>
std::vector<T> read(hid_t loc, const std::string& name, hsize_t* rows = nullptr);

void write_attr(hid_t loc, const std::string& name, const std::string& value);
void write_attr(hid_t loc, const std::string& name, double value);
// "" or NaN when absent.
std::string read_text_attr(hid_t loc, const std::string& name);
double read_number_attr(hid_t loc, const std::string& name);

// Creates a temporary file beside `path`, runs `body` on it, and renames it over `path`.
void write_atomically(const std::string& path, const std::function<void(hid_t)>& body);
// Opens an existing file for reading; throws std::runtime_error naming it.
hid_t open_read(const std::string& path);

}  // namespace granlab::h5
