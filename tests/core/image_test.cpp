// Image files: EXR round trips and error reporting, the PNG preview decoded back with libpng,
// and the spectral EXR layout of Fichet et al. 2021.
#include "spectra/render/image.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <regex>
#include <string>

#include "spectra/render/film.h"

namespace spectra {
namespace {

std::string temp_path(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "spectra_image_test_" + info->name() + "_" + name;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no std::runtime_error thrown)";
}

RgbImage random_image(int width, int height, unsigned seed) {
  RgbImage image;
  image.width = width;
  image.height = height;
  std::mt19937 rng(seed);
  for (int i = 0; i < 3 * width * height; ++i) {
    // Arbitrary finite bit patterns: every float must survive exactly.
    float v;
    do {
      const uint32_t bits = rng();
      std::memcpy(&v, &bits, sizeof v);
    } while (!std::isfinite(v));
    image.pixels.push_back(v);
  }
  return image;
}

TEST(RgbImage, MeanIsThePerChannelAverage) {
  RgbImage image;
  image.width = 2;
  image.height = 1;
  image.pixels = {1, 2, 3, 3, 6, 9};
  const Vec3 m = image.mean();
  EXPECT_EQ(m.x, 2.0f);
  EXPECT_EQ(m.y, 4.0f);
  EXPECT_EQ(m.z, 6.0f);
  EXPECT_EQ(RgbImage().mean().x, 0.0f);
}

// (f) EXR round trip.
TEST(Exr, RoundTripPreservesFloatsAndStringAttributes) {
  const RgbImage image = random_image(7, 5, 1234);
  const std::string path = temp_path("round_trip.exr");
  const std::map<std::string, std::string> attributes = {
      {"spectra", R"({"scene":"cbox.xml","spp":16,"params":{"thickness_nm":420.5}})"},
      {"note", "UTF-8 ok: λ = 550 nm"}};
  write_exr(path, image, attributes);

  const RgbImage back = read_exr(path);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  EXPECT_EQ(0, std::memcmp(back.pixels.data(), image.pixels.data(),
                           image.pixels.size() * sizeof(float)));

  const auto read_attributes = read_exr_string_attributes(path);
  for (const auto& [name, value] : attributes) {
    ASSERT_EQ(read_attributes.count(name), 1u) << name;
    EXPECT_EQ(read_attributes.at(name), value);
  }
}

TEST(Exr, GenericChannelsRoundTrip) {
  ExrChannels channels;
  channels.width = 3;
  channels.height = 2;
  channels.names = {"albedo.R", "depth"};
  channels.planes = {{0, 0.25f, 0.5f, 0.75f, 1, -1}, {1e-30f, 1e30f, 3, 4, 5, 6}};
  const std::string path = temp_path("channels.exr");
  write_exr_channels(path, channels);
  const ExrChannels back = read_exr_channels(path);
  ASSERT_EQ(back.names.size(), 2u);
  for (size_t i = 0; i < channels.names.size(); ++i) {
    const std::vector<float>* plane = back.find(channels.names[i]);
    ASSERT_NE(plane, nullptr) << channels.names[i];
    EXPECT_EQ(*plane, channels.planes[i]);
  }
}

TEST(Exr, ReadsTheCheckedInReference) {
  const RgbImage ref = read_exr(SPECTRA_TEST_DATA_DIR "/cbox_ref_16384spp.exr");
  EXPECT_GT(ref.width, 0);
  EXPECT_GT(ref.height, 0);
  const Vec3 mean = ref.mean();
  EXPECT_TRUE(is_finite(mean));
  EXPECT_GT(mean.y, 0.0f);
}

TEST(Exr, MissingFileThrowsNamingThePath) {
  const std::string path = temp_path("does/not/exist.exr");
  const std::string message = error_of([&] { read_exr(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(error_of([&] { read_exr_string_attributes(path); }).find(path), std::string::npos);
  EXPECT_NE(error_of([&] { read_exr_channels(path); }).find(path), std::string::npos);
}

TEST(Exr, CorruptAndTruncatedFilesThrowNamingThePath) {
  const std::string garbage = temp_path("garbage.exr");
  write_bytes(garbage, "this is not an OpenEXR file, just some text of moderate length\n");
  std::string message = error_of([&] { read_exr(garbage); });
  EXPECT_NE(message.find(garbage), std::string::npos) << message;

  // A valid magic number and version followed by nothing.
  const std::string header_only = temp_path("header_only.exr");
  write_bytes(header_only, std::string("\x76\x2f\x31\x01\x02\x00\x00\x00", 8));
  message = error_of([&] { read_exr(header_only); });
  EXPECT_NE(message.find(header_only), std::string::npos) << message;

  // A real file cut in half: the header survives, the pixel data does not.
  const std::string whole = temp_path("whole.exr");
  write_exr(whole, random_image(64, 64, 7));
  const std::string bytes = read_bytes(whole);
  const std::string truncated = temp_path("truncated.exr");
  write_bytes(truncated, bytes.substr(0, bytes.size() / 2));
  message = error_of([&] { read_exr(truncated); });
  EXPECT_NE(message.find(truncated), std::string::npos) << message;
}

TEST(Exr, AnAttributeLargerThanTheFileIsRefusedBeforeOpenExrAllocatesIt) {
  // The shape of fuzz/crashes-found/exr-string-attribute-oom.exr: a header whose `comments`
  // string declares 1.9 GB in a file of a few dozen bytes. OpenEXR 3.1 sized the string from
  // the declaration (a 1.9 GB allocation, over a sanitizer's or a job's memory budget).
  std::string bytes("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);
  bytes += std::string("comments\0string\0", 16);
  const uint32_t declared = 1900000000u;
  for (int i = 0; i < 4; ++i) bytes += char((declared >> (8 * i)) & 0xff);
  bytes += "a few bytes of the value";
  const std::string path = temp_path("huge_attribute.exr");
  write_bytes(path, bytes);
  for (const std::string& message : {error_of([&] { read_exr(path); }), error_of([&] { read_exr_channels(path); }),
                                     error_of([&] { read_exr_string_attributes(path); })}) {
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("'comments' declares 1900000000 bytes, but the file has only 24 after it"),
              std::string::npos)
        << message;
  }
  // What the exr fuzzer found next (tests/data/exr/chlist_then_huge_string.exr, 154 bytes): a
  // channel list whose declared size (55) is not what OpenEXR reads (it runs to the list's
  // empty name), then a `type` string declaring 1,064,501,261 bytes. A walk by declared sizes
  // went astray after the list and let OpenEXR allocate the string (2.1 GB RSS).
  const std::string found = SPECTRA_TEST_DATA_DIR "/exr/chlist_then_huge_string.exr";
  const std::string m = error_of([&] { read_exr(found); });
  EXPECT_NE(m.find("'type' declares 1064501261 bytes, but the file has only 59 after it"), std::string::npos) << m;

  // A real file, single part, passes the check: its header's sizes all fit.
  const std::string whole = temp_path("whole_for_header.exr");
  write_exr(whole, random_image(8, 8, 3));
  EXPECT_EQ(read_exr(whole).width, 8);
}

TEST(Exr, MissingChannelThrowsNamingTheChannel) {
  ExrChannels channels;
  channels.width = channels.height = 2;
  channels.names = {"R", "G"};
  channels.planes = {{1, 2, 3, 4}, {5, 6, 7, 8}};
  const std::string path = temp_path("no_blue.exr");
  write_exr_channels(path, channels);
  const std::string message = error_of([&] { read_exr(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("'B'"), std::string::npos) << message;
}

TEST(Exr, WriteErrorsAreReported) {
  const RgbImage image = random_image(2, 2, 3);
  const std::string bad_dir = temp_path("no/such/dir/out.exr");
  EXPECT_NE(error_of([&] { write_exr(bad_dir, image); }).find(bad_dir), std::string::npos);

  RgbImage wrong = image;
  wrong.pixels.pop_back();
  EXPECT_THROW(write_exr(temp_path("wrong.exr"), wrong), std::invalid_argument);
  EXPECT_THROW(write_exr(temp_path("reserved.exr"), image, {{"channels", "x"}}),
               std::invalid_argument);
  EXPECT_THROW(write_exr(temp_path("empty_name.exr"), image, {{"", "x"}}),
               std::invalid_argument);
}

// (g) PNG preview, decoded with libpng's simplified API.
std::vector<uint8_t> decode_png(const std::string& path, int& width, int& height) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    ADD_FAILURE() << "libpng cannot read " << path << ": " << png.message;
    return {};
  }
  png.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr)) {
    ADD_FAILURE() << "libpng cannot decode " << path << ": " << png.message;
    png_image_free(&png);
    return {};
  }
  width = int(png.width);
  height = int(png.height);
  png_image_free(&png);
  return pixels;
}

TEST(PngPreview, DecodesToTheSrgbEncodedValues) {
  RgbImage image;
  image.width = 4;
  image.height = 2;
  // Linear value → 8-bit sRGB (IEC 61966-2-1): 0 → 0, 1 → 255, 0.5 → 1.055·0.5^(1/2.4) − 0.055
  // = 0.7354 → 188, 0.002 (linear segment) → 12.92·0.002·255 = 6.6 → 7, 0.2 → 0.4845 → 124.
  image.pixels = {0.0f, 1.0f, 0.5f,                 // (0, 0)
                  0.002f, 0.2f, 4.0f,               // (1, 0): 4 clamps to 255
                  std::nanf(""), -1.0f, INFINITY,   // (2, 0): NaN → 0, negative → 0, inf → 255
                  0.5f, 0.5f, 0.5f,                 // (3, 0)
                  0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1};
  const std::string path = temp_path("preview.png");
  write_png_preview(path, image);
  int width = 0, height = 0;
  const std::vector<uint8_t> px = decode_png(path, width, height);
  ASSERT_EQ(width, 4);
  ASSERT_EQ(height, 2);
  const std::vector<uint8_t> expected = {0,   255, 188, 7,   124, 255, 0, 0, 255, 188, 188, 188,
                                         0,   0,   0,   0,   0,   0,   0, 0, 0,   255, 255, 255};
  EXPECT_EQ(px, expected);
}

TEST(PngPreview, ExposureIsInStops) {
  RgbImage image;
  image.width = 1;
  image.height = 1;
  image.pixels = {0.25f, 0.125f, 1.0f};
  const std::string path = temp_path("exposure.png");
  write_png_preview(path, image, 1.0f);  // ×2: 0.5 → 188, 0.25 → 137, 2 → 255
  int width = 0, height = 0;
  const std::vector<uint8_t> px = decode_png(path, width, height);
  EXPECT_EQ(px, (std::vector<uint8_t>{188, 137, 255}));
  write_png_preview(path, image, -2.0f);  // ×1/4: 1 → 0.25 → 137
  EXPECT_EQ(decode_png(path, width, height)[2], 137);
}

TEST(PngPreview, ErrorsNameThePath) {
  RgbImage image;
  image.width = image.height = 1;
  image.pixels = {1, 1, 1};
  const std::string path = temp_path("missing/dir/preview.png");
  const std::string message = error_of([&] { write_png_preview(path, image); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_THROW(write_png_preview(temp_path("nan.png"), image, std::nanf("")),
               std::invalid_argument);
  image.width = 2;
  EXPECT_THROW(write_png_preview(temp_path("size.png"), image), std::invalid_argument);
}

// (h) Spectral EXR.
TEST(SpectralExr, ChannelNamesFollowTheLayout) {
  EXPECT_EQ(spectral_channel_name(365.0), "S0.365,000000nm");
  EXPECT_EQ(spectral_channel_name(512.5), "S0.512,500000nm");

  const int width = 3, height = 2, bins = 47;
  RgbImage rgb;
  rgb.width = width;
  rgb.height = height;
  rgb.pixels.assign(3 * width * height, 0.5f);
  std::vector<float> spectral(size_t(width) * height * bins);
  for (size_t i = 0; i < spectral.size(); ++i) spectral[i] = float(i % bins) + 0.25f;
  const std::string path = temp_path("spectral.exr");
  write_spectral_exr(path, rgb, spectral, bins, {{"spectra", "{}"}});

  const ExrChannels back = read_exr_channels(path);
  ASSERT_EQ(back.names.size(), size_t(3 + bins));
  // The channel-name regular expression of Fichet et al. 2021.
  const std::regex layout(
      R"(^S([0-3])\.(\d*,?\d*([Ee][+-]?\d+)?)(Y|Z|E|P|T|G|M|k|h|da|d|c|m|u|n|p)?(m|Hz)$)");
  int spectral_channels = 0;
  for (size_t c = 0; c < back.names.size(); ++c) {
    const std::string& name = back.names[c];
    if (name == "R" || name == "G" || name == "B") {
      for (float v : back.planes[c]) EXPECT_EQ(v, 0.5f);
      continue;
    }
    std::smatch m;
    ASSERT_TRUE(std::regex_match(name, m, layout)) << name;
    EXPECT_EQ(m[1].str(), "0");
    EXPECT_EQ(m[4].str(), "n");
    std::string number = m[2].str();
    number[number.find(',')] = '.';
    const double lambda_nm = std::stod(number);
    // 10 nm bins over [360, 830] nm, named by their centres 365, 375, ..., 825 nm.
    const double bin = (lambda_nm - 365.0) / 10.0;
    ASSERT_NEAR(bin, std::round(bin), 1e-9) << name;
    const int b = int(std::lround(bin));
    ASSERT_GE(b, 0);
    ASSERT_LT(b, bins);
    for (float v : back.planes[c]) EXPECT_EQ(v, float(b) + 0.25f) << name;
    ++spectral_channels;
  }
  EXPECT_EQ(spectral_channels, bins);
  EXPECT_NE(back.find("S0.365,000000nm"), nullptr);
  EXPECT_NE(back.find("S0.825,000000nm"), nullptr);

  const auto attributes = read_exr_string_attributes(path);
  EXPECT_EQ(attributes.at("spectralLayoutVersion"), "1.0");
  EXPECT_EQ(attributes.at("emissiveUnits"), "W.m^-2.sr^-1");
  EXPECT_EQ(attributes.at("spectra"), "{}");
  // The RGB part is an ordinary image.
  EXPECT_EQ(read_exr(path).at(2, 1).y, 0.5f);
}

TEST(SpectralExr, FlatSpectrumFromTheFilmReadsBackFlat) {
  const int bins = 16;
  FilmSettings settings;
  settings.width = 2;
  settings.height = 2;
  settings.spectral_bins = bins;
  Film film(settings);
  FilmTile tile = film.make_tile(0, 0, 2, 2);
  // Uniform stratified wavelengths: every bin gets the same number of hits, so the estimate is
  // flat to float precision (the estimator itself is tested in film_test.cpp).
  const int n = 1 << 14;
  for (int pixel = 0; pixel < 4; ++pixel)
    for (int k = 0; k < n; ++k) {
      const SampledWavelengths wl =
          SampledWavelengths::sample((k + 0.5f) / n, WavelengthSampling::Uniform);
      tile.add_sample({0.5f + pixel % 2, 0.5f + pixel / 2}, SampledSpectrum(0.8f), wl);
    }
  film.merge(std::move(tile));
  const std::string path = temp_path("flat.exr");
  write_spectral_exr(path, film.develop(), film.develop_spectral(), bins);
  const ExrChannels back = read_exr_channels(path);
  int spectral_channels = 0;
  for (size_t c = 0; c < back.names.size(); ++c) {
    if (back.names[c].rfind("S0.", 0) != 0) continue;
    ++spectral_channels;
    for (float v : back.planes[c]) EXPECT_NEAR(v, 0.8f, 1e-4f) << back.names[c];
  }
  EXPECT_EQ(spectral_channels, bins);
}

TEST(SpectralExr, InconsistentInputThrows) {
  RgbImage rgb;
  rgb.width = rgb.height = 1;
  rgb.pixels = {0, 0, 0};
  const std::string path = temp_path("bad_spectral.exr");
  EXPECT_THROW(write_spectral_exr(path, rgb, std::vector<float>(3), 4), std::invalid_argument);
  EXPECT_THROW(write_spectral_exr(path, rgb, {}, 0), std::invalid_argument);
  EXPECT_THROW(
      write_spectral_exr(path, rgb, std::vector<float>(4), 4, {{"emissiveUnits", "W"}}),
      std::invalid_argument);
}

}  // namespace
}  // namespace spectra
