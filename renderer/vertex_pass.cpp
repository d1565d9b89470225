// The vertex pass (see renderer/vertex_pass.h), eight vertices at a time in lanes, the last < 8
// (and, for the interleaved stores, one more) one at a time with glm.
//
// The lanes compute every value in glm's association order, so both paths give the same bits
// (the build has -ffp-contract=off): mat4 * vec4 is, per row r, (m[0][r]x + m[1][r]y) +
// (m[2][r]z + m[3][r]w), with w = 1 here (m[3][r] * 1 is m[3][r] exactly); mat3 * vec3 is
// (m[0][r]x + m[1][r]y) + m[2][r]z. Bounds widen as glm::min(lo, w) = w < lo ? w : lo and
// glm::max(hi, w) = hi < w ? w : hi (a NaN coordinate never widens them).
//
// Memory: positions and normals are read 24 floats (eight vec3) at a time and deinterleaved in
// registers, clip positions written as eight vec4 records, never gathered or scattered.
#include "renderer/vertex_pass.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <cmath>
#include <cstring>

#include "shading/lanes.h"

namespace specula {

InstanceTransform instance_transform(const glm::mat4& world, const glm::mat4& clip_matrix) {
  return {world, clip_matrix, glm::inverseTranspose(glm::mat3(world))};
}

void size_instance_vertices(const Mesh& mesh, const VaryingLayout& layout, InstanceVertices& out) {
  const size_t count = mesh.positions.size();
  out.clip.resize(count);
  out.varyings.resize(count * layout.count);
}

namespace {

// A bitangent sign factor: a mirroring world matrix flips the bitangent N x T.
float mirror_sign(const glm::mat4& world) {
  return glm::determinant(glm::mat3(world)) < 0.0f ? -1.0f : 1.0f;
}

// One vertex with glm: the reference the lanes reproduce, and the path of a range's tail.
void transform_vertex(const Mesh& mesh, const InstanceTransform& transform, const VaryingLayout& layout,
                      float mirror, std::size_t v, InstanceVertices& out, glm::vec3& lo, glm::vec3& hi) {
  const glm::mat4& world = transform.world;
  const glm::vec4 p(mesh.positions[v], 1.0f);
  out.clip[v] = transform.clip_matrix * p;
  float* o = &out.varyings[v * static_cast<size_t>(layout.count)];
  const glm::vec3 w = glm::vec3(world * p);
  lo = glm::min(lo, w);
  hi = glm::max(hi, w);
  const glm::vec3 n = transform.normal_matrix * mesh.normals[v];
  if (layout.position >= 0)
    o[layout.position + 0] = w.x, o[layout.position + 1] = w.y, o[layout.position + 2] = w.z;
  o[layout.normal + 0] = n.x, o[layout.normal + 1] = n.y, o[layout.normal + 2] = n.z;
  if (layout.color >= 0) {
    const glm::vec4 c = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v];
    o[layout.color + 0] = c.r, o[layout.color + 1] = c.g, o[layout.color + 2] = c.b,
    o[layout.color + 3] = c.a;
  }
  if (layout.uv0 >= 0) {
    const glm::vec2 uv = mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[v];
    o[layout.uv0 + 0] = uv.x, o[layout.uv0 + 1] = uv.y;
  }
  if (layout.uv1 >= 0) {
    const glm::vec2 uv = mesh.uvs1.empty() ? glm::vec2(0.0f) : mesh.uvs1[v];
    o[layout.uv1 + 0] = uv.x, o[layout.uv1 + 1] = uv.y;
  }
  if (layout.tangent >= 0) {
    // Tangents transform with the model matrix (they lie in the surface), w is the sign.
    const glm::vec4 t = mesh.tangents.empty() ? glm::vec4(1.0f, 0.0f, 0.0f, 1.0f) : mesh.tangents[v];
    const glm::vec3 tw = glm::mat3(world) * glm::vec3(t);
    o[layout.tangent + 0] = tw.x, o[layout.tangent + 1] = tw.y, o[layout.tangent + 2] = tw.z,
    o[layout.tangent + 3] = t.w * mirror;
  }
}

// A matrix's entries in lanes, c[column][row] as glm indexes them (zero outside a mat3).
struct LaneMatrix {
  F8 c[4][4];
  template <glm::length_t C, glm::length_t R>
  explicit LaneMatrix(const glm::mat<C, R, float, glm::defaultp>& m) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) c[i][j] = F8(i < C && j < R ? m[i][j] : 0.0f);
  }
  // Row r of this * (x, y, z, 1) and of mat3(this) * (x, y, z), in glm's order.
  F8 affine_row(int r, F8 x, F8 y, F8 z) const { return (c[0][r] * x + c[1][r] * y) + (c[2][r] * z + c[3][r]); }
  F8 linear_row(int r, F8 x, F8 y, F8 z) const { return (c[0][r] * x + c[1][r] * y) + c[2][r] * z; }
};

