#!/usr/bin/env python3
"""What the plan/run/gather path of `spectra sweep` costs beyond rendering, and the speed-up
from running two tasks at once, on 1,000 tiny points (16x16 px, 1 spp: rendering is nearly
free, so what remains is the path's own cost).

Prints, for a 1,000-point plan:
  - plan, run and gather wall and CPU seconds (the CPU of the child processes);
  - the overhead per point beyond rendering: the wall of plan + run + gather minus the render
    loops' own seconds (from the points' records), over the points;
  - the same when every point is its own task (a process per point, as an array of 1,000
    indices runs them);
  - two tasks of 500 points one after the other, then at once (-t 1 each): the speed-up;
  - the bubble's 10,000-point sweep at 13 s a point (256 spp on this machine) on 50 such
    nodes, from these figures.
/proc/loadavg before and after: figures taken while the load is well above zero are not the
path's alone.

usage: python3 bench/sweep_tasks_bench.py [SPECTRA_BINARY] [--points N] [--repeats R]
"""
import argparse
import glob
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

SCENE = """<scene version="3.0.0">
  <default name="r" value="0.5"/>
  <integrator type="path"><integer name="max_depth" value="3"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/></film>
  </sensor>
  <shape type="sphere"><float name="radius" value="1"/>
    <bsdf type="diffuse"><spectrum name="reflectance" value="$r"/></bsdf>
  </shape>
  <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
</scene>
"""


def loadavg():
    return open("/proc/loadavg").read().split()[0:3]


def children_cpu():
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


class Timed:
    def __init__(self, label):
        self.label = label

    def __enter__(self):
        self.wall, self.cpu = time.perf_counter(), children_cpu()
        return self

    def __exit__(self, *exc):
        self.wall = time.perf_counter() - self.wall
        self.cpu = children_cpu() - self.cpu


def run(argv):
    r = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(argv)} exited {r.returncode}: {r.stderr}")


def render_seconds(plan):
    return sum(json.load(open(f))["render_seconds"] for f in glob.glob(os.path.join(plan, "results", "*.json")))


def plan_sweep(spectra, work, name, points, per_task):
    plan = os.path.join(work, name)
    step = 1.0 / points
    with Timed("plan") as t:
        run([spectra, "sweep", "plan", os.path.join(work, "tiny.xml"), "--sweep", f"r={step}:1:{step}",
             "--points-per-task", str(per_task), "-o", plan])
    n = len(json.load(open(os.path.join(plan, "plan.json")))["points"])
    assert n == points, f"the plan has {n} points, not {points}"
    return plan, t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("spectra", nargs="?", default="build/service/spectra")
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    spectra, n = os.path.abspath(a.spectra), a.points
    load_before = loadavg()
    print(f"load before: {' '.join(load_before)}  ({os.cpu_count()} cores)")
    with tempfile.TemporaryDirectory(prefix="spectra_sweep_bench_") as work:
        open(os.path.join(work, "tiny.xml"), "w").write(SCENE)

        # 1. two tasks of n/2 points, one after the other, then at once; alternated `repeats`
        # times on fresh plans, and the fastest of each kept (the least disturbed by others).
        seq, par = [], []
        for r in range(a.repeats):
            plan, t_plan = plan_sweep(spectra, work, f"plan_seq{r}", n, n // 2)
            with Timed("run") as t_seq:
                for task in (0, 1):
                    run([spectra, "sweep", "run", plan, "--task", str(task), "-t", "1"])
            with Timed("gather") as t_gather:
                run([spectra, "sweep", "gather", plan, "-o", os.path.join(work, f"out_seq{r}")])
            seq.append((t_seq.wall, t_plan, t_seq, t_gather, render_seconds(plan)))
            plan2, _ = plan_sweep(spectra, work, f"plan_par{r}", n, n // 2)
            with Timed("run") as t_par:
                with ThreadPoolExecutor(2) as pool:
                    list(pool.map(lambda task: run([spectra, "sweep", "run", plan2, "--task", str(task), "-t", "1"]),
                                  (0, 1)))
            par.append((t_par.wall, t_par))
        _, t_plan, t_seq, t_gather, rendering = min(seq, key=lambda x: x[0])
        _, t_par = min(par, key=lambda x: x[0])
        total = t_plan.wall + t_seq.wall + t_gather.wall
        print(f"{n} points, 2 tasks of {n // 2}, run one after the other with -t 1 (fastest of {a.repeats}):")
        for t in (t_plan, t_seq, t_gather):
            print(f"  {t.label:7s} {t.wall:7.3f} s wall {t.cpu:7.3f} s CPU  ({1000 * t.wall / n:6.2f} ms/point)")
        print(f"  render loops {rendering:.3f} s in all ({1000 * rendering / n:.2f} ms/point)")
        print(f"  overhead beyond rendering: {1000 * (total - rendering) / n:.2f} ms/point "
              f"(plan {1000 * t_plan.wall / n:.2f}, run {1000 * (t_seq.wall - rendering) / n:.2f}, "
              f"gather {1000 * t_gather.wall / n:.2f})")
        print(f"  the two tasks at once: {t_par.wall:.3f} s wall {t_par.cpu:.3f} s CPU; "
              f"speed-up 1 -> 2 tasks {t_seq.wall / t_par.wall:.2f}x by wall "
              f"(a task also waits for its fsyncs, which the other task's work fills)")

        # 3. one task per point: a process per point, as an array of n indices runs them.
        plan3, _ = plan_sweep(spectra, work, "plan_one", n, 1)
        with Timed("run") as t_one:
            for task in range(n):
                run([spectra, "sweep", "run", plan3, "--task", str(task), "-t", "1"])
        rendering3 = render_seconds(plan3)
        per_process = 1000 * (t_one.wall - rendering3) / n
        print(f"{n} tasks of 1 point, one after the other: run {t_one.wall:.3f} s wall {t_one.cpu:.3f} s CPU, "
              f"overhead {per_process:.2f} ms/point")

        # 4. the bubble's sweep: 10,000 points of 13 s on 50 nodes like this one, 2 tasks a node.
        points, seconds, nodes = 10000, 13.0, 50
        run_overhead = (t_seq.wall - rendering) / n
        per_node = points / nodes
        hours_one = points * seconds / 3600
        minutes = (per_node * (seconds + run_overhead) + (t_plan.wall + t_gather.wall) * points / n) / 60
        print(f"bubble sweep: {points} points x {seconds:.0f} s = {hours_one:.1f} h on one node; on {nodes} nodes "
              f"{per_node:.0f} points each -> {minutes:.0f} min (plan and gather {(t_plan.wall + t_gather.wall) * points / n:.0f} s "
              f"of it, assuming they scale with the points)")
    print(f"load after: {' '.join(loadavg())}")


if __name__ == "__main__":
    main()
