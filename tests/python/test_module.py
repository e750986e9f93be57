"""The granlab module (docs/python.md) against the command line it wraps.

Run through ctest (tests/python/CMakeLists.txt sets PYTHONPATH and GRANLAB_BIN):
    cd build && ctest -R Python.Module --output-on-failure
"""
import math
import pathlib
import tempfile
import threading
import unittest

import numpy as np

import granlab
from common import SCENES, SOURCE, cli_error, cli_json, sets_args

P_WAVE = SCENES / "lattice_p_wave.toml"
# A lattice small enough for a run in a fraction of a second, with the six regions.
TINY = ["sample.lattice.rows=12", "sample.lattice.columns=6", "time.duration_s=2e-5"]
# The quick study's lattice (data/studies/quick_lattice.toml): a wave test in ~0.2 s.
SMALL_WAVE = ["sample.lattice.rows=20", "sample.lattice.columns=12", "time.duration_s=1e-4"]

# The unstable lattice of tests/dem/scene_test.cc (Cli.UnstableRunExitsWith3...): above the
# stable step, with random velocities to excite the fastest mode.
UNSTABLE = """title = "unstable lattice"
[sample]
source = "lattice"
radius_m = 1e-3
[sample.lattice]
kind = "square"
rows = 4
columns = 5
gap_m = 1e-4
[bond]
E_Pa = 2e10
alpha = 0.5
beta = 0.0125
[time]
dt_fraction = 1.05
above_stable_reason = "the instability check's test"
steps = 20000
[initial]
random_velocity_m_s = 1e-3
random_spin_rad_s = 1.0
"""


def without(d, *keys):
    return {k: v for k, v in d.items() if k not in keys}


class SceneTest(unittest.TestCase):
    def test_load_scene_with_overrides(self):
        sc = granlab.load_scene(P_WAVE, TINY)
        self.assertEqual(sc.path, str(P_WAVE))
        self.assertEqual(sc.title, "square lattice P wave")
        self.assertEqual(sc.overrides, TINY)
        self.assertEqual(sc.source, "lattice")
        self.assertEqual(sc.duration_s, 2e-5)
        self.assertEqual(sc.n_particles_estimate, 72)
        self.assertIn("granlab.Scene", repr(sc))

    def test_bad_override_is_value_error_with_the_command_line_message(self):
        for bad in ["bond.E_Pa=-1", "bond.nope=1", "time.dt_fraction=abc", "no_equals_sign"]:
            with self.subTest(bad=bad):
                expected = cli_error("run", P_WAVE, "--set", bad)
                with self.assertRaises(ValueError) as caught:
                    granlab.load_scene(P_WAVE, [bad])
                self.assertEqual(str(caught.exception), expected)
                with self.assertRaises(ValueError) as caught:  # the same through a laboratory
                    granlab.wave(P_WAVE, [bad])
                self.assertEqual(str(caught.exception), expected)

    def test_missing_file_is_value_error_with_the_command_line_message(self):
        missing = SCENES / "no_such_scene.toml"
        with self.assertRaises(ValueError) as caught:
            granlab.load_scene(missing)
        self.assertEqual(str(caught.exception), cli_error("run", missing))

    def test_a_scene_argument_of_another_type_is_a_type_error(self):
        with self.assertRaises(TypeError):
            granlab.run(42)
        with self.assertRaises(TypeError):  # one string is not a list of overrides
            granlab.load_scene(P_WAVE, "bond.E_Pa=1e10")


class RunTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scene = granlab.load_scene(P_WAVE, TINY)
        cls.r = granlab.run(cls.scene)

    def test_arrays_have_the_run_shapes(self):
        r = self.r
        n_samples = r["time_s"].shape[0]
        self.assertGreater(n_samples, 2)
        self.assertEqual(r["time_s"].dtype, np.float64)
        self.assertEqual(r["region_velocity"].shape, (6, n_samples))
        for name, e in r["energy_J_m"].items():
            with self.subTest(term=name):
                self.assertEqual(e.shape, (n_samples,))
                self.assertTrue(np.all(np.isfinite(e)))
        self.assertEqual(r["reaction_y_N_m"].shape, (n_samples,))
        for k in ["x", "y", "vx", "vy", "phi", "w", "r"]:
            self.assertEqual(r["particles"][k].shape, (72,))
        n_bonds = 12 * 5 + 11 * 6  # rows (cols - 1) + (rows - 1) cols
        self.assertEqual(r["bonds"]["i"].shape, (n_bonds,))
        self.assertEqual(r["bonds"]["i"].dtype, np.int32)
        self.assertEqual(r["bonds"]["broken"].dtype, np.bool_)
        self.assertFalse(r["bonds"]["broken"].any())
        self.assertEqual(r["n_bonds"], n_bonds)
        self.assertEqual(r["steps"], math.ceil(self.scene.duration_s / r["dt_s"]))
        self.assertTrue(np.all(np.diff(r["time_s"]) > 0))

    def test_energy_balances(self):
        e = self.r["energy_J_m"]
        scale = np.max(np.abs(e["drive_work"]))
        self.assertGreater(scale, 0)  # the base was driven
        self.assertLess(np.max(np.abs(e["balance_error"])), 0.05 * scale)

    def test_summary_equals_the_command_line(self):
        j = cli_json("run", P_WAVE, *sets_args(TINY))
        r = self.r
        for k, v in without(j, "wall_s", "loop_wall_s", "energy_J_m").items():
            with self.subTest(key=k):
                self.assertEqual(r[k], v)
        # The command's energies are the state after the last step, as energy_final_J_m.
        for name, v in j["energy_J_m"].items():
            with self.subTest(energy=name):
                self.assertEqual(r["energy_final_J_m"][name], v)
        # The samples' series end at the last sample; the cumulative terms never decrease.
        self.assertLessEqual(float(r["energy_J_m"]["damping"][-1]), r["energy_final_J_m"]["damping"])

    def test_unstable_run_raises_unstable_error(self):
        self.assertTrue(issubclass(granlab.UnstableError, RuntimeError))
        with tempfile.TemporaryDirectory() as d:
            scene = pathlib.Path(d) / "unstable.toml"
            scene.write_text(UNSTABLE)
            with self.assertRaises(granlab.UnstableError) as caught:
                granlab.run(scene)
            self.assertIn("step", str(caught.exception))


