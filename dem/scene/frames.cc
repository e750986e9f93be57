#include "dem/scene/frames.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <type_traits>

#include "core/xdmf.h"
#include "dem/bond_kernel.h"
#include "core/h5_util.h"
#include "dem/scene/field_io.h"

namespace granlab::dem {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is held as int64_t in dem/scene/frames.h");

namespace {

std::string frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frames/%06zu", k);
  return buf;
}

using xdmf::attribute;
using xdmf::item;

}  // namespace

std::string frames_path(const std::string& out) { return xdmf::frames_path(out); }
std::string xdmf_path(const std::string& out) { return xdmf::index_path(out); }

FrameWriter::FrameWriter(const std::string& out, const World& w)
    : out_(out), tmp_(std::make_unique<output::TempFile>(frames_path(out))) {
  const h5::QuietErrors quiet;
  file_ = H5Fcreate(tmp_->path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create " + tmp_->path() + ": " + h5::innermost_error());
  particles_ = w.p.size();
  bonds_ = w.bonds.size();
  h5::write_attr(file_, "units", "SI; 2D, per metre of thickness; each dataset has its units");
  { h5::Group g{h5::make_group(file_, "frames")}; }
  h5::Group g{h5::make_group(file_, "constant")};
  h5::write(g.id, "radius", w.p.r, {"m", "particle radius"});
  h5::write(g.id, "group", w.p.group, {"1", "index of the scene's [[group]], -1 for none"});
  // Vertex cells for the particles and for the breaks so far (0, 1, ... in both), so that
  // ParaView draws them as points in every representation.
  std::vector<std::int32_t> ids(std::max(particles_, 3 * bonds_));
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = std::int32_t(k);
  h5::write(g.id, "vertex_ids", ids, {"1", "0, 1, 2, ...: the vertex cells of the particles and breaks"});
  std::vector<std::int32_t> conn(2 * bonds_);
  for (std::size_t b = 0; b < bonds_; ++b) conn[2 * b] = w.bonds.i[b], conn[2 * b + 1] = w.bonds.j[b];
  h5::write(g.id, "bond_connectivity", conn.data(), bonds_, 2, {"1", "the two particles of each bond"});
}

FrameWriter::~FrameWriter() {
  const h5::QuietErrors quiet;
  if (file_ >= 0) H5Fclose(file_);
}

void FrameWriter::write(const World& w, std::size_t step, double time_s, const CrackLog* breaks) {
  h5::Group g{h5::make_group(file_, frame_name(steps_.size()))};
  h5::write_attr(g.id, "time_s", time_s);
  h5::write_attr(g.id, "step", double(step));
  const std::size_t n = w.p.size(), m = w.bonds.size();
  std::vector<double> xyz(3 * n, 0.0), v(3 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    xyz[3 * k] = w.p.x[k], xyz[3 * k + 1] = w.p.y[k];
    v[3 * k] = w.p.vx[k], v[3 * k + 1] = w.p.vy[k];
  }
  h5::write(g.id, "xyz", xyz.data(), n, 3, {"m", "particle centres (z = 0)"});
  h5::write(g.id, "velocity", v.data(), n, 3, {"m/s", "particle velocity (z = 0)"});
  h5::write(g.id, "spin", w.p.w, {"rad/s", "particle spin"});
  std::vector<double> strain(m);
  for (std::size_t b = 0; b < m; ++b) strain[b] = bond_strain(w.p, w.bonds, b).u_n / w.bonds.d0[b];
  h5::write(g.id, "strain", strain, {"1", "bond normal strain u_n / d0 (tension > 0)"});
  write_fields(g.id, w.bonds, kFrame);
  const std::size_t nb = breaks ? breaks->breaks.size() : 0;
  std::vector<double> bxyz(3 * nb, 0.0), bt(nb);
  std::vector<std::int32_t> mode(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    const BreakEvent& e = breaks->breaks[k];
    bxyz[3 * k] = e.x_m, bxyz[3 * k + 1] = e.y_m, bt[k] = e.time_s;
    mode[k] = e.mode == BreakMode::Tension ? 0 : 1;
  }
  h5::write(g.id, "break_xyz", bxyz.data(), nb, 3, {"m", "centres of the bonds broken so far"});
  h5::write(g.id, "break_time_s", bt, {"s", "time of each break"});
  h5::write(g.id, "break_mode", mode, {"1", "0: tension, 1: mixed"});
  steps_.push_back(step);
  times_.push_back(time_s);
  breaks_.push_back(nb);
}

void FrameWriter::commit() {
  {
    const h5::QuietErrors quiet;
    H5Fclose(file_);
  }
  file_ = -1;
  tmp_->commit();
  const std::string h5 = std::filesystem::path(frames_path(out_)).filename().string();
  const std::string N = std::to_string(particles_), M = std::to_string(bonds_);
  std::ostringstream x;
  x.precision(12);  // frame times closer than 6 digits stay distinct
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n";
  // The first `count` vertex ids, as a hyperslab of the shared list.
  auto ids = [&](const std::string& count) {
    return "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" + count + "\" Type=\"HyperSlab\">"
           "<DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 " + count + "</DataItem>" +
           item(h5, "constant/vertex_ids", std::to_string(std::max(particles_, 3 * bonds_)), true) + "</DataItem>";
  };
  // One temporal collection of frames; each frame a spatial collection of the particles, the
  // bonds (when there are any) and the breaks so far (when there are any), so that ParaView
  // reads each frame as one multiblock of named blocks.
  x << "<Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    const std::string f = frame_name(k), K = std::to_string(breaks_[k]);
    x << "<Grid Name=\"frame\" GridType=\"Collection\" CollectionType=\"Spatial\">\n<Time Value=\"" << times_[k]
      << "\"/>\n";
    x << "<Grid Name=\"particles\" GridType=\"Uniform\">\n"
      << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << N << "\" NodesPerElement=\"1\">" << ids(N)
      << "</Topology>\n"
      << "<Geometry GeometryType=\"XYZ\">" << item(h5, f + "/xyz", N + " 3") << "</Geometry>\n"
      << attribute("velocity", "Vector", "Node", item(h5, f + "/velocity", N + " 3"))
      << attribute("spin", "Scalar", "Node", item(h5, f + "/spin", N))
      << attribute("radius", "Scalar", "Node", item(h5, "constant/radius", N))
      << attribute("group", "Scalar", "Node", item(h5, "constant/group", N, true)) << "</Grid>\n";
    if (bonds_ > 0) {
      x << "<Grid Name=\"bonds\" GridType=\"Uniform\">\n"
        << "<Topology TopologyType=\"Polyline\" NumberOfElements=\"" << M << "\" NodesPerElement=\"2\">"
        << item(h5, "constant/bond_connectivity", M + " 2", true) << "</Topology>\n"
        << "<Geometry GeometryType=\"XYZ\">" << item(h5, f + "/xyz", N + " 3") << "</Geometry>\n";
      x << attribute("strain", "Scalar", "Cell", item(h5, f + "/strain", M));
      const Bonds none;  // only the arrays' names and types are needed
      for_each_bond_field([&](const Field& field, const auto& v) {
        constexpr bool integer = std::is_integral_v<typename std::decay_t<decltype(v)>::value_type>;
        if (field.use & kFrame) x << attribute(field.name, "Scalar", "Cell", item(h5, f + "/" + field.name, M, integer));
      }, none);
      x << "</Grid>\n";
    }
    if (breaks_[k] > 0)
      x << "<Grid Name=\"breaks\" GridType=\"Uniform\">\n"
        << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << K << "\" NodesPerElement=\"1\">" << ids(K)
        << "</Topology>\n"
        << "<Geometry GeometryType=\"XYZ\">" << item(h5, f + "/break_xyz", K + " 3") << "</Geometry>\n"
        << attribute("time_s", "Scalar", "Node", item(h5, f + "/break_time_s", K))
        << attribute("mode", "Scalar", "Node", item(h5, f + "/break_mode", K, true)) << "</Grid>\n";
    x << "</Grid>\n";
  }
  x << "</Grid>\n";
  x << "</Domain>\n</Xdmf>\n";
  output::write_text(xdmf_path(out_), x.str());
}

}  // namespace granlab::dem
