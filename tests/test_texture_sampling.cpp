// Texture sampling and image loading: the eight-lane sampler (shading/texture_sampling.h) against
// the double reference (tests/support/reference_texturing.h) for every wrap, filter and mip
// rule; mip levels (sizes, renormalised normals, alpha coverage); images that are missing,
// corrupt or too large; and a checkerboard plane at grazing angles, where mipmaps must remove the
// moire that nearest sampling shows without blurring where the texture is magnified.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "renderer/rgba8_image.h"
#include "scene/gltf_import.h"
#include "scene/scene_load_error.h"
#include "scene/texture_mipmaps.h"
#include "shading/texture_sampling.h"
#include "tests/support/reference_texturing.h"
#include "tests/support/temp_dir.h"

namespace specula {
namespace {

// A w x h RGBA texture of random unorm16 texels.
Texture random_texture(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  Texture t;
  t.width = w, t.height = h, t.channels = 4;
  t.texels.resize(size_t(w) * h * 4);
  for (uint16_t& v : t.texels) v = uint16_t(rng() & 0xffff);
  build_mipmaps(t);
  return t;
}

// Largest |lane - reference| over random uv and derivatives; lanes whose level of detail is
// within `lod_margin` of a level or magnification boundary (where the 1e-4 log2 of the lanes and
// the exact one may round differently) are left out for the nearest-level rules.
double worst_difference(const Texture& t, unsigned seed, double lod_margin) {
  const TextureView view = texture_view(t);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uv(-3.0f, 3.0f), scale(-12.0f, 2.0f);
  double worst = 0.0;
  for (int round = 0; round < 400; ++round) {
    alignas(32) float u[8], v[8], dudx[8], dvdx[8], dudy[8], dvdy[8];
    for (int k = 0; k < 8; ++k) {
      u[k] = uv(rng), v[k] = uv(rng);
      const float s = std::exp2(scale(rng));
      dudx[k] = s * uv(rng) / 3.0f, dvdx[k] = s * uv(rng) / 3.0f;
      dudy[k] = s * uv(rng) / 3.0f, dvdy[k] = s * uv(rng) / 3.0f;
    }
    const F8 lod = texture_lod(view, F8::load(dudx), F8::load(dvdx), F8::load(dudy), F8::load(dvdy));
    F8 out[4];
    sample_texture(view, F8::load(u), F8::load(v), lod, M8(true), out);
    for (int k = 0; k < 8; ++k) {
      const glm::dvec2 dx(dudx[k], dvdx[k]), dy(dudy[k], dvdy[k]);
      const double rho = std::max(glm::length(dx * glm::dvec2(t.width, t.height)),
                                  glm::length(dy * glm::dvec2(t.width, t.height)));
      const double lambda = std::log2(rho);
      const double to_boundary = std::min({std::abs(lambda), std::abs(lambda - std::round(lambda)),
                                           std::abs(lambda - std::floor(lambda) - 0.5)});
      if (to_boundary < lod_margin) continue;
      const glm::dvec4 want = test::reference_sample(t, glm::dvec2(u[k], v[k]), dx, dy);
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(out[c][k]) - want[c]));
    }
  }
  return worst;
}

