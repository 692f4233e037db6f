// The rainbow of scenes/prism_rainbow.xml lands where Snell's law puts it. The particle tracer
// renders the scene with spectral bins; for 450, 550 and 650 nm the centroid of the band on the
// film (the two 10 nm bins around the wavelength) is compared, to half a pixel, with the centroid
// of the beam traced by Snell's law with SF11's Sellmeier index through both faces of the 60°
// prism to the wall and projected by the camera. A non-dispersive prism (n(550) at every
// wavelength) is the control: it puts 450 and 650 nm many pixels from where they are drawn.
//
// SF11's Sellmeier coefficients (λ in µm): Schott's optical glass data sheet, as tabulated by
// refractiveindex.info (specs/SCHOTT-optical/SF11).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "render_helpers.h"
#include "spectra/render/camera.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

namespace spectra {
namespace {

constexpr int kWidth = 160, kHeight = 120, kBins = 47;  // 10 nm bins over [360, 830] nm

double sf11_index(double lambda_nm) {
  const double B[3] = {1.73759695, 0.313747346, 1.89878101}, C[3] = {0.013188707, 0.0623068142, 155.23629};
  const double l2 = (lambda_nm * 1e-3) * (lambda_nm * 1e-3);
  double n2 = 1;
  for (int i = 0; i < 3; ++i) n2 += B[i] * l2 / (l2 - C[i]);
  return std::sqrt(n2);
}

struct D3 {
  double x, y, z;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
D3 unit(D3 a) { return a * (1.0 / std::sqrt(dot(a, a))); }

// Refraction of unit direction d at a surface of unit normal n facing the incoming side, with
// η = n_incident / n_transmitted (Snell's law in vector form).
D3 refract(D3 d, D3 n, double eta) {
  const double cos_i = -dot(n, d);
  const double cos_t = std::sqrt(1 - eta * eta * (1 - cos_i * cos_i));
  return d * eta + n * (eta * cos_i - cos_t);
}

// Where the ray p + t d meets the plane through q of normal n.
D3 meet(D3 p, D3 d, D3 q, D3 n) { return p + d * (dot(q - p, n) / dot(d, n)); }

// The scene's geometry (scenes/prism_rainbow.xml, meshes/prism.obj); the beam's axis lies in z = 0.
const D3 kLight{-2.74927, -1.51508, 0}, kLeftFaceMid{-0.25, 0.144338, 0};
const D3 kLeftNormal{-std::sqrt(3.0) / 2, 0.5, 0}, kRightNormal{std::sqrt(3.0) / 2, 0.5, 0};
const D3 kRightFacePoint{0.5, -0.288675, 0};
const D3 kWallCentre{2.33272, -1.23851, 0}, kWallNormal = unit(D3{1.49963, -0.685372, 0} - D3{2.33272, -1.23851, 0});
constexpr double kCutoffRad = 2.0 * M_PI / 180, kSlitDistance = 1.5, kSlitHalfWidth = 0.015;

// Where a ray leaving the light along d meets the wall, through a prism of index n.
D3 wall_point(D3 d0, double n) {
  const D3 p0 = meet(kLight, d0, kLeftFaceMid, kLeftNormal);
  const D3 d1 = unit(refract(d0, kLeftNormal, 1.0 / n));
  const D3 p1 = meet(p0, d1, kRightFacePoint, kRightNormal);
  const D3 d2 = unit(refract(d1, kRightNormal * -1.0, n));
  return meet(p1, d2, kWallCentre, kWallNormal);
}

// The film position at which the beam of a prism of index n is drawn: the beam's rays, a grid
// over the spot's cone cut by the slit, traced by Snell's law to the wall and projected by the
// camera, each weighted as the particle tracer's splat of equal power there weighs (the camera's
// importance times the wall's cosine towards it).
Vec2 beam_on_film(const PerspectiveCamera& camera, double n) {
  const D3 axis = unit(kLeftFaceMid - kLight), across{-axis.y, axis.x, 0}, along{0, 0, 1};
  const double r = std::tan(kCutoffRad);
  double sum = 0, sx = 0, sy = 0;
  constexpr int kGrid = 41;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double a = r * (2.0 * (i + 0.5) / kGrid - 1), b = r * (2.0 * (j + 0.5) / kGrid - 1);
      if (a * a + b * b > r * r || std::fabs(a) * kSlitDistance > kSlitHalfWidth) continue;
      const D3 d0 = unit(axis + across * a + along * b);
      const D3 p = wall_point(d0, n);
      const std::optional<CameraConnection> c = camera.connect(Vec3(float(p.x), float(p.y), float(p.z)));
      if (!c) continue;
      const double w = c->importance * std::fabs(dot(D3{c->wi.x, c->wi.y, c->wi.z}, kWallNormal));
      sum += w, sx += w * c->film_pos.x, sy += w * c->film_pos.y;
    }
  return sum > 0 ? Vec2(float(sx / sum), float(sy / sum)) : Vec2(-1e9f, -1e9f);
}

struct FilmPoint {
  double x = 0, y = 0;
};

// The intensity-weighted centroid, in pixels, of bins `b` and `b + 1`, over the pixels above a
// tenth of their brightest (the beam; stray light from the faces' reflections stays below).
FilmPoint band_centroid(const std::vector<float>& spectral, int b) {
  std::vector<double> v(size_t(kWidth) * kHeight);
  double peak = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] = double(spectral[i * kBins + b]) + spectral[i * kBins + b + 1];
    peak = std::max(peak, v[i]);
  }
  double sum = 0, sx = 0, sy = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double w = v[size_t(y) * kWidth + x];
      if (w < 0.1 * peak) continue;
      sum += w, sx += w * (x + 0.5), sy += w * (y + 0.5);
    }
  return {sx / sum, sy / sum};
}

