#!/usr/bin/env python3
"""Independent reference values for the optics tests, computed with the `tmm` package (PyPI,
Steven Byrnes; formulas in arXiv:1603.02720).

    python3 -m venv /work/.venv-tmm && /work/.venv-tmm/bin/pip install tmm numpy
    /work/.venv-tmm/bin/python tools/tmm_reference.py stack > tests/core/tmm_reference_cases.h
    /work/.venv-tmm/bin/python tools/tmm_reference.py colour > tests/core/soap_film_colour_reference.h
    /work/.venv-tmm/bin/python tools/tmm_reference.py sky > tests/core/flat_film_sky_reference.h

`stack` evaluates tmm.coh_tmm(pol, n_list, d_list, th_0, lam_vac) for pol in 's', 'p' on every
hard case of issue 5 and prints a C++ table of the inputs (with cos(th_0) as the double tmm
itself uses) and tmm's r, t, R, T.

Conventions checked against tmm's source (tmm_core.py):
- e^{-iwt}, n + ik with k > 0 absorbing, forward wave with Im(n cos th) > 0 (is_forward_angle),
  the same as spectra's complex_fresnel.h;
- r_p = (n2 cos th1 - n1 cos th2)/(n2 cos th1 + n1 cos th2), t = electric field ratio;
- T (T_from_t) is |t|^2 Re(n_f cos th_f)/Re(n_i cos th_i) (s) or with conj(cos th) (p): the
  Poynting flux into the last medium, i.e. what an absorbing substrate absorbs;
- for a layer with Im(delta) > 35 tmm replaces Im(delta) by 35 (its "opacity" clamp), which
  changes t by e^-35 relative: our T for such stacks is compared with an absolute tolerance;
- tmm cannot take th_0 = pi/2 with cos exactly 0 (its forward-angle test fails), so the
  "90 degree" case is th_0 = numpy.pi/2, whose cosine is 6.1e-17. Exactly 0 is tested in C++
  against the closed-form limit R = 1, T = 0.

`colour` computes the reflectance of a soap film (n = 1.33, normal incidence), free-standing in
air and on glass (n = 1.5), with tmm on the 1 nm grid 360..830 nm for thicknesses 0..1500 nm in 10 nm steps and
integrates it under D65 with the CIE 1931 2-degree observer read from core/data (the repository's
copies of the CIE tables), with the same conventions as core's cie.h: CMFs on their 1 nm grid,
D65 interpolated linearly between its 5 nm samples and held at its 780 nm value beyond, and
XYZ = sum(R * D65 * cmf) / sum(D65 * ybar) so that R = 1 gives Y = 1.

`sky` writes the reference of tests/core/flat_film_render_test.cpp, which renders the same two
films as flat rectangles under a uniform white sky, <rgb name="radiance" value="1, 1, 1"/>. What
the renderer emits for that sky (core/src/color/rgb_to_spectrum.cpp, RgbIlluminantSpectrum): scale =
2 max(rgb) = 2, and the exact grey rgb/scale = (0.5, 0.5, 0.5) upsamples to the constant
polynomial c0 = c1 = 0, c2 = S^-1(0.5) = 0, i.e. the flat spectrum sigmoid(0) = 0.5, so
S(lambda) = 2 * 0.5 * D65(lambda) * integral(ybar) / integral(D65 ybar): CIE D65 (5 nm table,
linear between samples, held at its 780 nm value beyond), scaled to unit luminance. The header
holds, from the same CIE tables:
- the sky's own white, sum(S cmf) / sum(S ybar) (Y = 1): the reference white of CIELAB;
- per thickness 0..1500 nm in 10 nm steps and per film (in air, on glass 1.5): XYZ at normal
  incidence (the exact colour), XYZ at the camera's largest ray angle (the image corner; the mean
  of s and p, which tmm gives separately), to bound the colour change the pinhole's spread of
  angles causes, and the XYZ of the naive two-beam formula of the original project
  (R = (|r12| + |t12 t21 r23| cos(delta))^2 + (|t12 t21 r23| sin(delta))^2 with delta = 4 pi n d /
  lambda: one internal bounce and no Fresnel phases), for a control that the test must reject.
The 1 nm node sum stands for the renderer's continuous integral of R times the linearly
interpolated tables; the two differ by at most 0.003 CIEDE2000 on these films.
"""
import contextlib
import io
import math
import os
import sys

