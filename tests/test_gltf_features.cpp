// glTF import features on small files made in code (tests/test_gltf_builder.h), each checked
// against values worked out by hand from the glTF 2.0 spec and docs/design.md's material rule;
// the framing camera; the scene summary.
#include "scene/framing_camera.h"
#include "scene/gltf_import.h"
#include "scene/scene_summary.h"
#include "tests/test_gltf_builder.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace specula {
namespace {

using test::GltfBuilder;
using test::TempDir;

Scene load(const std::filesystem::path& file, std::vector<std::string>* warnings_out = nullptr) {
  std::vector<std::string> warnings;
  Scene s = import_gltf(file, {}, warnings);
  if (warnings_out) *warnings_out = warnings;
  return s;
}

bool near(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
  return glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(eps)));
}

std::string attr(const std::string& name, int accessor) {
  return "\"" + name + "\": " + std::to_string(accessor);
}

// World positions of each drawn corner.
std::vector<glm::vec3> corners(const Scene& s) {
  std::vector<glm::vec3> out;
  for (const Instance& inst : s.instances)
    for (uint32_t i : s.meshes[inst.mesh].indices)
      out.push_back(glm::vec3(inst.world * glm::vec4(s.meshes[inst.mesh].positions[i], 1.0f)));
  return out;
}

int count_containing(const std::vector<std::string>& lines, const std::string& word) {
  return int(std::count_if(lines.begin(), lines.end(),
                           [&](const std::string& l) { return l.find(word) != std::string::npos; }));
}

TEST(GltfFeatures, DataUriBufferLoadsLikeAnExternalBin) {
  TempDir dir;
  const GltfBuilder g = test::one_triangle();
  const Scene a = load(g.write_gltf(dir.path, "external"));
  const Scene b = load(g.write_data_uri(dir.path, "embedded"));
  EXPECT_EQ(corners(a), corners(b));
  EXPECT_EQ(corners(a).size(), 3u);
}

TEST(GltfFeatures, EveryIndexTypeGivesTheSameTriangles) {
  TempDir dir;
  std::vector<std::vector<glm::vec3>> results;
  for (int type : {test::kU8, test::kU16, test::kU32}) {
    GltfBuilder g;
    const int pos = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    int view = 0;
    if (type == test::kU8) view = g.view(std::vector<uint8_t>{0, 1, 2, 2, 1, 3});
    if (type == test::kU16) view = g.view(std::vector<uint16_t>{0, 1, 2, 2, 1, 3});
    if (type == test::kU32) view = g.view(std::vector<uint32_t>{0, 1, 2, 2, 1, 3});
    const int idx = g.accessor(view, type, 6, "SCALAR");
    g.mesh("\"attributes\": {" + attr("POSITION", pos) + "}, \"indices\": " + std::to_string(idx));
    g.node(R"("mesh": 0)");
    results.push_back(corners(load(g.write_gltf(dir.path, "idx" + std::to_string(type)))));
  }
  const std::vector<glm::vec3> expected = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}};
  for (const auto& r : results) EXPECT_EQ(r, expected);
}

// Five vertices v0..v4 at x = 0..4 (with normals, so the importer keeps the indices).
std::vector<uint32_t> converted_indices(int mode) {
  TempDir dir;
  GltfBuilder g;
  std::vector<glm::vec3> p;
  for (int i = 0; i < 5; ++i) p.push_back({float(i), float(i % 2), 0.0f});
  const int pos = g.positions(p);
  const int nrm = g.positions(std::vector<glm::vec3>(5, glm::vec3(0, 0, 1)));
  g.mesh("\"attributes\": {" + attr("POSITION", pos) + ", " + attr("NORMAL", nrm) +
         "}, \"mode\": " + std::to_string(mode));
  g.node(R"("mesh": 0)");
  const Scene s = load(g.write_gltf(dir.path, "mode"));
  return s.meshes.at(0).indices;
}

TEST(GltfFeatures, StripAndFanBecomeTheSpecsTriangles) {
  // glTF 2.0 §3.7.2.1: strip p_i = (v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}); fan p_i = (v_{i+1}, v_{i+2}, v_0).
  EXPECT_EQ(converted_indices(5), (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  EXPECT_EQ(converted_indices(6), (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  EXPECT_EQ(converted_indices(4), (std::vector<uint32_t>{0, 1, 2}));  // list: 5 indices -> 1 triangle
}

TEST(GltfFeatures, PointAndLinePrimitivesAreSkippedWithOneWarning) {
  TempDir dir;
  GltfBuilder g = test::one_triangle();
  g.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}, {"attributes": {"POSITION": 0}, "mode": 1},
                   {"attributes": {"POSITION": 0}, "mode": 3}, {"attributes": {"POSITION": 0}}]})";
  std::vector<std::string> warnings;
  const Scene s = load(g.write_gltf(dir.path, "lines"), &warnings);
  EXPECT_EQ(triangle_count(s), 1u);
  EXPECT_EQ(count_containing(warnings, "point/line"), 1);
  EXPECT_EQ(count_containing(warnings, "3 point/line"), 1);
}

