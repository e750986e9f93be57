// The continuum scene (TOML, data/continuum/*.toml), plain data read once and validated. Bad
// input throws InputError naming the file, the key, the value and what is allowed. The law a
// scene runs with is the law file's (core/law.h).
#pragma once
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "continuum/explicit_dynamics.h"
#include "continuum/material.h"
#include "continuum/mesh.h"
#include "core/size_limits.h"

namespace granlab::continuum {

enum class Experiment { kWaveP, kWaveS, kTension, kStaticUniaxial };
const char* to_string(Experiment e);

struct Scene {
  std::string file;
  // [geometry]
  double width_m = 0.0, height_m = 0.0;
  int nx = 0, ny = 0;  // from nx/ny or element_size_m
  Pattern pattern = Pattern::kUnionJack;
  std::vector<Eigen::Vector2d> top_outline_m;  // always filled (flat top if not given)
  // [experiment]
  Experiment experiment = Experiment::kWaveP;
  Plane plane = Plane::kStrain;
  // [drive] (waves): the base moves at velocity_m_s (down for P, +x for S) for duration_s, then stops.
  double drive_velocity_m_s = 10.0, drive_duration_s = 0.0;
  bool lateral_rollers = false;  // "free" (DEM) or "roller" (uniaxial strain)
  // [regions]: `count` equal horizontal bands between the base and the top.
  int region_count = 6;
  // [time]
  double duration_s = 0.0, dt_fraction = 0.5;
  int sample_every = 1;
  // [damping]
  Damping damping;
  // [crack] (tension): centred at mid-height and mid-width, snapped to the mesh.
  double crack_half_length_m = 0.0;
  double j_inner_elements = 2.0, j_outer_elements = 5.0;
  double point_stress_m = 0.0;  // > 0: report the opening stress this far ahead of the tip
  // [load] (tension, static_uniaxial): "grip" (base fixed, top displaced rigidly) or
  // "traction" (uniform stress on top and base, rigid motion held minimally).
  bool grip = true;
  double stress_Pa = 1e6;
  // [output]: a ParaView frame every N steps (0: the first and last only)
  long frame_every = 0;
  // [limits]: memory and steps (core/size_limits.h)
  SizeLimits limits;
};

// `overrides` are "dotted.key=value" strings applied to the file before validation (the value
// is read as TOML: 1e10, true, "text" or bare text).
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// An override "key=value" whose value reads back as the same TOML float: 17 significant
// digits, and ".0" on a whole number, which TOML would otherwise read as an integer.
std::string real_override(const std::string& key, double value);
std::string integer_override(const std::string& key, int value);

}  // namespace granlab::continuum
