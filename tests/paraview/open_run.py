# ParaView itself opens granlab's frames (run by pvbatch, headless): a run of the paper's
# sample, a run whose bonds break and the continuum's P-wave twin, each checked for its
# point, cell and frame counts and for values that must hold (radii, broken flags against the
# breaks, finite strains and stresses), through both of ParaView's XDMF readers.
#   pvbatch --force-offscreen-rendering open_run.py GRANLAB DATA_DIR WORK_DIR
import json
import math
import os
import subprocess
import sys

from paraview.simple import OpenDataFile, XDMFReader, servermanager

granlab, data, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
failures = []


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(scene, out, sets, command=None):
    args = command or [granlab, "run", os.path.join(data, "scenes", scene), "--out", out, "--json"]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True, cwd=work)
    if p.returncode != 0:
        sys.exit("granlab failed: " + p.stderr)
    return json.loads(p.stdout)


def leaves(block):
    """The grids of the XDMF domain, in file order (particles, bonds, breaks)."""
    if block.IsA("vtkMultiBlockDataSet"):
        return [g for b in range(block.GetNumberOfBlocks()) for g in leaves(block.GetBlock(b))]
    if block.IsA("vtkMultiPieceDataSet"):
        return [g for b in range(block.GetNumberOfPieces()) for g in leaves(block.GetPiece(b))]
    return [block]


def values(grid, name, cells):
    a = (grid.GetCellData() if cells else grid.GetPointData()).GetArray(name)
    return [a.GetValue(k) for k in range(a.GetNumberOfTuples())] if a else []


def open_frames(out, legacy=False):
    xmf = out[:-3] + ".xmf" if out.endswith(".h5") else out
    r = XDMFReader(FileNames=[xmf]) if legacy else OpenDataFile(xmf)
    r.UpdatePipelineInformation()
    times = list(r.TimestepValues)
    r.UpdatePipeline(times[-1])
    return times, leaves(servermanager.Fetch(r))


# The paper's sample (the deposited 8 x ... packing of its wave test), 300 steps, a frame
# every 100: frames at steps 0, 100, 200, 300.
out = os.path.join(work, "paper.h5")
summary = run("paper_wave.toml", out, ["time.steps=300", "time.duration_s=0", "output.frame_every=100"])
times, grids = open_frames(out)
expect(len(times) == 4, "paper sample: 4 frames (%d)" % len(times))
expect(len(grids) == 2, "paper sample: particles and bonds, no breaks (%d grids)" % len(grids))
particles, bonds = grids[0], grids[1]
n, m = summary["n_particles"], summary["n_bonds"]
expect(particles.GetNumberOfPoints() == n, "particles: %d points (%d)" % (n, particles.GetNumberOfPoints()))
expect(particles.GetNumberOfCells() == n, "particles: %d vertex cells" % n)
expect(bonds.GetNumberOfCells() == m, "bonds: %d line cells (%d)" % (m, bonds.GetNumberOfCells()))
expect(bonds.GetCell(0).GetNumberOfPoints() == 2, "bonds: two points per cell")
radii = values(particles, "radius", False)
expect(len(radii) == n and all(abs(r - 1e-3) < 1e-3 for r in radii), "radii of the paper's disks, about 1 mm")
strain = values(bonds, "strain", True)
expect(len(strain) == m and all(math.isfinite(s) for s in strain), "bond strains finite")
expect(any(s != 0 for s in strain), "the wave strains some bonds by step 300")
expect(sum(values(bonds, "broken", True)) == 0, "no bond broken in a wave test")

# A lattice pulled apart: breaks appear, and the broken flags agree with them.
out = os.path.join(work, "tension.h5")
tension = summary = run("lattice_tension.toml", out, ["output.frame_every=6000"])
times, grids = open_frames(out)
expect(len(times) == 5, "tension: 5 frames (%d)" % len(times))
expect(len(grids) == 3, "tension: particles, bonds and breaks (%d grids)" % len(grids))
broken = summary["bonds_broken"]
expect(broken > 0, "tension: bonds break (%d)" % broken)
expect(grids[2].GetNumberOfPoints() == broken, "breaks: one point per broken bond at the last frame")
expect(sum(values(grids[1], "broken", True)) == broken, "broken flags sum to the breaks")
modes = values(grids[2], "mode", False)
expect(all(v in (0, 1) for v in modes), "break modes are 0 or 1")

# The wave laboratory's two tests, and the Griffith laboratory's explicit pull, with --frames.
out_dir = os.path.join(work, "wave")
summary = run(None, None, [], [granlab, "wave", os.path.join(data, "scenes", "lattice_p_wave.toml"), "--out", out_dir,
                               "--frames", "--json", "--set", "output.frame_every=200"])
for test in ("p", "s"):
    times, grids = open_frames(os.path.join(out_dir, "wave_%s.xmf" % test))
    expect(len(times) >= 3, "wave %s: frames over the run (%d)" % (test, len(times)))
    expect(grids[0].GetNumberOfPoints() == summary["n_particles"], "wave %s: every particle a point" % test)
    expect(grids[1].GetNumberOfCells() == summary["n_bonds"], "wave %s: every bond a line cell" % test)
out_dir = os.path.join(work, "griffith")
summary = run(None, None, [], [granlab, "griffith", "--set", "flat", "--cracks", "3", "--method", "dynamic",
                               "--steps-to-break", "2000", "--out", out_dir, "--frames", "--json"])
times, grids = open_frames(os.path.join(out_dir, "griffith_flat_3.xmf"))
expect(len(times) >= 50, "griffith: frames of the pull (%d)" % len(times))
expect(len(grids) == 3 and grids[2].GetNumberOfPoints() >= 1, "griffith: the pull ends at a break, shown as a point")

# The same run through the XDMF 2 reader: named blocks, the same counts.
times, grids = open_frames(os.path.join(work, "tension.h5"), legacy=True)
expect(len(times) == 5 and len(grids) == 3, "tension, XDMF 2 reader: 5 frames of 3 blocks")
expect(grids[1].GetNumberOfCells() == tension["n_bonds"] + broken, "XDMF 2 reader: every bond a line cell")

# The continuum's P-wave test on the DEM sample's block: its mesh and fields.
out = os.path.join(work, "wave_p.xmf")
law = os.path.join(data, "continuum", "example_law.json")
summary = run(None, out, ["output.frame_every=400"],
              [granlab, "continuum", law, os.path.join(data, "continuum", "wave_p.toml"), "--frames", out, "--json"])
times, grids = open_frames(out)
expect(len(times) == summary["steps"] // 400 + 1 + (summary["steps"] % 400 != 0),
       "continuum: a frame at step 0, every 400 steps and at the last (%d of %d steps)" % (len(times), summary["steps"]))
mesh = grids[0]
expect(mesh.GetNumberOfPoints() == summary["nodes"], "continuum: %d nodes" % summary["nodes"])
expect(mesh.GetNumberOfCells() == summary["elements"], "continuum: %d triangles" % summary["elements"])
syy = values(mesh, "stress_yy", True)
expect(len(syy) == summary["elements"] and all(math.isfinite(s) for s in syy), "continuum: stresses finite")
expect(any(s != 0 for s in syy), "continuum: the wave stresses the block")

sys.exit(1 if failures else 0)