double distance_px(FilmPoint a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(PrismRainbow, EachWavelengthLandsWhereSnellsLawPutsIt) {
  const std::map<std::string, std::string> defines = {{"width", std::to_string(kWidth)},
                                                      {"height", std::to_string(kHeight)},
                                                      {"spectral_bins", std::to_string(kBins)},
                                                      {"spp", "16"},
                                                      {"ambient", "0"}};
  const auto scene = build_scene(load_scene_description(std::string(SPECTRA_SCENES_DIR) + "/prism_rainbow.xml", defines));
  const RenderResult r = render(*scene, {});
  ASSERT_EQ(r.spectral.size(), size_t(kWidth) * kHeight * kBins);
  EXPECT_EQ(r.stats.invalid_samples, 0);

  const auto projected = [&](double n) { return beam_on_film(*scene->camera, n); };
  // Bin b covers [360 + 10 b, 370 + 10 b] nm: bins 8 and 9 hold 440-460 nm.
  const std::map<int, int> first_bin = {{450, 8}, {550, 18}, {650, 28}};
  std::map<int, FilmPoint> drawn;
  for (const auto& [lambda, bin] : first_bin) {
    drawn[lambda] = band_centroid(r.spectral, bin);
    const Vec2 expected = projected(sf11_index(lambda));
    SCOPED_TRACE(std::to_string(lambda) + " nm, n = " + std::to_string(sf11_index(lambda)));
    EXPECT_LT(distance_px(drawn[lambda], expected), 0.5)
        << "drawn at (" << drawn[lambda].x << ", " << drawn[lambda].y << "), Snell: (" << expected.x << ", "
        << expected.y << ")";
  }
  // The hues run in order along the band, and far enough apart for the check above to tell.
  const Vec2 at450 = projected(sf11_index(450)), at650 = projected(sf11_index(650));
  EXPECT_GT(std::hypot(at450.x - at650.x, at450.y - at650.y), 15.0);
  // The control: without dispersion the blue and red ends would both sit at 550 nm's place.
  const Vec2 flat = projected(sf11_index(550));
  EXPECT_GT(distance_px(drawn[450], flat), 5.0);
  EXPECT_GT(distance_px(drawn[650], flat), 3.0);
}

}  // namespace
}  // namespace spectra
