#!/usr/bin/env python3
"""convergence_bench: how fast a render of one scene converges, as relMSE against a long render
of the same scene, and the slope of log relMSE against log time (an unbiased Monte Carlo
estimator has slope -1: relMSE falls as 1/time once start-up no longer counts).

For each spp of --spp it runs `SPECTRA_BIN render SCENE [-D ...] --spp N -t THREADS -o ...` from
the repository root, timed as a whole process (start-up, load, BVH, render, EXR write; median of
--repeats runs, as bench/cbox_efficiency.py times), and measures relMSE = mean((x - ref)^2 /
(ref^2 + 0.01)) (bench/exr_error.py) against a render at --ref-spp with its own seed, made once
and cached outside the repository in $XDG_CACHE_HOME/spectra-bench (default ~/.cache), keyed by
the scene file's SHA-256, the defines and the spp. It prints one row per spp, then the
least-squares slopes of log relMSE against log seconds and against log spp.

relMSE and its slope against spp do not depend on the machine's load; times do. Each row prints
the cores other processes kept busy while it ran (LOADED above 0.3) and the load average.

  .venv-bench/bin/python bench/convergence_bench.py scenes/prism_rainbow.xml --spectra build-test/service/spectra
  options: -D name=value (repeatable), --spp (4 16 64 256), --ref-spp (4096), --repeats (3),
           --threads (2), --spectra BIN
Exit code 0, 2 for bad arguments or a missing input, 1 if a render failed.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import pathlib
import statistics
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cbox_efficiency import CACHE_DIR, LOADED_CORES, LoadMeter, Spectra, _loadavg  # noqa: E402
from exr_error import error_stats, read_rgb_exr  # noqa: E402

REPO_DIR = pathlib.Path(__file__).resolve().parent.parent


def reference(args, scene: pathlib.Path, defines: dict[str, str]) -> pathlib.Path:
    text = scene.read_bytes() + repr(sorted(defines.items())).encode()
    key = hashlib.sha256(text).hexdigest()[:16]
    path = CACHE_DIR / f"convergence_{scene.stem}_{args.ref_spp}spp_{key}.exr"
    if path.is_file():
        return path
    path.parent.mkdir(parents=True, exist_ok=True)
    print(f"convergence_bench: rendering the reference {path} ({args.ref_spp} spp, once)", file=sys.stderr,
          flush=True)
    tmp = path.with_suffix(".tmp.exr")
    command = [str(args.spectra), "render", str(scene), "--spp", str(args.ref_spp), "--seed", "987654",
               "-t", str(args.threads), "-o", str(tmp)]
    for name, value in defines.items():
        command += ["-D", f"{name}={value}"]
    result = subprocess.run(command, cwd=REPO_DIR, stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"`{' '.join(command)}` exited with {result.returncode}: {result.stderr.strip()}")
    tmp.replace(path)
    return path


def slope(xs: list[float], ys: list[float]) -> float:
    """Least-squares slope of log y against log x."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = statistics.fmean(lx), statistics.fmean(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="relMSE against time for one scene, and its slope.")
    parser.add_argument("scene", type=pathlib.Path)
    parser.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--spp", type=int, nargs="+", default=[4, 16, 64, 256])
    parser.add_argument("--ref-spp", type=int, default=4096)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--spectra", type=pathlib.Path, default=REPO_DIR / "build" / "service" / "spectra")
    parser.add_argument("--out-dir", type=pathlib.Path, default=REPO_DIR / "out" / "bench")
    args = parser.parse_args(argv)
    defines = {}
    for d in args.defines:
        if "=" not in d:
            parser.error(f"-D takes NAME=VALUE, not {d!r}")
        name, value = d.split("=", 1)
        defines[name] = value
    scene = args.scene.resolve()
    if not scene.is_file() or not args.spectra.is_file():
        print(f"convergence_bench: no {scene if not scene.is_file() else args.spectra}", file=sys.stderr)
        return 2
    if len(args.spp) < 2 or args.repeats < 1:
        parser.error("give at least two --spp values and one repeat")

    try:
        ref = read_rgb_exr(reference(args, scene, defines))
    except RuntimeError as e:
        print(f"convergence_bench: {e}", file=sys.stderr)
        return 1
    args.out_dir.mkdir(parents=True, exist_ok=True)
    ours = Spectra(args.spectra, scene, args.threads, args.out_dir, defines)
    print(f"{scene.name} {' '.join('-D ' + d for d in args.defines)} against {args.ref_spp} spp, "
          f"{args.threads} threads, median of {args.repeats}")
    print(f"{'spp':>6} {'seconds':>9} {'CPU s':>8} {'relMSE':>11} {'1/(relMSE*s)':>13} {'others':>7}  load")
    seconds, errors = [], []
    for spp in args.spp:
        load_before = _loadavg()
        meter = LoadMeter()
        try:
            runs = [ours.run_once(spp) for _ in range(args.repeats)]
        except RuntimeError as e:
            print(f"convergence_bench: {e}", file=sys.stderr)
            return 1
        others = meter.other_cores()
        wall = statistics.median(r[0] for r in runs)
        cpu = statistics.median(r[1] for r in runs)
        rel_mse = error_stats(ours.image(spp), ref).rel_mse
        seconds.append(wall)
        errors.append(rel_mse)
        mark = " LOADED" if others is None or others > LOADED_CORES else ""
        others_text = "?" if others is None else f"{others:.2f}"
        print(f"{spp:>6} {wall:>9.3f} {cpu:>8.2f} {rel_mse:>11.4e} {1 / (rel_mse * wall):>13.2f} {others_text:>7}  "
              f"{load_before} > {_loadavg()}{mark}")
    print(f"slope of log relMSE: against log seconds {slope(seconds, errors):.3f}, "
          f"against log spp {slope([float(s) for s in args.spp], errors):.3f} (an unbiased estimator: -1)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