TEST(TextureSampling, EveryWrapAndFilterMatchesTheReference) {
  using W = Sampler::Wrap;
  using F = Sampler::Filter;
  unsigned seed = 1;
  for (const auto& [w, h] : {std::pair{8, 8}, {5, 3}, {1, 7}, {16, 4}}) {
    for (W wrap : {W::repeat, W::clamp_to_edge, W::mirrored_repeat}) {
      for (F mag : {F::nearest, F::linear}) {
        for (int min_rule = 0; min_rule < 6; ++min_rule) {
          Texture t = random_texture(w, h, seed++);
          t.sampler.wrap_s = wrap;
          t.sampler.wrap_t = wrap == W::repeat ? W::mirrored_repeat : wrap;
          t.sampler.mag_filter = mag;
          t.sampler.min_filter = min_rule % 2 ? F::linear : F::nearest;
          t.sampler.mipmaps = min_rule >= 2;
          t.sampler.mip_filter = min_rule >= 4 ? F::linear : F::nearest;
          // Trilinear blends are continuous in lambda: the 1e-4 log2 moves them by about that
          // much; the nearest rules switch level or filter at a boundary.
          const bool continuous = t.sampler.mipmaps && t.sampler.mip_filter == F::linear &&
                                  t.sampler.min_filter == mag;
          const double margin = continuous ? 0.0 : 1e-3;
          // 5e-5 (about 3 unorm16 steps): float texel coordinates and weights for uv up to +-3.
          EXPECT_LT(worst_difference(t, seed, margin), continuous ? 2e-4 : 5e-5)
              << w << "x" << h << " wrap " << int(wrap) << " mag " << int(mag) << " min " << min_rule;
        }
      }
    }
  }
}

TEST(TextureMipmaps, SizesHalveRoundingDownAndLevelsAreAreaAverages) {
  Texture t;
  t.width = 5, t.height = 3, t.channels = 4;
  for (int i = 0; i < 15; ++i)
    for (int c = 0; c < 4; ++c) t.texels.push_back(uint16_t(i * 4000 + c));
  build_mipmaps(t);
  ASSERT_EQ(t.mip_levels.size(), 2u);
  EXPECT_EQ(t.mip_levels[0].width, 2);
  EXPECT_EQ(t.mip_levels[0].height, 1);
  EXPECT_EQ(t.mip_levels[1].width, 1);
  EXPECT_EQ(t.mip_levels[1].height, 1);
  // Level 1 texel 0 covers source columns [0, 2.5) of all 3 rows: the mean of value(i) over
  // columns 0, 1 (weight 1) and 2 (weight 1/2), rows 0..2.
  double sum = 0.0;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) sum += (x == 2 ? 0.5 : 1.0) * (y * 5 + x) * 4000.0;
  EXPECT_NEAR(t.mip_levels[0].texels[0], sum / 7.5, 1.0);
  // The last level is the mean of everything.
  EXPECT_NEAR(t.mip_levels[1].texels[0], 7 * 4000.0, 1.0);
}

// Level l+1 by brute force from the stored level l (w x h): on a grid of (w * w') x (h * h')
// cells, cell (X, Y) lies in source texel (X / w', Y / h') and destination texel (X / w, Y / h),
// so a destination texel is the mean of its w * h cells' source values, rounded half up.
std::vector<uint16_t> brute_force_level(int w, int h, const std::vector<uint16_t>& src) {
  const int w2 = std::max(1, w / 2), h2 = std::max(1, h / 2);
  std::vector<uint64_t> sums(size_t(w2) * h2 * 4, 0);
  for (int Y = 0; Y < h * h2; ++Y)
    for (int X = 0; X < w * w2; ++X)
      for (int c = 0; c < 4; ++c)
        sums[(size_t(Y / h) * w2 + X / w) * 4 + c] += src[(size_t(Y / h2) * w + X / w2) * 4 + c];
  const uint64_t cells = uint64_t(w) * h;
  std::vector<uint16_t> out(sums.size());
  for (size_t i = 0; i < sums.size(); ++i) out[i] = uint16_t((2 * sums[i] + cells) / (2 * cells));
  return out;
}

