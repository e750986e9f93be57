// Frames of a DEM run for ParaView (docs/cli.md, "Frames for ParaView"): beside the output
// F.h5, the frames F.frames.h5 and an XDMF index F.xmf that ParaView opens as a time series
// of three blocks:
//   particles  points: velocity (vector), spin, radius, group;
//   bonds      two-point line cells over the same points: normal strain u_n / d0, the
//              micro-crack half-width, the stiffnesses kn, ks, kr, broken (0 intact, 1 broken);
//   breaks     points at the bonds broken so far: time of the break, mode (0 tension, 1 mixed).
// A frame is written as the run goes (dem/simulation.h's frame hook), never kept in memory;
// the frames file is a temporary renamed when the run ends, so an interrupted or failed run
// leaves neither file behind.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/output.h"
#include "dem/crack_growth.h"
#include "dem/world.h"

namespace granlab::dem {

// F.frames.h5 and F.xmf for the output F.h5 (F.xmf for F alone).
std::string frames_path(const std::string& out);
std::string xdmf_path(const std::string& out);

class FrameWriter {
 public:
  // Opens the frames file for `out` and writes what does not change (radii, groups, bonds).
  FrameWriter(const std::string& out, const World& w);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void write(const World& w, std::size_t step, double time_s, const CrackLog* breaks);
  std::size_t last_step() const { return steps_.empty() ? std::size_t(-1) : steps_.back(); }
  // Closes and renames the frames file and writes the XDMF index (temporary, then renamed).
  void commit();

 private:
  std::string out_;
  std::unique_ptr<output::TempFile> tmp_;
  std::int64_t file_ = -1;  // an HDF5 hid_t, kept out of this header
  std::size_t particles_ = 0, bonds_ = 0;
  std::vector<std::size_t> steps_, breaks_;
  std::vector<double> times_;
};

}  // namespace granlab::dem
