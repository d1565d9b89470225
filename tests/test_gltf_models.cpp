// Import checks on the shared Khronos sample models (the SPECULA_MODELS_DIR folder): the counts in its README
// table (computed there by gltf_stats.py, independently of this importer) and the features each
// model exercises. Skipped, with a message, when the models folder is absent.
#include "scene/gltf_import.h"
#include "scene/scene_summary.h"
#include "tests/support/paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace specula {
namespace {

Scene load(const std::string& relative, std::vector<std::string>* warnings_out = nullptr,
           int scene = -1) {
  std::vector<std::string> warnings;
  GltfImportOptions options;
  options.scene = scene;
  Scene s = import_gltf(test::model_path(relative), options, warnings);
  if (warnings_out) *warnings_out = warnings;
  return s;
}

// World-space triangles (position and normal per corner), in drawing order.
struct WorldVertex {
  glm::vec3 p, n;
};
std::vector<WorldVertex> world_corners(const Scene& s) {
  std::vector<WorldVertex> out;
  for (const Instance& inst : s.instances) {
    const Mesh& m = s.meshes[inst.mesh];
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(inst.world)));
    for (uint32_t i : m.indices)
      out.push_back({glm::vec3(inst.world * glm::vec4(m.positions[i], 1.0f)),
                     glm::normalize(normal_matrix * m.normals[i])});
  }
  return out;
}

bool near(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) { return glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(eps))); }

int count_containing(const std::vector<std::string>& lines, const std::string& word) {
  return int(std::count_if(lines.begin(), lines.end(),
                           [&](const std::string& l) { return l.find(word) != std::string::npos; }));
}

// Every model in the folder (each .gltf and .glb) loads with consistent data.
TEST(GltfModels, EveryModelLoadsWithConsistentMeshes) {
  SPECULA_REQUIRE_MODELS();
  int files = 0;
  for (const std::filesystem::path& file : test::model_files()) {
    // The 1M-triangle stress model has its own test below (and the benchmark).
    if (file.filename() == "MetalRoughSpheresNoTextures.gltf") continue;
    ++files;
    SCOPED_TRACE(file.string());
    std::vector<std::string> warnings;
    Scene s;
    ASSERT_NO_THROW(s = import_gltf(file, {}, warnings));
    EXPECT_GT(triangle_count(s), 0u);
    EXPECT_FALSE(s.lights.empty());  // the file's lights or the default rig
    EXPECT_TRUE(std::isfinite(s.exposure) && s.exposure > 0.0f);
    for (const Mesh& m : s.meshes) {
      EXPECT_EQ(m.normals.size(), m.positions.size());
      EXPECT_TRUE(m.colors.empty() || m.colors.size() == m.positions.size());
      EXPECT_TRUE(m.uvs.empty() || m.uvs.size() == m.positions.size());
      EXPECT_EQ(m.indices.size() % 3, 0u);
      EXPECT_LT(m.material, s.materials.size());
      for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
      for (const glm::vec3& n : m.normals) ASSERT_TRUE(std::isfinite(n.x + n.y + n.z));
    }
    for (const Material& mat : s.materials) {
      EXPECT_GE(mat.shininess, 0.0f);
      EXPECT_LE(mat.shininess, 10000.0f);
    }
    EXPECT_FALSE(describe_scene(s).empty());
  }
  EXPECT_GE(files, 25);
}

TEST(GltfModels, TriangleGetsFlatNormalAndDefaultMaterial) {
  SPECULA_REQUIRE_MODELS();
  for (const char* file : {"Triangle/glTF/Triangle.gltf", "TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf"}) {
    SCOPED_TRACE(file);
    const Scene s = load(file);
    ASSERT_EQ(triangle_count(s), 1u);
    const std::vector<WorldVertex> c = world_corners(s);
    for (const WorldVertex& v : c) EXPECT_TRUE(near(v.n, {0, 0, 1}));
    // glTF default material: white, metallic 1, roughness 1 -> kd 0, ks 1, n 0.
    const Material& m = s.materials.at(s.meshes[0].material);
    EXPECT_EQ(m.kd, glm::vec3(0.0f));
    EXPECT_EQ(m.ks, glm::vec3(1.0f));
    EXPECT_EQ(m.shininess, 0.0f);
  }
}

TEST(GltfModels, SimpleMeshesInstancesOneMeshTwice) {
  SPECULA_REQUIRE_MODELS();
  const Scene s = load("SimpleMeshes/glTF/SimpleMeshes.gltf");
  EXPECT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(triangle_count(s), 2u);
  EXPECT_EQ(s.instances[0].mesh, s.instances[1].mesh);
  EXPECT_TRUE(near(glm::vec3(s.instances[1].world[3]), {1, 0, 0}));
  const Bounds b = world_bounds(s);
  EXPECT_TRUE(near(b.min, {0, 0, 0}));
  EXPECT_TRUE(near(b.max, {2, 1, 0}));
}

