// Wave speed from the period of a standing wave: the verification measurement whose
// discretisation error is the dispersion of the fundamental mode, O((kh)^2), rather than the
// O(h^0.75)-ish lag of a dispersed pulse front.
//
// A strip of length L along y with its ends held in the wave component is released from the
// fundamental mode shape u_c(y) = A sin(k y), k = pi / L (wavelength 2L), at rest:
//   P (uniaxial strain): c = u_y, the long sides on rollers (u_x = 0), c_expected = sqrt(C22/rho);
//   S (a shear layer):   c = u_x, the long sides held in y (u_y = 0), c_expected = sqrt(C66/rho).
// The mass-weighted projection q(t) = sum_d m_d phi_d u_d / sum_d m_d phi_d^2 on the mode shape
// oscillates as cos(omega t); its zero crossings (linear interpolation between steps; q is
// straight there, so the error is O(dt^3)) are fitted by t_j = t_0 + j T / 2, and
//   c_measured = omega / k = 2 L / T.
// For linear elements with lumped mass (1D reduction) omega_h = (2 c / h) sin(k h / 2), so the
// mesh makes c low by (kh)^2 / 24; central differences raise it by (omega dt)^2 / 24.
#pragma once
#include "continuum/material.h"
#include "continuum/mesh.h"

namespace granlab::continuum {

enum class WaveKind { kP, kS };

struct ModalWaveOptions {
  WaveKind kind = WaveKind::kP;
  int elements_per_wavelength = 20;  // even: the strip has half of them along L
  int elements_across = 2;           // square cells across the strip
  double length_m = 1.0;
  double dt_fraction = 0.5;          // of the element-bound stable step
  int half_periods = 20;             // zero crossings fitted
  Pattern pattern = Pattern::kUnionJack;
};

struct ModalWaveResult {
  double speed_m_s = 0.0, expected_m_s = 0.0;
  double relative_error = 0.0;  // speed / expected - 1 (signed)
  double period_s = 0.0, dt_s = 0.0;
  long steps = 0;
  int elements = 0;
};

// Throws InputError for odd or too few elements per wavelength, UnstableError if the run
// never crosses zero (a blown-up state).
ModalWaveResult modal_wave_speed(const PlaneElasticity& material, const ModalWaveOptions& options);

}  // namespace granlab::continuum
