// Rasterizer throughput, one thread: triangles of about 10x10, 100x100 and 500x500 pixels
// (right triangles with legs of that many pixels: area = legs^2 / 2) scattered over a 1920x1080
// frame at random depths, facing the camera.
//   BM_DepthOnly/S   setup + binning + rasterization with the reversed-Z depth test (no shader)
//   BM_Attributes3/S the whole frame with three perspective-correct varyings written as colour
//                    (setup, raster, shading in batches of 8, resolve to RGBA8 sRGB)
// Counters: Mtri/s (triangles submitted per second) and Gpix/s (covered pixels per second);
// BM_Attributes3 also each stage's share and ms per frame (setup, raster, shade, resolve: a
// change to one stage shows in its own counter, which the machine's drift moves much less
// than it moves a whole frame's time).
// Peer: Intel Masked Software Occlusion Culling, depth-only, AVX2, one thread: ~16 Mtri/s at
// 10x10 px. Targets: depth-only >= 10 Mtri/s at 10x10 and >= 4 Gpix/s at the larger sizes; three
// attributes >= 6 Mtri/s at 10x10.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "raster/frame.h"

namespace {

using namespace specula;
using namespace specula::raster;

constexpr int kWidth = 1920, kHeight = 1080;

struct Scene {
  std::vector<glm::vec4> positions;
  std::vector<float> varyings;  // 3 per vertex
  std::vector<uint32_t> indices;
  double pixels = 0;  // covered pixels (sum of areas: every triangle is on screen)
};

// About 2.5 screens of pixels per frame, but at least 64 and at most 100000 triangles.
Scene make_scene(int legs) {
  const double area = 0.5 * legs * legs;
  const int count = static_cast<int>(std::clamp(2.5 * kWidth * kHeight / area, 64.0, 100000.0));
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> ux(0.0f, static_cast<float>(kWidth - legs - 1)),
      uy(0.0f, static_cast<float>(kHeight - legs - 1)), uz(-0.9f, 0.9f), uc(0.0f, 1.0f);
  Scene s;
  for (int t = 0; t < count; ++t) {
    const float x = ux(rng), y = uy(rng), z = uz(rng);
    const float px[3] = {x, x, x + legs}, py[3] = {y, y + legs, y};
    for (int k = 0; k < 3; ++k) {
      // Screen (y down) to NDC; this winding is counter-clockwise in NDC: front facing.
      const float nx = 2.0f * px[k] / kWidth - 1.0f, ny = 1.0f - 2.0f * py[k] / kHeight;
      const float w = 1.0f + 0.5f * uc(rng);
      s.positions.push_back(glm::vec4(nx * w, ny * w, z * w, w));
      for (int j = 0; j < 3; ++j) s.varyings.push_back(uc(rng));
      s.indices.push_back(static_cast<uint32_t>(3 * t + k));
    }
  }
  s.pixels = count * area;
  return s;
}

struct ColourShader {
  void shade(const PixelBatch& b, F8 rgb[3]) const {
    rgb[0] = b.varying[0];
    rgb[1] = b.varying[1];
    rgb[2] = b.varying[2];
  }
};

void set_counters(benchmark::State& state, const Scene& s) {
  const double tris = static_cast<double>(s.indices.size() / 3);
  state.counters["Mtri/s"] = benchmark::Counter(tris * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["Gpix/s"] = benchmark::Counter(s.pixels * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tris"] = tris;
}

DrawInput draw_of(const Scene& s) {
  DrawInput d;
  d.positions = s.positions;
  d.varyings = s.varyings;
  d.indices = s.indices;
  return d;
}

// One frame before the timed ones: its prepare() allocates the frame's arrays and faults their
// pages in, which a render loop (Frame::reset keeps the allocations) pays once, not per frame.
// Short runs (bench_ab.sh's 0.2 s) would otherwise spread that over a dozen frames.
template <class Render>
void warm_up(Frame& frame, const Scene& s, Render render, TileWorker& worker) {
  frame.reset();
  frame.add_draw(draw_of(s));
  frame.prepare();
  render();
  worker.reset_stats();
}

void BM_DepthOnly(benchmark::State& state) {
  const Scene s = make_scene(static_cast<int>(state.range(0)));
  FrameDesc desc;
  desc.width = kWidth, desc.height = kHeight;
  TileWorker worker;
  ScopedFlushDenormals ftz;
  double setup = 0;
  Frame frame(desc);
  warm_up(frame, s, [&] { frame.rasterize_tiles(0, frame.num_tiles(), worker); }, worker);
  for (auto _ : state) {
    frame.reset();
    frame.add_draw(draw_of(s));
    frame.prepare();
    frame.rasterize_tiles(0, frame.num_tiles(), worker);
    setup += frame.stats().setup_seconds;
  }
  set_counters(state, s);
  state.counters["setup%"] = 100 * setup / (setup + worker.stats().raster_seconds);
}

void BM_Attributes3(benchmark::State& state) {
  const Scene s = make_scene(static_cast<int>(state.range(0)));
  FrameDesc desc;
  desc.width = kWidth, desc.height = kHeight, desc.num_varyings = 3;
  std::vector<uint32_t> image(static_cast<std::size_t>(kWidth) * kHeight);
  const Target target{Target::Format::rgba8_srgb, image.data(), kWidth * 4};
  TileWorker worker;
  ScopedFlushDenormals ftz;
  double setup = 0;
  Frame frame(desc);
  warm_up(frame, s, [&] { frame.render_tiles(ColourShader{}, target, 0, frame.num_tiles(), worker); },
          worker);
  for (auto _ : state) {
    frame.reset();
    frame.add_draw(draw_of(s));
    frame.prepare();
    frame.render_tiles(ColourShader{}, target, 0, frame.num_tiles(), worker);
    setup += frame.stats().setup_seconds;
  }
  set_counters(state, s);
  const FrameStats& st = worker.stats();
  const double total = st.raster_seconds + st.shade_seconds + st.resolve_seconds;
  state.counters["raster%"] = 100 * st.raster_seconds / total;
  state.counters["shade%"] = 100 * st.shade_seconds / total;
  state.counters["resolve%"] = 100 * st.resolve_seconds / total;
  const double frames = static_cast<double>(state.iterations());
  state.counters["setup_ms"] = 1e3 * setup / frames;
  state.counters["raster_ms"] = 1e3 * st.raster_seconds / frames;
  state.counters["shade_ms"] = 1e3 * st.shade_seconds / frames;
  state.counters["resolve_ms"] = 1e3 * st.resolve_seconds / frames;
}

BENCHMARK(BM_DepthOnly)->Arg(10)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Attributes3)->Arg(10)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
