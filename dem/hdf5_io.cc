#include "dem/hdf5_io.h"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>

#include "core/command_line.h"
#include "core/output.h"
#include "core/sha256.h"

namespace granlab::dem {

namespace {

struct H5File {
  hid_t id;
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
};
struct H5Group {
  hid_t id;
  ~H5Group() {
    if (id >= 0) H5Gclose(id);
  }
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

void write_attr(hid_t loc, const std::string& name, const std::string& value);

// Every dataset carries its unit and what it is (docs/cli.md, "HDF5 output"): `h5dump -A`
// tells a stranger what every number is.
struct Meaning {
  const char* units;        // SI, per metre of thickness where extensive; "1" for pure numbers
  const char* description;
};

template <typename T>
void write_dataset(hid_t loc, const std::string& name, const T* data, hsize_t rows, hsize_t cols, hid_t type,
                   const Meaning& meaning) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {
    H5Sclose(space);
    throw std::runtime_error("HDF5: cannot create dataset " + name);
  }
  const herr_t st = (rows == 0) ? 0 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  write_attr(set, "units", meaning.units);
  write_attr(set, "description", meaning.description);
  H5Dclose(set);
  H5Sclose(space);
  check(st, "writing " + name);
}

void write_vec(hid_t loc, const std::string& name, const std::vector<double>& v, const Meaning& m) {
  write_dataset(loc, name, v.data(), v.size(), 0, H5T_NATIVE_DOUBLE, m);
}
void write_ivec(hid_t loc, const std::string& name, const std::vector<std::int32_t>& v, const Meaning& m) {
  write_dataset(loc, name, v.data(), v.size(), 0, H5T_NATIVE_INT32, m);
}

void write_attr(hid_t loc, const std::string& name, const std::string& value) {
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
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(a);
  H5Sclose(space);
}

void write_particles(hid_t loc, const Particles& p) {
  write_vec(loc, "x", p.x, {"m", "centre, x"});
  write_vec(loc, "y", p.y, {"m", "centre, y (up)"});
  write_vec(loc, "vx", p.vx, {"m/s", "velocity, x"});
  write_vec(loc, "vy", p.vy, {"m/s", "velocity, y"});
  write_vec(loc, "phi", p.phi, {"rad", "rotation, counter-clockwise"});
  write_vec(loc, "w", p.w, {"rad/s", "spin, counter-clockwise"});
  write_vec(loc, "r", p.r, {"m", "radius"});
  write_vec(loc, "m", p.m, {"kg/m", "mass per metre of thickness, rho pi r^2"});
  write_ivec(loc, "group", p.group, {"1", "index of the scene's [[group]] (in its order), -1 for none"});
}

void write_bonds(hid_t loc, const Bonds& b) {
  write_ivec(loc, "i", b.i, {"1", "first particle (index into particles)"});
  write_ivec(loc, "j", b.j, {"1", "second particle (index into particles)"});
  write_vec(loc, "d0", b.d0, {"m", "centre distance at bonding"});
  write_vec(loc, "half_width", b.b, {"m", "bond half-width b (docs/physics.md section 2)"});
  write_vec(loc, "crack_half_width", b.c, {"m", "micro-crack half-width c inside the bond"});
  write_vec(loc, "kn", b.kn, {"Pa", "tension stiffness, N/m per m of thickness"});
  write_vec(loc, "ks", b.ks, {"Pa", "shearing-torsion stiffness, N/m per m of thickness"});
  write_vec(loc, "kr", b.kr, {"N", "rolling-torsion stiffness, N m per rad per m of thickness"});
  std::vector<std::int32_t> broken(b.broken.begin(), b.broken.end());
  write_ivec(loc, "broken", broken, {"1", "1: broken, 0: intact"});
}

hid_t make_group(hid_t loc, const char* name) {
  const hid_t g = H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error(std::string("HDF5: cannot create group ") + name);
  return g;
}

// Writes through `body` into a temporary file renamed over path when complete (core/output.h).
template <typename F>
void atomic_h5(const std::string& path, F body) {
  output::TempFile tmp(path);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  {
    H5File f{H5Fcreate(tmp.path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)};
    if (f.id < 0) throw std::runtime_error("cannot create " + tmp.path());
    body(f.id);
  }
  tmp.commit();
}

}  // namespace

H5Attributes scene_provenance(const Scene& scene) {
  std::string overrides;
  for (const auto& s : scene.overrides) overrides += s + "\n";
  H5Attributes a;
  a.text = {{"scene", scene.path},
            {"scene_text", scene.text},
            {"overrides", overrides},
            {"scene_sha256", sha256_hex(scene.text + "\n# --set\n" + overrides)},
            {"granlab_version", GRANLAB_VERSION},
            {"command_line", command_line()}};
  return a;
}

void write_run_h5(const std::string& path, const World& initial, const World& final, const RunResult& r,
                  const H5Attributes& attributes, const CrackLog* breaks) {
  atomic_h5(path, [&](hid_t f) {
    for (const auto& [k, v] : attributes.text) write_attr(f, k, v);
    for (const auto& [k, v] : attributes.numbers) write_attr(f, k, v);
    write_attr(f, "units", "SI; a 2D model, so extensive quantities are per metre of thickness "
                           "(kg/m, N/m, J/m); each dataset has its own units and description attribute");
    write_attr(f, "dt_s", r.dt_s);
    write_attr(f, "steps", double(r.steps_done));
    write_attr(f, "plan", r.plan.describe());
    {
      H5Group g{make_group(f, "probes")};
      write_vec(g.id, "time_s", r.time_s, {"s", "time of each sample"});
      std::vector<double> flat;
      for (const auto& reg : r.region_velocity) flat.insert(flat.end(), reg.begin(), reg.end());
      if (!r.region_velocity.empty())
        write_dataset(g.id, "region_velocity_m_s", flat.data(), r.region_velocity.size(), r.time_s.size(),
                      H5T_NATIVE_DOUBLE, {"m/s", "mean velocity component of the free particles of each horizontal "
                                                 "region (rows, bottom first) at each sample (columns)"});
      if (!r.reaction_x_N_m.empty()) {
        write_vec(g.id, "reaction_x_N_m", r.reaction_x_N_m, {"N/m", "reaction force on the reaction group, x"});
        write_vec(g.id, "reaction_y_N_m", r.reaction_y_N_m, {"N/m", "reaction force on the reaction group, y"});
      }
    }
    {
      H5Group g{make_group(f, "energy")};
      const Ledger& l = r.ledger;
      write_vec(g.id, "kinetic", l.kinetic, {"J/m", "kinetic energy of the free particles"});
      write_vec(g.id, "bond", l.bond, {"J/m", "strain energy of the intact bonds"});
      write_vec(g.id, "contact", l.contact, {"J/m", "strain energy of the contact springs"});
      write_vec(g.id, "gravity", l.gravity, {"J/m", "potential energy in gravity"});
      write_vec(g.id, "drive_work", l.drive_work, {"J/m", "work done by the drives so far"});
      write_vec(g.id, "damping", l.damping, {"J/m", "energy removed by local damping so far"});
      write_vec(g.id, "contact_loss", l.contact_loss, {"J/m", "energy lost in contact damping and friction so far"});
      write_vec(g.id, "released", l.released, {"J/m", "strain energy released by crack growth and breaks so far"});
      write_vec(g.id, "shadow", l.shadow, {"J/m", "shadow (modified) energy of the integrator, for drift checks"});
    }
    if (breaks) {
      H5Group g{make_group(f, "breaks")};
      std::vector<double> t, x, y;
      std::vector<std::int32_t> bond, mode;
      for (const BreakEvent& e : breaks->breaks) {
        t.push_back(e.time_s);
        x.push_back(e.x_m);
        y.push_back(e.y_m);
        bond.push_back(std::int32_t(e.bond));
        mode.push_back(e.mode == BreakMode::Tension ? 0 : 1);
      }
      write_vec(g.id, "time_s", t, {"s", "time of each break"});
      write_ivec(g.id, "bond", bond, {"1", "the bond that broke (index into bonds)"});
      write_vec(g.id, "x_m", x, {"m", "bond centre at the break, x"});
      write_vec(g.id, "y_m", y, {"m", "bond centre at the break, y"});
      write_ivec(g.id, "mode", mode, {"1", "0: tension, 1: mixed mode"});
      write_attr(g.id, "growth_events", double(breaks->growth_events));
    }
    for (const auto& [name, w] : {std::pair<const char*, const World*>{"initial", &initial}, {"final", &final}}) {
      H5Group g{make_group(f, name)};
      H5Group gp{make_group(g.id, "particles")};
      write_particles(gp.id, w->p);
      H5Group gb{make_group(g.id, "bonds")};
      write_bonds(gb.id, w->bonds);
    }
  });
}

std::vector<double> read_h5_vector(const std::string& path, const std::string& dataset) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5File f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)};
  if (f.id < 0) throw std::runtime_error("cannot open " + path);
  const hid_t set = H5Dopen2(f.id, dataset.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(path + ": no dataset " + dataset);
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> out(std::size_t(n > 0 ? n : 0));
  herr_t st = n > 0 ? H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) : 0;
  H5Sclose(space);
  H5Dclose(set);
  check(st, "reading " + dataset);
  return out;
}

