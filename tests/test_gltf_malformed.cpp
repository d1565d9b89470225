// The malformed-file corpus: every file is made here, in code, from a valid one-triangle file
// with one thing broken. Each must throw SceneLoadError whose message names the file and the
// problem, and never crash or read out of bounds (this suite also runs under ASan+UBSan).
#include "scene/gltf_import.h"
#include "tests/test_gltf_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace specula {
namespace {

using test::GltfBuilder;
using test::one_triangle;
using test::TempDir;

// Loads `file` expecting SceneLoadError; the message must name the file and contain `problem`.
void expect_error(const std::filesystem::path& file, const std::string& problem, int scene = -1) {
  std::vector<std::string> warnings;
  GltfImportOptions options;
  options.scene = scene;
  try {
    import_gltf(file, options, warnings);
    ADD_FAILURE() << file << " loaded, but should fail with \"" << problem << "\"";
  } catch (const SceneLoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << "expected \"" << problem << "\" in: " << what;
    EXPECT_EQ(e.file(), file);
  }
}

TEST(GltfMalformed, TheValidBaseFileLoads) {
  // Guards the corpus: each case below differs from this file in one place only.
  TempDir dir;
  std::vector<std::string> warnings;
  const Scene s = import_gltf(one_triangle().write_gltf(dir.path, "base"), {}, warnings);
  EXPECT_EQ(triangle_count(s), 1u);
  const Scene glb = [&] {
    const std::vector<uint8_t> bytes = one_triangle().glb();
    test::write_bytes(dir / "base.glb", bytes.data(), bytes.size());
    return import_gltf(dir / "base.glb", {}, warnings);
  }();
  EXPECT_EQ(glb.meshes.at(0).positions, s.meshes.at(0).positions);
}

TEST(GltfMalformed, MissingFileIsReported) {
  TempDir dir;
  expect_error(dir / "nothing-here.gltf", "no such file");
}

TEST(GltfMalformed, DirectoryIsReported) {
  TempDir dir;
  std::filesystem::create_directories(dir / "folder.gltf");
  expect_error(dir / "folder.gltf", "directory");
}

TEST(GltfMalformed, EmptyFileIsReported) {
  TempDir dir;
  test::write_text(dir / "empty.gltf", "");
  expect_error(dir / "empty.gltf", "empty");
}

TEST(GltfMalformed, InvalidJsonIsReported) {
  TempDir dir;
  test::write_text(dir / "broken.gltf", R"({"asset": {"version": "2.0"}, "nodes": [)");
  expect_error(dir / "broken.gltf", "invalid JSON: parse error at line 1, column 41");
  test::write_text(dir / "garbage.gltf", "\x01\x02 this is not JSON");
  expect_error(dir / "garbage.gltf", "invalid JSON: parse error at line 1, column 1");
}

TEST(GltfMalformed, MissingBinIsReported) {
  TempDir dir;
  const auto file = one_triangle().write_gltf(dir.path, "nobin");
  std::filesystem::remove(dir / "nobin.bin");
  expect_error(file, "nobin.bin");
}

TEST(GltfMalformed, ShortBinIsReported) {
  TempDir dir;
  const GltfBuilder g = one_triangle();
  test::write_bytes(dir / "short.bin", g.bin.data(), g.bin.size() / 2);
  test::write_text(dir / "short.gltf", g.json("short.bin"));
  expect_error(dir / "short.gltf", "short.bin has " + std::to_string(g.bin.size() / 2) +
                                       " bytes, but the buffer's byteLength is " +
                                       std::to_string(g.bin.size()));
}

TEST(GltfMalformed, OutOfRangeAccessorIsReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 7}}]})";
  expect_error(g.write_gltf(dir.path, "accessor"), "accessor 7 is out of range");
}

TEST(GltfMalformed, OutOfRangeIndicesAccessorIsReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "indices": 9}]})";
  expect_error(g.write_gltf(dir.path, "indices-accessor"), "primitive indices accessor out of bounds");
}

TEST(GltfMalformed, IndexBeyondTheVertexCountIsReported) {
  TempDir dir;
  GltfBuilder g;
  const int pos = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const int idx = g.accessor(g.view(std::vector<uint16_t>{0, 1, 3}), test::kU16, 3, "SCALAR");
  g.mesh(R"("attributes": {"POSITION": )" + std::to_string(pos) + R"(}, "indices": )" + std::to_string(idx));
  g.node(R"("mesh": 0)");
  expect_error(g.write_gltf(dir.path, "index"), "index 3");
}

TEST(GltfMalformed, BufferViewPastTheEndOfItsBufferIsReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.views[0] = R"({"buffer": 0, "byteOffset": 0, "byteLength": 4000})";
  expect_error(g.write_gltf(dir.path, "view"), "runs past the end of buffer 0");
}

