// Frames of a continuum wave run for ParaView (docs/cli.md, "granlab continuum"), the same way
// as the DEM's (dem/scene/frames.h), so a DEM run and its continuum twin open side by side: beside
// `--frames F.xmf`, the data F.frames.h5. Each frame is the mesh (triangles over the nodes'
// reference positions) with the nodes' displacement and velocity (vectors; warp by the
// displacement to see the deformed block) and the elements' stress sxx, syy, sxy. Written as
// the run goes; the data file is a temporary renamed when the run ends.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "continuum/elastic_operator.h"
#include "continuum/mesh.h"
#include "core/output.h"

namespace granlab::continuum {

class FrameWriter {
 public:
  FrameWriter(const std::string& out, const Mesh& mesh);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void write(long step, double t_s, const Vec& u, const Vec& v, const ElasticOperator& elastic);
  void commit();

 private:
  std::string out_;
  std::unique_ptr<output::TempFile> tmp_;
  std::int64_t file_ = -1;  // an HDF5 hid_t, kept out of this header
  std::size_t nodes_ = 0, elements_ = 0;
  std::vector<double> times_;
};

}  // namespace granlab::continuum
