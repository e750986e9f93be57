#!/usr/bin/env python3
"""Convergence of breaking runs in the time step (docs/convergence.md).

Runs each shipped breaking scene over its own duration at time.dt_fraction from 0.9 down to
1/16 and prints, per step: the bonds broken, the
peak reaction, the strain energy released, the ledger's balance error over the drive work and
the run's wall time. Each scene's finest step is the reference; a row's errors are against it.

    scripts/step_convergence.py [--granlab build/apps/granlab] [--json out.json]

Only `granlab run --json` is called, so the table is what a user gets from the command.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
FRACTIONS = [0.9, 0.75, 0.5, 0.35, 0.25, 0.125, 0.0625, 0.03125, 0.015625]
# name, scene, extra overrides; the duration is the scene's own (steps at its dt_fraction)
# name, scene, extra overrides, the reaction's extreme that is the test's peak
CASES = [
    ("lattice_tension (damped)", "data/scenes/lattice_tension.toml", [], "max"),
    ("lattice_tension (undamped)", "data/scenes/lattice_tension.toml", ["damping.local=0"], "max"),
    ("deposit_compression", "data/scenes/deposit_compression.toml", [], "min"),
]


def run(granlab, scene, sets):
    cmd = [granlab, "run", str(HERE / scene), "--json"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"step_convergence: {' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-400:]}")
    return json.loads(p.stdout)


def study(granlab, name, scene, extra, extreme):
    # The scene's own run fixes the duration; the peak reaction is every step's (not only
    # the samples'), so the steps compare alike.
    own = run(granlab, scene, extra)
    duration = own["steps"] * own["dt_s"]
    rows = []
    for f in FRACTIONS:
        j = run(granlab, scene, extra + [f"time.dt_fraction={f}", "time.steps=0", f"time.duration_s={duration:.17g}"])
        e = j["energy_J_m"]
        rows.append({"dt_fraction": f, "steps": j["steps"], "bonds_broken": j["bonds_broken"],
                     "peak_reaction_N_m": j["reaction_peak"]["y"][extreme]["N_m"], "released_J_m": e["released"],
                     "balance_error_of_work": e["balance_error"] / e["drive_work"],
                     "released_shadow_of_work": e["released_shadow"] / e["drive_work"], "wall_s": j["wall_s"]})
    return {"case": name, "scene": scene, "sets": extra, "duration_s": duration, "rows": rows}


def table(s):
    ref = s["rows"][-1]
    out = [f"### {s['case']}: {s['duration_s']:.4g} s", "",
           "| dt_fraction | steps | bonds broken | peak reaction (N/m) | vs finest | released (J/m) | vs finest "
           "| balance error / work | released_shadow / work | wall (s) |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in s["rows"]:
        dp = r["peak_reaction_N_m"] / ref["peak_reaction_N_m"] - 1 if ref["peak_reaction_N_m"] else 0.0
        dr = r["released_J_m"] / ref["released_J_m"] - 1 if ref["released_J_m"] else 0.0
        out.append(f"| {r['dt_fraction']:g} | {r['steps']} | {r['bonds_broken']} | {r['peak_reaction_N_m']:.4g} "
                   f"| {dp:+.1%} | {r['released_J_m']:.4g} | {dr:+.1%} | {r['balance_error_of_work']:.1e} "
                   f"| {r['released_shadow_of_work']:.1e} | {r['wall_s']:.2f} |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--granlab", default=str(HERE / "build/apps/granlab"))
    ap.add_argument("--json", help="write the rows here as JSON")
    a = ap.parse_args()
    studies = []
    for name, scene, extra, extreme in CASES:
        print(f"step_convergence: {name}", file=sys.stderr)
        studies.append(study(a.granlab, name, scene, extra, extreme))
        print(table(studies[-1]))
    if a.json:
        Path(a.json).write_text(json.dumps(studies, indent=1) + "\n")


if __name__ == "__main__":
    main()
