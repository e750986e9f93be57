// The per-particle and per-bond arrays of dem::Particles and dem::Bonds, each declared once
// with its name in files, its unit and meaning, and where it goes. Everything that walks the
// arrays (reordering, trimming, checkpoints, the run's HDF5 output, ParaView frames) walks
// these lists, so a new array is added in one place and cannot be forgotten by one of them.
//
//   for_each_particle_field(f, p)     calls f(const Field&, std::vector<T>& of p) per array;
//   for_each_particle_field(f, p, q)  f(field, p's array, q's array): copies between states;
//   for_each_bond_field(f, b...)      the same for the bonds.
//
// Each state may be const (writing) or not (reading, permuting).
#pragma once
#include "dem/state.h"

namespace granlab::dem {

// Where an array goes, as bits of Field::use.
enum FieldUse : unsigned {
  kRestart = 1,  // changes during a run: a checkpoint writes it and a resume restores it
  kOutput = 2,   // written to the run's HDF5 file (dem/scene/hdf5_io.h)
  kFrame = 4,    // written to every ParaView frame (dem/scene/frames.h)
};

struct Field {
  const char* name;  // dataset name in every file that holds it
  const char* unit;
  const char* meaning;
  unsigned use;  // FieldUse bits; an array with none is still reordered and trimmed
};

template <class F, class... P>
void for_each_particle_field(F&& f, P&... p) {
  f(Field{"x", "m", "centre, x", kRestart | kOutput}, p.x...);
  f(Field{"y", "m", "centre, y (up)", kRestart | kOutput}, p.y...);
  f(Field{"vx", "m/s", "velocity, x", kRestart | kOutput}, p.vx...);
  f(Field{"vy", "m/s", "velocity, y", kRestart | kOutput}, p.vy...);
  f(Field{"phi", "rad", "rotation, counter-clockwise", kRestart | kOutput}, p.phi...);
  f(Field{"w", "rad/s", "spin, counter-clockwise", kRestart | kOutput}, p.w...);
  f(Field{"fx", "N/m", "force of the last step, x", kRestart}, p.fx...);
  f(Field{"fy", "N/m", "force of the last step, y", kRestart}, p.fy...);
  f(Field{"t", "N", "torque of the last step (N m per m)", kRestart}, p.t...);
  f(Field{"r", "m", "radius", kOutput}, p.r...);
  f(Field{"m", "kg/m", "mass per metre of thickness, rho pi r^2", kOutput}, p.m...);
  f(Field{"I", "kg m", "moment of inertia per metre of thickness, m r^2 / 2", 0}, p.I...);
  f(Field{"inv_m", "m/kg", "1 / m, 0 for a kinematic particle", 0}, p.inv_m...);
  f(Field{"inv_I", "1/(kg m)", "1 / I, 0 for a kinematic particle", 0}, p.inv_I...);
  f(Field{"group", "1", "index of the scene's [[group]] (in its order), -1 for none", kOutput}, p.group...);
}

template <class F, class... B>
void for_each_bond_field(F&& f, B&... b) {
  f(Field{"i", "1", "first particle (index into particles)", kOutput}, b.i...);
  f(Field{"j", "1", "second particle (index into particles)", kOutput}, b.j...);
  f(Field{"d0", "m", "centre distance at bonding", kOutput}, b.d0...);
  f(Field{"theta0", "rad", "bond-line angle at bonding", 0}, b.theta0...);
  f(Field{"theta", "rad", "current bond-line angle, unwrapped", kRestart}, b.theta...);
  f(Field{"ux", "1", "bond-line direction at the last force evaluation, x", kRestart}, b.ux...);
  f(Field{"uy", "1", "bond-line direction at the last force evaluation, y", kRestart}, b.uy...);
  f(Field{"half_width", "m", "bond half-width b (docs/physics.md section 2)", kOutput | kFrame}, b.b...);
  f(Field{"crack_half_width_initial", "m", "micro-crack half-width at bonding, c0 (as drawn)", kOutput | kFrame}, b.c0...);
  f(Field{"crack_half_width", "m", "micro-crack half-width c inside the bond", kRestart | kOutput | kFrame}, b.c...);
  f(Field{"kn", "Pa", "tension stiffness, N/m per m of thickness", kRestart | kOutput | kFrame}, b.kn...);
  f(Field{"ks", "Pa", "shearing-torsion stiffness, N/m per m of thickness", kRestart | kOutput | kFrame}, b.ks...);
  f(Field{"kr", "N", "rolling-torsion stiffness, N m per rad per m of thickness", kRestart | kOutput | kFrame}, b.kr...);
  f(Field{"broken", "1", "1: broken, 0: intact", kRestart | kOutput | kFrame}, b.broken...);
}

}  // namespace granlab::dem
