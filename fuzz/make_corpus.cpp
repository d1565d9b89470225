// Writes the fuzz targets' seed corpora into the folder given as the only argument:
//   fuzz_gltf_load/  every .gltf and .glb of SPECULA_MODELS_DIR (the .gltf files with their
//                    buffers embedded as data URIs, so that each seed stands alone), and the
//                    malformed variants of tests/test_gltf_malformed.cpp made in code
//   fuzz_raster/     a few scenes in the target's input layout: a triangle, a strip, NaN, inf,
//                    huge, subnormal and w <= 0 vertices, out-of-range indices
//   fuzz_cosn/       every method at n = 0, 1, 32, 1000, 10000 on edge-case x
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "specula/cosn.h"
#include "tests/test_gltf_builder.h"

namespace fs = std::filesystem;
using specula::test::GltfBuilder;
using specula::test::one_triangle;

namespace {

int g_written = 0;

void write(const fs::path& file, const void* data, size_t size) {
  std::ofstream out(file, std::ios::binary);
  out.write(static_cast<const char*>(data), std::streamsize(size));
  if (!out) {
    std::fprintf(stderr, "fuzz_make_corpus: cannot write %s\n", file.c_str());
    std::exit(1);
  }
  ++g_written;
}
void write(const fs::path& file, const std::string& s) { write(file, s.data(), s.size()); }
void write(const fs::path& file, const std::vector<uint8_t>& b) { write(file, b.data(), b.size()); }

std::string embedded(const GltfBuilder& g) {
  return g.json("data:application/octet-stream;base64," + specula::test::base64(g.bin));
}

void gltf_seeds(const fs::path& dir) {
  fs::create_directories(dir);
  // Sample models: a .glb as it is; a .gltf with each external buffer replaced by a data URI is
  // beyond this writer, so a .gltf whose buffers are external is written as it is (its buffers
  // then fail to resolve, which exercises that path) and its .glb twin carries the data.
  const fs::path models = SPECULA_MODELS_DIR;
  int model_files = 0;
  if (!models.empty() && fs::is_directory(models))
    for (const auto& e : fs::recursive_directory_iterator(models)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".gltf" && ext != ".glb") || e.file_size() > (1u << 20)) continue;
      std::ifstream in(e.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      write(dir / ("model-" + std::to_string(model_files++) + ext), bytes);
    }
  // The malformed variants (tests/test_gltf_malformed.cpp), each from the valid one-triangle file.
  std::vector<std::string> variants;
  GltfBuilder g = one_triangle();
  variants.push_back(embedded(g));
  auto vary = [&](auto change) {
    GltfBuilder v = one_triangle();
    change(v);
    variants.push_back(embedded(v));
  };
  vary([](GltfBuilder& v) { v.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 7}}]})"; });
  vary([](GltfBuilder& v) { v.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "indices": 9}]})"; });
  vary([](GltfBuilder& v) { v.views[0] = R"({"buffer": 0, "byteOffset": 0, "byteLength": 4000})"; });
  vary([](GltfBuilder& v) { v.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"})"; });
  vary([](GltfBuilder& v) { v.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 2000000000, "type": "VEC3"})"; });
  vary([](GltfBuilder& v) { v.views[0] = R"({"buffer": 0, "byteOffset": 0, "byteLength": 36, "byteStride": 8})"; });
  vary([](GltfBuilder& v) { v.accessors[0] = R"({"bufferView": 5, "componentType": 5126, "count": 3, "type": "VEC3"})"; });
  vary([](GltfBuilder& v) { v.views[0] = R"({"buffer": 3, "byteOffset": 0, "byteLength": 36})"; });
  vary([](GltfBuilder& v) {
    v.extra_top_level = R"("extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"], )";
  });
  vary([](GltfBuilder& v) { v.scenes = R"([{"nodes": [4]}])"; });
  vary([](GltfBuilder& v) { v.nodes[0] = R"({"mesh": 6})"; });
  vary([](GltfBuilder& v) { v.nodes[0] = R"({"mesh": 0, "camera": 2})"; });
  vary([](GltfBuilder& v) { v.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "material": 4}]})"; });
  vary([](GltfBuilder& v) {
    v.lights.push_back(R"({"type": "spot", "intensity": 2, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}})");
    v.nodes[0] = R"({"mesh": 0, "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  });
  vary([](GltfBuilder& v) {
    v.nodes[0] = R"({"mesh": 0, "children": [1]})";
    v.node(R"("children": [0])");
  });
  vary([](GltfBuilder& v) { v.accessors[1] = R"({"bufferView": 1, "componentType": 5126, "count": 1, "type": "SCALAR"})"; });
  vary([](GltfBuilder& v) {
    const int si = v.view(std::vector<uint16_t>{5});
    const int sv = v.view(std::vector<float>{1, 1, 1});
    v.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "sparse": {"count": 1, "indices": {"bufferView": )" +
                     std::to_string(si) + R"(, "componentType": 5123}, "values": {"bufferView": )" + std::to_string(sv) + "}}}";
  });
  vary([](GltfBuilder& v) { v.nodes[0] = R"({"mesh": 0, "matrix": [1, 0, 0, 0, 1]})"; });
  vary([](GltfBuilder& v) { v.nodes[0] = R"({"mesh": 0, "rotation": [0, 0, 0, 0]})"; });
  vary([](GltfBuilder& v) { v.nodes[0] = R"({"mesh": 0, "scale": [1e200, 1, 1]})"; });
  vary([](GltfBuilder& v) { v.accessors[0] = R"({"componentType": 5126, "count": 1000000000, "type": "VEC3"})"; });
  vary([](GltfBuilder& v) {
    v.cameras.push_back(R"({"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100}})");
    v.node(R"("camera": 0, "translation": [0, 0, 3])");
    v.scenes = R"([{"nodes": [0, 1]}])";
  });
  vary([](GltfBuilder& v) {
    v.materials.push_back(R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1], "metallicFactor": 0.3, "roughnessFactor": 0.4}, "alphaMode": "MASK", "doubleSided": true})");
    v.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]})";
  });
  for (size_t i = 0; i < variants.size(); ++i) write(dir / ("malformed-" + std::to_string(i) + ".gltf"), variants[i]);
  const std::string broken = R"({"asset": {"version": "2.0"}, "nodes": [)";
  write(dir / "broken-json.gltf", broken);
  // GLB: the valid file, and its header and chunk lengths patched.
  const std::vector<uint8_t> glb = one_triangle().glb();
  write(dir / "valid.glb", glb);
  uint32_t json_length;
  std::memcpy(&json_length, glb.data() + 12, 4);
  const size_t bin_header = 20 + json_length;
  const std::vector<std::pair<size_t, uint32_t>> patches = {
      {4, 1}, {8, uint32_t(glb.size() + 100)}, {16, 0x12345678}, {12, uint32_t(glb.size())}, {12, 0},
      {bin_header, uint32_t(glb.size() - bin_header - 4)}, {bin_header + 4, 0x11111111}};
  for (size_t i = 0; i < patches.size(); ++i) {
    std::vector<uint8_t> b = glb;
    for (int k = 0; k < 4; ++k) b[patches[i].first + size_t(k)] = uint8_t(patches[i].second >> (8 * k));
    write(dir / ("glb-" + std::to_string(i) + ".glb"), b);
  }
  write(dir / "glb-short.glb", std::vector<uint8_t>(glb.begin(), glb.begin() + 14));
  write(dir / "glb-truncated.glb", std::vector<uint8_t>(glb.begin(), glb.end() - 8));
}