class WaveTest(unittest.TestCase):
    def test_wave_equals_the_command_line_to_the_last_digit(self):
        j = cli_json("wave", P_WAVE, *sets_args(SMALL_WAVE))
        w = granlab.wave(granlab.load_scene(P_WAVE, SMALL_WAVE))
        for k in ["c_l_m_s", "c_s_m_s", "nu", "E_Pa", "E_over_rho_m2_s2", "n_bonds", "dt_s", "steps"]:
            with self.subTest(key=k):
                self.assertEqual(w[k], j[k])  # exact: the JSON numbers read back bit for bit
        self.assertEqual(without(w, "wall_s", "histories"), without(j, "wall_s"))

    def test_scene_overrides_add_to_its_own(self):
        base = granlab.load_scene(P_WAVE, SMALL_WAVE[:2])
        a = granlab.wave(base, SMALL_WAVE[2:])
        b = granlab.wave(P_WAVE, SMALL_WAVE)
        self.assertEqual(without(a, "wall_s", "histories"), without(b, "wall_s", "histories"))

    def test_histories(self):
        w = granlab.wave(P_WAVE, SMALL_WAVE)
        for test in ["p", "s"]:
            h = w["histories"][test]
            n = h["time_s"].shape[0]
            self.assertEqual(h["region_velocity"].shape, (6, n))
            self.assertEqual(h["region_height_m"].shape, (6,))
        # The P test drives down: the bottom region moves down first.
        self.assertLess(w["histories"]["p"]["region_velocity"][0].min(), 0)

    def test_the_gil_is_released_while_it_runs(self):
        done = threading.Event()
        t = threading.Thread(target=lambda: (granlab.wave(P_WAVE, SMALL_WAVE), done.set()))
        ticks = 0
        t.start()
        while t.is_alive():
            ticks += 1
        t.join()
        self.assertTrue(done.is_set())
        # Held, the GIL would leave this loop a few turns per 5 ms switch interval.
        self.assertGreater(ticks, 10000)


class OtherLaboratoriesTest(unittest.TestCase):
    def test_calibrate_elastic_equals_the_command_line(self):
        csv = SOURCE / "data" / "calibrate" / "elastic_waves.csv"
        law = granlab.calibrate_elastic(csv)
        j = cli_json("calibrate", "elastic", csv)
        for k in ["E_Pa", "nu", "rho_bulk_kg_m3", "sigma", "convention"]:
            self.assertEqual(law[k], j[k])

    def test_calibrate_griffith_equals_the_command_line(self):
        csv = SOURCE / "data" / "calibrate" / "griffith_flat.csv"
        law = granlab.calibrate_griffith(csv, loss="huber")
        j = cli_json("calibrate", "griffith", csv, "--loss", "huber")
        for k in ["K_Ic_Pa_sqrt_m", "a0_m", "sigma"]:
            self.assertEqual(law[k], j[k])
        with self.assertRaises(ValueError):
            granlab.calibrate_griffith(csv, loss="square")
        with self.assertRaises(ValueError):
            granlab.calibrate_griffith(csv, width_m=-1.0)

    def test_continuum_equals_the_command_line(self):
        law = SOURCE / "data" / "continuum" / "example_law.json"
        scene = SOURCE / "data" / "continuum" / "wave_p.toml"
        j = cli_json("continuum", law, scene)
        c = granlab.continuum(law, scene)
        self.assertEqual(without(c, "wall_s"), without(j, "wall_s"))

    def test_griffith_equals_the_command_line(self):
        j = cli_json("griffith", "--set", "flat", "--cracks", "2:6")
        g = granlab.griffith(set="flat", cracks="2:6")
        self.assertEqual(g["fits"], j["fits"])
        with self.assertRaises(ValueError) as caught:
            granlab.griffith(method="implicit")
        self.assertEqual(str(caught.exception), cli_error("griffith", "--method", "implicit"))


if __name__ == "__main__":
    unittest.main()