TEST(TextureMipmaps, LevelsAreExactAreaAveragesOfTheStoredLevelAboveRoundedHalfUp) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{8, 8}, {5, 3}, {7, 13}, {1, 9}, {12, 1}, {11, 6}}) {
    const Texture t = random_texture(w, h, unsigned(w * 100 + h));
    int above_w = t.width, above_h = t.height;
    const std::vector<uint16_t>* above = &t.texels;
    for (const TextureLevel& l : t.mip_levels) {
      ASSERT_EQ(l.texels, brute_force_level(above_w, above_h, *above)) << w << "x" << h << " level " << l.width << "x" << l.height;
      above_w = l.width, above_h = l.height, above = &l.texels;
    }
  }
  // Ties round up, and each level is made from the rounded level above: 2x2 blocks of sums
  // 2, 2, 2, 0 give level 1 = (1, 1, 1, 0) (0.5 rounds to 1) and level 2 = round(3/4) = 1, where
  // the mean of level 0 would be 6/16.
  Texture t;
  t.width = 4, t.height = 4, t.channels = 4;
  const int block_sums[4] = {2, 2, 2, 0};
  t.texels.assign(16 * 4, 0);
  for (int b = 0; b < 4; ++b)
    for (int k = 0; k < block_sums[b]; ++k) {
      const int x = (b % 2) * 2 + k, y = (b / 2) * 2;
      t.texels[size_t(y * 4 + x) * 4] = 1;
    }
  build_mipmaps(t);
  ASSERT_EQ(t.mip_levels.size(), 2u);
  EXPECT_EQ(t.mip_levels[0].texels[0], 1);
  EXPECT_EQ(t.mip_levels[0].texels[12], 0);
  EXPECT_EQ(t.mip_levels[1].texels[0], 1);
}

TEST(TextureMipmaps, NormalMapLevelsAreUnitAndKeepTheLostLengthInAlpha) {
  Texture t;
  t.width = 2, t.height = 1, t.channels = 4;
  // Two normals 90 degrees apart: (1, 0, 0) and (0, 0, 1), stored as (n + 1) / 2.
  t.texels = {65535, 32768, 32768, 65535, 32768, 32768, 65535, 65535};
  build_texture_mipmaps(t, MipContent::normal_map);
  ASSERT_EQ(t.mip_levels.size(), 1u);
  const std::vector<uint16_t>& n = t.mip_levels[0].texels;
  double len2 = 0.0;
  for (int c = 0; c < 3; ++c) len2 += std::pow(2.0 * n[size_t(c)] / 65535.0 - 1.0, 2.0);
  EXPECT_NEAR(std::sqrt(len2), 1.0, 1e-3);
  EXPECT_NEAR(n[3] / 65535.0, std::sqrt(0.5), 1e-3);  // |(1/2, 0, 1/2)|
  EXPECT_EQ(t.texels[3], 65535);
}

TEST(TextureMipmaps, AlphaCoverageIsKeptForMask) {
  Texture t;
  t.width = 64, t.height = 64, t.channels = 4;
  std::mt19937 rng(7);
  for (int i = 0; i < 64 * 64; ++i) {
    const uint16_t a = (rng() % 10) < 3 ? 65535 : 0;  // 30% opaque texels, scattered
    t.texels.insert(t.texels.end(), {65535, 65535, 65535, a});
  }
  build_texture_mipmaps(t, MipContent::alpha_coverage, 0.5f);
  for (size_t l = 0; l + 2 < t.mip_levels.size(); ++l) {  // levels of at least 4x4
    const std::vector<uint16_t>& v = t.mip_levels[l].texels;
    size_t above = 0;
    for (size_t i = 3; i < v.size(); i += 4) above += v[i] >= 32768;
    const double coverage = double(above) / double(v.size() / 4);
    EXPECT_NEAR(coverage, 0.3, 0.08) << "level " << l + 1;
  }
}

// ---- images in glTF files -----------------------------------------------------------------------

