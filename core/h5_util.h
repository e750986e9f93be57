// The HDF5 calls granlab's outputs share (dem/scene/hdf5_io.cc, dem/scene/checkpoint.cc, dem/scene/frames.cc, continuum/frames.cc): RAII handles,
// typed 1D and 2D datasets with their units and description, string and number attributes,
// and the write-to-a-temporary-then-rename of every output file (core/output.h).
//
// HDF5 prints its error stack to stderr by default. granlab's calls turn that off only for
// their own scope (QuietErrors) and report a failure as an exception naming the file and
// HDF5's innermost reason, so a program that links granlab (the Python module's host, a
// tool that wants HDF5's messages) keeps its own handler.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace granlab::h5 {

// HDF5's automatic error printing off from construction to destruction, on this thread (the
// library is built thread-safe: each thread has its own handler), and the caller's handler
// back afterwards. Nests. A handler set through the old H5Eset_auto1 cannot be read back
// with H5Eget_auto2; it is then left alone rather than lost.
struct QuietErrors {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  bool saved = false;
  QuietErrors() {
    saved = H5Eget_auto2(H5E_DEFAULT, &func, &data) >= 0;
    if (saved) H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() {
    if (saved) H5Eset_auto2(H5E_DEFAULT, func, data);
  }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
};

// The innermost message on this thread's HDF5 error stack ("" when it is empty): what went
// wrong first, e.g. "file signature not found". Read it before any other HDF5 call, which
// clears the stack.
std::string innermost_error();

struct File {
  hid_t id;
  ~File() {
    const QuietErrors quiet;
    if (id >= 0) H5Fclose(id);
  }
};
struct Group {
  hid_t id;
  ~Group() {
    const QuietErrors quiet;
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
// Opens an existing file for reading; throws InputError naming it and HDF5's reason.
hid_t open_read(const std::string& path);

}  // namespace granlab::h5
