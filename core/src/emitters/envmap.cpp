// `envmap`: an infinitely distant light given by a latitude–longitude image, with Mitsuba 3's
// conventions (src/emitters/envmap.cpp there), so that its scenes light the same way:
//   - the map's local frame has +y as zenith. A local direction d has
//       u = atan2(d.x, −d.z) / 2π (mod 1),   v = acos(d.y) / π,
//     and conversely θ = π v, φ = 2π u, d = (sin φ sin θ, cos θ, −cos φ sin θ); world
//     directions are to_world · d.
//   - horizontally texel x sits at u = (x + ½)/W and the map is periodic (column W − 1 blends
//     into column 0); vertically row y sits at v = y/(H − 1), so row 0 is the zenith and row
//     H − 1 the nadir. Between these points the radiance is interpolated bilinearly.
//   - each texel's linear RGB becomes an illuminant spectrum, scale·upsample(rgb/scale)·D65 with
//     scale = 2·max(rgb) (RgbIlluminantSpectrum, Mitsuba's srgb_d65), fitted once per texel.
//     We blend the four texels' spectra with the bilinear weights; Mitsuba blends the unscaled
//     spectra and the scales separately and multiplies them, which differs only between texels
//     of different brightness and colour, and not at all at texel centres.
//
// Sampling (as pbrt-v4's ImageInfiniteLight, PBR 4th ed. §12.5.2): a piecewise-constant 2D
// distribution (distribution_2d.h) over the W × (H − 1) cells between texel points, each cell
// weighted by the mean luminance of its four corners (the exact mean of the bilinear luminance
// over the cell) times the mean of sin θ over its rows, so that a cell's probability follows its
// share of solid angle. It is positive wherever the radiance is. A point (s, t) of the
// distribution is uv = (s + ½/W, t), and with dω = 2π² sin θ du dv the solid-angle density is
//   p(ω) = p(s, t) / (2π² sin θ).
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "spectra/color/cie.h"
#include "spectra/math/distribution_2d.h"
#include "spectra/emitters/emitter.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/color/rgb_to_spectrum.h"
#include "spectra/scene/scene_description.h"
#include "spectra/textures/texture.h"
#include "spectra/textures/bitmap_file.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

constexpr double kPiD = 3.14159265358979323846;

std::string texel_text(const BitmapData& d, size_t i) {
  std::ostringstream s;
  s << "texel (" << i % size_t(d.width) << ", " << i / size_t(d.width) << ") = (";
  for (int c = 0; c < d.channels; ++c) s << (c ? ", " : "") << d.texels[i * d.channels + c];
  s << ")";
  return s.str();
}

Vec3 texel_rgb(const BitmapData& d, size_t i) {
  auto lin = [&](float v) { return d.srgb_encoded ? srgb_to_linear(v) : v; };
  if (d.channels == 1) {
    const float g = lin(d.texels[i]);
    return {g, g, g};
  }
  return {lin(d.texels[3 * i]), lin(d.texels[3 * i + 1]), lin(d.texels[3 * i + 2])};
}

// Why an envmap cannot have this scale or to_world (empty when it can). Directions must keep
// their solid angle, so only rotations (and mirrors) are allowed.
std::string scale_problem(double scale) {
  if (!(scale >= 0) || !std::isfinite(scale))
    return "scale must be finite and non-negative, got " + std::to_string(scale);
  return {};
}
std::string to_world_problem(const Transform& to_world) {
  const Vec3 c[3] = {to_world.apply_vector({1, 0, 0}), to_world.apply_vector({0, 1, 0}),
                     to_world.apply_vector({0, 0, 1})};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::fabs(dot(c[i], c[j]) - (i == j ? 1.0f : 0.0f)) > 1e-3f)
        return "to_world must be a rotation (no scale or shear), got " + to_world.to_string();
  return {};
}

std::vector<float> sampling_weights(const std::vector<float>& lum, int w, int h) {
  const int rows = h - 1;
  std::vector<float> f(size_t(w) * size_t(rows));
  for (int j = 0; j < rows; ++j) {
    const double dtheta = kPiD / rows;
    const double mean_sin = (std::cos(j * dtheta) - std::cos((j + 1) * dtheta)) / dtheta;
    for (int i = 0; i < w; ++i) {
      const int i1 = (i + 1) % w;
      const double corners = double(lum[size_t(j) * w + i]) + lum[size_t(j) * w + i1] +
                             lum[size_t(j + 1) * w + i] + lum[size_t(j + 1) * w + i1];
      f[size_t(j) * w + i] = float(0.25 * corners * mean_sin);
    }
  }
  return f;
}

