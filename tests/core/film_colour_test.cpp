// The interference colour of a soap film (n = 1.33, normal incidence, D65, CIE 1931 2°), as the
// renderer computes it (float airy_film per wavelength, core's CIE tables), against XYZ computed
// independently with tmm and numpy (tools/tmm_reference.py colour), for every thickness from 0 to
// 1500 nm in 10 nm steps: CIEDE2000 ≤ 0.1, the acceptance bound of the film colours. CIEDE2000 itself is checked on
// the test pairs published with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "ciede2000.h"
#include "core/soap_film_colour_reference.h"
#include "spectra/color/cie.h"
#include "spectra/optics/airy_film.h"

namespace spectra {
namespace {

using test::ciede2000;
using test::Lab;

// Sharma, Wu & Dalal 2005, Table 1: (L*, a*, b*) pairs and their ΔE00, to 4 decimals.
struct SharmaPair {
  Lab c1, c2;
  double dE;
};
const SharmaPair kSharmaPairs[] = {
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(Ciede2000, SharmaTestPairs) {
  for (const auto& p : kSharmaPairs) {
    EXPECT_NEAR(ciede2000(p.c1, p.c2), p.dE, 5e-5) << p.c1.L << " " << p.c1.a << " " << p.c1.b;
    EXPECT_NEAR(ciede2000(p.c2, p.c1), p.dE, 5e-5);  // symmetric
  }
  EXPECT_EQ(ciede2000({50, 10, -3}, {50, 10, -3}), 0.0);
}

struct Xyz {
  double X, Y, Z;
};

// The film's colour as the renderer's float path gives it: R(λ) at 1 nm steps, weighted by D65
// and the CMFs of core, normalised so that R = 1 gives Y = 1 (the reference's convention).
Xyz film_xyz(float thickness_nm, float substrate) {
  double X = 0, Y = 0, Z = 0, norm = 0;
  for (int lambda = 360; lambda <= 830; ++lambda) {
    const float l = float(lambda);
    const float R = substrate == 1.0f
                        ? airy_film_thin_walled(1.0f, 1.0f, {1.33f, 0.0f}, thickness_nm, l).R()
                        : airy_film(1.0f, 1.0f, {1.33f, 0.0f}, thickness_nm, {substrate, 0.0f}, l).R();
    const Vec3 cmf = cie::xyz_bar(l);
    const double w = cie::d65(l);
    X += R * w * cmf.x;
    Y += R * w * cmf.y;
    Z += R * w * cmf.z;
    norm += w * cmf.y;
  }
  return {X / norm, Y / norm, Z / norm};
}

Xyz white() {
  double X = 0, Y = 0, Z = 0;
  for (int lambda = 360; lambda <= 830; ++lambda) {
    const Vec3 cmf = cie::xyz_bar(float(lambda));
    const double w = cie::d65(float(lambda));
    X += w * cmf.x, Y += w * cmf.y, Z += w * cmf.z;
  }
  return {X / Y, 1.0, Z / Y};
}

Lab lab(const Xyz& c) {
  static const Xyz w = white();
  return test::xyz_to_lab(c.X, c.Y, c.Z, w.X, w.Y, w.Z);
}

template <size_t N>
void check_sequence(const tmm_reference::FilmColour (&reference)[N], float substrate,
                    const char* what) {
  std::vector<double> errors;
  for (const auto& ref : reference) {
    const double dE = ciede2000(lab(film_xyz(float(ref.thickness_nm), substrate)),
                                lab({ref.X, ref.Y, ref.Z}));
    EXPECT_LE(dE, 0.1) << what << " at " << ref.thickness_nm << " nm";
    errors.push_back(dE);
  }
  std::sort(errors.begin(), errors.end());
  std::printf("%s, 0-1500 nm in 10 nm steps (%zu films): CIEDE2000 median %.2e, max %.2e\n", what,
              errors.size(), errors[errors.size() / 2], errors.back());
}

TEST(FilmColour, SoapFilmInAirMatchesTmmWithinCiede2000Of0_1) {
  check_sequence(tmm_reference::kSoapFilmInAirColours, 1.0f, "soap film in air");
}

TEST(FilmColour, SoapFilmOnGlassMatchesTmmWithinCiede2000Of0_1) {
  check_sequence(tmm_reference::kSoapFilmOnGlassColours, 1.5f, "soap film on glass");
}

// The check resolves the sequence: a film 3 nm or 1% thicker is more than 0.1 away at
// some thickness, so the ≤ 0.1 above is a real constraint and not a tolerance any film meets.
TEST(FilmColour, TheCheckDetectsSmallErrors) {
  double worst_offset = 0, worst_scale = 0;
  for (const auto& ref : tmm_reference::kSoapFilmInAirColours) {
    const Lab expected = lab({ref.X, ref.Y, ref.Z});
    worst_offset = std::max(worst_offset,
                            ciede2000(lab(film_xyz(float(ref.thickness_nm) + 3.0f, 1.0f)), expected));
    worst_scale = std::max(worst_scale, ciede2000(lab(film_xyz(float(ref.thickness_nm) * 1.01f, 1.0f)),
                                                  expected));
  }
  EXPECT_GT(worst_offset, 0.1);
  EXPECT_GT(worst_scale, 0.1);
}

}  // namespace
}  // namespace spectra
