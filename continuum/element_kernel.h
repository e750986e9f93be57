// The explicit path's internal-force kernel over flat arrays (docs/physics.md section 7):
// f_e = -A_e B_e^T C B_e u_e for the CST elements, grouped by colour (no two elements of a
// colour share a node). Internal to continuum: callers use ElasticOperator::internal_force.
#pragma once
#include <cstdint>
#include <vector>

namespace granlab::continuum {

// The elements in the kernel's order, structure of arrays: element k has the x dofs
// dof0[k], dof1[k], dof2[k] (2 n of its nodes; the y dof is the next one), area A[k] and
// B's entries b0..b2, c0..c2 (already divided by 2A). Colour c is [colour_begin[c],
// colour_begin[c + 1]).
struct ElementArrays {
  std::vector<std::int32_t> dof0, dof1, dof2;
  std::vector<double> area, b0, b1, b2, c0, c1, c2;
  std::vector<int> colour_begin;
  int size() const { return static_cast<int>(area.size()); }
  int num_colours() const { return static_cast<int>(colour_begin.size()) - 1; }
};

// The plane stiffness C, row-major.
struct PlaneC {
  double c00, c01, c02, c10, c11, c12, c20, c21, c22;
};

// f -= A B^T C B u over the elements [begin, end), which must lie in one colour: with
//   eps   = (e_xx, e_yy, g_xy) = sum_i (b_i u_x,i, c_i u_y,i, c_i u_x,i + b_i u_y,i)
//   sigma = A C eps
//   f_x,i -= b_i s_xx + c_i s_xy,   f_y,i -= c_i s_yy + b_i s_xy,
// each sum taken left to right from 0. element_forces_scalar does this one element at a time;
// element_forces does it several elements at a time on the widest vectors the processor has
// (Google Highway, chosen at run time) with the same operations in the same order and no
// fused multiply-adds, so the two give the same bits.
void element_forces_scalar(const ElementArrays& e, int begin, int end, const PlaneC& C, const double* u, double* f);
void element_forces(const ElementArrays& e, int begin, int end, const PlaneC& C, const double* u, double* f);

// The instruction set element_forces runs on ("AVX3", "AVX2", "SSE4", "EMU128", ...).
const char* element_kernel_target();

}  // namespace granlab::continuum
