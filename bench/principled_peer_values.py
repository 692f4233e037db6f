#!/usr/bin/env python3
"""principled_peer_values: Mitsuba 3's own eval() and pdf() of its `principled` and
`principledthin` BSDFs at fixed directions, written as tests/core/principled_mitsuba_values.h for
tests/core/principled_bsdf_test.cpp, which checks ours against them.

Each configuration is given once, as the XML parameters both renderers read; the base colour is a
uniform spectrum (the same reflectance at every wavelength, so no upsampling is involved) and no
tint is set (Mitsuba's spectral tint is a deliberate difference, principled.h). Directions are
drawn from a fixed seed, wi on either side for the transmissive configurations. Variant
scalar_spectral, every hero wavelength at 550 nm. Values are f·|cos θo| and the solid-angle pdf.

Run (after `bash bench/setup_peer.sh`):
  .venv-bench/bin/python bench/principled_peer_values.py > tests/core/principled_mitsuba_values.h
"""

from __future__ import annotations

import math
import random
import re

CONFIGS = [
    ("principled", 0.5, {}, False),
    ("principled", 0.7, {"metallic": 0.5, "roughness": 0.35, "anisotropic": 0.6, "sheen": 0.8, "flatness": 0.5}, False),
    ("principled", 0.3, {"clearcoat": 1.0, "clearcoat_gloss": 0.4, "roughness": 0.6, "specular": 0.9}, False),
    ("principled", 0.9, {"spec_trans": 0.8, "roughness": 0.3, "eta": 1.45, "metallic": 0.1}, True),
    ("principledthin", 0.6, {"spec_trans": 0.5, "diff_trans": 0.9, "roughness": 0.4, "eta": 1.33, "sheen": 0.4,
                             "anisotropic": 0.3}, True),
]
PAIRS_PER_CONFIG = 12


def direction(rng: random.Random, below: bool) -> list[float]:
    z = rng.uniform(0.05, 1.0)
    phi = rng.uniform(0, 2 * math.pi)
    s = math.sqrt(1 - z * z)
    return [s * math.cos(phi), s * math.sin(phi), -z if below else z]


def main() -> None:
    import mitsuba as mi

    mi.set_variant("scalar_spectral")
    rng = random.Random(17)
    ctx = mi.BSDFContext()
    print("#pragma once")
    print(f"// Written by bench/principled_peer_values.py with Mitsuba {mi.__version__} (scalar_spectral,")
    print("// hero wavelengths at 550 nm): eval (f |cos θo|) and pdf of Mitsuba's principled and principledthin.")
    print("// Do not edit; run the script again.")
    print("namespace spectra::test {")
    print("struct MitsubaPrincipledValue {")
    print("  const char* bsdf_xml;")
    print("  float wi[3], wo[3];")
    print("  double f, pdf;")
    print("};")
    print("inline const MitsubaPrincipledValue kMitsubaPrincipledValues[] = {")
    for plugin, base, params, transmissive in CONFIGS:
        d = {"type": plugin, "base_color": {"type": "uniform", "value": base}}
        d.update(params)
        bsdf = mi.load_dict(d)
        xml = f'<bsdf type="{plugin}"><spectrum name="base_color" value="{base}"/>' + "".join(
            f'<float name="{k}" value="{v}"/>' for k, v in params.items()) + "</bsdf>"
        xml_c = xml.replace('"', '\\"')
        for _ in range(PAIRS_PER_CONFIG):
            wi = direction(rng, transmissive and rng.random() < 0.5)
            wo = direction(rng, transmissive and rng.random() < 0.5)
            wi = [float(f"{x:.6f}") for x in wi]
            wo = [float(f"{x:.6f}") for x in wo]
            si = mi.SurfaceInteraction3f()
            si.wi = mi.Vector3f(wi)
            si.wavelengths = mi.Spectrum([550.0] * 4)
            f = bsdf.eval(ctx, si, mi.Vector3f(wo))[0]
            p = bsdf.pdf(ctx, si, mi.Vector3f(wo))
            fmt = lambda v: ", ".join(f"{x:.6f}f" for x in v)
            print(f'    {{"{xml_c}", {{{fmt(wi)}}}, {{{fmt(wo)}}}, {f:.9g}, {p:.9g}}},')
    print("};")
    print("}  // namespace spectra::test")


if __name__ == "__main__":
    main()
