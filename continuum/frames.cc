#include "continuum/frames.h"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/h5_util.h"
#include "core/xdmf.h"

namespace granlab::continuum {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is held as int64_t in continuum/frames.h");

namespace {

std::string frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frames/%06zu", k);
  return buf;
}

}  // namespace

FrameWriter::FrameWriter(const std::string& out, const Mesh& mesh)
    : out_(out), tmp_(std::make_unique<output::TempFile>(xdmf::frames_path(out))) {
  const h5::QuietErrors quiet;
  file_ = H5Fcreate(tmp_->path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create " + tmp_->path() + ": " + h5::innermost_error());
  nodes_ = mesh.x.size();
  elements_ = mesh.tri.size();
  h5::write_attr(file_, "units", "SI; plane model, per metre of thickness; each dataset has its units");
  { h5::Group g{h5::make_group(file_, "frames")}; }
  h5::Group g{h5::make_group(file_, "mesh")};
  std::vector<double> xyz(3 * nodes_, 0.0);
  for (std::size_t n = 0; n < nodes_; ++n) xyz[3 * n] = mesh.x[n].x(), xyz[3 * n + 1] = mesh.x[n].y();
  h5::write(g.id, "xyz", xyz.data(), nodes_, 3, {"m", "node reference positions (z = 0)"});
  std::vector<std::int32_t> tri(3 * elements_);
  for (std::size_t e = 0; e < elements_; ++e)
    for (int k = 0; k < 3; ++k) tri[3 * e + k] = mesh.tri[e][k];
  h5::write(g.id, "triangles", tri.data(), elements_, 3, {"1", "the three nodes of each element, counter-clockwise"});
}

FrameWriter::~FrameWriter() {
  const h5::QuietErrors quiet;
  if (file_ >= 0) H5Fclose(file_);
}

void FrameWriter::write(long step, double t_s, const Vec& u, const Vec& v, const ElasticOperator& elastic) {
  h5::Group g{h5::make_group(file_, frame_name(times_.size()))};
  h5::write_attr(g.id, "time_s", t_s);
  h5::write_attr(g.id, "step", double(step));
  std::vector<double> du(3 * nodes_, 0.0), dv(3 * nodes_, 0.0);
  for (std::size_t n = 0; n < nodes_; ++n) {
    du[3 * n] = u[2 * n], du[3 * n + 1] = u[2 * n + 1];
    dv[3 * n] = v[2 * n], dv[3 * n + 1] = v[2 * n + 1];
  }
  h5::write(g.id, "displacement", du.data(), nodes_, 3, {"m", "node displacement (z = 0)"});
  h5::write(g.id, "velocity", dv.data(), nodes_, 3, {"m/s", "node velocity (z = 0)"});
  std::vector<double> sxx(elements_), syy(elements_), sxy(elements_);
  for (std::size_t e = 0; e < elements_; ++e) {
    const Eigen::Vector3d s = elastic.stress(int(e), u);
    sxx[e] = s[0], syy[e] = s[1], sxy[e] = s[2];
  }
  h5::write(g.id, "stress_xx", sxx, {"Pa", "element stress, xx (tension > 0)"});
  h5::write(g.id, "stress_yy", syy, {"Pa", "element stress, yy"});
  h5::write(g.id, "stress_xy", sxy, {"Pa", "element stress, xy"});
  times_.push_back(t_s);
}

void FrameWriter::commit() {
  {
    const h5::QuietErrors quiet;
    H5Fclose(file_);
  }
  file_ = -1;
  tmp_->commit();
  const std::string h5 = std::filesystem::path(xdmf::frames_path(out_)).filename().string();
  const std::string N = std::to_string(nodes_), E = std::to_string(elements_);
  std::ostringstream x;
  x.precision(12);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
    << "<Grid Name=\"continuum\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::string f = frame_name(k);
    x << "<Grid Name=\"mesh\" GridType=\"Uniform\">\n<Time Value=\"" << times_[k] << "\"/>\n"
      << "<Topology TopologyType=\"Triangle\" NumberOfElements=\"" << E << "\">"
      << xdmf::item(h5, "mesh/triangles", E + " 3", true) << "</Topology>\n"
      << "<Geometry GeometryType=\"XYZ\">" << xdmf::item(h5, "mesh/xyz", N + " 3") << "</Geometry>\n"
      << xdmf::attribute("displacement", "Vector", "Node", xdmf::item(h5, f + "/displacement", N + " 3"))
      << xdmf::attribute("velocity", "Vector", "Node", xdmf::item(h5, f + "/velocity", N + " 3"));
    for (const char* s : {"stress_xx", "stress_yy", "stress_xy"})
      x << xdmf::attribute(s, "Scalar", "Cell", xdmf::item(h5, f + "/" + s, E));
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  output::write_text(xdmf::index_path(out_), x.str());
}

}  // namespace granlab::continuum