std::string read_h5_text_attribute(const std::string& path, const std::string& object, const std::string& name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5File f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)};
  if (f.id < 0) throw std::runtime_error("cannot open " + path);
  if (H5Aexists_by_name(f.id, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return "";
  const hid_t a = H5Aopen_by_name(f.id, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(a, type, value.data());
  H5Tclose(type);
  H5Aclose(a);
  return value.c_str();  // up to the terminating NUL
}

std::vector<std::string> h5_dataset_paths(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5File f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)};
  if (f.id < 0) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> out;
  auto visit = [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  check(H5Ovisit2(f.id, H5_INDEX_NAME, H5_ITER_INC, visit, &out, H5O_INFO_BASIC), "listing " + path);
  return out;
}

void write_sample_h5(const std::string& path, const Particles& p, const std::string& key, double width_m) {
  atomic_h5(path, [&](hid_t f) {
    write_attr(f, "key", key);
    write_attr(f, "width_m", width_m);
    write_vec(f, "x", p.x, {"m", "centre, x"});
    write_vec(f, "y", p.y, {"m", "centre, y (up)"});
    write_vec(f, "r", p.r, {"m", "radius"});
    write_vec(f, "m", p.m, {"kg/m", "mass per metre of thickness"});
  });
}

bool read_sample_h5(const std::string& path, const std::string& key, Particles& p, double& width_m) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::string stored;
  {
    H5File f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)};
    if (f.id < 0) return false;
    const hid_t a = H5Aopen(f.id, "key", H5P_DEFAULT);
    if (a < 0) return false;
    const hid_t type = H5Aget_type(a);
    stored.resize(H5Tget_size(type));
    H5Aread(a, type, stored.data());
    H5Tclose(type);
    H5Aclose(a);
    const hid_t wa = H5Aopen(f.id, "width_m", H5P_DEFAULT);
    if (wa < 0) return false;
    H5Aread(wa, H5T_NATIVE_DOUBLE, &width_m);
    H5Aclose(wa);
  }
  if (stored.c_str() != key) return false;
  const auto x = read_h5_vector(path, "x"), y = read_h5_vector(path, "y"), r = read_h5_vector(path, "r"),
             m = read_h5_vector(path, "m");
  p = Particles{};
  p.resize(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    p.x[k] = x[k];
    p.y[k] = y[k];
    p.r[k] = r[k];
    p.m[k] = m[k];
    p.I[k] = 0.5 * m[k] * r[k] * r[k];
    p.inv_m[k] = 1.0 / m[k];
    p.inv_I[k] = 1.0 / p.I[k];
  }
  return true;
}

}  // namespace granlab::dem