// A 2x1 8-bit RGBA PNG: red (alpha 255), green (alpha 128).
const unsigned char kPng2x1[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0xf4, 0x22, 0x7f,
    0x8a, 0x00, 0x00, 0x00, 0x0f, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0,
    0x1f, 0x08, 0x1b, 0x00, 0x10, 0x79, 0x03, 0x7e, 0x7d, 0x63, 0xce, 0xd7, 0x00, 0x00, 0x00, 0x00,
    0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
// The header of a 20000 x 1 PNG (valid CRC), then the start of its data.
const unsigned char kPngTooWide[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x4e, 0x20, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x3b, 0xb4, 0x9e,
    0x8e, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60};

// One triangle (positions, TEXCOORD_0, normals in a data-URI buffer) whose material's base colour
// is texture 0 from image `image_uri`.
std::string textured_triangle_gltf(const std::string& image_uri) {
  return R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 96, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                  {"buffer": 0, "byteOffset": 60, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"}],
  "images": [{"name": "albedo", "uri": ")" + image_uri + R"("}],
  "samplers": [{"magFilter": 9728, "minFilter": 9728}],
  "textures": [{"source": 0, "sampler": 0}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "NORMAL": 2}, "material": 0}]}],
  "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
}

void write_file(const std::filesystem::path& p, const void* data, size_t size) {
  std::ofstream(p, std::ios::binary).write(static_cast<const char*>(data), std::streamsize(size));
}

std::string load_error(const std::filesystem::path& file) {
  std::vector<std::string> warnings;
  try {
    import_gltf(file, GltfImportOptions{}, warnings);
  } catch (const SceneLoadError& e) {
    return e.what();
  }
  return "";
}

TEST(TextureImages, AnExternalPngIsDecodedToLinearUnorm16WithSrgbForBaseColour) {
  test::TempDir dir;
  write_file(dir.path / "albedo.png", kPng2x1, sizeof kPng2x1);
  const std::string json = textured_triangle_gltf("albedo.png");
  write_file(dir.path / "tri.gltf", json.data(), json.size());
  std::vector<std::string> warnings;
  const Scene scene = import_gltf(dir.path / "tri.gltf", GltfImportOptions{}, warnings);
  ASSERT_EQ(scene.textures.size(), 1u);
  const Texture& t = scene.textures[0];
  ASSERT_EQ(t.width, 2);
  ASSERT_EQ(t.height, 1);
  const std::vector<uint16_t> want = {65535, 0, 0, 65535, 0, 65535, 0, uint16_t(std::lround(128 / 255.0 * 65535))};
  EXPECT_EQ(t.texels, want);  // sRGB 0 and 255 are linear 0 and 1; alpha stays linear
  EXPECT_EQ(t.sampler.mag_filter, Sampler::Filter::nearest);
  EXPECT_FALSE(t.sampler.mipmaps);
  EXPECT_TRUE(scene.materials[0].base_color_texture.used());
}

TEST(TextureImages, MissingCorruptAndOversizedImagesAreErrorsNamingTheImage) {
  test::TempDir dir;
  write_file(dir.path / "corrupt.png", kPng2x1, 40);  // cut inside the data
  write_file(dir.path / "wide.png", kPngTooWide, sizeof kPngTooWide);
  write_file(dir.path / "text.png", "not an image", 12);
  const std::pair<const char*, const char*> cases[] = {
      {"missing.png", "missing.png"}, {"corrupt.png", "cannot decode the PNG"},
      {"wide.png", "wide.png"}, {"text.png", "neither PNG nor JPEG"}};
  for (const auto& [uri, expect] : cases) {
    const std::string json = textured_triangle_gltf(uri);
    const std::filesystem::path file = dir.path / (std::string(uri) + ".gltf");
    write_file(file, json.data(), json.size());
    const std::string error = load_error(file);
    EXPECT_NE(error.find(file.filename().string()), std::string::npos) << error;
    EXPECT_NE(error.find("image 0 \"albedo\""), std::string::npos) << error;
    EXPECT_NE(error.find(expect), std::string::npos) << error;
  }
}

// ---- the grazing checkerboard -------------------------------------------------------------------