TEST(GltfFeatures, InterleavedAttributesAndNormalizedColoursAreRead) {
  TempDir dir;
  GltfBuilder g;
  // One view, stride 28: position (12 bytes), normal (12), colour as normalized u8 RGBA (4).
  struct Vertex {
    float p[3], n[3];
    uint8_t c[4];
  };
  static_assert(sizeof(Vertex) == 28);
  const std::vector<Vertex> v = {{{0, 0, 0}, {0, 0, 1}, {255, 0, 128, 255}},
                                 {{1, 0, 0}, {0, 1, 0}, {0, 255, 0, 0}},
                                 {{0, 1, 0}, {1, 0, 0}, {51, 102, 153, 204}}};
  const int view = g.view(v, 28);
  const int pos = g.accessor(view, test::kF32, 3, "VEC3");
  const int nrm = g.accessor(view, test::kF32, 3, "VEC3", "", 12);
  const int col = g.accessor(view, test::kU8, 3, "VEC4", R"(, "normalized": true)", 24);
  g.mesh("\"attributes\": {" + attr("POSITION", pos) + ", " + attr("NORMAL", nrm) + ", " + attr("COLOR_0", col) + "}");
  g.node(R"("mesh": 0)");
  const Mesh m = load(g.write_gltf(dir.path, "interleaved")).meshes.at(0);
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(m.normals[1], glm::vec3(0, 1, 0));
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], glm::vec4(1.0f, 0.0f, 128.0f / 255.0f, 1.0f));
  EXPECT_EQ(m.colors[1], glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
  EXPECT_TRUE(glm::all(glm::lessThan(glm::abs(m.colors[2] - glm::vec4(0.2f, 0.4f, 0.6f, 0.8f)), glm::vec4(1e-6f))));
}

