// Writes small glTF files for tests, in code: a binary buffer built from typed arrays, buffer
// views and accessors, and the JSON around them, so each test states exactly what it feeds the
// importer (valid features and malformed variants alike).
#pragma once

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace specula::test {

inline void write_bytes(const std::filesystem::path& file, const void* data, size_t size) {
  std::ofstream out(file, std::ios::binary);
  out.write(static_cast<const char*>(data), std::streamsize(size));
}
inline void write_text(const std::filesystem::path& file, const std::string& text) {
  write_bytes(file, text.data(), text.size());
}

inline std::string base64(const std::vector<uint8_t>& data) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    const uint32_t b0 = data[i], b1 = i + 1 < data.size() ? data[i + 1] : 0,
                   b2 = i + 2 < data.size() ? data[i + 2] : 0;
    const uint32_t v = b0 << 16 | b1 << 8 | b2;
    out += digits[v >> 18 & 63];
    out += digits[v >> 12 & 63];
    out += i + 1 < data.size() ? digits[v >> 6 & 63] : '=';
    out += i + 2 < data.size() ? digits[v & 63] : '=';
  }
  return out;
}

// Component type codes (glTF 2.0 accessor.componentType).
enum : int { kU8 = 5121, kU16 = 5123, kU32 = 5125, kF32 = 5126, kI8 = 5120 };

struct GltfBuilder {
  std::vector<uint8_t> bin;
  std::vector<std::string> views, accessors, meshes, nodes, materials, cameras, lights;
  std::string scenes = R"([{"nodes": [0]}])";
  std::string extra_top_level;  // e.g. R"("extensionsRequired": ["X"],)"

  // Appends raw values (4-byte aligned) and a bufferView over them; returns the view index.
  template <class T>
  int view(const std::vector<T>& values, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(bin.data() + offset, values.data(), values.size() * sizeof(T));
    std::string v = R"({"buffer": 0, "byteOffset": )" + std::to_string(offset) +
                    R"(, "byteLength": )" + std::to_string(values.size() * sizeof(T));
    if (stride) v += R"(, "byteStride": )" + std::to_string(stride);
    views.push_back(v + "}");
    return int(views.size()) - 1;
  }
  // Returns the accessor index. `extra` is appended inside the object (e.g. R"(, "normalized": true)").
  int accessor(int view_index, int component_type, size_t count, const char* type,
               const std::string& extra = "", size_t byte_offset = 0) {
    std::string a = "{";
    if (view_index >= 0) a += R"("bufferView": )" + std::to_string(view_index) + ", ";
    a += R"("byteOffset": )" + std::to_string(byte_offset) + R"(, "componentType": )" +
         std::to_string(component_type) + R"(, "count": )" + std::to_string(count) +
         R"(, "type": ")" + type + "\"" + extra + "}";
    accessors.push_back(a);
    return int(accessors.size()) - 1;
  }
  int positions(const std::vector<glm::vec3>& p) {
    std::vector<float> f;
    for (const glm::vec3& v : p) f.insert(f.end(), {v.x, v.y, v.z});
    return accessor(view(f), kF32, p.size(), "VEC3");
  }
  // One mesh with one primitive; `primitive` is the JSON body inside the primitive's braces.
  int mesh(const std::string& primitive) {
    meshes.push_back(R"({"primitives": [{)" + primitive + "}]}");
    return int(meshes.size()) - 1;
  }
  int node(const std::string& body) {
    nodes.push_back("{" + body + "}");
    return int(nodes.size()) - 1;
  }

  static std::string list(const std::vector<std::string>& items) {
    std::string s = "[";
    for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
    return s + "]";
  }
  // The JSON with the buffer given by `buffer_uri` ("" for a GLB's BIN chunk).
  std::string json(const std::string& buffer_uri) const {
    std::string buffer = R"({"byteLength": )" + std::to_string(bin.size());
    if (!buffer_uri.empty()) buffer += R"(, "uri": ")" + buffer_uri + "\"";
    buffer += "}";
    std::string s = R"({"asset": {"version": "2.0"}, )" + extra_top_level;
    s += R"("scene": 0, "scenes": )" + scenes + R"(, "nodes": )" + list(nodes);
    s += R"(, "meshes": )" + list(meshes) + R"(, "accessors": )" + list(accessors);
    s += R"(, "bufferViews": )" + list(views) + R"(, "buffers": [)" + buffer + "]";
    if (!materials.empty()) s += R"(, "materials": )" + list(materials);
    if (!cameras.empty()) s += R"(, "cameras": )" + list(cameras);
    if (!lights.empty())
      s += R"(, "extensionsUsed": ["KHR_lights_punctual"], "extensions": {"KHR_lights_punctual": {"lights": )" +
           list(lights) + "}}";
    return s + "}";
  }
  // Writes name.gltf and name.bin into `dir`; returns the .gltf path.
  std::filesystem::path write_gltf(const std::filesystem::path& dir, const std::string& name) const {
    write_bytes(dir / (name + ".bin"), bin.data(), bin.size());
    write_text(dir / (name + ".gltf"), json(name + ".bin"));
    return dir / (name + ".gltf");
  }
  std::filesystem::path write_data_uri(const std::filesystem::path& dir, const std::string& name) const {
    write_text(dir / (name + ".gltf"), json("data:application/octet-stream;base64," + base64(bin)));
    return dir / (name + ".gltf");
  }
  // GLB bytes: 12-byte header, JSON chunk (space-padded), BIN chunk (zero-padded).
  std::vector<uint8_t> glb() const {
    std::string j = json("");
    while (j.size() % 4) j += ' ';
    std::vector<uint8_t> b = bin;
    while (b.size() % 4) b.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    u32(0x46546C67);
    u32(2);
    u32(uint32_t(12 + 8 + j.size() + 8 + b.size()));
    u32(uint32_t(j.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), j.begin(), j.end());
    u32(uint32_t(b.size()));
    u32(0x004E4942);
    out.insert(out.end(), b.begin(), b.end());
    return out;
  }
};

// The smallest valid file: one triangle in the z = 0 plane, u16 indices, no normals.
inline GltfBuilder one_triangle() {
  GltfBuilder g;
  const int pos = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const int idx = g.accessor(g.view(std::vector<uint16_t>{0, 1, 2}), kU16, 3, "SCALAR");
  g.mesh(R"("attributes": {"POSITION": )" + std::to_string(pos) + R"(}, "indices": )" + std::to_string(idx));
  g.node(R"("mesh": 0)");
  return g;
}

}  // namespace specula::test