TEST(GltfModels, BoxGltfAndGlbAreTheSameScene) {
  SPECULA_REQUIRE_MODELS();
  const Scene a = load("Box/glTF/Box.gltf");
  const Scene b = load("Box/glTF-Binary/Box.glb");
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);
    EXPECT_EQ(a.meshes[i].normals, b.meshes[i].normals);
    EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
  }
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (size_t i = 0; i < a.instances.size(); ++i) EXPECT_EQ(a.instances[i].world, b.instances[i].world);
  EXPECT_EQ(triangle_count(a), 12u);
  // baseColorFactor (0.8, 0, 0), metallic 0: kd = base, ks = 0.04.
  const Material& m = a.materials.at(a.meshes[0].material);
  EXPECT_TRUE(near(m.kd, {0.8f, 0.0f, 0.0f}));
  EXPECT_TRUE(near(m.ks, glm::vec3(0.04f)));
  // The parent's matrix turns Z-up into Y-up; the box stays the unit cube around the origin.
  const Bounds bounds = world_bounds(a);
  EXPECT_TRUE(near(bounds.min, glm::vec3(-0.5f)));
  EXPECT_TRUE(near(bounds.max, glm::vec3(0.5f)));
}

TEST(GltfModels, BoxInterleavedHasTheGeometryOfBox) {
  SPECULA_REQUIRE_MODELS();
  const std::vector<WorldVertex> a = world_corners(load("Box/glTF/Box.gltf"));
  const std::vector<WorldVertex> b = world_corners(load("BoxInterleaved/glTF/BoxInterleaved.gltf"));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(near(a[i].p, b[i].p)) << i;
    EXPECT_TRUE(near(a[i].n, b[i].n)) << i;
  }
}

TEST(GltfModels, MeshPrimitiveModesDrawsTrianglesStripAndFanAndWarnsOnceForTheRest) {
  SPECULA_REQUIRE_MODELS();
  std::vector<std::string> warnings;
  const Scene s = load("MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf", &warnings);
  // TRIANGLES 6 + TRIANGLE_STRIP 4 + TRIANGLE_FAN 6 (README table).
  EXPECT_EQ(triangle_count(s), 16u);
  EXPECT_EQ(s.instances.size(), 3u);
  EXPECT_EQ(count_containing(warnings, "point/line"), 1);
  EXPECT_EQ(count_containing(warnings, "4 point/line"), 1);  // POINTS, LINES, LINE_LOOP, LINE_STRIP
}

TEST(GltfModels, SimpleSparseAccessorShowsTheDisplacedVertices) {
  SPECULA_REQUIRE_MODELS();
  const Scene s = load("SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
  EXPECT_EQ(triangle_count(s), 12u);
  // Golden values read from SimpleSparseAccessor.bin with Python's struct module: the sparse
  // part moves vertices 8, 10, 12 from y = 1 to (1, 2, 0), (3, 3, 0), (5, 4, 0).
  std::set<std::tuple<float, float, float>> points;
  for (const WorldVertex& v : world_corners(s)) points.insert({v.p.x, v.p.y, v.p.z});
  EXPECT_TRUE(points.count({1.0f, 2.0f, 0.0f}));
  EXPECT_TRUE(points.count({3.0f, 3.0f, 0.0f}));
  EXPECT_TRUE(points.count({5.0f, 4.0f, 0.0f}));
  EXPECT_FALSE(points.count({1.0f, 1.0f, 0.0f}));
  EXPECT_FALSE(points.count({3.0f, 1.0f, 0.0f}));
  EXPECT_FALSE(points.count({5.0f, 1.0f, 0.0f}));
  EXPECT_TRUE(points.count({2.0f, 1.0f, 0.0f}));  // vertex 9 is not displaced
  EXPECT_EQ(world_bounds(s).max.y, 4.0f);
}

TEST(GltfModels, MultipleScenesHonoursTheDefaultSceneAndTheOption) {
  SPECULA_REQUIRE_MODELS();
  const char* file = "MultipleScenes/glTF/MultipleScenes.gltf";
  EXPECT_EQ(triangle_count(load(file)), 2u);         // "scene": 1 -> the quad
  EXPECT_EQ(triangle_count(load(file, nullptr, 1)), 2u);
  EXPECT_EQ(triangle_count(load(file, nullptr, 0)), 1u);  // the triangle
  EXPECT_THROW(load(file, nullptr, 2), SceneLoadError);
}

TEST(GltfModels, CamerasHasAPerspectiveAndAnOrthographicCamera) {
  SPECULA_REQUIRE_MODELS();
  const Scene s = load("Cameras/glTF/Cameras.gltf");
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.cameras[0].type, Camera::Type::perspective);
  EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.7f);
  EXPECT_FLOAT_EQ(s.cameras[0].aspect, 1.0f);
  EXPECT_FLOAT_EQ(s.cameras[0].znear, 0.01f);
  EXPECT_FLOAT_EQ(s.cameras[0].zfar, 100.0f);
  EXPECT_EQ(s.cameras[1].type, Camera::Type::orthographic);
  EXPECT_FLOAT_EQ(s.cameras[1].xmag, 1.0f);
  EXPECT_FLOAT_EQ(s.cameras[1].ymag, 1.0f);
  for (const Camera& c : s.cameras) EXPECT_TRUE(near(glm::vec3(c.world[3]), {0.5f, 0.5f, 3.0f}));
  EXPECT_EQ(triangle_count(s), 2u);
}

