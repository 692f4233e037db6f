// The images of every showcase scene in scenes/ are bit-identical to golden hashes: SHA-256 of
// the float32 pixel buffer (then of the spectral bins, if the film has any) of a render at an
// eighth of the scene's resolution, 2 spp, seed 7. Scene loading and building may be reorganised
// freely; what reaches the pixels may not change by accident.
//
// The goldens in tests/data/showcase_golden.txt were recorded from main before the plugin
// registry refactor (Release build, GCC, -march=native on x86-64; see tests/data/README.md). They
// must only change with a deliberate image change, recorded in the same commit: run this suite
// with SPECTRA_RECORD_GOLDEN=<path of the file> and say in the commit message why the images
// change. A different compiler or instruction set may round differently; re-record there only
// after checking the images by eye.
//
// rebuild_materials() must give the same image as build_scene(), so each scene is also rebuilt
// in place and rendered again.
#include <gtest/gtest.h>
#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "render_helpers.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

namespace fs = std::filesystem;
using namespace spectra;

namespace {

constexpr int kResolutionDivisor = 8;
constexpr uint32_t kSpp = 2;
constexpr uint64_t kSeed = 7;
const char* const kGoldenFile = SPECTRA_TEST_DATA_DIR "/showcase_golden.txt";

// SHA-256 (FIPS 180-4) of the bytes of both buffers, in lower-case hex.
std::string sha256_hex(const std::vector<float>& a, const std::vector<float>& b) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  EXPECT_TRUE(ctx && EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) == 1);
  EVP_DigestUpdate(ctx.get(), a.data(), a.size() * sizeof(float));
  EVP_DigestUpdate(ctx.get(), b.data(), b.size() * sizeof(float));
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx.get(), md, &len);
  static const char* digits = "0123456789abcdef";
  std::string hex;
  for (unsigned i = 0; i < len; ++i) hex += digits[md[i] >> 4], hex += digits[md[i] & 15];
  return hex;
}

// The film's width and height divided by kResolutionDivisor (Mitsuba's 768 × 576 when unset).
void shrink_film(SceneDescription& desc) {
  for (const auto& child : desc.root->children) {
    if (child->category != "sensor") continue;
    for (const auto& film : child->children) {
      if (film->category != "film") continue;
      for (const auto& [name, full] : {std::pair<const char*, double>{"width", 768}, {"height", 576}}) {
        auto p = std::find_if(film->properties.begin(), film->properties.end(),
                              [&](const Property& q) { return q.name == name; });
        if (p == film->properties.end()) {
          film->properties.push_back(Property{});
          p = film->properties.end() - 1;
          p->name = name;
          p->type = PropertyType::Integer;
          p->number = full;
        }
        p->number = std::max(1.0, double(int64_t(p->number) / kResolutionDivisor));
      }
    }
  }
}

struct Golden {
  std::string size, hash;
};

std::map<std::string, Golden> read_goldens() {
  std::map<std::string, Golden> goldens;
  std::ifstream in(kGoldenFile);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string scene;
    Golden g;
    if (fields >> scene >> g.size >> g.hash) goldens[scene] = g;
  }
  return goldens;
}

std::string render_hash(const RenderScene& scene, std::string& size) {
  RenderSettings settings;
  settings.spp = kSpp;
  settings.seed = kSeed;
  const RenderResult r = render(scene, settings);
  size = std::to_string(r.image.width) + "x" + std::to_string(r.image.height);
  return sha256_hex(r.image.pixels, r.spectral);
}

}  // namespace

TEST(ShowcaseGolden, EverySceneRendersBitIdenticalToItsGolden) {
  const std::map<std::string, Golden> goldens = read_goldens();
  const char* record = std::getenv("SPECTRA_RECORD_GOLDEN");
  std::ostringstream recorded;
  recorded << "# scene  width x height  SHA-256 of the float32 pixels (then spectral bins) at 1/"
           << kResolutionDivisor << " resolution, " << kSpp << " spp, seed " << kSeed
           << " (tests/core/showcase_golden_test.cpp)\n";
  const std::vector<std::string> scenes = test::showcase_scene_paths();
  ASSERT_FALSE(scenes.empty());
  for (const std::string& path : scenes) {
    const std::string name = fs::path(path).filename().string();
    SCOPED_TRACE(name);
    SceneDescription desc = load_scene_description(path);
    shrink_film(desc);
    const auto scene = build_scene(desc);
    std::string size;
    const std::string hash = render_hash(*scene, size);
    recorded << name << ' ' << size << ' ' << hash << '\n';
    std::printf("%-26s %-7s %s\n", name.c_str(), size.c_str(), hash.c_str());

    rebuild_materials(*scene, desc);
    std::string rebuilt_size;
    EXPECT_EQ(render_hash(*scene, rebuilt_size), hash) << "rebuild_materials changed the image";

    if (record) continue;
    const auto golden = goldens.find(name);
    if (golden == goldens.end()) {
      ADD_FAILURE() << name << " has no golden in " << kGoldenFile << " (record one, see the top of this file)";
      continue;
    }
    EXPECT_EQ(size, golden->second.size);
    EXPECT_EQ(hash, golden->second.hash) << "the image of " << name << " changed";
  }
  if (!record) {
    EXPECT_EQ(goldens.size(), scenes.size()) << kGoldenFile << " names a scene that scenes/ no longer has";
    return;
  }
  std::ofstream(record) << recorded.str();
  std::printf("recorded %zu goldens in %s\n", scenes.size(), record);
}
