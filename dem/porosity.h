// Porosity of a 2D disk packing inside a measuring window (area fractions).
//
// The packing's porosity of record (measure_packing, deposit.h) divides by the box up to the
// highest disk's top, so it counts the rough free surface and the looser layers along the
// walls and the floor as pore space. The bulk porosity leaves them out: the disks' area
// inside a window set in from the walls and the floor by `wall_margin` and from the highest
// top by `top_margin`, over the window's area,
//
//     n_bulk = 1 - sum_k |D_k ∩ W| / |W|,
//     |D ∩ W| = ∫_{x0}^{x1} | [yc - h(x), yc + h(x)] ∩ [y0, y1] | dx,   h(x) = sqrt(r^2 - (x - xc)^2),
//
// each disk's clipped area by adaptive quadrature (GSL CQUAD: the integrand has kinks where
// the chord meets the window's edges and a square-root end at x = xc +- r).
#pragma once
#include <vector>

#include "dem/world.h"

namespace granlab::dem {

struct Window {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

// Area of the disk (xc, yc, r) inside the window, to a relative accuracy of about 1e-10.
double disk_area_in_window(double xc, double yc, double r, const Window& w);

// 1 - (disk area inside w) / |w|. Throws std::invalid_argument for an empty window.
double window_porosity(const Particles& p, const Window& w);

// The bulk window of a deposit in the box [0, width] x [0, ...]: set in by two largest radii
// (one diameter) from the walls and the floor and by two diameters from the highest disk's
// top, where the free surface is rough. The trimmed samples (dem/trim.h) are cut to it.
Window bulk_window(const Particles& p, double width_m);

// The bulk porosity of a deposit: window_porosity inside its bulk_window.
double bulk_porosity(const Particles& p, double width_m);

// The window porosity of horizontal slabs slab_m high from the floor (y = 0) up to the
// highest top (the last slab may be shorter), one diameter clear of the walls: how the
// packing's density varies with height.
std::vector<double> porosity_profile(const Particles& p, double width_m, double slab_m);

}  // namespace granlab::dem