// The interleaved varyings of eight vertices are written as eight-float rows from a transpose of
// their fields; a vertex's row may run past its record into the next ones, which later rows
// overwrite: the last vertex's runs past the block, by up to 7 floats.
constexpr int kMaxLaneVaryings = 24;  // three transposes of eight fields

// Vertices past a block that its stores may write (and that the caller writes afterwards).
int vertices_overwritten_past_block(const VaryingLayout& layout) {
  if (layout.count == 3) return 0;  // the normal alone: exact 3-float records
  const int groups = (layout.count + 7) / 8, floats_past = 8 * groups - layout.count;
  return (floats_past + layout.count - 1) / layout.count;
}

// Folds the eight lanes of a coordinate's running minimum (or maximum) into `r`, giving the value
// the one-at-a-time loop reaches. That loop keeps the first of equal values, so the fold is exact
// unless the lanes holding the extreme differ in bits (+0 and -0): then it returns false.
bool fold_lanes(F8 lanes, bool is_min, float& r) {
  for (int k = 0; k < 8; ++k)
    if (is_min ? lanes[k] < r : r < lanes[k]) r = lanes[k];
  for (int k = 0; k < 8; ++k)
    if (lanes[k] == r && std::signbit(lanes[k]) != std::signbit(r)) return false;
  return true;
}

