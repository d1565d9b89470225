// Every input on which a fuzz target (fuzz/) failed, rebuilt here through the public API, with
// the property the target checks. Each case names the target and what went wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "raster/clip.h"
#include "specula/specula.h"

namespace specula {
namespace {

TEST(FuzzRegressions, ClippingAVertexAtTheEyeAgainstHugeOnesLeavesNoZeroW) {
  // fuzz_raster: a vertex at the eye (w = 0) and two at 1e30 m. Cutting an edge from w = 1e30 to
  // the w plane (2^-20) rounded the cut to w = 0, which the snap turned into NaN, then into an
  // int (undefined behaviour). Expected: the render succeeds, every pixel finite.
  Scene s;
  s.materials.push_back(Material{});
  s.lights.push_back(Light{});
  s.cameras.push_back(Camera{});
  Mesh m;
  m.positions = {{0, 0, 0}, {0, 3, -1e30f}, {-1e30f, 0, 1e30f}};
  m.normals.assign(3, glm::vec3(0, 0, 1));
  m.indices = {0, 1, 2, 0, 2, 1, 1, 0, 2, 1, 2, 0, 2, 0, 1, 2, 1, 0};
  s.meshes.push_back(m);
  s.instances.push_back(Instance{0, glm::mat4(1.0f)});
  Renderer renderer(RendererOptions{1, {}});
  std::vector<float> rgba(32 * 24 * 4);
  const Status st = renderer.render(s, {}, {rgba.data(), 32, 24, 32 * 16, PixelFormat::rgba32f_linear});
  ASSERT_TRUE(st.ok()) << st.error();
  for (float v : rgba) ASSERT_TRUE(std::isfinite(v));
  // The same triangle's clip-space corners (32 x 24 samples, the fuzz camera) straight into the
  // clipper: every vertex it returns has w > 0 and is finite.
  const raster::ClipVolume volume(raster::Viewport{32, 24}, false);
  raster::ClipVertex in[3] = {};
  in[0].position = {-1.77392e30, 0, -1e30, -1e30};
  in[1].position = {0, 0, -0.2, 0};
  in[2].position = {0, 7.09567, 1e30, 1e30};
  unsigned planes = 0;
  for (const raster::ClipVertex& v : in) planes |= volume.outcode(v.position);
  raster::ClipVertex out[raster::kMaxClipVertices];
  const int n = raster::clip_triangle(volume, in, 0, planes, out);
  for (int i = 0; i < n; ++i) {
    EXPECT_GT(out[i].position.w, 0.0) << "vertex " << i << " of " << n;
    EXPECT_TRUE(raster::is_finite(out[i].position)) << "vertex " << i << " of " << n;
  }
}

TEST(FuzzRegressions, ClippingAHugeVertexAgainstTheGuardBandStaysInsideTheSnapRange) {
  // fuzz_raster: clip-space x = -1.2e38 against 1.8e30, cut at the left guard plane: rounding
  // left the cut at x/w = -7e13, far beyond the guard band, whose snap overflowed int (undefined
  // behaviour). Expected: every vertex the clipper returns lies within twice the guard band.
  const raster::ClipVolume volume(raster::Viewport{32, 24}, false);
  raster::ClipVertex in[3] = {};
  in[0].position = {-1.1869711298947758e+38, 1.3937095033611513e-08, 2.8000030517578125, 3};
  in[1].position = {1.7826335054552201e+30, 0, 3.8000030517578125, 4};
  in[2].position = {0, 7.9228154958477965e+29, 3.8000030517578125, 4};
  unsigned planes = 0;
  for (const raster::ClipVertex& v : in) planes |= volume.outcode(v.position);
  raster::ClipVertex out[raster::kMaxClipVertices];
  const int n = raster::clip_triangle(volume, in, 0, planes, out);
  for (int i = 0; i < n; ++i) {
    const double x = out[i].position.x / out[i].position.w, y = out[i].position.y / out[i].position.w;
    EXPECT_TRUE(x >= -2.0 * volume.kx_lo && x <= 2.0 * volume.kx_hi) << "vertex " << i << ": x/w " << x;
    EXPECT_TRUE(y >= -2.0 * volume.ky_hi && y <= 2.0 * volume.ky_lo) << "vertex " << i << ": y/w " << y;
  }
}

TEST(FuzzRegressions, CosnAtATinyPositiveExponentKeepsItsCertifiedBound) {
  // fuzz_cosn: n = 1.6966188177615386e-307 and n = 4.9406564584124654e-324 (positive, 0 as
  // floats). The table method's chord-error search computed slope / n = inf and missed the jump
  // of x^n between 0 and the smallest floats: its certified bound was 2.4e-7 where the error is
  // about 1.
  for (const double n : {1.6966188177615386e-307, 4.9406564584124654e-324, 1e-30, 0.01}) {
    const std::vector<float> xs = {-0.74609375f, -0.0f,  0.0f,  1e-45f,  1.79366203e-43f, 1e-40f,
                                   2.7689837e-38f, 1e-8f, 0.25f, 0.5f,   0.9f,  0.99f,
                                   0.999f,         0.99999994f, 1.0f,  1.5f};
    for (const cosn::MethodInfo& m : cosn::list_methods()) {
      const auto p = cosn::prepare(m.name, n);
      ASSERT_TRUE(p.ok()) << m.name << ": " << p.error();
      std::vector<float> ys(xs.size());
      ASSERT_TRUE(cosn::eval(*p, xs, ys).ok());
      for (size_t i = 0; i < xs.size(); ++i) {
        EXPECT_TRUE(ys[i] >= 0.0f && ys[i] <= 1.0f) << m.name << " x " << xs[i] << ": " << ys[i];
        if (p->bound_kind() == cosn::BoundKind::certified && xs[i] >= 0.0f && xs[i] <= 1.0f) {
          EXPECT_LE(std::abs(double(ys[i]) - cosn::reference(xs[i], p->exponent())), p->bound())
              << m.name << " n " << n << " x " << xs[i] << ": " << ys[i] << " bound " << p->bound();
        }
      }
    }
  }
}

}  // namespace
}  // namespace specula