import numpy as np
import tmm

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INF = float("inf")


def deg(x):
    return math.radians(x)


# (name, ambient n, [(n, k, thickness_nm), ...], (substrate n, k), th_0 in radians, lambda_nm,
#  reference class). The class sets how the reference is made and the test's tolerance:
# - "ordinary": tmm at th_0, tolerance 1e-10.
# - "substrate_critical": th_0 = asin(n_sub/n0) rounded to a double. There R and T depend on
#   sqrt(n_sub^2 - n0^2 sin^2 th_0), the square root of a rounding error, so any two correct
#   evaluations differ by ~sqrt(eps) = 1.5e-8 relative in that root: tolerance 3e-7.
# - "film_critical": th_0 = asin(n_film/n0), where N1 cos th1 = 0 and tmm returns nonsense (its
#   interface form divides by t12 = 0 up to rounding; R + T = 1.56 there). The exact result is
#   analytic in (N1 cos th1)^2 around this angle, so the reference is the mean of tmm at
#   th_0 -+ 1e-6 rad (curvature error ~1e-12, tmm's own error there ~1e-12): tolerance 1e-9.
TOLERANCE = {"ordinary": 1e-10, "substrate_critical": 3e-7, "film_critical": 1e-9}


def stack_cases():
    quarter = 550.0 / (4 * 1.38)
    bragg = []
    for _ in range(8):
        bragg += [(2.40, 0.0, 550.0 / (4 * 2.40)), (1.46, 0.0, 550.0 / (4 * 1.46))]
    return [
        ("soap_on_glass_normal", 1.0, [(1.33, 0, 500)], (1.5, 0), 0.0, 550, "ordinary"),
        ("soap_on_glass_45", 1.0, [(1.33, 0, 500)], (1.5, 0), deg(45), 480, "ordinary"),
        ("soap_on_glass_89.9", 1.0, [(1.33, 0, 500)], (1.5, 0), deg(89.9), 550, "ordinary"),
        ("soap_on_glass_90", 1.0, [(1.33, 0, 500)], (1.5, 0), np.pi / 2, 550, "ordinary"),
        ("bubble_normal", 1.0, [(1.33, 0, 700)], (1.0, 0), 0.0, 610, "ordinary"),
        ("bubble_60", 1.0, [(1.33, 0, 300)], (1.0, 0), deg(60), 430, "ordinary"),
        ("bubble_89.9", 1.0, [(1.33, 0, 1000)], (1.0, 0), deg(89.9), 500, "ordinary"),
        ("zero_thickness", 1.0, [(1.33, 0, 0)], (1.5, 0), deg(45), 550, "ordinary"),
        ("zero_thickness_gold", 1.0, [(1.7, 0, 0)], (0.27, 2.9), deg(70), 650, "ordinary"),
        ("thick_20um", 1.0, [(1.5, 0, 20000)], (1.33, 0), deg(30), 633, "ordinary"),
        ("thick_20um_blue", 1.0, [(1.38, 0, 20000)], (1.52, 0), deg(5), 380, "ordinary"),
        ("film_equals_ambient", 1.0, [(1.0, 0, 300)], (1.5, 0), deg(60), 550, "ordinary"),
        ("film_equals_substrate", 1.0, [(1.5, 0, 300)], (1.5, 0), deg(60), 550, "ordinary"),
        ("frustrated_tir_100nm", 1.5, [(1.0, 0, 100)], (1.5, 0), deg(60), 550, "ordinary"),
        ("frustrated_tir_2um", 1.5, [(1.0, 0, 2000)], (1.5, 0), deg(50), 550, "ordinary"),
        ("frustrated_tir_p_sub", 1.6, [(1.2, 0, 250)], (1.45, 0), deg(70), 500, "ordinary"),
        ("tir_at_substrate", 1.5, [(1.7, 0, 200)], (1.0, 0), deg(60), 550, "ordinary"),
        ("substrate_critical", 1.5, [(1.33, 0, 250)], (1.0, 0), math.asin(1 / 1.5), 550,
         "substrate_critical"),
        ("film_critical", 1.5, [(1.2, 0, 150)], (1.7, 0), math.asin(1.2 / 1.5), 550, "film_critical"),
        ("absorbing_film_on_glass", 1.0, [(0.47, 2.4, 30)], (1.5, 0), deg(45), 550, "ordinary"),
        ("absorbing_film_normal", 1.0, [(2.0, 0.3, 120)], (1.5, 0), 0.0, 450, "ordinary"),
        ("absorbing_film_20um", 1.0, [(0.2, 3.0, 20000)], (1.5, 0), deg(20), 550, "ordinary"),
        ("absorbing_film_frustrated", 1.5, [(1.0, 0.1, 100)], (1.5, 0), deg(60), 550,
         "ordinary"),
        ("mgf2_on_gold_normal", 1.0, [(1.38, 0, 100)], (0.27, 2.9), 0.0, 650, "ordinary"),
        ("mgf2_on_gold_30", 1.0, [(1.38, 0, 100)], (0.27, 2.9), deg(30), 650, "ordinary"),
        ("mgf2_on_gold_70", 1.0, [(1.38, 0, 100)], (0.27, 2.9), deg(70), 650, "ordinary"),
        ("oxide_on_gold_89.9", 1.0, [(1.46, 0, 300)], (0.47, 2.4), deg(89.9), 550, "ordinary"),
        ("oil_on_water", 1.0, [(1.47, 0, 400)], (1.333, 0), deg(40), 520, "ordinary"),
        ("ar_quarter_wave", 1.0, [(1.38, 0, quarter)], (1.52, 0), 0.0, 550, "ordinary"),
        ("bragg_8_pairs_normal", 1.0, bragg, (1.52, 0), 0.0, 550, "ordinary"),
        ("bragg_8_pairs_40", 1.0, bragg, (1.52, 0), deg(40), 600, "ordinary"),
        ("metal_sandwich", 1.0, [(1.46, 0, 100), (0.13, 3.5, 10), (1.46, 0, 100)], (1.52, 0),
         deg(30), 500, "ordinary"),
        ("three_layers_89.9", 1.0, [(2.0, 0, 80), (1.38, 0, 120), (2.3, 0.01, 60)], (1.5, 0),
         deg(89.9), 620, "ordinary"),
        ("stack_frustrated", 1.5, [(1.7, 0, 100), (1.0, 0, 150), (1.6, 0.02, 90)], (1.5, 0),
         deg(55), 550, "ordinary"),
    ]