class EnvmapEmitter final : public Emitter {
 public:
  EnvmapEmitter(const BitmapData& image, float scale, const Transform& to_world, std::string name)
      : w_(image.width), h_(image.height), scale_(scale), to_world_(to_world),
        to_local_(to_world.inverse()), name_(std::move(name)), distribution_(init(image)) {}

  bool is_environment() const override { return true; }

  SampledSpectrum eval_environment(Vec3 d, const SampledWavelengths& w) const override {
    return radiance(uv_of(local(d)), w);
  }

  std::optional<EmitterSample> sample(Vec3 ref, Vec2 u, const SampledWavelengths& w) const override {
    float pdf_st = 0;
    const Vec2 st = distribution_.sample(u, &pdf_st);
    if (!(pdf_st > 0)) return std::nullopt;
    Vec2 uv(st.x + half_texel(), st.y);
    if (uv.x >= 1.0f) uv.x -= 1.0f;
    const float theta = kPi * uv.y, phi = 2 * kPi * uv.x;
    const float sin_theta = std::sin(theta);
    if (!(sin_theta > 0)) return std::nullopt;
    const Vec3 d_local(std::sin(phi) * sin_theta, std::cos(theta), -std::cos(phi) * sin_theta);
    EmitterSample e;
    e.wi = normalize(to_world_.apply_vector(d_local));
    e.dist = std::numeric_limits<float>::infinity();
    e.p = ref + e.wi * 1e30f;
    e.pdf = pdf_st / (2 * kPi * kPi * sin_theta);
    e.radiance = radiance(uv, w);
    return e;
  }

  float pdf(Vec3, const SurfaceInteraction*, Vec3 d) const override {
    const Vec3 l = local(d);
    const float sin_theta = std::sqrt(l.x * l.x + l.z * l.z);
    if (!(sin_theta > 0)) return 0.0f;
    const Vec2 uv = uv_of(l);
    float s = uv.x - half_texel();
    if (s < 0) s += 1.0f;
    return distribution_.pdf(Vec2(s, uv.y)) / (2 * kPi * kPi * sin_theta);
  }

  bool emits_particles() const override { return true; }

  std::optional<EmittedRay> sample_emission(Vec2 u_pos, Vec2 u_dir, const SampledWavelengths& w,
                                            const BoundingSphere& scene) const override {
    return emit_from_environment(sample(scene.center, u_dir, w), u_pos, scene);
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "envmap(" << name_ << ", " << w_ << "×" << h_ << ", scale=" << scale_ << ")";
    return s.str();
  }

 private:
  Distribution2D init(const BitmapData& image) {
    // The map's problems start with its name, so that a scene's error names the file.
    const std::string map = "\"" + name_ + "\": ";
    if (image.width < 2 || image.height < 3)
      throw std::invalid_argument(map + "the map is " + std::to_string(image.width) + " × " +
                                  std::to_string(image.height) + " texels; an envmap needs at least 2 × 3");
    if (image.channels != 1 && image.channels != 3)
      throw std::invalid_argument(map + "the map has " + std::to_string(image.channels) +
                                  " channels (1 or 3 expected)");
    if (const std::string why = scale_problem(scale_); !why.empty()) throw std::invalid_argument(why);
    if (const std::string why = to_world_problem(to_world_); !why.empty()) throw std::invalid_argument(why);
    const size_t n = size_t(w_) * size_t(h_);
    texels_.reserve(n);
    std::vector<float> lum(n);
    for (size_t i = 0; i < n; ++i) {
      for (int ch = 0; ch < image.channels; ++ch) {
        const float v = image.texels[i * image.channels + ch];
        if (!std::isfinite(v)) throw std::invalid_argument(map + texel_text(image, i) + " is not finite");
        if (v < 0) throw std::invalid_argument(map + texel_text(image, i) + " is negative");
        // The texel's spectrum peaks near 2·max(rgb) (its RgbIlluminantSpectrum scale).
        if (2.0 * double(v) * double(scale_) > double(kMaxEmittedValue)) {
          std::ostringstream why;
          why << map << texel_text(image, i) << " times scale " << scale_
              << " emits more than the largest radiance allowed (" << kMaxEmittedValue << ")";
          throw std::invalid_argument(why.str());
        }
      }
      const Vec3 rgb = texel_rgb(image, i);
      texels_.emplace_back(rgb);
      lum[i] = luminance(rgb);
    }
    return Distribution2D(sampling_weights(lum, w_, h_), size_t(w_), size_t(h_ - 1));
  }

  float half_texel() const { return 0.5f / float(w_); }

  Vec3 local(Vec3 d) const { return normalize(to_local_.apply_vector(d)); }

