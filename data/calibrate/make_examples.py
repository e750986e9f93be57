#!/usr/bin/env python3
"""Regenerates the example calibration inputs in this folder (synthetic, seeded).

These are NOT DEM results: they are made from known constants plus seeded noise, so that the
calibrate commands have something to run on and their answers can be checked by eye.
  elastic_waves.csv  physical speeds of 6 packings around nu = 0.27, E/rho = 7.0e6 m^2/s^2
                     (twice the paper's Table 1 baseline speeds: its 2L/T convention is half
                     the pulse speed), 1.5 % packing-to-packing scatter, rho_bulk ~ 1670
  griffith_flat.csv  strengths of the 8 x 59 array (width 0.1254 m) for flat cracks of 1..24
                     bonds, K_Ic = 0.3 MPa sqrt(m), a0 = 1.5 mm, Feddersen correction, 3 % scatter
  lattice_waves.csv  square lattice s = 2.125 mm, R = 1 mm: C11 = C22 = 1.0e11, C66 = 1.77e10,
                     C12 = 0, three seeds, two of them with a uniaxial-strain test
"""
import math
import random

rng = random.Random(1989)
here = __file__.rsplit("/", 1)[0] if "/" in __file__ else "."

nu, e_over_rho = 0.27, 7.0e6
c_s = math.sqrt(e_over_rho / (2 * (1 + nu)))
c_l = c_s * math.sqrt(2 * (1 - nu) / (1 - 2 * nu))
with open(f"{here}/elastic_waves.csv", "w") as f:
    f.write("# Synthetic example (data/calibrate/make_examples.py), physical wave speeds.\n")
    f.write("seed,c_l_m_s,c_s_m_s,rho_bulk_kg_m3\n")
    for seed in range(1, 7):
        k = 1 + 0.015 * rng.gauss(0, 1)  # a packing's stiffness moves both speeds
        f.write(f"{seed},{c_l * k * (1 + 0.005 * rng.gauss(0, 1)):.1f},"
                f"{c_s * k * (1 + 0.005 * rng.gauss(0, 1)):.1f},{1670 * (1 + 0.01 * rng.gauss(0, 1)):.1f}\n")

K, a0, s = 0.3e6, 1.5e-3, 2.125e-3
W = 59 * s
with open(f"{here}/griffith_flat.csv", "w") as f:
    f.write("# Synthetic example (data/calibrate/make_examples.py): flat cracks of n bonds,\n")
    f.write("# half-length a = n s / 2, strip width W = 59 s.\n")
    f.write("n_bonds,half_length_m,strength_Pa,width_m\n")
    for n in [1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 24]:
        a = n * s / 2
        sigma = K / (math.sqrt(1 / math.cos(math.pi * a / W)) * math.sqrt(math.pi * (a + a0)))
        f.write(f"{n},{a:.6g},{sigma * math.exp(0.03 * rng.gauss(0, 1)):.6g},{W:.6g}\n")

C11, rho = 1.0e11, 2650 * math.pi * 1e-6 / s**2
ks = 4.0e10
C66 = ks * (2e-3) ** 2 / (2 * s * s)
with open(f"{here}/lattice_waves.csv", "w") as f:
    f.write("# Synthetic example (data/calibrate/make_examples.py): square lattice, 3 seeds.\n")
    f.write("# strain_yy, stress_xx_Pa: a uniaxial-strain test (eps_xx = 0); empty = not run.\n")
    f.write("seed,c_lx_m_s,c_ly_m_s,c_s_m_s,rho_bulk_kg_m3,strain_yy,stress_xx_Pa\n")
    for seed in range(1, 4):
        n = lambda: 1 + 0.002 * rng.gauss(0, 1)
        static = f"1e-05,{1.0e11 * 1e-5 * 0.001 * rng.gauss(0, 1):.4g}" if seed < 3 else ","
        f.write(f"{seed},{math.sqrt(C11 / rho) * n():.1f},{math.sqrt(C11 / rho) * n():.1f},"
                f"{math.sqrt(C66 / rho) * n():.1f},{rho:.1f},{static}\n")