def cfmt(z):
    z = complex(z)
    return "{%.17g, %.17g}" % (z.real, z.imag)


def print_stack():
    print("// Generated by tools/tmm_reference.py stack with tmm %s and numpy %s; do not edit."
          % (tmm_version(), np.__version__))
    print("// Each row: tmm.coh_tmm(pol, [n0] + layers + [substrate], [inf] + d + [inf], th_0,")
    print("// lambda_nm) for pol = 's' and 'p'. cos_theta_i is numpy.cos(th_0), the value tmm uses.")
    print("#pragma once")
    print("#include <complex>")
    print("#include <vector>")
    print("")
    print("namespace tmm_reference {")
    print("")
    print("struct Layer { double n, k, thickness_nm; };")
    print("struct Case {")
    print("  const char* name;")
    print("  double eta_ambient;")
    print("  std::vector<Layer> layers;")
    print("  std::complex<double> substrate;")
    print("  double theta_i_rad, cos_theta_i, wavelength_nm;")
    print("  double tolerance;  // see the reference classes in tools/tmm_reference.py")
    print("  double R_s, R_p, T_s, T_p;")
    print("  std::complex<double> r_s, r_p, t_s, t_p;")
    print("};")
    print("")
    print("inline const std::vector<Case>& cases() {")
    print("  static const std::vector<Case> table = {")
    for name, n0, layers, sub, th0, lam, cls in stack_cases():
        n_list = [complex(n0)] + [complex(n, k) for n, k, _ in layers] + [complex(*sub)]
        d_list = [INF] + [float(d) for _, _, d in layers] + [INF]
        # tmm prints its opacity-clamp warning on stdout, which is our C++ output.
        with contextlib.redirect_stdout(io.StringIO()):
            if cls == "film_critical":
                res = {}
                for pol in "sp":
                    lo = tmm.coh_tmm(pol, n_list, d_list, th0 - 1e-6, lam)
                    hi = tmm.coh_tmm(pol, n_list, d_list, th0 + 1e-6, lam)
                    res[pol] = {key: 0.5 * (lo[key] + hi[key]) for key in ("r", "t", "R", "T")}
            else:
                res = {pol: tmm.coh_tmm(pol, n_list, d_list, th0, lam) for pol in "sp"}
        lay = ", ".join("{%.17g, %.17g, %.17g}" % (n, k, d) for n, k, d in layers)
        print("      {\"%s\", %.17g, {%s}, {%.17g, %.17g}, %.17g, %.17g, %.17g, %s," % (
            name, n0, lay, sub[0], sub[1], th0, np.cos(th0), lam,
            "%g" % TOLERANCE[cls]))
        print("       %.17g, %.17g, %.17g, %.17g," % (
            res["s"]["R"], res["p"]["R"], res["s"]["T"], res["p"]["T"]))
        print("       %s, %s, %s, %s}," % (cfmt(res["s"]["r"]), cfmt(res["p"]["r"]),
                                          cfmt(res["s"]["t"]), cfmt(res["p"]["t"])))
    print("  };")
    print("  return table;")
    print("}")
    print("")
    print("}  // namespace tmm_reference")