TEST(GltfFeatures, U16AndFloatVec3ColoursGetUnitRangeAndOpaqueAlpha) {
  TempDir dir;
  for (int type : {test::kU16, test::kF32}) {
    GltfBuilder g;
    const int pos = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    int col = 0;
    if (type == test::kU16)
      col = g.accessor(g.view(std::vector<uint16_t>{65535, 0, 32768, 0, 0, 0, 1, 1, 1}), type, 3, "VEC3",
                       R"(, "normalized": true)");
    else
      col = g.accessor(g.view(std::vector<float>{1, 0, 32768.0f / 65535.0f, 0, 0, 0, 1, 1, 1}), type, 3, "VEC3");
    g.mesh("\"attributes\": {" + attr("POSITION", pos) + ", " + attr("COLOR_0", col) + "}");
    g.node(R"("mesh": 0)");
    const Mesh m = load(g.write_gltf(dir.path, "c" + std::to_string(type))).meshes.at(0);
    ASSERT_EQ(m.colors.size(), 3u);  // de-indexed for flat normals: still one per corner
    EXPECT_EQ(m.colors[0], glm::vec4(1.0f, 0.0f, 32768.0f / 65535.0f, 1.0f));
    EXPECT_EQ(m.colors[1], glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  }
}

TEST(GltfFeatures, SparseAccessorWithoutBufferViewStartsFromZeros) {
  TempDir dir;
  GltfBuilder g;
  const int si = g.view(std::vector<uint8_t>{1, 2, 0, 0});
  const int sv = g.view(std::vector<float>{1, 0, 0, 0, 1, 0});
  g.accessors.push_back(R"({"componentType": 5126, "count": 3, "type": "VEC3", "sparse": {"count": 2, "indices": {"bufferView": )" +
                        std::to_string(si) + R"(, "componentType": 5121}, "values": {"bufferView": )" + std::to_string(sv) + "}}}");
  g.mesh(R"("attributes": {"POSITION": 0})");
  g.node(R"("mesh": 0)");
  EXPECT_EQ(corners(load(g.write_gltf(dir.path, "sparse"))),
            (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

TEST(GltfFeatures, TrsAndMatrixNodesComposeWithTheirParents) {
  TempDir dir;
  GltfBuilder g = test::one_triangle();
  // Parent: translation (1, 2, 3). Child: rotation 90 deg about +Z (quaternion (0, 0, s, s),
  // s = sqrt(1/2)), scale 2. Vertex (1, 0, 0) -> scale (2, 0, 0) -> rotate (0, 2, 0) -> (1, 4, 3).
  g.nodes[0] = R"({"translation": [1, 2, 3], "children": [1]})";
  g.node(R"("mesh": 0, "rotation": [0, 0, 0.70710678, 0.70710678], "scale": [2, 2, 2])");
  const std::vector<glm::vec3> trs = corners(load(g.write_gltf(dir.path, "trs")));
  ASSERT_EQ(trs.size(), 3u);
  EXPECT_TRUE(near(trs[0], {1, 2, 3}));
  EXPECT_TRUE(near(trs[1], {1, 4, 3}));
  EXPECT_TRUE(near(trs[2], {-1, 2, 3}));  // (0, 1, 0) -> (0, 2, 0) -> (-2, 0, 0) -> (-1, 2, 3)
  // The same child as a column-major matrix.
  g.nodes[1] = R"({"mesh": 0, "matrix": [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]})";
  const std::vector<glm::vec3> mat = corners(load(g.write_gltf(dir.path, "matrix")));
  for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(near(trs[i], mat[i])) << i;
}

TEST(GltfFeatures, MissingNormalsAreFlatAndFollowTheWinding) {
  TempDir dir;
  GltfBuilder g;
  const int pos = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const int idx = g.accessor(g.view(std::vector<uint16_t>{0, 1, 2, 0, 2, 1}), test::kU16, 6, "SCALAR");
  g.mesh("\"attributes\": {" + attr("POSITION", pos) + "}, \"indices\": " + std::to_string(idx));
  g.node(R"("mesh": 0)");
  const Mesh m = load(g.write_gltf(dir.path, "flat")).meshes.at(0);
  ASSERT_EQ(m.normals.size(), 6u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m.normals[i], glm::vec3(0, 0, 1));   // counter-clockwise
  for (int i = 3; i < 6; ++i) EXPECT_EQ(m.normals[i], glm::vec3(0, 0, -1));  // clockwise
}

TEST(GltfFeatures, MaterialsFollowTheDesignMapping) {
  TempDir dir;
  GltfBuilder g = test::one_triangle();
  g.materials = {
      R"({"name": "half", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1.0, 0.75], "metallicFactor": 0.5, "roughnessFactor": 0.5},
          "emissiveFactor": [0.1, 0.2, 0.3], "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true})",
      R"({"name": "mirror", "pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 0}, "alphaMode": "BLEND"})",
      R"({"name": "glass", "alphaMode": "BLEND"})"};
  g.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "material": 0}, {"attributes": {"POSITION": 0}, "material": 1},
                   {"attributes": {"POSITION": 0}, "material": 2}]})";
  std::vector<std::string> warnings;
  const Scene s = load(g.write_gltf(dir.path, "materials"), &warnings);
  ASSERT_EQ(s.materials.size(), 3u);
  const Material& half = s.materials[s.meshes[0].material];
  EXPECT_EQ(half.name, "half");
  // kd = b (1 - m), ks = mix(0.04, b, m) = 0.02 + b / 2, alpha = 0.25, n = 2 / 0.0625 - 2 = 30.
  EXPECT_TRUE(near(half.kd, {0.25f, 0.125f, 0.5f}));
  EXPECT_TRUE(near(half.ks, {0.27f, 0.145f, 0.52f}));
  EXPECT_FLOAT_EQ(half.shininess, 30.0f);
  EXPECT_EQ(half.model, ShadingModel::blinn);
  EXPECT_TRUE(near(half.emissive, {0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(half.alpha_mode, AlphaMode::mask);
  EXPECT_FLOAT_EQ(half.alpha_cutoff, 0.3f);
  EXPECT_FLOAT_EQ(half.alpha, 0.75f);
  EXPECT_TRUE(half.double_sided);
  EXPECT_TRUE(near(half.ka, glm::min(half.kd + half.ks, glm::vec3(1.0f))));
  const Material& mirror = s.materials[s.meshes[1].material];
  EXPECT_FLOAT_EQ(mirror.shininess, 10000.0f);  // roughness 0 clamps to the largest n
  EXPECT_TRUE(near(mirror.kd, glm::vec3(1.0f)));
  EXPECT_FALSE(mirror.double_sided);
  EXPECT_EQ(mirror.alpha_mode, AlphaMode::blend);
  const Material& glass = s.materials[s.meshes[2].material];
  EXPECT_FLOAT_EQ(glass.shininess, 0.0f);  // default roughness 1: 2/1 - 2
  EXPECT_EQ(count_containing(warnings, "BLEND"), 1);
  EXPECT_EQ(count_containing(warnings, "2 material(s) with alphaMode BLEND"), 1);
}

TEST(GltfFeatures, LightsArePlacedByTheirNodesAndSetTheExposure) {
  TempDir dir;
  GltfBuilder g = test::one_triangle();
  g.lights = {R"({"type": "spot", "intensity": 40, "color": [1, 0.5, 0.25], "range": 9, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}})",
              R"({"type": "directional", "intensity": 3})"};
  // Spot at (0, 0, 5), rotated +90 deg about X: its -Z axis turns to +Y. Directional: unrotated.
  g.node(R"("translation": [0, 0, 5], "rotation": [0.70710678, 0, 0, 0.70710678], "extensions": {"KHR_lights_punctual": {"light": 0}})");
  g.node(R"("extensions": {"KHR_lights_punctual": {"light": 1}})");
  g.scenes = R"([{"nodes": [0, 1, 2]}])";
  std::vector<std::string> warnings;
  const Scene s = load(g.write_gltf(dir.path, "lights"), &warnings);
  ASSERT_EQ(s.lights.size(), 2u);
  const Light& spot = s.lights[0];
  EXPECT_EQ(spot.type, LightType::spot);
  EXPECT_TRUE(near(spot.position, {0, 0, 5}));
  EXPECT_TRUE(near(spot.direction, {0, 1, 0}));
  EXPECT_EQ(spot.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(spot.range, 9.0f);
  EXPECT_FLOAT_EQ(spot.inner_cone, 0.2f);
  EXPECT_FLOAT_EQ(spot.outer_cone, 0.5f);
  EXPECT_EQ(s.lights[1].type, LightType::directional);
  EXPECT_TRUE(near(s.lights[1].direction, {0, 0, -1}));
  // Bounds of the triangle: centre (0.5, 0.5, 0), radius sqrt(2)/2; the spot is farther than
  // the radius: d^2 = 0.5 + 25. exposure = 1 / (40 / 25.5 + 3).
  EXPECT_NEAR(s.exposure, 1.0 / (40.0 / 25.5 + 3.0), 1e-6);
  EXPECT_EQ(count_containing(warnings, "default light rig"), 0);
}

TEST(GltfFeatures, NoLightsGiveTheDefaultRigAndAWarning) {
  TempDir dir;
  std::vector<std::string> warnings;
  const Scene s = load(test::one_triangle().write_gltf(dir.path, "dark"), &warnings);
  ASSERT_EQ(s.lights.size(), 3u);
  float lux = 0.0f;
  for (const Light& l : s.lights) {
    EXPECT_EQ(l.type, LightType::directional);
    EXPECT_NEAR(glm::length(l.direction), 1.0f, 1e-6f);
    lux += l.intensity;
  }
  EXPECT_FLOAT_EQ(lux, 1.0f);
  EXPECT_FLOAT_EQ(s.exposure, 1.0f);
  EXPECT_EQ(count_containing(warnings, "default light rig"), 1);
}

TEST(GltfFeatures, CamerasLoseTheirNodesScaleAndKeepTheirParameters) {
  TempDir dir;
  GltfBuilder g = test::one_triangle();
  g.cameras = {R"({"name": "persp", "type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.2, "aspectRatio": 1.5}})",
               R"({"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 3, "znear": 0, "zfar": 50}})"};
  g.node(R"("camera": 0, "translation": [0, 0, 4], "scale": [3, 3, 3])");
  g.node(R"("camera": 1, "scale": [-1, 1, 1])");
  g.scenes = R"([{"nodes": [0, 1, 2]}])";
  const Scene s = load(g.write_gltf(dir.path, "cameras"));
  ASSERT_EQ(s.cameras.size(), 2u);
  const Camera& p = s.cameras[0];
  EXPECT_EQ(p.name, "persp");
  EXPECT_EQ(p.type, Camera::Type::perspective);
  EXPECT_FLOAT_EQ(p.yfov, 0.5f);
  EXPECT_FLOAT_EQ(p.aspect, 1.5f);
  EXPECT_FLOAT_EQ(p.zfar, 0.0f);  // absent: infinite
  EXPECT_TRUE(near(glm::vec3(p.world[3]), {0, 0, 4}));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::length(glm::vec3(p.world[i])), 1.0f, 1e-6f);
  const Camera& o = s.cameras[1];
  EXPECT_EQ(o.type, Camera::Type::orthographic);
  EXPECT_FLOAT_EQ(o.xmag, 2.0f);
  EXPECT_FLOAT_EQ(o.ymag, 3.0f);
  EXPECT_FLOAT_EQ(o.zfar, 50.0f);
}