TEST(GltfMalformed, AccessorPastTheEndOfItsViewIsReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"})";
  expect_error(g.write_gltf(dir.path, "count"), "reads past the end of bufferView 0");
  g.accessors[0] = R"({"bufferView": 0, "byteOffset": 4, "componentType": 5126, "count": 3, "type": "VEC3"})";
  expect_error(g.write_gltf(dir.path, "offset"), "reads past the end of bufferView 0");
  // A count so large that stride * count overflows 64 bits must not wrap around.
  g.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 2000000000, "type": "VEC3"})";
  expect_error(g.write_gltf(dir.path, "huge"), "past the end");
}

TEST(GltfMalformed, StrideSmallerThanTheElementIsReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.views[0] = R"({"buffer": 0, "byteOffset": 0, "byteLength": 36, "byteStride": 8})";
  expect_error(g.write_gltf(dir.path, "stride"), "smaller than its element");
}

TEST(GltfMalformed, OutOfRangeBufferViewAndBufferAreReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.accessors[0] = R"({"bufferView": 5, "componentType": 5126, "count": 3, "type": "VEC3"})";
  expect_error(g.write_gltf(dir.path, "viewindex"), "bufferView 5 is out of range");
  g = one_triangle();
  g.views[0] = R"({"buffer": 3, "byteOffset": 0, "byteLength": 36})";
  expect_error(g.write_gltf(dir.path, "bufferindex"), "bufferView 0: buffer 3 is out of range");
}

TEST(GltfMalformed, NanAndInfinitePositionsAreReported) {
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (float bad : {nan, inf, -inf}) {
    GltfBuilder g;
    const int pos = g.positions({{0, 0, 0}, {1, bad, 0}, {0, 1, 0}});
    g.mesh(R"("attributes": {"POSITION": )" + std::to_string(pos) + "}");
    g.node(R"("mesh": 0)");
    expect_error(g.write_gltf(dir.path, "nan"), "NaN or infinite value at element 1");
  }
}

TEST(GltfMalformed, UnsupportedRequiredExtensionIsReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.extra_top_level = R"("extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"], )";
  expect_error(g.write_gltf(dir.path, "draco"), "unsupported extension KHR_draco_mesh_compression");
}

TEST(GltfMalformed, BadSceneIndexIsReported) {
  TempDir dir;
  const auto file = one_triangle().write_gltf(dir.path, "scene");
  expect_error(file, "scene 3 does not exist", 3);
  GltfBuilder g = one_triangle();
  g.scenes = R"([{"nodes": [4]}])";
  expect_error(g.write_gltf(dir.path, "scenenode"), "node index 4 is out of range");
  std::string json = one_triangle().json("default.bin");
  json.replace(json.find(R"("scene": 0)"), 10, R"("scene": 2)");
  test::write_text(dir / "default.gltf", json);
  test::write_bytes(dir / "default.bin", one_triangle().bin.data(), one_triangle().bin.size());
  expect_error(dir / "default.gltf", "default scene 2 does not exist");
}

TEST(GltfMalformed, BadMeshCameraMaterialAndLightIndicesAreReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.nodes[0] = R"({"mesh": 6})";
  expect_error(g.write_gltf(dir.path, "mesh"), "mesh index 6 is out of range");
  g = one_triangle();
  g.nodes[0] = R"({"mesh": 0, "camera": 2})";
  expect_error(g.write_gltf(dir.path, "camera"), "camera index 2 is out of range (the file has 0 cameras)");
  g = one_triangle();
  g.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "material": 4}]})";
  expect_error(g.write_gltf(dir.path, "material"), "material index 4 is out of range");
  g = one_triangle();
  g.lights.push_back(R"({"type": "point", "intensity": 2})");
  g.nodes[0] = R"({"mesh": 0, "extensions": {"KHR_lights_punctual": {"light": 3}}})";
  expect_error(g.write_gltf(dir.path, "light"), "light index 3 is out of range");
}

TEST(GltfMalformed, NodeCyclesAndSharedChildrenAreReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.nodes[0] = R"({"mesh": 0, "children": [1]})";
  g.node(R"("children": [0])");
  expect_error(g.write_gltf(dir.path, "cycle"), "not a tree");
  g = one_triangle();
  g.nodes[0] = R"({"children": [1, 1]})";
  g.node(R"("mesh": 0)");
  expect_error(g.write_gltf(dir.path, "shared"), "not a tree");
}

TEST(GltfMalformed, WrongComponentTypesAreReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.accessors[0] = R"({"bufferView": 0, "componentType": 5121, "count": 3, "type": "VEC3"})";
  expect_error(g.write_gltf(dir.path, "posu8"), "UNSIGNED_BYTE");
  g = one_triangle();
  g.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC2"})";
  expect_error(g.write_gltf(dir.path, "posvec2"), "wrong type");
  g = one_triangle();
  g.accessors[1] = R"({"bufferView": 1, "componentType": 5126, "count": 1, "type": "SCALAR"})";
  expect_error(g.write_gltf(dir.path, "floatindex"), "FLOAT");
}