def read_table(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#") or line[0].isalpha():
                continue
            rows.append([float(x) for x in line.split(",")])
    return np.array(rows)


def print_colour():
    cmf = read_table(os.path.join(ROOT, "core/data/cie1931_2deg_xyz_1nm.csv"))
    d65 = read_table(os.path.join(ROOT, "core/data/cie_d65_5nm.csv"))
    lam = cmf[:, 0]
    illum = np.interp(lam, d65[:, 0], d65[:, 1])  # numpy holds the end value beyond 780 nm
    norm = np.sum(illum * cmf[:, 2])
    thicknesses = list(range(0, 1501, 10))
    print("// Generated by tools/tmm_reference.py colour with tmm %s and numpy %s; do not edit."
          % (tmm_version(), np.__version__))
    print("// XYZ of a soap film (n = 1.33) at normal incidence, free-standing in air and on glass")
    print("// (n = 1.5): R = tmm.coh_tmm('s', [1, 1.33, n_sub], [inf, d, inf], 0, lambda)['R'] on")
    print("// 360..830 nm in 1 nm steps, XYZ = sum(R D65 cmf) / sum(D65 ybar) with core/data's CIE")
    print("// tables (D65 interpolated linearly, held at its 780 nm value beyond).")
    print("#pragma once")
    print("")
    print("namespace tmm_reference {")
    print("")
    print("struct FilmColour { double thickness_nm, X, Y, Z; };")
    for array, n_sub in (("kSoapFilmInAirColours", 1.0), ("kSoapFilmOnGlassColours", 1.5)):
        print("constexpr FilmColour %s[] = {" % array)
        for d in thicknesses:
            R = np.array([tmm.coh_tmm("s", [1.0, 1.33, n_sub], [INF, float(d), INF], 0.0, l)["R"]
                          for l in lam])
            xyz = [np.sum(R * illum * cmf[:, i]) / norm for i in (1, 2, 3)]
            print("    {%g, %.17g, %.17g, %.17g}," % (d, xyz[0], xyz[1], xyz[2]))
        print("};")
    print("")
    print("}  // namespace tmm_reference")


# The film camera of flat_film_render_test.cpp: a pinhole at fov 0.5 degrees on a square image,
# so the image corner's ray is atan(sqrt(2) tan(0.25 degrees)) off the axis.
CAMERA_FOV_DEG = 0.5
CORNER_ANGLE_RAD = math.atan(math.sqrt(2) * math.tan(math.radians(CAMERA_FOV_DEG / 2)))


def naive_two_beam_R(n_film, n_sub, d, lam):
    r12 = abs((1 - n_film) / (1 + n_film))
    r23 = abs((n_film - n_sub) / (n_film + n_sub))
    t = (1 - r12 * r12) * r23  # t12 t21 r23, magnitudes only
    delta = 4 * math.pi * n_film * d / lam
    return (r12 + t * math.cos(delta)) ** 2 + (t * math.sin(delta)) ** 2


def print_sky():
    cmf = read_table(os.path.join(ROOT, "core/data/cie1931_2deg_xyz_1nm.csv"))
    d65 = read_table(os.path.join(ROOT, "core/data/cie_d65_5nm.csv"))
    lam = cmf[:, 0]
    # The renderer's sky: 2 * sigmoid(0) * D65 at unit luminance (see the module docstring).
    sky = 2 * 0.5 * np.interp(lam, d65[:, 0], d65[:, 1])
    sky *= np.sum(cmf[:, 2]) / np.sum(sky * cmf[:, 2])
    norm = np.sum(sky * cmf[:, 2])

    def xyz(R):
        return [np.sum(R * sky * cmf[:, i]) / norm for i in (1, 2, 3)]

    def tmm_R(n_sub, d, th0):
        Rs = np.array([tmm.coh_tmm("s", [1.0, 1.33, n_sub], [INF, float(d), INF], th0, l)["R"]
                       for l in lam])
        if th0 == 0:
            return Rs
        Rp = np.array([tmm.coh_tmm("p", [1.0, 1.33, n_sub], [INF, float(d), INF], th0, l)["R"]
                       for l in lam])
        return 0.5 * (Rs + Rp)

    print("// Generated by tools/tmm_reference.py sky with tmm %s and numpy %s; do not edit."
          % (tmm_version(), np.__version__))
    print("// Regenerate: /work/.venv-tmm/bin/python tools/tmm_reference.py sky \\")
    print("//   > tests/core/flat_film_sky_reference.h")
    print("// The colour of a flat soap film (n = 1.33) under a uniform white sky <rgb value=\"1, 1, 1\"/>,")
    print("// whose spectrum in the renderer is CIE D65 at unit luminance (2 * sigmoid(0) * D65, see the")
    print("// tool). R from tmm.coh_tmm([1, 1.33, n_sub], [inf, d, inf]) on 360..830 nm in 1 nm steps;")
    print("// XYZ = sum(R S cmf) / sum(S ybar) with core/data's CIE 1931 2-degree tables.")
    print("#pragma once")
    print("")
    print("namespace tmm_reference {")
    print("")
    white = xyz(np.ones_like(lam))
    print("// The sky's own white (Y = 1), the reference white of CIELAB.")
    print("constexpr double kSkyWhite[3] = {%.17g, %.17g, %.17g};" % tuple(white))
    print("// The camera of the test (fov %g degrees, square image) and its corner ray's angle." %
          CAMERA_FOV_DEG)
    print("constexpr double kCameraFovDeg = %.17g;" % CAMERA_FOV_DEG)
    print("constexpr double kCornerAngleDeg = %.17g;" % math.degrees(CORNER_ANGLE_RAD))
    print("")
    print("struct FlatFilmColour {")
    print("  double thickness_nm;")
    print("  double normal[3];  // XYZ at normal incidence: the exact colour")
    print("  double corner[3];  // XYZ at kCornerAngleDeg, unpolarised")
    print("  double naive[3];   // XYZ of the naive two-beam formula without Fresnel phases")
    print("};")
    for array, n_sub in (("kFlatFilmInAir", 1.0), ("kFlatFilmOnGlass", 1.5)):
        print("constexpr FlatFilmColour %s[] = {" % array)
        for d in range(0, 1501, 10):
            with contextlib.redirect_stdout(io.StringIO()):
                normal = xyz(tmm_R(n_sub, d, 0.0))
                corner = xyz(tmm_R(n_sub, d, CORNER_ANGLE_RAD))
            naive = xyz(np.array([naive_two_beam_R(1.33, n_sub, d, l) for l in lam]))
            print("    {%g, {%.17g, %.17g, %.17g}, {%.17g, %.17g, %.17g}, {%.17g, %.17g, %.17g}}," %
                  tuple([d] + normal + corner + naive))
        print("};")
    print("")
    print("}  // namespace tmm_reference")


def tmm_version():
    try:
        from importlib.metadata import version
        return version("tmm")
    except Exception:
        return "unknown"


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "stack"
    if what == "stack":
        print_stack()
    elif what == "colour":
        print_colour()
    elif what == "sky":
        print_sky()
    else:
        sys.exit("usage: tmm_reference.py stack|colour|sky")
