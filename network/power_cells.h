// The particles' own cells for the network model's homogenisation (docs/physics.md section
// 10.1): the power (radical) tessellation of the disks, each cell clipped to the sample's box,
//
//     cell_i = { q in box : |q - x_i|^2 - r_i^2 <= |q - x_j|^2 - r_j^2  for every j },
//
// the Voronoi tessellation when the radii are equal. The power plane of two disks is their
// radical axis, which for touching disks passes through the contact point: each disk's half
// of a bond segment lies in its own cell (a Voronoi bisector would cut the larger disk of a
// polydisperse pair). On a regular lattice every interior cell is the unit cell (the square
// of side s, the hexagon of area sqrt(3)/2 s^2), so the cells' area and the bond line inside
// them count one periodic cell per particle whatever the window.
//
// Why by hand: Boost.Polygon's voronoi (libboost-dev, on the machine only as a dependency of
// python3-pythran, not of the project) has no weights and takes integer coordinates, so it
// cannot give the power cells of a polydisperse deposit; CGAL's regular triangulation
// would, at the cost of a new dependency (libcgal-dev with GMP and MPFR) and of building the
// dual cells and clipping the unbounded ones ourselves. The model needs only the cells of the
// window's own particles, each a convex polygon: the box clipped by the power planes of the
// neighbours found on a grid, with a stopping radius that is proven below (power_cell).
#pragma once
#include <cstdint>
#include <vector>

#include "dem/porosity.h"
#include "dem/state.h"

namespace granlab::network {

// A convex polygon, counter-clockwise (empty when the cell is empty).
struct Polygon {
  std::vector<double> x, y;
};

double polygon_area(const Polygon& poly);

// Fraction of the segment (ax, ay) -> (bx, by) inside the closed convex polygon (Cyrus-Beck).
double segment_fraction_in_polygon(double ax, double ay, double bx, double by, const Polygon& poly);

// The power cells of the particles with wanted[q] set, among all of p, clipped to box; the
// others' cells are left empty. on_box[q]: the cell reaches the box's boundary (a particle of
// the sample's free surface, floor or walls, whose cell the box closes rather than the
// neighbours; also set for a wanted particle whose centre is outside the box).
struct PowerCells {
  std::vector<Polygon> cell;
  std::vector<double> area_m2;
  std::vector<std::uint8_t> on_box;
};
PowerCells power_cells(const dem::Particles& p, const std::vector<std::uint8_t>& wanted, const dem::Window& box);

// Per bond: the fraction of its branch segment (centre to centre) inside the union of the
// given cells (those of the wanted particles; the cells do not overlap, so the fractions in
// each add up), 0 for a broken bond. Fractions within 1e-12 of 0 or 1 are snapped to them
// (round-off of a segment ending on, or crossing at, a cell's edge).
std::vector<double> bond_fractions_in_cells(const dem::Particles& p, const dem::Bonds& b, const PowerCells& cells);

}  // namespace granlab::network
