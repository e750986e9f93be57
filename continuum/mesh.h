// Triangle meshes for the plane solver: structured blocks, blocks under an irregular top
// outline (how a DEM sample's outline looks), and cracks as seams of duplicated nodes.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace granlab::continuum {

struct Mesh {
  std::vector<Eigen::Vector2d> x;       // node positions, m
  std::vector<std::array<int, 3>> tri;  // counter-clockwise node triples
  int num_nodes() const { return static_cast<int>(x.size()); }
  int num_dofs() const { return 2 * num_nodes(); }  // dof 2n is u_x of node n, 2n+1 is u_y
};

// How a structured cell is cut into triangles. Both avoid the directional bias of a single
// diagonal direction (which makes a mesh stiffer along one diagonal than the other):
//  - kUnionJack: two triangles per cell, the diagonal flipped on a checkerboard, so each
//    2x2 block forms a union jack. No extra nodes.
//  - kCrossed: four triangles per cell meeting at an added centre node (both diagonals).
enum class Pattern { kUnionJack, kCrossed };

// A column mapping between y = 0 and y_top(x): node (i, j) sits at x_i = i W / nx,
// y = j / ny * y_top(x_i). top_m is a polyline (x ascending, spanning [0, W], y > 0); a
// flat top of height H is {{0, H}, {W, H}}.
Mesh block_under_outline(double width_m, const std::vector<Eigen::Vector2d>& top_m, int nx, int ny,
                         Pattern pattern);
Mesh rectangle(double width_m, double height_m, int nx, int ny, Pattern pattern);
// A rectangle on the tensor grid of the given grid-line coordinates (ascending, from 0).
Mesh grid(const std::vector<double>& xs_m, const std::vector<double>& ys_m, Pattern pattern);

// Grid lines on [0, length]: spacing h_fine on [fine_lo, fine_hi], growing outward by at most
// `growth` per cell up to h_coarse, the outer spacings scaled so the ends land on 0 and length.
// fine_lo and fine_hi are grid lines (so a crack line or tip placed there lies on nodes).
std::vector<double> graded_axis(double length_m, double fine_lo_m, double fine_hi_m, double h_fine_m,
                                double h_coarse_m, double growth = 1.15);

// Height of a polyline outline at x (linear interpolation, clamped at the ends).
double outline_height(const std::vector<Eigen::Vector2d>& top_m, double x);

// A straight crack along y = y_m between the tips x_left_m < x_right_m. Nodes strictly
// between the tips on that line are split into a lower copy (the original) and an upper copy;
// every element whose centroid lies above the line is reconnected to the upper copies. The
// tip nodes stay single. Tips and line must lie on nodes (within tol_m), else InputError.
struct CrackSeam {
  double y_m = 0.0;
  int tip_left = -1, tip_right = -1;  // node ids
  std::vector<int> lower, upper;      // paired face nodes, ordered by x
};
CrackSeam add_crack_seam(Mesh& mesh, double y_m, double x_left_m, double x_right_m, double tol_m);

// Nodes inside an axis-aligned box (inclusive, with tolerance tol_m).
std::vector<int> nodes_in_box(const Mesh& mesh, double xmin, double xmax, double ymin, double ymax,
                              double tol_m = 1e-12);
// Nodes within tol_m of the lowest (bottom) or highest-in-their-column (top) boundary.
std::vector<int> bottom_nodes(const Mesh& mesh, double tol_m);
std::vector<int> top_nodes(const Mesh& mesh, const std::vector<Eigen::Vector2d>& top_m, double tol_m);

double triangle_area(const Mesh& mesh, int e);

}  // namespace granlab::continuum
