// transform_vertices (eight vertices at a time in lanes, a glm tail) gives bit for bit what the
// one-vertex-at-a-time glm loop below gives: clip positions, every varying of every layout (with
// and without world position, colours, uv sets, tangents; empty optional arrays take their
// defaults), under a plain and a mirroring world matrix, over ranges with odd ends, shorter than
// a block and empty; bounds equal too, also where +0 and -0 both reach an extreme. Nothing outside
// [begin, end) is written.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "renderer/scene_shader.h"
#include "renderer/vertex_pass.h"

namespace specula::test {
namespace {

// The reference: the vertex pass written as the plain glm loop, one vertex at a time.
void reference_pass(const Mesh& mesh, const InstanceTransform& t, const VaryingLayout& layout,
                    size_t begin, size_t end, InstanceVertices& out, Bounds& bounds) {
  const float mirror = glm::determinant(glm::mat3(t.world)) < 0.0f ? -1.0f : 1.0f;
  for (size_t v = begin; v < end; ++v) {
    const glm::vec4 p(mesh.positions[v], 1.0f);
    out.clip[v] = t.clip_matrix * p;
    float* o = &out.varyings[v * layout.count];
    const glm::vec3 w = glm::vec3(t.world * p);
    bounds.min = glm::min(bounds.min, w);
    bounds.max = glm::max(bounds.max, w);
    const glm::vec3 n = t.normal_matrix * mesh.normals[v];
    auto put = [&](int at, const float* x, int k) {
      if (at >= 0) std::memcpy(o + at, x, sizeof(float) * k);
    };
    put(layout.position, &w.x, 3);
    put(layout.normal, &n.x, 3);
    const glm::vec4 c = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v];
    put(layout.color, &c.x, 4);
    const glm::vec2 uv0 = mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[v];
    const glm::vec2 uv1 = mesh.uvs1.empty() ? glm::vec2(0.0f) : mesh.uvs1[v];
    put(layout.uv0, &uv0.x, 2);
    put(layout.uv1, &uv1.x, 2);
    const glm::vec4 tan = mesh.tangents.empty() ? glm::vec4(1.0f, 0.0f, 0.0f, 1.0f) : mesh.tangents[v];
    const glm::vec3 tw = glm::mat3(t.world) * glm::vec3(tan);
    const glm::vec4 tangent(tw, tan.w * mirror);
    put(layout.tangent, &tangent.x, 4);
  }
}

Mesh random_mesh(size_t count, bool optional_arrays, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  Mesh m;
  for (size_t i = 0; i < count; ++i) {
    m.positions.emplace_back(u(rng), u(rng), u(rng));
    m.normals.emplace_back(u(rng), u(rng), u(rng));
    if (!optional_arrays) continue;
    m.colors.emplace_back(u(rng), u(rng), u(rng), u(rng));
    m.uvs.emplace_back(u(rng), u(rng));
    m.uvs1.emplace_back(u(rng), u(rng));
    m.tangents.emplace_back(u(rng), u(rng), u(rng), i % 3 == 0 ? -1.0f : 1.0f);
  }
  return m;
}

// Every layout varying_layout makes: 2 x 2 x 2^3.
std::vector<VaryingLayout> all_layouts() {
  std::vector<VaryingLayout> layouts;
  for (int bits = 0; bits < 32; ++bits)
    layouts.push_back(varying_layout(bits & 1, bits & 2, TextureNeeds{(bits & 4) != 0, (bits & 8) != 0, (bits & 16) != 0}));
  return layouts;
}

InstanceTransform some_transform(bool mirroring) {
  glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -1.7f, 2.1f));
  world = glm::rotate(world, 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f)));
  world = glm::scale(world, mirroring ? glm::vec3(1.3f, -0.6f, 2.2f) : glm::vec3(1.3f, 0.6f, 2.2f));
  const glm::mat4 clip = glm::perspective(0.9f, 1.6f, 0.1f, 100.0f) *
                         glm::lookAt(glm::vec3(4.0f, 3.0f, 9.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  return instance_transform(world, clip * world);
}

// Sized and filled with a sentinel, so that writes outside a range show.
InstanceVertices sentinel_vertices(const Mesh& mesh, const VaryingLayout& layout) {
  InstanceVertices v;
  size_instance_vertices(mesh, layout, v);
  std::fill(v.clip.begin(), v.clip.end(), glm::vec4(-123.0f));
  std::fill(v.varyings.begin(), v.varyings.end(), -321.0f);
  return v;
}

void expect_same_bits(const InstanceVertices& a, const InstanceVertices& b, const Bounds& ba,
                      const Bounds& bb, const std::string& what) {
  ASSERT_EQ(a.clip.size(), b.clip.size());
  ASSERT_EQ(a.varyings.size(), b.varyings.size());
  for (size_t i = 0; i < a.clip.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.clip[i], &b.clip[i], sizeof(glm::vec4)), 0) << what << " clip of vertex " << i;
  for (size_t i = 0; i < a.varyings.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.varyings[i], &b.varyings[i], sizeof(float)), 0) << what << " varying float " << i;
  EXPECT_EQ(std::memcmp(&ba, &bb, sizeof(Bounds)), 0) << what << " bounds";
}