// A plane y = 0 from z = -200 to 2 (x in +-100) with a 2-texel checkerboard repeated 400 times
// (a square per 0.25 m), seen from 1 m above at a grazing angle.
Scene checkerboard_scene(bool mipmaps) {
  Scene s;
  Texture t;
  t.width = t.height = 2;
  t.channels = 1;
  t.texels = {65535, 0, 0, 65535};
  t.sampler.mag_filter = Sampler::Filter::nearest;
  t.sampler.min_filter = mipmaps ? Sampler::Filter::linear : Sampler::Filter::nearest;
  t.sampler.mipmaps = mipmaps;
  if (mipmaps) build_mipmaps(t);
  s.textures.push_back(t);
  Material m;
  m.base_color_texture.texture = 0;
  m.base_color = glm::vec4(1.0f);
  m.metallic = 0.0f, m.roughness = 1.0f;
  s.materials.push_back(m);
  Mesh mesh;
  mesh.positions = {{-100, 0, 2}, {100, 0, 2}, {100, 0, -200}, {-100, 0, -200}};
  mesh.normals.assign(4, glm::vec3(0, 1, 0));
  mesh.uvs = {{0, 0}, {400, 0}, {400, 404}, {0, 404}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  s.meshes.push_back(mesh);
  s.instances.push_back({});
  Light sun;
  sun.type = LightType::directional;
  sun.direction = glm::vec3(0, -1, 0);
  sun.intensity = 1.0f;
  s.lights.push_back(sun);
  s.ambient = glm::vec3(0.0f);
  Camera c;
  c.world = glm::mat4(1.0f);
  c.world[3] = glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);  // at (0, 1, 0), looking down -Z
  c.yfov = 0.6f;
  s.cameras.push_back(c);
  return s;
}

std::vector<double> luminance(const Scene& scene, int ssaa) {
  FrameOptions o;
  o.width = 256, o.height = 192, o.ssaa = ssaa;
  const Rgba8Image image = render_rgba8(scene, o);
  std::vector<double> y(size_t(o.width) * o.height);
  for (size_t i = 0; i < y.size(); ++i) y[i] = image.pixels[i * 4 + 1] / 255.0;
  return y;
}

// Mean squared difference of horizontally and vertically adjacent pixels over rows [y0, y1).
double high_frequency_energy(const std::vector<double>& y, int y0, int y1) {
  const int w = 256;
  double sum = 0.0;
  int count = 0;
  for (int r = y0; r < y1 - 1; ++r)
    for (int x = 0; x + 1 < w; ++x) {
      const double a = y[size_t(r) * w + x];
      sum += std::pow(a - y[size_t(r) * w + x + 1], 2) + std::pow(a - y[size_t(r + 1) * w + x], 2);
      ++count;
    }
  return sum / count;
}

TEST(TextureSampling, GrazingCheckerboardHasNoMoireWithMipmapsAndStaysSharpWhereMagnified) {
  const std::vector<double> nearest = luminance(checkerboard_scene(false), 1);
  const std::vector<double> mipmapped = luminance(checkerboard_scene(true), 1);
  const std::vector<double> supersampled = luminance(checkerboard_scene(true), 4);
  // The horizon is the middle row (96); rows 97..110 are far away (many texels per pixel), rows
  // 170..192 close (a square spans several pixels).
  const double far_nearest = high_frequency_energy(nearest, 97, 110);
  const double far_mip = high_frequency_energy(mipmapped, 97, 110);
  EXPECT_GT(far_nearest, 0.05);  // moire: adjacent pixels jump between black and white
  EXPECT_LT(far_mip, 0.1 * far_nearest);
  const double near_mip = high_frequency_energy(mipmapped, 170, 192);
  const double near_ssaa = high_frequency_energy(supersampled, 170, 192);
  EXPECT_GT(near_mip, 0.7 * near_ssaa);  // the edges are as sharp as with 16 samples a pixel
  double diff = 0.0;
  for (size_t i = 170 * 256; i < mipmapped.size(); ++i) diff += std::abs(mipmapped[i] - supersampled[i]);
  // What remains is the single-sample render's aliased square edges; a blurred one is ~0.3.
  EXPECT_LT(diff / double(mipmapped.size() - 170 * 256), 0.1);
}

}  // namespace
}  // namespace specula