TEST(GltfModels, LightsPunctualLampHasFivePointLightsAndAnExposureThatDoesNotClip) {
  SPECULA_REQUIRE_MODELS();
  std::vector<std::string> warnings;
  const Scene s = load("LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", &warnings);
  ASSERT_EQ(s.lights.size(), 5u);
  std::multiset<float> intensities;
  for (const Light& l : s.lights) {
    EXPECT_EQ(l.type, LightType::point);
    intensities.insert(l.intensity);
  }
  EXPECT_EQ(intensities, (std::multiset<float>{15.0f, 1.5f, 80.0f, 80.0f, 180.0f}));
  // Light 4 ("Point.004") sits at its node's translation (matrix column 3).
  EXPECT_TRUE(near(s.lights[4].position, {0.2920210361f, 1.0323998928f, 1.5589159727f}));
  // The exposure makes the summed irradiance at the scene centre 1 (gltf_import.h).
  const Bounds b = world_bounds(s);
  const glm::vec3 centre = 0.5f * (b.min + b.max);
  const float radius = 0.5f * glm::length(b.max - b.min);
  double sum = 0.0;
  for (const Light& l : s.lights) {
    const double d = std::max(glm::length(l.position - centre), radius);
    sum += l.intensity / (d * d);
  }
  EXPECT_NEAR(s.exposure * sum, 1.0, 1e-4);
  EXPECT_EQ(count_containing(warnings, "BLEND"), 1);
  EXPECT_EQ(count_containing(warnings, "default light rig"), 0);
}

TEST(GltfModels, NegativeScaleTestHasMirroredInstances) {
  SPECULA_REQUIRE_MODELS();
  const Scene s = load("NegativeScaleTest/glTF/NegativeScaleTest.gltf");
  EXPECT_EQ(triangle_count(s), 7724u);
  int mirrored = 0;
  for (const Instance& inst : s.instances)
    if (glm::determinant(glm::mat3(inst.world)) < 0.0f) ++mirrored;
  EXPECT_EQ(mirrored, 4);  // README: 4 mesh instances with a negative determinant
}

TEST(GltfModels, DrawnTriangleCountsMatchTheReadme) {
  SPECULA_REQUIRE_MODELS();
  EXPECT_EQ(triangle_count(load("OrientationTest/glTF/OrientationTest.gltf")), 524u);
  EXPECT_EQ(triangle_count(load("CesiumMilkTruck/glTF/CesiumMilkTruck.gltf")), 3624u);
  EXPECT_EQ(triangle_count(load("TextureTransformTest/glTF/TextureTransformTest.gltf")), 24u);
  EXPECT_EQ(triangle_count(load("Duck/glTF-Binary/Duck.glb")), 4212u);
  EXPECT_EQ(triangle_count(load("Avocado/glTF/Avocado.gltf")), 682u);
}

TEST(GltfModels, BoxVertexColorsKeepsNormalizedColours) {
  SPECULA_REQUIRE_MODELS();
  const Scene s = load("BoxVertexColors/glTF/BoxVertexColors.gltf");
  bool any = false;
  for (const Mesh& m : s.meshes) {
    if (m.colors.empty()) continue;
    any = true;
    for (const glm::vec4& c : m.colors) {
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(c, glm::vec4(0.0f))));
      EXPECT_TRUE(glm::all(glm::lessThanEqual(c, glm::vec4(1.0f))));
    }
  }
  EXPECT_TRUE(any);
}

TEST(GltfModels, MetalRoughSpheresHasAboutOneMillionTriangles) {
  SPECULA_REQUIRE_MODELS();
  const Scene s = load("MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf");
  EXPECT_EQ(triangle_count(s), 1040409u);
  EXPECT_GE(s.materials.size(), 98u);
}

}  // namespace
}  // namespace specula
