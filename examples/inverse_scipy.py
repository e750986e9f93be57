#!/usr/bin/env python3
"""An inverse study scripted in Python: SciPy's Nelder-Mead drives the wave laboratory.

It reads a study file of `granlab inverse` (inverse/study.h: the scene, the fixed overrides,
the free parameters with their bounds, the targets) and searches the same unit box with
scipy.optimize.minimize instead of NLopt, minimising the same objective

    f(x) = sum_i w_i ((y_i(x) - t_i) / t_i)^2,   y(x) the mean over seeds 1..packings,

so its answer can be set beside the command's. The wave laboratory runs in C++ through the
granlab module, without the GIL; the search is ten lines of Python.

    PYTHONPATH=build/python /usr/bin/python3 examples/inverse_scipy.py --quick
    PYTHONPATH=build/python /usr/bin/python3 examples/inverse_scipy.py data/studies/target_rock.toml

--quick is data/studies/quick_lattice.toml (a small lattice, ~0.2 s an evaluation, seconds in
all). What `granlab inverse` does beyond the search is left out here: no log or resume, no
validation stage or verification, and no K_Ic target (the command derives the bond toughness
from its Griffith laboratory; such a target is reported as skipped). The answer is printed as
one JSON object on stdout; progress goes to stderr.
"""
import argparse
import json
import math
import pathlib
import sys
import time
import tomllib

import granlab
import numpy as np
from scipy.optimize import minimize

HERE = pathlib.Path(__file__).resolve().parent
QUICK_STUDY = HERE.parent / "data" / "studies" / "quick_lattice.toml"


def wave_output(result, quantity, convention):
    """A target's quantity in a `granlab.wave` result (docs/cli.md keys)."""
    if quantity in ("n_bonds", "porosity", "porosity_bulk"):
        return float(result[quantity])
    if convention == "physical":
        keys = {"c_l": "c_l_m_s", "c_s": "c_s_m_s", "nu": "nu", "E": "E_Pa"}
        return float(result[keys[quantity]])
    paper = result["estimators"]["paper_convention"]
    if quantity == "E":
        return paper["E_over_rho_m2_s2"] * result["rho_bulk_kg_m3"]
    keys = {"c_l": "c_l_m_s", "c_s": "c_s_m_s", "nu": "nu"}
    return float(paper[keys[quantity]])


class Parameter:
    """A free scene key seen by the optimiser as u in [0, 1] (inverse/study.cc's mapping)."""

    def __init__(self, table):
        self.key, self.min, self.max = table["key"], float(table["min"]), float(table["max"])
        self.log = bool(table.get("log", False))
        mid = math.sqrt(self.min * self.max) if self.log else (self.min + self.max) / 2
        self.start = float(table.get("start", mid))

    def to_value(self, u):
        if u <= 0:
            return self.min
        if u >= 1:
            return self.max
        if self.log:
            return math.exp(math.log(self.min) + u * (math.log(self.max) - math.log(self.min)))
        return self.min + u * (self.max - self.min)

    def to_unit(self, value):
        if self.log:
            return (math.log(value) - math.log(self.min)) / (math.log(self.max) - math.log(self.min))
        return (value - self.min) / (self.max - self.min)


class Study:
    def __init__(self, path):
        self.path = pathlib.Path(path)
        s = tomllib.loads(self.path.read_text())
        self.title = s.get("title", self.path.stem)
        self.scene = str((self.path.parent / s["scene"]).resolve())
        self.fixed = list(s.get("fixed", []))
        self.packings = int(s.get("packings", 1))
        self.max_evaluations = int(s.get("max_evaluations", 200))
        self.initial_step = float(s.get("initial_step", 0.1))
        self.parameters = [Parameter(p) for p in s["parameter"]]
        self.targets, self.skipped = [], []
        for t in s["target"]:
            (self.skipped if t["quantity"] == "K_Ic" else self.targets).append(t)
        if not self.targets:
            raise SystemExit(f"{path}: no target this example can compute (K_Ic needs `granlab inverse`)")
        self.evaluations = []

    def overrides(self, x):
        # repr() of a float is the shortest text that reads back exactly, as the command's own.
        return self.fixed + [f"{p.key}={x_i!r}" for p, x_i in zip(self.parameters, x)]

    def outputs(self, x):
        """Each target's quantity, averaged over seeds 1..packings (one packing: the scene's own seed)."""
        sets = self.overrides(x)
        seeds = range(1, self.packings + 1)
        runs = [granlab.wave(self.scene, sets + ([f"sample.deposit.seed={k}"] if self.packings > 1 else []))
                for k in seeds]
        return [float(np.mean([wave_output(r, t["quantity"], t.get("convention")) for r in runs]))
                for t in self.targets]

    def objective(self, u):
        x = [p.to_value(min(max(float(u_i), 0.0), 1.0)) for p, u_i in zip(self.parameters, u)]
        t0 = time.perf_counter()
        y = self.outputs(x)
        f = sum(t.get("weight", 1.0) * ((y_i - t["value"]) / t["value"]) ** 2 for t, y_i in zip(self.targets, y))
        self.evaluations.append((f, x, y))
        shown = " ".join(f"{p.key}={x_i:.5g}" for p, x_i in zip(self.parameters, x))
        print(f"scipy: {len(self.evaluations):4d} {shown} | f={f:.3e} ({time.perf_counter() - t0:.2f} s)",
              file=sys.stderr)
        return f


def solve(study, max_evaluations):
    u0 = np.array([p.to_unit(p.start) for p in study.parameters])
    # The first simplex: the start and one step along each axis of the unit box, as NLopt's
    # initial step (stepping back where a step would leave the box).
    simplex = [u0]
    for k in range(len(u0)):
        v = u0.copy()
        v[k] = v[k] + study.initial_step if v[k] + study.initial_step <= 1 else v[k] - study.initial_step
        simplex.append(v)
    return minimize(study.objective, u0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(u0),
                    options={"maxfev": max_evaluations, "initial_simplex": np.array(simplex),
                             "xatol": 1e-6, "fatol": 1e-12})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("study", nargs="?", help="study file (TOML; default: --quick's)")
    ap.add_argument("--quick", action="store_true", help=f"the quick study, {QUICK_STUDY.name}")
    ap.add_argument("--max-evaluations", type=int, help="the budget (default: the study's max_evaluations)")
    a = ap.parse_args()
    if a.quick and a.study:
        ap.error("--quick runs its own study; give either a study file or --quick")
    study = Study(QUICK_STUDY if a.quick or not a.study else a.study)
    t0 = time.perf_counter()
    res = solve(study, a.max_evaluations or study.max_evaluations)
    f, x, y = min(study.evaluations, key=lambda e: e[0])
    answer = {
        "study": str(study.path),
        "title": study.title,
        "algorithm": "scipy.optimize.minimize Nelder-Mead (bounded)",
        "parameters": {p.key: x_i for p, x_i in zip(study.parameters, x)},
        "objective": f,
        "targets": [{"quantity": t["quantity"], "convention": t.get("convention"), "target": t["value"],
                     "achieved": y_i, "relative_error": (y_i - t["value"]) / t["value"]}
                    for t, y_i in zip(study.targets, y)],
        "skipped_targets": [t["quantity"] for t in study.skipped],
        "evaluations": len(study.evaluations),
        "stop_reason": res.message,
        "wall_s": time.perf_counter() - t0,
    }
    print(json.dumps(answer, indent=2))


if __name__ == "__main__":
    main()