  static Vec2 uv_of(Vec3 l) {
    float u = std::atan2(l.x, -l.z) * kInvTwoPi;
    u -= std::floor(u);
    if (!(u < 1.0f)) u = 0.0f;  // NaN, or −tiny + 1 rounding to 1
    float v = std::acos(std::clamp(l.y, -1.0f, 1.0f)) * kInvPi;
    if (!(v >= 0.0f && v <= 1.0f)) v = 0.0f;  // a NaN direction reads a texel, never out of range
    return {u, v};
  }

  SampledSpectrum radiance(Vec2 uv, const SampledWavelengths& w) const {
    const float x = uv.x * float(w_) - 0.5f;
    const float fx = std::floor(x);
    const float tx = x - fx;
    int x0 = int(fx) % w_;
    if (x0 < 0) x0 += w_;
    const int x1 = (x0 + 1) % w_;
    const float y = std::clamp(uv.y, 0.0f, 1.0f) * float(h_ - 1);
    const int y0 = std::min(int(y), h_ - 2);
    const float ty = std::clamp(y - float(y0), 0.0f, 1.0f);
    const size_t row0 = size_t(y0) * w_, row1 = row0 + w_;
    const size_t idx[4] = {row0 + x0, row0 + x1, row1 + x0, row1 + x1};
    const float wt[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
    SampledSpectrum s;
    for (int i = 0; i < 4; ++i) {
      const RgbIlluminantSpectrum& t = texels_[idx[i]];
      if (wt[i] != 0 && t.scale != 0) s += t.poly.sample(w) * (wt[i] * t.scale);
    }
    SampledSpectrum d65;
    for (int i = 0; i < kNumWavelengths; ++i) d65[i] = cie::d65_normalized(w.lambda_nm(i));
    return s * d65 * scale_;
  }

  int w_, h_;
  float scale_;
  Transform to_world_, to_local_;
  std::string name_;
  std::vector<RgbIlluminantSpectrum> texels_;
  Distribution2D distribution_;
};

}  // namespace

std::shared_ptr<Emitter> make_envmap_emitter(const BitmapData& image, float scale, const Transform& to_world,
                                             const std::string& name) {
  return std::make_shared<EnvmapEmitter>(image, scale, to_world, name);
}

std::shared_ptr<Emitter> build_envmap_emitter(const SceneNode& node, std::vector<std::string>& warnings) {
  const std::string path = node.get_path("filename");
  const Property* file = node.find("filename");
  const double scale = node.get_float("scale", 1.0);
  const Transform to_world = node.get_transform("to_world");
  node.get_bool("mis_compensation", false);
  if (const std::string why = scale_problem(scale); !why.empty()) node.fail("scale", why);
  if (const std::string why = to_world_problem(to_world); !why.empty()) node.fail("to_world", why);
  auto where = [&](const std::string& what) {
    return node.describe() + ": parameter 'filename' (\"" + file->text + "\"): " + what;
  };
  const BitmapData image = node.with_parameter("filename", [&] { return load_bitmap_file(path, node.limits); });
  if (image.width != 2 * image.height)
    warnings.push_back(file->loc.to_string() + ": " +
                       where("the map is " + std::to_string(image.width) + " × " + std::to_string(image.height) +
                             ", not the 2:1 of a latitude–longitude map; it is used as one (as Mitsuba does)"));
  if (const Property* m = node.find("mis_compensation"); m && m->boolean)
    warnings.push_back(m->loc.to_string() + ": envmap parameter 'mis_compensation' is not applied (sampling follows the map alone)");
  // With scale and to_world checked here, what the factory refuses is in the file.
  return node.with_parameter("filename", [&] { return make_envmap_emitter(image, float(scale), to_world, file->text); });
}

Plugin<EmitterFactory> envmap_emitter_plugin() {
  return {"envmap",
          [](const SceneNode& node, const Shape* shape, BuildContext& context) {
            if (shape) node.fail("", "an envmap emitter cannot be attached to a shape");
            std::vector<std::string> warnings;
            auto emitter = build_envmap_emitter(node, warnings);
            for (const std::string& w : warnings) context.warn(w);
            return emitter;
          },
          "An environment map in latitude–longitude layout (Mitsuba 3's conventions), importance sampled.",
          {{"filename", "string", "required", "OpenEXR (or PNG) image, relative to the scene folder"},
           {"scale", "float", "1", "factor on the radiance"},
           {"to_world", "transform", "identity", "rotation of the map (its +y is the map's zenith, row 0)"},
           {"mis_compensation", "boolean", "false", "Mitsuba's sampling option; true is not applied (a warning)"}}};
}

}  // namespace spectra