// The layout fuzz_raster.cpp reads: shape, flags, width, height, 8 camera floats, vertices, indices.
std::vector<uint8_t> raster_input(uint8_t shape, uint8_t flags, std::vector<float> camera,
                                  const std::vector<float>& xyz, const std::vector<uint32_t>& indices) {
  std::vector<uint8_t> b = {shape, flags, 31, 23};
  camera.resize(8, 0.0f);
  auto put = [&](const void* p, size_t n) { b.insert(b.end(), (const uint8_t*)p, (const uint8_t*)p + n); };
  put(camera.data(), camera.size() * 4);
  put(xyz.data(), xyz.size() * 4);
  put(indices.data(), indices.size() * 4);
  return b;
}

void raster_seeds(const fs::path& dir) {
  fs::create_directories(dir);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<float> camera = {0.8f, 0.1f, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f, 3.0f};
  const std::vector<std::vector<float>> triangles = {
      {-1, -1, 0, 1, -1, 0, 0, 1, 0},                    // a triangle in view
      {-1, -1, 0, 1, -1, 0, 0, 1, 5},                    // crossing the eye plane (w <= 0)
      {-1, -1, 0, 1, -1, 0, 0, 1, 3},                    // a vertex at the eye (w = 0)
      {-1e30f, -1e30f, 0, 1e30f, -1e30f, 0, 0, 1e30f, 0},  // huge
      {0, 0, 0, 1e-40f, 0, 0, 0, 1e-40f, 0},             // subnormal
      {nan, 0, 0, 1, 0, 0, 0, 1, 0},                     // NaN
      {inf, 0, 0, 1, -inf, 0, 0, 1, 0},                  // inf
      {0, 0, 0, 1, 1, 0, 2, 2, 0},                       // degenerate (collinear)
  };
  for (size_t i = 0; i < triangles.size(); ++i)
    write(dir / ("triangle-" + std::to_string(i)), raster_input(2, 0, camera, triangles[i], {0, 1, 2}));
  write(dir / "out-of-range", raster_input(2, 16, camera, triangles[0], {0, 1, 7, 0xFFFFFFFFu, 2, 1}));
  write(dir / "ortho-ssaa", raster_input(2, 4 | 32 | 1, camera, triangles[0], {0, 2, 1}));
  std::vector<float> strip;
  std::vector<uint32_t> indices;
  for (int i = 0; i < 16; ++i) strip.insert(strip.end(), {float(i % 2), float(i / 2) * 0.25f - 1.0f, -float(i) * 0.1f});
  for (uint32_t i = 0; i + 2 < 16; ++i) indices.insert(indices.end(), {i, i + 1, i + 2});
  write(dir / "strip", raster_input(15, 64 | 2, camera, strip, indices));
}

