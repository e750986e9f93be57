"""examples/inverse_scipy.py --quick (SciPy's Nelder-Mead) against `granlab inverse` (NLopt's
SBPLX) on the same study, data/studies/quick_lattice.toml: two optimisers on one objective
must find the same answer, within what their stopping leaves open.

The tolerances (docs/python.md, "The SciPy example"): both answers reach each target within
the study's own tolerance (0.2 %), their achieved E and nu agree within 0.1 %, and their
parameters within 0.005 (bond.nu, absolute) and 1 % (bond.E_Pa, relative). nu moves by only
0.022 over the whole bond.nu range, so bond.nu is the loosely determined one, and E at a given
bond modulus falls by ~2 % per 0.01 of bond.nu, hence the looser bond.E_Pa. Both runs are
deterministic; the margins (about ten times what they differ by here) are for other machines.
"""
import json
import subprocess
import sys
import tempfile
import time
import unittest

from common import SOURCE, cli_json

STUDY = SOURCE / "data" / "studies" / "quick_lattice.toml"
EXAMPLE = SOURCE / "examples" / "inverse_scipy.py"


class InverseExampleTest(unittest.TestCase):
    def test_scipy_example_agrees_with_granlab_inverse(self):
        with tempfile.TemporaryDirectory() as d:
            t0 = time.perf_counter()
            nlopt = cli_json("inverse", STUDY, "--fresh", "--log", f"{d}/quick.inverse.h5")
            nlopt_wall = time.perf_counter() - t0
        t0 = time.perf_counter()
        p = subprocess.run([sys.executable, str(EXAMPLE), "--quick"], capture_output=True, text=True)
        scipy_wall = time.perf_counter() - t0
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        scipy = json.loads(p.stdout)
        print(f"\ngranlab inverse: {nlopt['parameters']} in {nlopt['evaluations']} evaluations, {nlopt_wall:.1f} s",
              file=sys.stderr)
        print(f"inverse_scipy.py: {scipy['parameters']} in {scipy['evaluations']} evaluations, {scipy_wall:.1f} s",
              file=sys.stderr)
        self.assertLess(scipy_wall, 60)

        a, b = nlopt["parameters"], scipy["parameters"]
        self.assertLess(abs(a["bond.E_Pa"] / b["bond.E_Pa"] - 1), 0.01)
        self.assertLess(abs(a["bond.nu"] - b["bond.nu"]), 0.005)
        achieved = {t["quantity"]: t["achieved"] for t in nlopt["targets"]}
        for t in scipy["targets"]:
            with self.subTest(quantity=t["quantity"]):
                self.assertLess(abs(t["relative_error"]), 0.002)
                self.assertLess(abs(t["achieved"] / achieved[t["quantity"]] - 1), 0.001)
        for t in nlopt["targets"]:
            self.assertTrue(t["reached"], t)


if __name__ == "__main__":
    unittest.main()
