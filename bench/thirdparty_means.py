#!/usr/bin/env python3
"""thirdparty_means: a third-party scene rendered by spectra and by Mitsuba 3 at the same
settings, and the ratio of their channel means (the check of "loads Mitsuba 3 scenes as they
are": within 3% at width <= 256 and 256 spp).

Both renderers get the same -D parameters (Mitsuba's load_file keyword arguments) and the same
spp; the scene's own integrator is used by both. The renders go to --out-dir (default
out/thirdparty, outside the repository's tracked files) and are not kept in the repository.

Run (after `bash bench/setup_peer.sh` and a build of build-test/service/spectra):
  .venv-bench/bin/python bench/thirdparty_means.py SCENE.xml --root DIR [-D name=value]... \
      [--spp 256] [--variant llvm_ad_spectral] [--spectra build-test/service/spectra]
Prints, for each renderer, the wall seconds and the mean R, G, B; then the ratios spectra /
Mitsuba per channel and whether each lies within 3%.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from exr_error import read_rgb_exr  # noqa: E402

LIBLLVM = "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1"


def mitsuba_render(scene: pathlib.Path, params: dict[str, str], spp: int, variant: str, out: pathlib.Path):
    os.environ.setdefault("DRJIT_LIBLLVM_PATH", LIBLLVM)
    import mitsuba as mi

    mi.set_variant(variant)
    start = time.perf_counter()
    loaded = mi.load_file(str(scene), **params)
    image = mi.render(loaded, spp=spp)
    # The film's colour channels come first; `moment` and AOV integrators append their own.
    rgb = np.array(image)[:, :, :3]
    seconds = time.perf_counter() - start
    mi.util.write_bitmap(str(out), rgb)
    return rgb, seconds


def spectra_render(binary: str, scene: pathlib.Path, root: str, params: dict[str, str], spp: int, out: pathlib.Path,
                   extra: list[str]):
    args = [binary, "render", str(scene), "--spp", str(spp), "-o", str(out)] + extra
    if root:
        args += ["--root", root]
    for k, v in params.items():
        args += ["-D", f"{k}={v}"]
    start = time.perf_counter()
    run = subprocess.run(args, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if run.returncode != 0:
        sys.exit(f"spectra failed ({run.returncode}):\n{run.stdout}{run.stderr}")
    return read_rgb_exr(out), seconds, run.stdout.strip().splitlines()[0]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", type=pathlib.Path)
    ap.add_argument("--root", default="", help="spectra's --root (the folder holding the scene and its files)")
    ap.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--spp", type=int, default=256)
    ap.add_argument("--variant", default="llvm_ad_spectral")
    ap.add_argument("--spectra", default="build-test/service/spectra")
    ap.add_argument("--out-dir", type=pathlib.Path, default=pathlib.Path("out/thirdparty"))
    ap.add_argument("--spectra-flag", action="append", default=[], metavar="FLAG=VALUE",
                    help="an option for spectra alone, e.g. --spectra-flag=--max-image-texels=40000000")
    a = ap.parse_args(argv)
    params = dict(d.split("=", 1) for d in a.defines)
    a.out_dir.mkdir(parents=True, exist_ok=True)
    stem = a.scene.stem
    extra = [part for flag in a.spectra_flag for part in flag.split("=", 1)]
    ours, ours_s, summary = spectra_render(a.spectra, a.scene, a.root, params, a.spp, a.out_dir / f"{stem}_spectra.exr",
                                           extra)
    peer, peer_s = mitsuba_render(a.scene, params, a.spp, a.variant, a.out_dir / f"{stem}_mitsuba.exr")
    if ours.shape != peer.shape:
        sys.exit(f"image sizes differ: spectra {ours.shape}, Mitsuba {peer.shape}")
    m_ours, m_peer = ours.reshape(-1, 3).mean(0), peer.reshape(-1, 3).mean(0)
    print(f"scene: {a.scene} ({ours.shape[1]}x{ours.shape[0]}, {a.spp} spp, -D {params or 'none'})")
    print(f"spectra   {ours_s:7.2f} s  mean RGB {m_ours[0]:.5f} {m_ours[1]:.5f} {m_ours[2]:.5f}   ({summary})")
    print(f"Mitsuba   {peer_s:7.2f} s  mean RGB {m_peer[0]:.5f} {m_peer[1]:.5f} {m_peer[2]:.5f}   ({a.variant})")
    ratio = m_ours / np.where(m_peer > 0, m_peer, np.nan)
    within = np.all(np.abs(ratio - 1) <= 0.03)
    print(f"ratio     R {ratio[0]:.4f}  G {ratio[1]:.4f}  B {ratio[2]:.4f}   {'within 3%' if within else 'NOT within 3%'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
