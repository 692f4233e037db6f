#!/usr/bin/env python3
"""peer_references: Mitsuba 3 reference images of the small scenes in tests/data/peer/, for
tests/core/peer_image_test.cpp.

Each tests/data/peer/<name>.xml is Mitsuba 3 XML that loads unchanged in both renderers. This
script renders it with Mitsuba (default variant llvm_ad_spectral, as the Cornell box reference)
as the mean of independent passes of --pass-spp samples (different seeds, so no pass repeats
another's random numbers), and writes tests/data/peer/<name>_ref.exr: float32 linear sRGB, as
Mitsuba's own hdrfilm output. It also writes the synthetic environment map the scenes use
(tests/data/peer/sky.exr, see write_sky) before rendering.

Run (after `bash bench/setup_peer.sh`):
  .venv-bench/bin/python bench/peer_references.py [--only NAME ...] [--spp-scale S]
Prints per scene: spp, time, the mean pixel and the reference's own noise estimate (relMSE of one
half of the passes against the other, divided by 4: the error of the mean of all passes against
the converged image, with the measure of tests/data/README.md).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys
import time

import numpy as np

from peer_renders import DEFAULT_LIBLLVM, REPO_DIR

PEER_DIR = REPO_DIR / "tests" / "data" / "peer"

# (scene name, total spp): chosen so that each render takes about a minute on the shared
# 2-core machine with llvm_ad_spectral.
SCENES = [
    ("conductors_envmap", 4096),
    ("blackbody_plane", 4096),
    ("rough_envmap", 4096),
    ("glass_checker", 4096),
    ("roughplastic_envmap", 4096),
    ("principled_envmap", 4096),
    ("orthographic_checker", 4096),
    ("thinlens_spheres", 4096),
    ("cylinder_light", 4096),
    ("projector_floor", 4096),
    ("blendbsdf_spheres", 4096),
    ("bumpmap_plane", 4096),
    ("mask_plane", 4096),
]


def write_sky(path: pathlib.Path, width: int = 64, height: int = 32) -> None:
    """A small lat-long map whose features expose orientation and colour conventions.

    Row 0 is the zenith (Mitsuba's convention, v = θ/π). Texel (x, y) = f(x, y)·c(x): a
    brightness f that depends on the row only (a sky brighter towards the horizon, then a dark
    ground), except for one bright 4×3-texel patch above the horizon (f = 40, a sharp highlight
    in every sphere), times a hue ramp c(x) around the azimuth (red, green, blue; max component
    1) that breaks the left/right symmetry and is constant over the patch and its neighbours.

    Why this structure: within a cell Mitsuba's spectral envmap blends the four texels' unscaled
    spectra and their scales (2·max rgb) separately and multiplies the two blends; spectra blends
    the scaled spectra (core/src/emitters/envmap.cpp). The two agree exactly when, in every cell,
    either the colour is constant or brightness and colour separate into a row and a column
    factor, which holds here everywhere. Linear RGB, float32.
    """
    import OpenEXR

    theta = (np.arange(height) + 0.5) / height          # 0 at the zenith, 1 at the nadir
    brightness = np.where(theta < 0.5, 0.5 + 1.0 * theta / 0.5, 0.12)
    phi = (np.arange(width) + 0.5) / width
    ramp = np.stack([np.clip(1.5 - 3 * np.abs(phi - c), 0, 1) for c in (1 / 6, 1 / 2, 5 / 6)], axis=1)
    colour = 0.35 + 0.65 * ramp
    colour[18:26] = colour[22]                          # constant around the patch
    colour /= colour.max(axis=1, keepdims=True)
    f = np.repeat(brightness[:, None], width, axis=1)
    f[9:12, 20:24] = 40.0
    sky = (f[:, :, None] * colour[None, :, :]).astype(np.float32)
    write_rgb_exr(path, sky)


def write_rgb_exr(path: pathlib.Path, rgb: np.ndarray) -> None:
    import OpenEXR

    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    channels = {c: np.ascontiguousarray(rgb[:, :, i], dtype=np.float32) for i, c in enumerate("RGB")}
    with OpenEXR.File(header, channels) as f:
        f.write(str(path))


def rel_mse(x: np.ndarray, ref: np.ndarray) -> float:
    return float(np.mean((x - ref) ** 2 / (ref ** 2 + 0.01)))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Mitsuba 3 references of tests/data/peer/*.xml.")
    parser.add_argument("--variant", default="llvm_ad_spectral")
    parser.add_argument("--only", nargs="*", help="scene names to render (default: all)")
    parser.add_argument("--pass-spp", type=int, default=256, help="spp of each independent pass")
    parser.add_argument("--spp-scale", type=float, default=1.0, help="multiplies every spp count")
    parser.add_argument("--out-dir", type=pathlib.Path, default=PEER_DIR)
    args = parser.parse_args(argv)

    os.environ.setdefault("DRJIT_LIBLLVM_PATH", DEFAULT_LIBLLVM)
    import drjit as dr
    import mitsuba as mi

    mi.set_variant(args.variant)
    write_sky(PEER_DIR / "sky.exr")
    args.out_dir.mkdir(parents=True, exist_ok=True)
    for name, base_spp in SCENES:
        if args.only and name not in args.only:
            continue
        spp = max(args.pass_spp, round(base_spp * args.spp_scale / args.pass_spp) * args.pass_spp)
        passes = spp // args.pass_spp
        scene = mi.load_file(str(PEER_DIR / f"{name}.xml"), spp=args.pass_spp)
        t0 = time.perf_counter()
        images = []
        for seed in range(passes):
            image = mi.render(scene, spp=args.pass_spp, seed=seed)
            dr.eval(image)
            images.append(np.array(image, dtype=np.float64))
        seconds = time.perf_counter() - t0
        mean = np.mean(images, axis=0)
        half = passes // 2
        noise = rel_mse(np.mean(images[:half], axis=0), np.mean(images[half:], axis=0)) / 4 if half else float("nan")
        path = args.out_dir / f"{name}_ref.exr"
        write_rgb_exr(path, mean.astype(np.float32))
        m = mean.reshape(-1, 3).mean(axis=0)
        print(f"{path.name}: Mitsuba {mi.__version__} {args.variant}, {spp} spp ({passes} × "
              f"{args.pass_spp}), {seconds:.1f} s; mean pixel ({m[0]:.6f}, {m[1]:.6f}, {m[2]:.6f}); "
              f"own noise relMSE ~{noise:.2e}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
