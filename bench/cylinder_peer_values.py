#!/usr/bin/env python3
"""cylinder_peer_values: Mitsuba 3's own hit record and area sample of a tilted `cylinder`, the
values tests/core/cylinder_test.cpp (CylinderMitsuba) checks ours against: the intersection
distance, point, normal, uv and shading tangent of one ray, and sample_position of one sample.

The cylinder runs from p0 = (0, 0, 0) to p1 = (1, 0, 0), radius 0.5, under to_world = a rotation
of 30° about +y: its axis is not +z, so its frame (Mitsuba's coordinate_system of the axis), and
with it the u seam and the tangent, is exercised. Variant scalar_spectral.

Run (after `bash bench/setup_peer.sh`):
  .venv-bench/bin/python bench/cylinder_peer_values.py
"""

from __future__ import annotations

import os

from peer_renders import DEFAULT_LIBLLVM


def main() -> None:
    os.environ.setdefault("DRJIT_LIBLLVM_PATH", DEFAULT_LIBLLVM)
    import mitsuba as mi

    mi.set_variant("scalar_spectral")
    cylinder = mi.load_dict({"type": "cylinder", "p0": [0, 0, 0], "p1": [1, 0, 0], "radius": 0.5,
                             "to_world": mi.ScalarTransform4f().rotate([0, 1, 0], 30)})
    si = cylinder.ray_intersect(mi.Ray3f(mi.Point3f(0.4, 3, 0.1), mi.Vector3f(0, -1, 0)))
    print(f"Mitsuba {mi.__version__}: ray (0.4, 3, 0.1) -> (0, -1, 0)")
    print(f"  t {si.t:.6f} p {si.p} n {si.n} uv {si.uv} sh_frame.s {si.sh_frame.s}")
    ps = cylinder.sample_position(0.0, mi.Point2f(0.3, 0.1))
    print(f"sample_position (0.3, 0.1): p {ps.p} n {ps.n} pdf {ps.pdf:.6f}")


if __name__ == "__main__":
    main()
