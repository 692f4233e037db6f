#include "spectra/textures/bitmap.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "spectra/color/rgb_to_spectrum.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/bitmap_file.h"

namespace spectra {

namespace {

int wrap_index(int i, int n, BitmapWrap mode) {
  switch (mode) {
    case BitmapWrap::Clamp:
      return std::clamp(i, 0, n - 1);
    case BitmapWrap::Mirror: {
      // Period 2n: 0 … n−1 forwards, then n−1 … 0 backwards.
      int r = i % (2 * n);
      if (r < 0) r += 2 * n;
      return r >= n ? 2 * n - 1 - r : r;
    }
    case BitmapWrap::Repeat:
    default: {
      int r = i % n;
      return r < 0 ? r + n : r;
    }
  }
}

// The texels a lookup reads and their weights: one for nearest, four for bilinear.
struct Footprint {
  size_t texel[4];
  float weight[4];
  int count;
};

class TexelGrid {
 public:
  TexelGrid(int w, int h, const BitmapOptions& o) : w_(w), h_(h), o_(o) {}

  Footprint footprint(Vec2 uv_in) const {
    Vec2 uv = o_.to_uv.apply(uv_in);
    // NaN or absurd coordinates (degenerate mesh data) must still read inside the image; beyond
    // 2^24 texels a float has no fractional part left anyway.
    auto tame = [](float v) { return std::isfinite(v) ? std::clamp(v, -1.6e7f, 1.6e7f) : 0.0f; };
    const float x = tame(uv.x * float(w_)), y = tame(uv.y * float(h_));
    Footprint f;
    if (o_.filter == BitmapFilter::Nearest) {
      f.count = 1;
      f.texel[0] = index(int(std::floor(x)), int(std::floor(y)));
      f.weight[0] = 1.0f;
      return f;
    }
    const float px = x - 0.5f, py = y - 0.5f;
    const float fx0 = std::floor(px), fy0 = std::floor(py);
    const int x0 = int(fx0), y0 = int(fy0);
    const float tx = px - fx0, ty = py - fy0;
    f.count = 4;
    f.texel[0] = index(x0, y0), f.weight[0] = (1 - tx) * (1 - ty);
    f.texel[1] = index(x0 + 1, y0), f.weight[1] = tx * (1 - ty);
    f.texel[2] = index(x0, y0 + 1), f.weight[2] = (1 - tx) * ty;
    f.texel[3] = index(x0 + 1, y0 + 1), f.weight[3] = tx * ty;
    return f;
  }

  TexelResolution resolution() const { return {w_, h_}; }

  std::string describe(const char* kind, int channels) const {
    std::ostringstream s;
    s << "bitmap(" << o_.name << ", " << w_ << "×" << h_ << "×" << channels << ", " << kind << ", "
      << (o_.filter == BitmapFilter::Nearest ? "nearest" : "bilinear") << ")";
    return s.str();
  }

 private:
  size_t index(int x, int y) const {
    return size_t(wrap_index(y, h_, o_.wrap)) * size_t(w_) + size_t(wrap_index(x, w_, o_.wrap));
  }
  int w_, h_;
  BitmapOptions o_;
};

[[noreturn]] void bad_texel(const BitmapData& d, size_t texel, const std::string& why) {
  std::ostringstream s;
  s << "texel (" << texel % size_t(d.width) << ", " << texel / size_t(d.width) << ") = (";
  for (int c = 0; c < d.channels; ++c) s << (c ? ", " : "") << d.texels[texel * d.channels + c];
  s << ") " << why;
  throw std::invalid_argument(s.str());
}

void check_size(const BitmapData& d) {
  if (d.width <= 0 || d.height <= 0 || (d.channels != 1 && d.channels != 3) ||
      d.texels.size() != size_t(d.width) * size_t(d.height) * size_t(d.channels))
    throw std::invalid_argument("bitmap data of inconsistent size");
}

// The linear value of a stored one, and its checks.
float linear(const BitmapData& d, float v, const BitmapOptions& o) {
  return d.srgb_encoded && !o.raw ? srgb_to_linear(v) : v;
}

// Grey (or luminance) values: a uniform spectrum per texel.
class ScalarBitmap final : public Texture {
 public:
  ScalarBitmap(std::vector<float> values, int w, int h, const BitmapOptions& o, const char* kind)
      : grid_(w, h, o), values_(std::move(values)), kind_(kind) {
    const auto [lo, hi] = std::minmax_element(values_.begin(), values_.end());
    min_ = *lo, max_ = *hi;
  }
  SampledSpectrum eval(const SurfaceInteraction& si, const SampledWavelengths&) const override {
    return SampledSpectrum(eval_float(si));
  }
  float eval_float(const SurfaceInteraction& si) const override {
    const Footprint f = grid_.footprint(si.uv);
    float v = 0;
    for (int i = 0; i < f.count; ++i) v += f.weight[i] * values_[f.texel[i]];
    return v;
  }
  float min_value() const override { return min_; }
  float max_value() const override { return max_; }
  TexelResolution resolution() const override { return grid_.resolution(); }
  std::string to_string() const override { return grid_.describe(kind_, 1); }

