#!/usr/bin/env python3
"""The network model on packings of a recipe (docs/network_model.md): runs
`granlab network SCENE --json --set ... --set sample.deposit.seed=N` for seeds 1..N and prints,
per recipe, the mean and standard error of the coordination, the exact C11, C22, C12, C66,
the ratios affine/exact and Ritz/exact, the bulk-wave ratio c_s / c_l = sqrt(C66 / C22), the DEM uniaxial gauge stiffness against E_y and E_x,
and how the ratios move with the coordination (least-squares slope), then the per-packing rows.

Usage: network_table.py GRANLAB SCENE SEEDS NAME --set KEY=VALUE [--set ...] [NAME --set ...]
"""
import json
import math
import subprocess
import sys


def run(granlab, scene, sets, seed):
    args = [granlab, "network", scene, "--json", "--set", f"sample.deposit.seed={seed}"]
    for s in sets:
        args += ["--set", s]
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def mean_se(v):
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, float("nan")
    s2 = sum((x - m) ** 2 for x in v) / (len(v) - 1)
    return m, math.sqrt(s2 / len(v))


def slope(x, y):
    mx, my = sum(x) / len(x), sum(y) / len(y)
    sxx = sum((a - mx) ** 2 for a in x)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx if sxx > 0 else float("nan")


def report(name, rows):
    z = [r["coordination"] for r in rows]
    print(f"\n## {name}: {len(rows)} packings\n")
    print("| quantity | mean | s.e. | slope d/dz |")
    print("|---|---|---|---|")
    line = lambda q, v: print(f"| {q} | {mean_se(v)[0]:.4g} | {mean_se(v)[1]:.2g} | {slope(z, v):.3g} |")
    line("coordination z", z)
    line("bonds in the window", [r["weighted_bonds"] for r in rows])
    for c in ("C11", "C22", "C12", "C66"):
        line(f"{c} exact (GPa)", [r["exact"][c + "_Pa"] / 1e9 for r in rows])
    for est in ("affine", "ritz", "local"):
        for c in ("C11", "C22", "C12", "C66", "E_x", "E_y"):
            line(f"{c} {est}/exact", [r[est]["over_exact"][c] for r in rows])
    for est in ("affine", "ritz", "exact"):
        line(f"c_s / c_l along y {est}, sqrt(C66 / C22)", [(r[est]["C66_Pa"] / r[est]["C22_Pa"]) ** 0.5 for r in rows])
    for est in ("affine", "ritz", "exact"):
        line(f"E_y {est} (GPa)", [r[est]["E_y_Pa"] / 1e9 for r in rows])
        line(f"E_x {est} (GPa)", [r[est]["E_x_Pa"] / 1e9 for r in rows])
    u = [r["dem_uniaxial"] for r in rows]
    if all(x and x["along_y"] and x["across_x"] for x in u):
        line("DEM gauge along y (GPa)", [x["along_y"]["gauge_stiffness_Pa"] / 1e9 for x in u])
        line("DEM gauge across x (GPa)", [x["across_x"]["gauge_stiffness_Pa"] / 1e9 for x in u])
        line("E_y exact / DEM gauge along", [r["exact"]["E_y_Pa"] / x["along_y"]["gauge_stiffness_Pa"] for r, x in zip(rows, u)])
        line("E_x exact / DEM gauge across", [r["exact"]["E_x_Pa"] / x["across_x"]["gauge_stiffness_Pa"] for r, x in zip(rows, u)])
    print(f"\n| seed | z | C22 exact (GPa) | C66 exact (GPa) | C22 aff/ex | C66 aff/ex | C22 RR/ex | C66 RR/ex |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['seed']} | {r['coordination']:.3f} | {r['exact']['C22_Pa'] / 1e9:.2f} | {r['exact']['C66_Pa'] / 1e9:.2f} | "
              f"{r['affine']['over_exact']['C22']:.3f} | {r['affine']['over_exact']['C66']:.3f} | "
              f"{r['ritz']['over_exact']['C22']:.3f} | {r['ritz']['over_exact']['C66']:.3f} |")


def main(argv):
    granlab, scene, seeds = argv[1], argv[2], int(argv[3])
    recipes, k = [], 4
    while k < len(argv):
        if argv[k] == "--set":
            recipes[-1][1].append(argv[k + 1])
            k += 2
        else:
            recipes.append((argv[k], []))
            k += 1
    for name, sets in recipes:
        rows = []
        for seed in range(1, seeds + 1):
            r = run(granlab, scene, sets, seed)
            r["seed"] = seed
            rows.append(r)
        report(name, rows)


if __name__ == "__main__":
    main(sys.argv)