TEST(GltfFeatures, NegativeScaleGivesANegativeDeterminantAndKeepsTheIndices) {
  TempDir dir;
  GltfBuilder g = test::one_triangle();
  g.nodes[0] = R"({"mesh": 0, "scale": [-1, 1, 1]})";
  const Scene s = load(g.write_gltf(dir.path, "mirror"));
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_LT(glm::determinant(glm::mat3(s.instances[0].world)), 0.0f);
  // The importer does not reorder: the pipeline flips its front-face test (gltf_import.h).
  EXPECT_EQ(s.meshes[0].normals[0], glm::vec3(0, 0, 1));
}

// A scene holding one box mesh spanning [lo, hi].
Scene box_scene(glm::vec3 lo, glm::vec3 hi) {
  Scene s;
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  m.normals.assign(8, glm::vec3(0, 0, 1));
  m.indices = {0, 1, 2};
  s.meshes.push_back(m);
  s.materials.push_back(Material{});
  s.instances.push_back(Instance{0, glm::mat4(1.0f)});
  return s;
}

TEST(GltfFeatures, FramingCameraSeesTheWholeSceneAtEverySizeAndAspect) {
  const glm::vec3 shapes[] = {{1, 1, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}, {4, 0.01f, 0.02f}};
  for (float size : {1e-3f, 0.06f, 1.0f, 1000.0f}) {
    for (const glm::vec3& shape : shapes) {
      for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
        const glm::vec3 offset(3.0f * size, -size, 0.5f * size);
        const Scene s = box_scene(offset, offset + size * shape);
        const Camera cam = framing_camera(s, aspect);
        SCOPED_TRACE(testing::Message() << "size " << size << " aspect " << aspect);
        ASSERT_EQ(cam.type, Camera::Type::perspective);
        ASSERT_GT(cam.znear, 0.0f);
        ASSERT_GT(cam.zfar, cam.znear);
        const glm::mat4 view = glm::inverse(cam.world);
        const float t = std::tan(0.5f * cam.yfov);
        float widest = 0.0f;
        for (const glm::vec3& p : s.meshes[0].positions) {
          const glm::vec3 v = glm::vec3(view * glm::vec4(p, 1.0f));
          const float depth = -v.z;
          EXPECT_GT(depth, cam.znear);
          EXPECT_LT(depth, cam.zfar);
          const float x = v.x / (depth * t * aspect), y = v.y / (depth * t);
          EXPECT_LE(std::abs(x), 1.0f);
          EXPECT_LE(std::abs(y), 1.0f);
          widest = std::max({widest, std::abs(x), std::abs(y)});
        }
        EXPECT_GT(widest, 0.3f);  // framed, not a dot in the middle
      }
    }
  }
}