// Vertices [begin, end) eight at a time; returns the first vertex not transformed, leaving at
// least vertices_overwritten_past_block and at most 7 more than that to the caller.
std::size_t transform_blocks(const Mesh& mesh, const InstanceTransform& transform, const VaryingLayout& layout,
                             float mirror, std::size_t begin, std::size_t end, InstanceVertices& out,
                             glm::vec3& lo, glm::vec3& hi) {
  const std::size_t margin = 8 + static_cast<std::size_t>(vertices_overwritten_past_block(layout));
  if (layout.count > kMaxLaneVaryings || end - begin < margin) return begin;
  const LaneMatrix clip_m(transform.clip_matrix), world_m(transform.world), normal_m(transform.normal_matrix);
  const int count = layout.count, groups = (count + 7) / 8;
  const float* positions = reinterpret_cast<const float*>(mesh.positions.data());
  const float* normals = reinterpret_cast<const float*>(mesh.normals.data());
  const float* tangents = mesh.tangents.empty() ? nullptr : reinterpret_cast<const float*>(mesh.tangents.data());
  const glm::vec4* colors = mesh.colors.empty() ? nullptr : mesh.colors.data();
  const glm::vec2* uvs[2] = {mesh.uvs.empty() ? nullptr : mesh.uvs.data(),
                             mesh.uvs1.empty() ? nullptr : mesh.uvs1.data()};
  const int uv_offset[2] = {layout.uv0, layout.uv1};
  const glm::vec3 lo_before = lo, hi_before = hi;
  F8 lo8[3], hi8[3];
  for (int r = 0; r < 3; ++r) lo8[r] = F8(lo[r]), hi8[r] = F8(hi[r]);
  // The fields of eight vertices, layout.count of them (colour and uvs are copied per vertex
  // after the rows are written), zero beyond.
  F8 fields[kMaxLaneVaryings];
  for (F8& f : fields) f = F8::zero();
  std::size_t v = begin;
  for (; end - v >= margin; v += 8) {
    F8 p[3], n[3], c[4], w[3];
    load_records3(positions + 3 * v, p);
    for (int r = 0; r < 4; ++r) c[r] = clip_m.affine_row(r, p[0], p[1], p[2]);
    store_records4(reinterpret_cast<float*>(out.clip.data() + v), c);
    for (int r = 0; r < 3; ++r) {
      w[r] = world_m.affine_row(r, p[0], p[1], p[2]);
      lo8[r] = min(w[r], lo8[r]);
      hi8[r] = max(w[r], hi8[r]);
    }
    load_records3(normals + 3 * v, p);
    for (int r = 0; r < 3; ++r) n[r] = normal_m.linear_row(r, p[0], p[1], p[2]);
    float* o = out.varyings.data() + v * static_cast<std::size_t>(count);
    if (count == 3) {
      store_records3(o, n);
      continue;
    }
    if (layout.position >= 0)
      for (int r = 0; r < 3; ++r) fields[layout.position + r] = w[r];
    for (int r = 0; r < 3; ++r) fields[layout.normal + r] = n[r];
    if (layout.tangent >= 0) {
      F8 t[4] = {F8(1.0f), F8(0.0f), F8(0.0f), F8(1.0f)};
      if (tangents != nullptr) load_records4(tangents + 4 * v, t);
      for (int r = 0; r < 3; ++r) fields[layout.tangent + r] = world_m.linear_row(r, t[0], t[1], t[2]);
      fields[layout.tangent + 3] = t[3] * F8(mirror);
    }
    F8 rows[kMaxLaneVaryings / 8][8];
    for (int g = 0; g < groups; ++g) {
      for (int k = 0; k < 8; ++k) rows[g][k] = fields[8 * g + k];
      transpose8(rows[g]);
    }
    for (int k = 0; k < 8; ++k)
      for (int g = 0; g < groups; ++g) rows[g][k].storeu(o + k * count + 8 * g);
    for (int k = 0; k < 8; ++k) {
      float* ok = o + k * count;
      if (layout.color >= 0) {
        const glm::vec4 col = colors != nullptr ? colors[v + k] : glm::vec4(1.0f);
        std::memcpy(ok + layout.color, &col, sizeof col);
      }
      for (int s = 0; s < 2; ++s)
        if (uv_offset[s] >= 0) {
          const glm::vec2 uv = uvs[s] != nullptr ? uvs[s][v + k] : glm::vec2(0.0f);
          std::memcpy(ok + uv_offset[s], &uv, sizeof uv);
        }
    }
  }
  for (int r = 0; r < 3; ++r)
    if (!fold_lanes(lo8[r], true, lo[r]) || !fold_lanes(hi8[r], false, hi[r])) {
      // Signed zeros at the extreme: which came first decides, so fold this coordinate in order.
      lo[r] = lo_before[r], hi[r] = hi_before[r];
      for (std::size_t u = begin; u < v; ++u) {
        const float x = glm::vec3(transform.world * glm::vec4(mesh.positions[u], 1.0f))[r];
        lo[r] = glm::min(lo[r], x);
        hi[r] = glm::max(hi[r], x);
      }
    }
  return v;
}

}  // namespace

void transform_vertices(const Mesh& mesh, const InstanceTransform& transform,
                        const VaryingLayout& layout, std::size_t begin, std::size_t end,
                        InstanceVertices& out, Bounds& bounds) {
  const float mirror = mirror_sign(transform.world);
  glm::vec3 lo = bounds.min, hi = bounds.max;
  std::size_t v = begin < end ? transform_blocks(mesh, transform, layout, mirror, begin, end, out, lo, hi) : end;
  for (; v < end; ++v) transform_vertex(mesh, transform, layout, mirror, v, out, lo, hi);
  bounds.min = lo, bounds.max = hi;
}

}  // namespace specula
