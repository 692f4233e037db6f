#!/usr/bin/env python3
"""ptracer_caustic_bench: the particle tracer against the path tracer (and Mitsuba 3's ptracer) on
a caustic, scenes/glass_sphere_caustic.xml: a glass ball (n = 1.5, not dispersive) focusing a
small area light onto a diffuse floor, an LSDE path that camera paths find only by chance.

What it measures, for each point (integrator, spp):
  - ours: `SPECTRA_BIN render SCENE -D integrator=ptracer|path --spp N -t THREADS -o ...`, run as a
    subprocess from the repository root; timed as a WHOLE process (start-up, scene load, BVH,
    render, EXR write), median of --repeats runs, as bench/cbox_efficiency.py does.
  - Mitsuba 3 (with --vs-mitsuba): its `ptracer` in this process, the scene loaded once, one
    untimed warm-up per spp (JIT compilation), then `mi.render` timed per repeat with its own
    seed (cbox_efficiency.py's Mitsuba class). The timing favours Mitsuba.
  Points are interleaved per spp (ours ptracer, ours path, Mitsuba) so all see the same load.

Error: relMSE = mean((x - ref)^2 / (ref^2 + 0.01)) (bench/exr_error.py) over the pixels where
the camera sees the floor directly. The ball's own pixels are left out: there the camera sees the
caustic through glass (LS+E... paths), which a particle tracer cannot render (ours and Mitsuba's
show them black) and the path tracer can, so the two estimate different images there. Everywhere
else both are unbiased estimates of the same image. The mask is computed from the scene's camera
and ball (parsed from the XML). efficiency = 1 / (relMSE * seconds).

Reference: our ptracer at --ref-spp (default 4096) with its own seed, rendered once and cached
outside the repository in $XDG_CACHE_HOME/spectra-bench (default ~/.cache), keyed by the scene
file's SHA-256 and the spp. With --vs-mitsuba the masked mean of Mitsuba's longest run is printed
beside the reference's, a check that both render the same floor.

The machine is shared: each row prints the cores other processes kept busy while it ran and the
load average before and after; a row with others above 0.3 is marked LOADED and is not a result.

Run (after `bash bench/setup_peer.sh`, with the CLI built in build/):
  .venv-bench/bin/python bench/ptracer_caustic_bench.py
  .venv-bench/bin/python bench/ptracer_caustic_bench.py --vs-mitsuba --spectra build-h/service/spectra
Options: --ptracer-spp (4 16 64), --path-spp (16 64 256), --repeats (3), --threads (2), --ref-spp,
  --ref (an EXR instead of the cached one), --spectra, --variant, --csv
  (default out/bench/glass_sphere_caustic_ptracer.csv).
Exit code 0, 2 for bad arguments or a missing input, 1 if a render failed.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import math
import pathlib
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cbox_efficiency import (CACHE_DIR, LOADED_CORES, LoadMeter, Mitsuba, Spectra,  # noqa: E402
                             _display_path, _loadavg)
from exr_error import ImageError, error_stats, read_rgb_exr  # noqa: E402

REPO_DIR = pathlib.Path(__file__).resolve().parent.parent
SCENE = REPO_DIR / "scenes" / "glass_sphere_caustic.xml"


def _vec(text: str) -> np.ndarray:
    return np.array([float(v) for v in text.replace(",", " ").split()], dtype=np.float64)


def floor_mask(scene: pathlib.Path) -> np.ndarray:
    """True for the pixels whose camera ray (through the pixel centre) misses the ball: the camera
    and the sphere as the XML gives them, with Mitsuba's perspective conventions (lookat: +x left,
    fov along x, film row 0 at the top)."""
    root = ET.parse(scene).getroot()
    sensor = root.find("sensor")
    look = sensor.find("transform/lookat")
    origin, target, up = _vec(look.get("origin")), _vec(look.get("target")), _vec(look.get("up"))
    fov = float(sensor.find("float[@name='fov']").get("value"))
    width = int(sensor.find("film/integer[@name='width']").get("value"))
    height = int(sensor.find("film/integer[@name='height']").get("value"))
    sphere = root.find("shape[@type='sphere']")
    c = sphere.find("point[@name='center']")
    centre = np.array([float(c.get(k)) for k in "xyz"])
    radius = float(sphere.find("float[@name='radius']").get("value"))

    forward = (target - origin) / np.linalg.norm(target - origin)
    left = np.cross(up, forward)
    left /= np.linalg.norm(left)
    new_up = np.cross(forward, left)
    tx = math.tan(math.radians(fov) / 2)
    ty = tx * height / width
    xs = (np.arange(width) + 0.5) / width
    ys = (np.arange(height) + 0.5) / height
    dx = tx * (1 - 2 * xs)[None, :, None]
    dy = ty * (1 - 2 * ys)[:, None, None]
    d = dx * left + dy * new_up + forward
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    oc = origin - centre
    b = d @ oc
    disc = b * b - (oc @ oc - radius * radius)
    # A margin of a pixel's worth keeps the ball's silhouette (partly glass) out.
    hits = disc > -2.0 * radius * (2 * tx / width) * np.linalg.norm(oc)
    return ~hits


def masked_error(image: np.ndarray, reference: np.ndarray, mask: np.ndarray):
    return error_stats(image[mask][:, None, :], reference[mask][:, None, :])


def reference_image(args, binary: pathlib.Path) -> pathlib.Path:
    if args.ref is not None:
        return args.ref
    key = hashlib.sha256(SCENE.read_bytes()).hexdigest()[:16]
    path = CACHE_DIR / f"glass_sphere_caustic_ptracer_{args.ref_spp}spp_{key}.exr"
    if path.is_file():
        return path
    path.parent.mkdir(parents=True, exist_ok=True)
    print(f"ptracer_caustic_bench: rendering the reference {path} ({args.ref_spp} spp of ptracer, once)",
          file=sys.stderr, flush=True)
    tmp = path.with_suffix(".tmp.exr")
    command = [str(binary), "render", str(SCENE), "-D", "integrator=ptracer", "--spp", str(args.ref_spp),
               "--seed", "987654", "-t", str(args.threads), "-o", str(tmp)]
    result = subprocess.run(command, cwd=REPO_DIR, stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"`{' '.join(command)}` exited with {result.returncode}: {result.stderr.strip()}")
    tmp.replace(path)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="ptracer vs path (vs Mitsuba ptracer) on a glass-sphere caustic.")
    parser.add_argument("--ptracer-spp", type=int, nargs="+", default=[4, 16, 64])
    parser.add_argument("--path-spp", type=int, nargs="+", default=[16, 64, 256])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--spectra", type=pathlib.Path, default=REPO_DIR / "build" / "service" / "spectra")
    parser.add_argument("--ref", type=pathlib.Path, default=None)
    parser.add_argument("--ref-spp", type=int, default=4096)
    parser.add_argument("--variant", default="llvm_ad_spectral")
    parser.add_argument("--vs-mitsuba", action="store_true", help="also time Mitsuba 3's ptracer at --ptracer-spp")
    parser.add_argument("--out-dir", type=pathlib.Path, default=REPO_DIR / "out" / "bench")
    parser.add_argument("--csv", type=pathlib.Path, default=None)
    args = parser.parse_args(argv)
    if min(args.ptracer_spp + args.path_spp) < 1 or args.repeats < 1 or args.threads < 1 or args.ref_spp < 1:
        parser.error("spp, --repeats, --threads and --ref-spp must be at least 1")
    binary = (args.spectra if args.spectra.is_absolute() else pathlib.Path.cwd() / args.spectra).resolve()
    if not binary.is_file():
        parser.error(f"--spectra {args.spectra}: no such file (build the CLI first)")
    if args.ref is not None and not args.ref.is_file():
        parser.error(f"--ref {args.ref}: no such file")
    args.csv = args.csv or args.out_dir / "glass_sphere_caustic_ptracer.csv"

    try:
        reference = read_rgb_exr(reference_image(args, binary))
    except (ImageError, RuntimeError) as e:
        print(f"ptracer_caustic_bench: {e}", file=sys.stderr)
        return 2 if isinstance(e, ImageError) else 1
    mask = floor_mask(SCENE)
    if mask.shape != reference.shape[:2]:
        print(f"ptracer_caustic_bench: the reference is {reference.shape[1]}x{reference.shape[0]}, the scene's film "
              f"{mask.shape[1]}x{mask.shape[0]}", file=sys.stderr)
        return 2
    ours = {name: Spectra(binary, SCENE, args.threads, args.out_dir / name, {"integrator": name})
            for name in ("ptracer", "path")}
    for name in ours:
        (args.out_dir / name).mkdir(parents=True, exist_ok=True)
    peer = Mitsuba(args.variant, SCENE, args.threads, args.out_dir, {"integrator": "ptracer"}) if args.vs_mitsuba else None

    print(f"scene {_display_path(SCENE)}, reference ptracer {args.ref_spp} spp, {mask.sum()} of {mask.size} "
          f"pixels compared (the ball's are not), {args.threads} threads, median of {args.repeats}")
    print(f"{'renderer':<18} {'spp':>5} {'seconds':>8} {'relMSE':>10} {'efficiency':>11} {'others':>6} {'load':>11}")
    rows = []
    failed = False
    points = sorted({*[(s, "ptracer") for s in args.ptracer_spp], *[(s, "path") for s in args.path_spp]})
    last_peer_image = None
    for spp, name in points:
        renderers = [name] + (["mitsuba ptracer"] if peer is not None and name == "ptracer" else [])
        for renderer in renderers:
            if renderer.startswith("mitsuba"):
                peer.warm_up(spp)
            load, before = LoadMeter(), _loadavg()
            times, errors = [], []
            try:
                for _ in range(args.repeats):
                    if renderer.startswith("mitsuba"):
                        wall, _cpu, image = peer.run_once(spp)
                        times.append(wall)
                        errors.append(masked_error(image[..., :3], reference, mask).rel_mse)
                        last_peer_image = image[..., :3]
                    else:
                        times.append(ours[renderer].run_once(spp)[0])
                if not renderer.startswith("mitsuba"):
                    errors.append(masked_error(ours[renderer].image(spp), reference, mask).rel_mse)
            except (RuntimeError, ImageError) as e:
                print(f"ptracer_caustic_bench: {renderer} at {spp} spp failed: {e}", file=sys.stderr)
                failed = True
                continue
            others, after = load.other_cores(), _loadavg()
            seconds, rel_mse = statistics.median(times), statistics.mean(errors)
            loaded = others is None or others > LOADED_CORES
            efficiency = 1.0 / (rel_mse * seconds) if rel_mse > 0 else float("inf")
            rows.append((renderer, spp, seconds, rel_mse, efficiency, others, before, after, loaded))
            print(f"{renderer:<18} {spp:>5} {seconds:>8.3f} {rel_mse:>10.3e} {efficiency:>11.3f} "
                  f"{'-' if others is None else f'{others:.2f}':>6} {before + '>' + after:>11}"
                  f"{'  LOADED' if loaded else ''}", flush=True)

    def best(renderer):
        candidates = [r for r in rows if r[0] == renderer]
        return max(candidates, key=lambda r: r[4]) if candidates else None

    pt, pa, mi = best("ptracer"), best("path"), best("mitsuba ptracer")
    if pt and pa:
        note = "   LOADED: not a result" if pt[8] or pa[8] else ""
        print(f"\nefficiency ptracer / path (best point of each): {pt[4] / pa[4]:.2f}{note}")
    if pt and mi:
        note = "   LOADED: not a result" if pt[8] or mi[8] else ""
        print(f"efficiency ours ptracer / Mitsuba ptracer (best point of each): {pt[4] / mi[4]:.2f}{note}")
    if last_peer_image is not None:
        print(f"masked mean: reference {reference[mask].mean(axis=0).round(5)}, "
              f"Mitsuba ptracer {last_peer_image[mask].mean(axis=0).round(5)}")
    args.csv.parent.mkdir(parents=True, exist_ok=True)
    with args.csv.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["renderer", "spp", "seconds", "rel_mse", "efficiency", "other_cores", "load_before",
                         "load_after", "loaded"])
        for r in rows:
            writer.writerow([r[0], r[1], f"{r[2]:.6g}", f"{r[3]:.6g}", f"{r[4]:.6g}",
                             "" if r[5] is None else f"{r[5]:.3g}", r[6], r[7], int(r[8])])
    print(f"wrote {_display_path(args.csv)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