TEST(GltfFeatures, FramingCameraOfAnEmptySceneIsFinite) {
  const Camera cam = framing_camera(Scene{}, 1.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(cam.world[c][r]));
  EXPECT_GT(cam.znear, 0.0f);
}

TEST(GltfFeatures, SummaryListsWhatWasLoaded) {
  TempDir dir;
  GltfBuilder g = test::one_triangle();
  g.materials = {R"({"name": "brass", "pbrMetallicRoughness": {"metallicFactor": 1, "roughnessFactor": 0.5}, "doubleSided": true})"};
  g.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]})";
  g.cameras = {R"({"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 3, "znear": 0, "zfar": 50}})"};
  g.lights = {R"({"type": "point", "intensity": 7})"};
  g.node(R"("camera": 0, "extensions": {"KHR_lights_punctual": {"light": 0}})");
  g.nodes[0] = R"({"mesh": 0, "children": [1]})";
  const std::string info = describe_scene(load(g.write_gltf(dir.path, "summary")));
  for (const char* expected : {"triangles: 1 drawn", "instances: 1", "cameras: 1", "orthographic", "lights: 1",
                               "point, intensity 7 cd", "\"brass\"", "n 30 blinn", "double-sided", "bounds: min (0, 0, 0), max (1, 1, 0)"})
    EXPECT_NE(info.find(expected), std::string::npos) << "missing \"" << expected << "\" in:\n" << info;
}

}  // namespace
}  // namespace specula