void check(const Mesh& mesh, const InstanceTransform& t, const VaryingLayout& layout, size_t begin,
           size_t end, const Bounds& start, const std::string& what) {
  InstanceVertices lanes = sentinel_vertices(mesh, layout), reference = sentinel_vertices(mesh, layout);
  Bounds lane_bounds = start, reference_bounds = start;
  transform_vertices(mesh, t, layout, begin, end, lanes, lane_bounds);
  reference_pass(mesh, t, layout, begin, end, reference, reference_bounds);
  expect_same_bits(lanes, reference, lane_bounds, reference_bounds,
                   what + " layout count " + std::to_string(layout.count) + " range [" +
                       std::to_string(begin) + ", " + std::to_string(end) + ")");
}

TEST(VertexPass, LanesGiveTheBitsOfTheGlmLoopForEveryLayoutAndRange) {
  const size_t n = 203;
  const std::pair<size_t, size_t> ranges[] = {{0, n}, {3, n - 5}, {1, 2}, {7, 14}, {5, 13}, {5, 14},
                                              {8, 24}, {9, 26}, {17, 17}, {0, 0}, {n, n}, {190, n}};
  for (bool optional_arrays : {true, false}) {
    const Mesh mesh = random_mesh(n, optional_arrays, optional_arrays ? 1u : 2u);
    for (bool mirroring : {false, true}) {
      const InstanceTransform t = some_transform(mirroring);
      for (const VaryingLayout& layout : all_layouts())
        for (const auto& [b, e] : ranges)
          check(mesh, t, layout, b, e, Bounds{},
                std::string(optional_arrays ? "with" : "without") + " optional arrays," +
                    (mirroring ? " mirroring," : ""));
    }
  }
}

TEST(VertexPass, BoundsKeepTheFirstOfSignedZerosAtAnExtreme) {
  // World x = (x + 0*y) + (0*z + -0): -0 for x = -0 with y, z < 0, +0 for x = +0. The earliest
  // zero decides, in whichever lane it falls; a bound already at a zero keeps its own.
  glm::mat4 world(1.0f);
  world[3] = glm::vec4(-0.0f, -0.0f, -0.0f, 1.0f);
  const InstanceTransform t = instance_transform(world, world);
  for (int first_zero = 0; first_zero < 20; ++first_zero)
    for (int second_zero = first_zero + 1; second_zero < 24; second_zero += 3)
      for (bool negative_first : {false, true}) {
        Mesh mesh = random_mesh(40, false, 3u);
        for (glm::vec3& p : mesh.positions) p = glm::vec3(std::abs(p.x) + 0.5f, -1.0f, -1.0f);
        mesh.positions[first_zero].x = negative_first ? -0.0f : 0.0f;
        mesh.positions[second_zero].x = negative_first ? 0.0f : -0.0f;
        // Also as the maximum: the same zeros with every other x negative.
        Mesh mirrored = mesh;
        for (glm::vec3& p : mirrored.positions)
          if (p.x != 0.0f) p.x = -p.x;
        for (const VaryingLayout& layout : {varying_layout(true, false), varying_layout(false, true)}) {
          check(mesh, t, layout, 0, 40, Bounds{}, "zeros " + std::to_string(first_zero) + ", " + std::to_string(second_zero));
          check(mirrored, t, layout, 0, 40, Bounds{}, "zeros as maximum");
          Bounds at_zero;
          at_zero.min = glm::vec3(0.0f), at_zero.max = glm::vec3(-0.0f);
          check(mesh, t, layout, 0, 40, at_zero, "bounds starting at zero");
          check(mirrored, t, layout, 0, 40, at_zero, "bounds starting at zero, maximum");
        }
      }
}

}  // namespace
}  // namespace specula::test
