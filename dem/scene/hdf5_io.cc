#include "dem/scene/hdf5_io.h"


#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/command_line.h"
#include "core/sha256.h"
#include "core/h5_util.h"
#include "dem/scene/field_io.h"

namespace granlab::dem {

using h5::write_attr;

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
  h5::write_atomically(path, [&](hid_t f) {
    for (const auto& [k, v] : attributes.text) write_attr(f, k, v);
    for (const auto& [k, v] : attributes.numbers) write_attr(f, k, v);
    write_attr(f, "units", "SI; a 2D model, so extensive quantities are per metre of thickness "
                           "(kg/m, N/m, J/m); each dataset has its own units and description attribute");
    write_attr(f, "dt_s", r.dt_s);
    write_attr(f, "steps", double(r.steps_done));
    write_attr(f, "plan", r.plan.describe());
    {
      h5::Group g{h5::make_group(f, "probes")};
      h5::write(g.id, "time_s", r.time_s, {"s", "time of each sample"});
      std::vector<double> flat;
      for (const auto& reg : r.region_velocity) flat.insert(flat.end(), reg.begin(), reg.end());
      if (!r.region_velocity.empty())
        h5::write(g.id, "region_velocity_m_s", flat.data(), r.region_velocity.size(), r.time_s.size(), {"m/s", "mean velocity component of the free particles of each horizontal "
                                                 "region (rows, bottom first) at each sample (columns)"});
      if (!r.reaction_x_N_m.empty()) {
        h5::write(g.id, "reaction_x_N_m", r.reaction_x_N_m, {"N/m", "reaction force on the reaction group, x"});
        h5::write(g.id, "reaction_y_N_m", r.reaction_y_N_m, {"N/m", "reaction force on the reaction group, y"});
      }
    }
    {
      h5::Group g{h5::make_group(f, "energy")};
      const Ledger& l = r.ledger;
      for (const LedgerField& field : kLedgerFields) h5::write(g.id, field.name, l.*field.series, {"J/m", field.meaning});
    }
    if (breaks) {
      h5::Group g{h5::make_group(f, "breaks")};
      write_breaks(g.id, *breaks, FlagType::Int32);
    }
    for (const auto& [name, w] : {std::pair<const char*, const World*>{"initial", &initial}, {"final", &final}}) {
      h5::Group g{h5::make_group(f, name)};
      h5::Group gp{h5::make_group(g.id, "particles")};
      write_fields(gp.id, w->p, kOutput);
      h5::Group gb{h5::make_group(g.id, "bonds")};
      write_fields(gb.id, w->bonds, kOutput);
    }
  });
}

std::vector<double> read_h5_vector(const std::string& path, const std::string& dataset) {
  h5::File f{h5::open_read(path)};
  return h5::read<double>(f.id, dataset);
}

std::string read_h5_text_attribute(const std::string& path, const std::string& object, const std::string& name) {
  const h5::QuietErrors quiet;
  h5::File f{h5::open_read(path)};
  const hid_t o = H5Oopen(f.id, object.c_str(), H5P_DEFAULT);
  if (o < 0) return "";
  const std::string v = h5::read_text_attr(o, name);
  H5Oclose(o);
  return v;
}

std::vector<std::string> h5_dataset_paths(const std::string& path) {
  const h5::QuietErrors quiet;
  h5::File f{h5::open_read(path)};
  std::vector<std::string> out;
  auto visit = [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  h5::check(H5Ovisit2(f.id, H5_INDEX_NAME, H5_ITER_INC, visit, &out, H5O_INFO_BASIC), "listing " + path);
  return out;
}

void write_sample_h5(const std::string& path, const Particles& p, const std::string& key, double width_m) {
  h5::write_atomically(path, [&](hid_t f) {
    write_attr(f, "key", key);
    write_attr(f, "width_m", width_m);
    h5::write(f, "x", p.x, {"m", "centre, x"});
    h5::write(f, "y", p.y, {"m", "centre, y (up)"});
    h5::write(f, "r", p.r, {"m", "radius"});
    h5::write(f, "m", p.m, {"kg/m", "mass per metre of thickness"});
  });
}

bool read_sample_h5(const std::string& path, const std::string& key, Particles& p, double& width_m) {
  const h5::QuietErrors quiet;  // a file that is not a sample is a miss, not a message
  {
    h5::File f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)};
    if (f.id < 0) return false;
    if (h5::read_text_attr(f.id, "key") != key) return false;
    width_m = h5::read_number_attr(f.id, "width_m");
    if (!std::isfinite(width_m)) return false;
  }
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
