#include "inverse/inverse_log.h"

#include <algorithm>
#include <cmath>

#include <hdf5.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "core/h5_util.h"
#include "core/output.h"

namespace granlab::inverse {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

void write_matrix(hid_t file, const std::string& name, const std::vector<double>& data, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (set < 0) throw std::runtime_error("HDF5: cannot create dataset " + name);
  const herr_t st = rows ? H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) : 0;
  H5Dclose(set);
  check(st, "writing " + name);
}

void write_attr(hid_t loc, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  check(st, "writing attribute " + name);
}

std::string read_attr(hid_t loc, const std::string& obj, const std::string& name) {
  if (H5Aexists_by_name(loc, obj.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return "";
  const hid_t a = H5Aopen_by_name(loc, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string s(H5Tget_size(type), '\0');
  const hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, s.size());
  H5Aread(a, mem, s.data());
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(a);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::vector<double> read_matrix(hid_t file, const std::string& name, hsize_t& rows, hsize_t& cols) {
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("missing dataset /" + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  rows = dims[0];
  cols = rank == 2 ? dims[1] : 1;
  std::vector<double> v(rows * cols);
  const herr_t st = v.empty() ? 0 : H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  check(st, "reading " + name);
  return v;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : "\n") + e;
  return s;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Where each column of /outputs goes among output_names(), read from the names the log wrote
// beside them, so that a log stays readable when outputs are added, reordered or retired.
// Logs without the names fall back to the column count: logs from
// before the K_Ic outputs (kRhoBulk was the last of 11) or the bulk porosity (kA0 the last)
// hold a prefix of today's outputs, the others NaN.
std::vector<std::size_t> output_columns(hid_t file, hsize_t columns) {
  const std::vector<std::string> names = split(read_attr(file, "outputs", "names"));
  std::vector<std::size_t> where;
  if (names.empty()) {
    if (columns != kNumOutputs && columns != kRhoBulk + 1 && columns != kA0 + 1)
      throw std::runtime_error("/outputs has " + std::to_string(columns) + " columns and no names");
    for (hsize_t j = 0; j < columns; ++j) where.push_back(std::size_t(j));
    return where;
  }
  if (names.size() != columns)
    throw std::runtime_error("/outputs has " + std::to_string(columns) + " columns and " + std::to_string(names.size()) +
                             " names");
  const auto& known = output_names();
  for (const std::string& name : names) {
    const auto at = std::find(known.begin(), known.end(), name);
    if (at == known.end()) throw std::runtime_error("/outputs names an output '" + name + "' this version does not have");
    where.push_back(std::size_t(at - known.begin()));
  }
  return where;
}

}  // namespace

// Written through a TempFile (core/output.h): an interruption leaves the previous log whole.
void write_inverse_log(const std::string& path, const InverseLog& log) {
  output::TempFile tmp(path);
  const h5::QuietErrors quiet;
  const hid_t file = H5Fcreate(tmp.path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw InputError(path + ": cannot create the inverse-study log");
  try {
    const hsize_t n = log.evaluations.size(), p = log.keys.size();
    std::vector<double> x, y, se, f, wall, stage, seeds, failed;
    std::vector<std::string> failures;
    for (const auto& e : log.evaluations) {
      failed.push_back(e.failed ? 1 : 0);
      std::string why = e.failure;  // one line per row
      for (char& c : why)
        if (c == '\n') c = ' ';
      failures.push_back(why);
      x.insert(x.end(), e.x.begin(), e.x.end());
      y.insert(y.end(), e.y.begin(), e.y.end());
      se.insert(se.end(), e.se.begin(), e.se.end());
      f.push_back(e.objective);
      wall.push_back(e.wall_s);
      stage.push_back(double(int(e.stage)));
      seeds.push_back(e.seeds.first);
      seeds.push_back(e.seeds.count);
    }
    write_matrix(file, "parameters", x, n, p);
    write_matrix(file, "outputs", y, n, kNumOutputs);
    write_matrix(file, "standard_error", se, n, kNumOutputs);
    write_matrix(file, "objective", f, n, 0);
    write_matrix(file, "wall_s", wall, n, 0);
    write_matrix(file, "stage", stage, n, 0);
    write_matrix(file, "seeds", seeds, n, 2);
    write_matrix(file, "failed", failed, n, 0);
    write_attr(file, "fingerprint", log.fingerprint);
    write_attr(file, "study", log.study);
    const hid_t px = H5Dopen2(file, "parameters", H5P_DEFAULT);
    write_attr(px, "keys", join(log.keys));
    H5Dclose(px);
    const std::string names = join({output_names().begin(), output_names().end()});
    const hid_t py = H5Dopen2(file, "outputs", H5P_DEFAULT);
    write_attr(py, "names", names);
    H5Dclose(py);
    const hid_t pse = H5Dopen2(file, "standard_error", H5P_DEFAULT);
    write_attr(pse, "names", names);
    H5Dclose(pse);
    const hid_t pst = H5Dopen2(file, "stage", H5P_DEFAULT);
    write_attr(pst, "values", "0 training (seeds 1..packings, what the optimiser saw)\n1 validation");
    H5Dclose(pst);
    const hid_t psd = H5Dopen2(file, "seeds", H5P_DEFAULT);
    write_attr(psd, "columns", "first seed\nnumber of packings");
    H5Dclose(psd);
    const hid_t pf = H5Dopen2(file, "failed", H5P_DEFAULT);
    write_attr(pf, "values", "0 ran\n1 a packing failed: outputs NaN, objective the penalty (inverse/packings.h)");
    std::string reasons;  // a line per row, empty lines kept (join drops leading empty ones)
    for (std::size_t i = 0; i < failures.size(); ++i) reasons += (i ? "\n" : "") + failures[i];
    write_attr(pf, "reasons", reasons);
    H5Dclose(pf);
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  check(H5Fclose(file), "closing " + tmp.path());
  tmp.commit();
}

InverseLog read_inverse_log(const std::string& path) {
  const h5::QuietErrors quiet;  // a missing dataset is reported below, naming the log
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file (expected an inverse-study log)");
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw InputError(path + ": cannot open the inverse-study log");
  InverseLog log;
  try {
    log.fingerprint = read_attr(file, ".", "fingerprint");
    log.study = read_attr(file, ".", "study");
    log.keys = split(read_attr(file, "parameters", "keys"));
    hsize_t n = 0, p = 0, m = 0, mc = 0, k = 0, kc = 0;
    const auto x = read_matrix(file, "parameters", n, p);
    const auto y = read_matrix(file, "outputs", m, mc);
    const auto f = read_matrix(file, "objective", k, kc);
    const auto w = read_matrix(file, "wall_s", k, kc);
    // Outputs a log does not hold are NaN: it comes from a study without such a target (its
    // fingerprint says so).
    const std::vector<std::size_t> column = output_columns(file, mc);
    if (m != n || k != n || (n && p != log.keys.size())) throw std::runtime_error("inconsistent dataset shapes");
    // Logs written before the validation stage have no stage, seeds or standard errors: all
    // their rows are training evaluations (seeds filled in by the objective), errors unknown.
    const bool staged = H5Lexists(file, "stage", H5P_DEFAULT) > 0;
    std::vector<double> se, stage, seeds;
    if (staged) {
      hsize_t r = 0, c = 0;
      se = read_matrix(file, "standard_error", r, c);
      if (r != n || c != mc) throw std::runtime_error("inconsistent /standard_error shape");
      stage = read_matrix(file, "stage", r, c);
      if (r != n) throw std::runtime_error("inconsistent /stage shape");
      seeds = read_matrix(file, "seeds", r, c);
      if (r != n || c != 2) throw std::runtime_error("inconsistent /seeds shape");
    }
    // Logs written before failures were recorded: every row ran.
    std::vector<double> failed(n, 0.0);
    std::vector<std::string> reasons(n);
    if (H5Lexists(file, "failed", H5P_DEFAULT) > 0) {
      hsize_t r = 0, c = 0;
      failed = read_matrix(file, "failed", r, c);
      if (r != n) throw std::runtime_error("inconsistent /failed shape");
      std::istringstream in(read_attr(file, "failed", "reasons"));
      for (hsize_t i = 0; i < n && std::getline(in, reasons[i]);) ++i;
    }
    for (hsize_t i = 0; i < n; ++i) {
      Evaluation e;
      e.failed = failed[i] != 0;
      e.failure = reasons[i];
      e.x.assign(x.begin() + i * p, x.begin() + (i + 1) * p);
      e.y.fill(std::nan(""));
      for (hsize_t j = 0; j < mc; ++j) e.y[column[j]] = y[i * mc + j];
      e.objective = f[i];
      e.wall_s = w[i];
      e.se.fill(std::nan(""));
      e.seeds = {1, 0};  // unknown
      if (staged) {
        for (hsize_t j = 0; j < mc; ++j) e.se[column[j]] = se[i * mc + j];
        e.stage = stage[i] == 1 ? Stage::kValidation : Stage::kTraining;
        e.seeds = {int(seeds[2 * i]), int(seeds[2 * i + 1])};
      }
      log.evaluations.push_back(std::move(e));
    }
  } catch (const std::runtime_error& e) {
    H5Fclose(file);
    throw InputError(path + ": not an inverse-study log (" + e.what() + ")");
  }
  H5Fclose(file);
  return log;
}

}  // namespace granlab::inverse