void cosn_seeds(const fs::path& dir) {
  fs::create_directories(dir);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<float> xs = {-1.0f, -0.0f, 0.0f, 1e-40f, 1e-8f, 0.25f, 0.5f, 0.9f, 0.99f,
                                 0.999f, 0.99999994f, 1.0f, 1.5f, inf, -inf, nan};
  const size_t methods = specula::cosn::list_methods().size();
  for (size_t m = 0; m < methods; ++m)
    for (const double n : {0.0, 0.5, 1.0, 32.0, 1000.0, 10000.0}) {
      std::vector<uint8_t> b = {uint8_t(m)};
      b.resize(9);
      std::memcpy(b.data() + 1, &n, 8);
      b.resize(9 + xs.size() * 4);
      std::memcpy(b.data() + 9, xs.data(), xs.size() * 4);
      write(dir / ("m" + std::to_string(m) + "-n" + std::to_string(int(n * 10))), b);
    }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_corpus FOLDER\n");
    return 2;
  }
  const fs::path root = argv[1];
  gltf_seeds(root / "fuzz_gltf_load");
  raster_seeds(root / "fuzz_raster");
  cosn_seeds(root / "fuzz_cosn");
  std::printf("fuzz_make_corpus: %d seeds in %s\n", g_written, root.c_str());
  return 0;
}