TEST(GltfMalformed, BadSparseAccessorsAreReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  const int si = g.view(std::vector<uint16_t>{5});  // beyond the 3 elements
  const int sv = g.view(std::vector<float>{1, 1, 1});
  g.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "sparse": {"count": 1, "indices": {"bufferView": )" +
                   std::to_string(si) + R"(, "componentType": 5123}, "values": {"bufferView": )" +
                   std::to_string(sv) + "}}}";
  expect_error(g.write_gltf(dir.path, "sparseindex"), "sparse index 5");
  g.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "sparse": {"count": 2, "indices": {"bufferView": )" +
                   std::to_string(si) + R"(, "componentType": 5123}, "values": {"bufferView": )" +
                   std::to_string(sv) + "}}}";
  expect_error(g.write_gltf(dir.path, "sparsecount"), "past the end");
}

TEST(GltfMalformed, BadNodeTransformsAreReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.nodes[0] = R"({"mesh": 0, "matrix": [1, 0, 0, 0, 1]})";
  expect_error(g.write_gltf(dir.path, "matrix"), "16 numbers");
  g.nodes[0] = R"({"mesh": 0, "rotation": [0, 0, 0, 0]})";
  expect_error(g.write_gltf(dir.path, "rotation"), "zero quaternion");
}

TEST(GltfMalformed, HugeCoordinatesAreReported) {
  TempDir dir;
  GltfBuilder g;
  const int pos = g.positions({{0, 0, 0}, {1e30f, 0, 0}, {0, 1, 0}});
  g.mesh(R"("attributes": {"POSITION": )" + std::to_string(pos) + "}");
  g.node(R"("mesh": 0)");
  expect_error(g.write_gltf(dir.path, "hugeposition"), "world coordinates reach");
  g = one_triangle();
  g.nodes[0] = R"({"mesh": 0, "scale": [1e200, 1, 1]})";
  expect_error(g.write_gltf(dir.path, "hugescale"), "huge scale");
}

TEST(GltfMalformed, UnbackedAccessorWithAHugeCountIsReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.accessors[0] = R"({"componentType": 5126, "count": 1000000000, "type": "VEC3"})";
  expect_error(g.write_gltf(dir.path, "unbacked"), "no bufferView");
}

// GLB: 12-byte header (magic, version, length), then (length, type) chunk headers.
std::vector<uint8_t> patched_glb(size_t at, uint32_t value) {
  std::vector<uint8_t> b = one_triangle().glb();
  for (int i = 0; i < 4; ++i) b.at(at + size_t(i)) = uint8_t(value >> (8 * i));
  return b;
}

TEST(GltfMalformed, GlbWithBadHeaderOrChunkLengthsIsReported) {
  TempDir dir;
  const std::vector<uint8_t> good = one_triangle().glb();
  uint32_t json_length;
  std::memcpy(&json_length, good.data() + 12, 4);
  const size_t bin_header = 20 + json_length;
  struct Case {
    const char* name;
    std::vector<uint8_t> bytes;
    const char* problem;
  };
  std::vector<Case> cases = {
      {"version.glb", patched_glb(4, 1), "version 1"},
      {"length.glb", patched_glb(8, uint32_t(good.size() + 100)), "larger than the file"},
      {"jsontype.glb", patched_glb(16, 0x12345678), "not JSON"},
      {"jsonlength.glb", patched_glb(12, uint32_t(good.size())), "JSON chunk length"},
      {"jsonzero.glb", patched_glb(12, 0), "JSON chunk length"},
      {"binlength.glb", patched_glb(bin_header, uint32_t(good.size() - bin_header - 4)), "BIN chunk length"},
      {"bintype.glb", patched_glb(bin_header + 4, 0x11111111), "not BIN"},
      {"short.glb", std::vector<uint8_t>(good.begin(), good.begin() + 14), "too short"},
      {"truncated.glb", std::vector<uint8_t>(good.begin(), good.end() - 8), "larger than the file"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    test::write_bytes(dir / c.name, c.bytes.data(), c.bytes.size());
    expect_error(dir / c.name, c.problem);
  }
}

TEST(GltfMalformed, BadCameraParametersAreReported) {
  TempDir dir;
  GltfBuilder g = one_triangle();
  g.cameras.push_back(R"({"type": "perspective", "perspective": {"yfov": 0, "znear": 0.1}})");
  g.node(R"("camera": 0)");
  g.scenes = R"([{"nodes": [0, 1]}])";
  expect_error(g.write_gltf(dir.path, "yfov"), "yfov");
  g.cameras[0] = R"({"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 1, "zfar": 0.5}})";
  expect_error(g.write_gltf(dir.path, "ortho"), "zfar");
}

}  // namespace
}  // namespace specula
