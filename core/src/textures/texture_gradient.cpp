// Texture::eval_float_gradient's default (texture.h).
#include "spectra/textures/texture.h"

namespace spectra {

Vec2 Texture::eval_float_gradient(const SurfaceInteraction& si) const {
  const TexelResolution res = resolution();
  const float hu = 0.01f / float(res.width), hv = 0.01f / float(res.height);
  SurfaceInteraction at = si;
  const auto value = [&](float du, float dv) {
    at.uv = Vec2(si.uv.x + du, si.uv.y + dv);
    return eval_float(at);
  };
  return Vec2((value(hu, 0) - value(-hu, 0)) / (2 * hu), (value(0, hv) - value(0, -hv)) / (2 * hv));
}

}  // namespace spectra