 private:
  TexelGrid grid_;
  std::vector<float> values_;
  const char* kind_;
  float min_ = 0, max_ = 0;
};

// RGB texels as spectra: the sigmoid polynomial of every texel, fitted at load, and its
// luminance; the footprint's blend of the polynomials, each times its scale when `scales` is
// given (an emitted radiance whose texels may exceed 1).
class SpectralBitmap final : public Texture {
 public:
  SpectralBitmap(std::vector<SigmoidPolynomial> polys, std::vector<float> scales, std::vector<float> lum, int w, int h,
                 const BitmapOptions& o)
      : grid_(w, h, o), polys_(std::move(polys)), scales_(std::move(scales)), luminance_(std::move(lum)) {
    for (size_t i = 0; i < polys_.size(); ++i)
      max_ = std::max(max_, polys_[i].max_value() * (scales_.empty() ? 1.0f : scales_[i]));
  }
  SampledSpectrum eval(const SurfaceInteraction& si, const SampledWavelengths& w) const override {
    const Footprint f = grid_.footprint(si.uv);
    SampledSpectrum s = polys_[f.texel[0]].sample(w) * weight(f, 0);
    for (int i = 1; i < f.count; ++i)
      if (f.weight[i] != 0) s += polys_[f.texel[i]].sample(w) * weight(f, i);
    return s;
  }
  float eval_float(const SurfaceInteraction& si) const override {
    const Footprint f = grid_.footprint(si.uv);
    float v = 0;
    for (int i = 0; i < f.count; ++i) v += f.weight[i] * luminance_[f.texel[i]];
    return v;
  }
  // The sigmoid is positive; blends of texel spectra stay under the largest texel maximum.
  float min_value() const override { return 0.0f; }
  float max_value() const override { return max_; }
  TexelResolution resolution() const override { return grid_.resolution(); }
  std::string to_string() const override { return grid_.describe(scales_.empty() ? "rgb reflectance" : "rgb illuminant", 3); }

 private:
  float weight(const Footprint& f, int i) const { return scales_.empty() ? f.weight[i] : scales_[f.texel[i]] * f.weight[i]; }

