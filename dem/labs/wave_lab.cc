#include "dem/labs/wave_lab.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/elastic.h"
#include "core/errors.h"
#include "core/format.h"
#include "dem/scene/build_world.h"
#include "dem/scene/frames.h"
#include "dem/probes.h"
#include "dem/scene/run_options.h"
#include "dem/porosity.h"
#include "dem/labs/uniaxial.h"

namespace granlab::dem {

ElasticFromSpeeds elastic_from_speeds(double c_l, double c_s) {
  const elastic::IsotropicConstants k = elastic::isotropic_from_speeds(c_l, c_s);
  ElasticFromSpeeds e;
  e.c_l_m_s = c_l;
  e.c_s_m_s = c_s;
  e.nu = k.nu;
  e.E_over_rho_m2_s2 = k.E_over_rho_m2_s2;
  return e;
}

namespace {

// One test on a copy of the prepared sample: its drives turned to `component` (0: S,
// sideways; 1: P, down), six regions probing that component.
WaveTest run_one(const PreparedRun& prepared, int component, double base_y, double length, bool progress,
                 const std::string& frames, std::size_t frame_every) {
  World w = prepared.world;
  const StableStep& st = prepared.stable;
  const Drive& d0 = w.drives.front();
  const double speed = std::hypot(d0.vx_m_s, d0.vy_m_s);
  for (Drive& d : w.drives) {
    d.vx_m_s = component == 0 ? speed : 0.0;
    d.vy_m_s = component == 0 ? 0.0 : -speed;
  }
  RunOptions o = prepared.options;
  o.region_probe = horizontal_regions(w, 6, component);
  o.progress = progress;
  WaveTest t;
  std::unique_ptr<FrameWriter> writer;
  if (!frames.empty()) {
    writer = std::make_unique<FrameWriter>(frames + (component == 1 ? "_p.h5" : "_s.h5"), w);
    writer->write(w, 0, 0.0, nullptr);
    o.frame_every = frame_every;
    o.frame = [&](const World& world, std::size_t step) { writer->write(world, step, double(step) * o.dt_s, nullptr); };
  }
  t.run = run(w, o, st);
  if (writer) {
    if (writer->last_step() != t.run.steps_done)
      writer->write(w, t.run.steps_done, double(t.run.steps_done) * o.dt_s, nullptr);
    writer->commit();
  }
  analysis::WaveRecord& rec = t.record;
  rec.dt_s = o.dt_s * double(o.sample_every);
  rec.length_m = length;
  rec.drive_end_s = d0.until_s;
  for (double h : o.region_probe.region_height_m) rec.region_height_m.push_back(h - (base_y - 0.0));
  rec.velocity = t.run.region_velocity;
  // The record keeps the sign of the motion (a P drive moves down), as the continuum's
  // does, so that the two overlay; the arrival reads the front moving with the drive.
  rec.drive_sign = component == 0 ? 1.0 : -1.0;
  t.speeds = analysis::estimate_wave_speeds(rec);
  const auto& sh = t.run.ledger.shadow;
  double ref = 0, dev = 0;
  bool have = false;
  for (std::size_t k = 0; k < sh.size(); ++k) {
    if (t.run.time_s[k] <= d0.until_s + 2 * o.dt_s) continue;
    if (!have) {
      ref = sh[k];
      have = true;
    }
    dev = std::max(dev, std::abs(sh[k] - ref));
  }
  t.shadow_drift = have && ref != 0 ? dev / std::abs(ref) : 0.0;
  return t;
}

// A wave test needs no contacts, damping, gravity, crack growth or initial agitation.
Scene wave_scene(const Scene& scene) {
  Scene sc = scene;
  sc.contacts = false;
  sc.local_damping = 0;
  sc.gravity = false;
  sc.crack_growth = false;
  sc.random_velocity_m_s = sc.random_spin_rad_s = 0;
  return sc;
}

// The wave estimators need histories of at least EstimatorOptions::min_samples samples. Too few
// comes from the scene: a run shorter than a few steps, or bonds nearly cut through (beta next
// to alpha) whose low stiffness makes the stable step long.
void require_enough_samples(const RunOptions& o, const Scene& sc) {
  const std::size_t samples = o.steps / std::max<std::size_t>(1, o.sample_every) + 1;
  const std::size_t need = analysis::EstimatorOptions{}.min_samples;
  if (samples >= need) return;
  std::string why = sc.path + ": the wave test would record " + std::to_string(samples) + " samples (" +
                    std::to_string(o.steps) + " steps of " + short_number(o.dt_s) + " s, one sample every " +
                    std::to_string(o.sample_every) + "); the wave estimators need at least " + std::to_string(need);
  if (sc.bond.beta > 0.9 * sc.bond.alpha)
    why += ". The bonds are nearly cut through (bond.beta = " + short_number(sc.bond.beta) + " next to bond.alpha = " +
           short_number(sc.bond.alpha) + "), so their stiffness is low and the stable step long";
  throw InputError(why + "; allowed: a longer time.duration_s, a smaller time.sample_every, or bond.beta further "
                         "below bond.alpha");
}

}  // namespace

WaveLabResult run_wave_lab(const Scene& scene_in, bool progress, const std::string& frames) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene sc = wave_scene(scene_in);
  if (sc.drives.empty())
    throw InputError(sc.path + ": a wave test needs a [[drive]] on the base group (speed and until_s)");
  if (sc.drives.front().until_s <= 0)
    throw InputError(sc.path + ": key 'drive[0].until_s': a wave test drives the base for a short time; give until_s > 0");
  if (progress) std::fprintf(stderr, "  building the sample (%s)\n", name_of(sc.source, kSourceNames));
  World w = build_world(sc);
  if (w.bonds.count_intact() == 0) {
    std::string why = sc.path + ": key 'bond.bonding_gap_m': value " + std::to_string(sc.bonding_gap_m) +
                      " m bonds no pair of this sample";
    if (sc.source == Source::kDeposit)
      why += " (deposition with sample.deposit.inflate_m = " + std::to_string(sc.deposit.inflate_m) +
             " m leaves settled neighbours about that far apart); allowed: a gap above the inflation";
    throw InputError(why);
  }
  WaveLabResult res = run_wave_tests(std::move(w), sc, progress, frames);
  res.porosity_bulk = sc.source == Source::kDeposit ? bulk_porosity(res.world.p, res.world.box_width_m) : std::nan("");
  if (sc.source == Source::kDeposit) res.porosity_profile = porosity_profile(res.world.p, res.world.box_width_m, 4e-3);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

WaveLabResult run_wave_tests(World sample, const Scene& scene, bool progress, const std::string& frames) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene sc = wave_scene(scene);
  sample.contacts = sample.gravity = false;
  sample.local_damping = 0;
  if (sample.drives.empty())
    throw InputError(sc.path + ": a wave test needs a [[drive]] on the base group (speed and until_s)");
  PreparedRun prepared = prepare_run(std::move(sample), sc);
  require_enough_samples(prepared.options, sc);
  const World& w = prepared.world;
  const StableStep& st = prepared.stable;
  WaveLabResult res;
  res.n_particles = w.p.size();
  res.n_bonds = w.bonds.count_intact();
  res.porosity = w.porosity;
  res.height_m = w.height_m;
  res.width_m = w.box_width_m;
  res.coordination = 2.0 * double(res.n_bonds) / double(res.n_particles);
  res.rho_bulk_kg_m3 = sc.density_kg_m3 * (1.0 - w.porosity);
  res.dt_stable_s = st.dt_stable_s;
  res.stable_method = st.method;
  // The column: from the mean height of the driven particles to the top surface.
  double base_y = 0;
  const auto& members = w.groups.at(w.drives.front().group).members;
  for (int k : members) base_y += w.p.y[k];
  base_y /= double(members.size());
  double top = 0;
  for (std::size_t k = 0; k < w.p.size(); ++k) top = std::max(top, w.p.y[k] + w.p.r[k]);
  res.length_m = top - base_y;
  double ground = HUGE_VAL;
  for (std::size_t k = 0; k < w.p.size(); ++k) ground = std::min(ground, w.p.y[k]);
  // horizontal_regions measures heights from the lowest particle centre; shift to base_y.
  const double shift = base_y - ground;
  if (progress) std::fprintf(stderr, "  P test\n");
  res.p = run_one(prepared, 1, shift, res.length_m, false, frames, sc.frame_every);
  if (progress) std::fprintf(stderr, "  S test\n");
  res.s = run_one(prepared, 0, shift, res.length_m, false, frames, sc.frame_every);
  res.dt_s = res.p.run.dt_s;
  res.steps = res.p.run.steps_done;
  res.physical = elastic_from_speeds(res.p.speeds.arrival_m_s, res.s.speeds.arrival_m_s);
  res.spectral = elastic_from_speeds(res.p.speeds.spectrum_m_s, res.s.speeds.spectrum_m_s);
  res.paper = elastic_from_speeds(res.p.speeds.paper_cycles_m_s, res.s.speeds.paper_cycles_m_s);
  res.E_Pa = res.physical.E_over_rho_m2_s2 * res.rho_bulk_kg_m3;
  res.regions = horizontal_regions(w, 6, 1);
  res.world = std::move(prepared.world);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

World turned_sample(const World& in) {
  World w = in;
  // The old base moves freely again; the new one is made kinematic below.
  for (const Drive& d : w.drives)
    for (int k : w.groups.at(d.group).members) {
      w.p.inv_m[k] = 1.0 / w.p.m[k];
      w.p.inv_I[k] = 1.0 / w.p.I[k];
    }
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, rmax = 0;
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    const double x = w.p.x[k], y = w.p.y[k];
    w.p.x[k] = y;
    w.p.y[k] = -x;
    std::swap(w.p.vx[k], w.p.vy[k]);
    w.p.vy[k] = -w.p.vy[k];
    x0 = std::min(x0, w.p.x[k] - w.p.r[k]);
    y0 = std::min(y0, w.p.y[k] - w.p.r[k]);
    x1 = std::max(x1, w.p.x[k] + w.p.r[k]);
    rmax = std::max(rmax, w.p.r[k]);
  }
  for (std::size_t k = 0; k < w.p.size(); ++k) w.p.x[k] -= x0, w.p.y[k] -= y0;
  for (std::size_t b = 0; b < w.bonds.size(); ++b) {
    w.bonds.theta0[b] -= M_PI / 2;
    w.bonds.theta[b] -= M_PI / 2;
    const double ux = w.bonds.ux[b], uy = w.bonds.uy[b];
    w.bonds.ux[b] = uy;
    w.bonds.uy[b] = -ux;
  }
  const double width = x1 - x0;
  // The base: the lowest disk of each column (top_layer of the sample mirrored in y).
  Particles mirrored = w.p;
  for (auto& y : mirrored.y) y = -y;
  std::vector<std::int32_t> base = top_layer(mirrored, 0.0, width, int(std::lround(width / (2.0 * rmax))));
  if (w.drives.empty()) throw std::invalid_argument("turned_sample: the sample has no drive (no base group)");
  Group g{w.groups.at(w.drives.front().group).name, std::move(base)};
  std::fill(w.p.group.begin(), w.p.group.end(), -1);
  w.groups = {g};
  for (int k : w.groups[0].members) w.p.group[k] = 0;
  for (Drive& d : w.drives) d.group = 0;
  w.drives.resize(1);
  apply_kinematics(w);
  w.box_width_m = width;
  return w;
}

}  // namespace granlab::dem
