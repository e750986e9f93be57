"""Ensembles on MPI ranks (ensemble/ensemble.h): a study and sweeps give the same files on one
process without mpirun, and on 1 and 2 ranks; a killed sweep resumes to the same table.

Environment: GRANLAB_BINARY (build/apps/granlab), MPIEXEC (mpirun), MPIEXEC_FLAGS (e.g.
"--oversubscribe --allow-run-as-root"). Run one case: python3 ensemble_test.py Study.test_x
"""
import json
import os
import re
import shlex
import signal
import subprocess
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get("GRANLAB_BINARY", os.path.join(HERE, "../../build/apps/granlab"))
MPIEXEC = os.environ.get("MPIEXEC", "mpirun")
FLAGS = shlex.split(os.environ.get("MPIEXEC_FLAGS", "--oversubscribe"))


def command(ranks, args):
    """granlab ARGS alone (ranks 0) or under mpirun -np RANKS."""
    base = [BINARY] + args
    return base if ranks == 0 else [MPIEXEC] + FLAGS + ["-np", str(ranks)] + base


def run(ranks, args, cwd):
    p = subprocess.run(command(ranks, args), cwd=cwd, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise AssertionError(f"{command(ranks, args)} exited {p.returncode}:\n{p.stderr[-3000:]}")
    return p


def without_wall_times(j):
    """The JSON with every wall time and every output path removed (they differ by design)."""
    if isinstance(j, dict):
        return {k: without_wall_times(v) for k, v in j.items() if k not in ("wall_s", "log", "csv")}
    if isinstance(j, list):
        return [without_wall_times(v) for v in j]
    return j


def h5_text(path):
    """h5dump of a file without its name and without the /wall_s dataset."""
    text = subprocess.run(["h5dump", path], capture_output=True, text=True, check=True).stdout
    text = text.split("\n", 1)[1]
    return re.sub(r'DATASET "wall_s" \{.*?\n   \}\n', "", text, flags=re.S)


def on_each(ranks_list, args_for, read):
    """{ranks: read(tmp, ranks, process)} of granlab args_for(tmp, ranks) on each rank count."""
    with tempfile.TemporaryDirectory() as tmp:
        return {r: read(tmp, r, run(r, args_for(tmp, r), tmp)) for r in ranks_list}


class Study(unittest.TestCase):
    def test_same_answer_log_and_json_without_mpirun_and_on_one_and_two_ranks(self):
        # Without mpirun and on 1 rank the packings run side by side on the threads; on 2 ranks
        # of one thread each, one after another on each rank.
        study = os.path.join(HERE, "small_study.toml")
        out = on_each((0, 1, 2), lambda tmp, r: ["inverse", study, "--log", os.path.join(tmp, f"log{r}.h5"), "--fresh",
                                                 "--json"],
                      lambda tmp, r, p: (without_wall_times(json.loads(p.stdout)),
                                         h5_text(os.path.join(tmp, f"log{r}.h5"))))
        self.assertGreater(out[0][0]["runs"], 1)
        self.assertIn("verification", out[0][0])
        self.assertIn("validation", out[0][0])
        for ranks in (1, 2):
            self.assertEqual(out[0][0], out[ranks][0], f"JSON on {ranks} rank(s)")
            self.assertEqual(out[0][1], out[ranks][1], f"log on {ranks} rank(s)")


class Sweep(unittest.TestCase):
    def test_same_table_without_mpirun_and_on_one_and_two_ranks_with_a_failed_row(self):
        table = os.path.join(HERE, "sweep_run.toml")

        def read(tmp, r, p):
            with open(os.path.join(tmp, f"s{r}", "sweep.csv")) as f:
                return without_wall_times(json.loads(p.stdout)), f.read(), h5_text(os.path.join(tmp, f"s{r}", "sweep.h5"))

        out = on_each((0, 1, 2), lambda tmp, r: ["sweep", table, "--out", os.path.join(tmp, f"s{r}"), "--json"], read)
        summary, csv, _ = out[0]
        # The unstable row is recorded with its reason; the rows after it ran.
        self.assertEqual([f["row"] for f in summary["failed"]], ["unstable"])
        self.assertTrue(summary["failed"][0]["reason"].startswith("unstable: "))
        lines = csv.splitlines()
        self.assertEqual(len(lines), 5)
        self.assertEqual([l.split(",")[4] for l in lines[1:]], ["ok", "failed", "ok", "ok"])
        for ranks in (1, 2):
            self.assertEqual(out[0], out[ranks], f"sweep on {ranks} rank(s)")

    def test_killed_sweep_resumes_to_the_same_table(self):
        table = os.path.join(HERE, "sweep_wave.toml")
        with tempfile.TemporaryDirectory() as tmp:
            whole = os.path.join(tmp, "whole")
            run(0, ["sweep", table, "--out", whole], tmp)
            killed = os.path.join(tmp, "killed")
            csv = os.path.join(killed, "sweep.csv")
            p = subprocess.Popen(command(0, ["sweep", table, "--out", killed]), cwd=tmp,
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            rows = 0
            while p.poll() is None and rows < 3:  # header and two jobs
                time.sleep(0.01)
                if os.path.exists(csv):
                    with open(csv) as f:
                        rows = len(f.read().splitlines())
            p.send_signal(signal.SIGKILL)
            p.wait()
            self.assertEqual(p.returncode, -signal.SIGKILL, "the sweep finished before it could be killed")
            with open(csv) as f:
                done = len(f.read().splitlines()) - 1
            self.assertLess(done, 9)
            # Resumed on two ranks: the jobs of the log are not rerun, the table is the whole one.
            r = run(2, ["sweep", table, "--out", killed, "--json"], tmp)
            summary = json.loads(r.stdout)
            self.assertEqual(summary["resumed_from_log"], done)
            self.assertEqual(summary["ran"], 9 - done)
            with open(os.path.join(whole, "sweep.csv")) as a, open(csv) as b:
                self.assertEqual(a.read(), b.read())
            self.assertEqual(h5_text(os.path.join(whole, "sweep.h5")), h5_text(os.path.join(killed, "sweep.h5")))


if __name__ == "__main__":
    unittest.main()