  TexelGrid grid_;
  std::vector<SigmoidPolynomial> polys_;
  std::vector<float> scales_;  // empty for a reflectance
  std::vector<float> luminance_;
  float max_ = 0;
};

}  // namespace

std::shared_ptr<const Texture> make_illuminant_bitmap(const BitmapData& d, const BitmapOptions& o) {
  check_size(d);
  if (o.raw)
    throw std::invalid_argument("an emitted radiance is upsampled from its colour; raw = true gives it none, remove raw");
  const size_t n = size_t(d.width) * size_t(d.height);
  const RgbToSpectrumTable& table = RgbToSpectrumTable::srgb();
  std::vector<SigmoidPolynomial> polys(n);
  std::vector<float> scales(n), lum(n);
  for (size_t i = 0; i < n; ++i) {
    Vec3 rgb;
    for (int c = 0; c < 3; ++c) {
      const float v = d.texels[i * d.channels + (d.channels == 1 ? 0 : c)];
      if (!std::isfinite(v) || v < 0) bad_texel(d, i, "is negative or not finite, which an emitted radiance must not be");
      rgb[c] = linear(d, v, o);
    }
    // As Mitsuba 3 reads a bitmap radiance: the texel's reflectance sigmoid, not times D65 (a
    // white texel emits the same at every wavelength); above 1, the sigmoid of rgb / (2 max)
    // times 2 max, RgbIlluminantSpectrum's scaling without its illuminant.
    if (max_component(rgb) <= 1.0f) {
      polys[i] = table.fetch(rgb);
      scales[i] = 1.0f;
    } else {
      const RgbIlluminantSpectrum spectrum(rgb);
      polys[i] = spectrum.poly;
      scales[i] = spectrum.scale;
    }
    lum[i] = luminance(rgb);
  }
  return std::make_shared<SpectralBitmap>(std::move(polys), std::move(scales), std::move(lum), d.width, d.height, o);
}

std::shared_ptr<const Texture> make_reflectance_bitmap(const BitmapData& d, const BitmapOptions& o) {
  check_size(d);
  const size_t n = size_t(d.width) * size_t(d.height);
  if (d.channels == 3 && o.raw)
    throw std::invalid_argument(
        "an RGB bitmap with raw = true has no spectrum to give a reflectance (Mitsuba 3 refuses it too); "
        "remove raw");
  auto check = [&](size_t texel, float v) {
    if (!std::isfinite(v)) bad_texel(d, texel, "is not finite");
    if (v < 0 || v > 1) bad_texel(d, texel, "lies outside [0, 1], which a reflectance must not");
  };
  if (d.channels == 1) {
    std::vector<float> values(n);
    for (size_t i = 0; i < n; ++i) {
      check(i, d.texels[i]);
      values[i] = linear(d, d.texels[i], o);
    }
    return std::make_shared<ScalarBitmap>(std::move(values), d.width, d.height, o, "grey reflectance");
  }
  const RgbToSpectrumTable& table = RgbToSpectrumTable::srgb();
  std::vector<SigmoidPolynomial> polys(n);
  std::vector<float> lum(n);
  for (size_t i = 0; i < n; ++i) {
    Vec3 rgb;
    for (int c = 0; c < 3; ++c) {
      check(i, d.texels[3 * i + c]);
      rgb[c] = linear(d, d.texels[3 * i + c], o);
    }
    polys[i] = table.fetch(rgb);
    lum[i] = luminance(rgb);
  }
  return std::make_shared<SpectralBitmap>(std::move(polys), std::vector<float>(), std::move(lum), d.width, d.height, o);
}

std::shared_ptr<const Texture> make_float_bitmap(const BitmapData& d, const BitmapOptions& o) {
  check_size(d);
  const size_t n = size_t(d.width) * size_t(d.height);
  if (d.channels == 3 && !o.raw)
    throw std::invalid_argument(
        "an RGB bitmap gives a scalar parameter only with raw = true (its luminance is then used), "
        "as in Mitsuba 3; or use a single-channel image");
  std::vector<float> values(n);
  for (size_t i = 0; i < n; ++i) {
    float v = 0;
    for (int c = 0; c < d.channels; ++c)
      if (!std::isfinite(d.texels[i * d.channels + c])) bad_texel(d, i, "is not finite");
    if (d.channels == 1) {
      v = linear(d, d.texels[i], o);
    } else {
      v = luminance({d.texels[3 * i], d.texels[3 * i + 1], d.texels[3 * i + 2]});
    }
    values[i] = v;
  }
  return std::make_shared<ScalarBitmap>(std::move(values), d.width, d.height, o, d.channels == 1 ? "grey" : "luminance");
}

namespace {

std::shared_ptr<const Texture> build_bitmap(const SceneNode& node, TextureRole role) {
  BitmapOptions o;
  const std::string filter = node.get_string("filter_type", "bilinear");
  if (filter == "bilinear") o.filter = BitmapFilter::Bilinear;
  else if (filter == "nearest") o.filter = BitmapFilter::Nearest;
  else node.fail("filter_type", "'" + filter + "' is not one of bilinear, nearest");
  const std::string wrap = node.get_string("wrap_mode", "repeat");
  if (wrap == "repeat") o.wrap = BitmapWrap::Repeat;
  else if (wrap == "mirror") o.wrap = BitmapWrap::Mirror;
  else if (wrap == "clamp") o.wrap = BitmapWrap::Clamp;
  else node.fail("wrap_mode", "'" + wrap + "' is not one of repeat, mirror, clamp");
  o.raw = node.get_bool("raw", false);
  o.to_uv = UvTransform::from_transform(node.get_transform("to_uv"));
  // Mitsuba's storage precision and CUDA texture options change nothing on our CPU backend.
  const std::string format = node.get_string("format", "auto");
  if (format != "auto" && format != "variant" && format != "fp16")
    node.fail("format", "'" + format + "' is not one of auto, variant, fp16");
  node.get_bool("accel", true);
  const std::string path = node.get_path("filename");
  o.name = node.find("filename")->text;
  // The file's problems, and the texels it holds, are the filename's.
  return node.with_parameter("filename", [&]() -> std::shared_ptr<const Texture> {
    const BitmapData data = load_bitmap_file(path, node.limits);
    switch (role) {
      case TextureRole::Reflectance: return make_reflectance_bitmap(data, o);
      case TextureRole::Illuminant: return make_illuminant_bitmap(data, o);
      case TextureRole::Float: break;
    }
    return make_float_bitmap(data, o);
  });
}

}  // namespace

Plugin<TextureFactory> bitmap_texture_plugin() {
  return {"bitmap",
          build_bitmap,
          "An image (PNG, JPEG, OpenEXR, BMP or Radiance HDR) looked up by (u, v); sRGB-decoded and upsampled unless raw.",
          {{"filename", "string", "required", "PNG, JPEG, OpenEXR, BMP or Radiance HDR file, relative to the scene folder"},
           {"filter_type", "string", "bilinear", "bilinear or nearest"},
           {"wrap_mode", "string", "repeat", "repeat, mirror or clamp"},
           {"raw", "boolean", "false", "take the stored values as they are (no sRGB decoding, no spectral upsampling)"},
           {"to_uv", "transform", "none", "map of (u, v) before the lookup (z row/col dropped)"},
           {"format", "string", "auto", "Mitsuba's storage precision (auto, variant, fp16); no effect here"},
           {"accel", "boolean", "true", "Mitsuba's GPU texture option; no effect here"}}};
}

}  // namespace spectra
