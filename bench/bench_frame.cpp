// Whole-frame time of the renderer (raster/pipeline.h), one thread, with the per-stage split
// (setup, raster, shading, resolve) as counters in ms per frame. Output is Google Benchmark's:
// use --benchmark_format=json (or --benchmark_out=FILE --benchmark_out_format=json) for the
// llvmpipe comparison.
//
// Benchmarks are named  frame/SCENE/WIDTHxHEIGHT/lights:L/n:N/MODEL/COSN  where COSN is "exact"
// (double pow per lane, the reference), "pow-float" (our exact float lane path, the fastest exact
// pow the renderer can use) or "auto" (the fastest method per material within 1 8-bit level;
// the label names it).
//   default run:  sphere:1000, sphere:100000, sphere:1000000, default at 1280x720 and 1920x1080,
//                 4 lights, n = 32, blinn, exact and auto; and redraw/ of default and large
//                 at 1280x720, 1 and 4 lights, n 32 and 1000, blinn, pow-float, auto and
//                 schlick (the cheapest method: the floor of the shading stage), and of
//                 sphere:1000 (pixel-bound: the llvmpipe comparison's rows) at 1280x720,
//                 pow-float, Blinn with 1 and 4 lights and Phong with 4;
//                 shade/ of the same scenes: the shade pass alone (FrameStats::shade_seconds)
//                 of pow-float, auto, schlick and no highlight (ks = 0) drawn in turn in one
//                 loop, so that load on the machine hits all four alike (the figures of
//                 --cosn auto's gain: counter speedup = pow-float / auto, floor = pow-float /
//                 schlick, ceiling = pow-float / no highlight; each pass's fastest frame, the
//                 least disturbed one); and shader/: shade_phong_blinn alone on eight-lane batches of a
//                 sphere's visible half, ns per eight lanes (the shader without interpolation)
//                 prepare/ of sphere:1000000, large and default at 1280x720 with 1 and 2 threads: stage
//                 1 alone of a warm frame (one SceneFrame prepared again and again on a pool),
//                 counters vertex_ns_per_vertex_core (vertex pass time x threads / vertices) and
//                 setup_ns_per_triangle_core (triangle setup and binning time x threads /
//                 submitted triangles), other_us (the rest of stage 1: the cos^n choice...)
//   --full:       every combination of {default, large, sphere:1000, sphere:100000,
//                 sphere:1000000} x {1280x720, 1920x1080} x {1, 4 lights} x {n 32, 1000} x
//                 {phong, blinn} x {exact, pow-float, auto}, as frame/ and as redraw/ (960
//                 benchmarks: filter with --benchmark_filter)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "renderer/scene_frame.h"
#include "scene/builtin_scenes.h"
#include "shading/phong_blinn.h"

namespace {

using namespace specula;

// Built scenes, shared by benchmarks (building the large ones takes a while).
const Scene& cached_scene(const std::string& name, int lights) {
  static std::map<std::string, std::unique_ptr<Scene>> cache;
  const std::string key = name + "#" + std::to_string(lights);
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  Scene s;
  if (name.starts_with("sphere:")) {
    s = make_builtin_scene(name + ":" + std::to_string(lights));
  } else {
    s = make_builtin_scene(name);  // three point lights
    if (lights == 1) s.lights.resize(1);
    if (lights == 4) {
      Light fill;
      fill.type = LightType::directional;
      fill.direction = glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f));
      fill.intensity = 0.25f;
      s.lights.push_back(fill);
    }
  }
  return *cache.emplace(key, std::make_unique<Scene>(std::move(s))).first->second;
}

struct Config {
  std::string scene;
  int width, height, lights;
  float n;
  ShadingModel model;
  std::string cosn;
};

FrameOptions options_of(const Config& c) {
  FrameOptions o;
  o.width = c.width;
  o.height = c.height;
  o.threads = 1;
  o.cosn = c.cosn;
  o.overrides.has_model = true;
  o.overrides.model = c.model;
  o.overrides.has_shininess = true;
  o.overrides.shininess = c.n;
  return o;
}

// An RGBA8 target of the configuration's size over `pixels` (resized here).
raster::Target rgba8_target(const Config& c, std::vector<uint8_t>& pixels) {
  pixels.assign(static_cast<size_t>(c.width) * c.height * 4, 0);
  raster::Target target;
  target.pixels = pixels.data();
  target.row_stride_bytes = static_cast<size_t>(c.width) * 4;
  return target;
}

// frame/...: whole frames (render_scene: setup + raster + shading + resolve) when `redraw` is
// false; redraw/...: the scene prepared once (PreparedScene), each iteration draws it again
// (raster + shading + resolve only) — the low-noise way to time the shading stage.
void run_frame(benchmark::State& state, Config c, bool redraw) {
  const Scene& scene = cached_scene(c.scene, c.lights);
  const FrameOptions o = options_of(c);
  std::unique_ptr<PreparedScene> prepared;
  if (redraw) prepared = std::make_unique<PreparedScene>(scene, o);
  std::vector<uint8_t> pixels;
  const raster::Target target = rgba8_target(c, pixels);
  double setup = 0, raster_s = 0, shade = 0, resolve = 0;
  RenderResult last;
  for (auto _ : state) {
    last = redraw ? prepared->render(target) : render_scene(scene, o, target);
    setup += last.vertex_seconds + last.stats.setup_seconds;
    raster_s += last.stats.raster_seconds;
    shade += last.stats.shade_seconds;
    resolve += last.stats.resolve_seconds;
    benchmark::DoNotOptimize(pixels.data());
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["setup_ms"] = setup * 1e3 / frames;
  state.counters["raster_ms"] = raster_s * 1e3 / frames;
  state.counters["shade_ms"] = shade * 1e3 / frames;
  state.counters["resolve_ms"] = resolve * 1e3 / frames;
  state.counters["triangles"] = static_cast<double>(last.stats.triangles_in);
  state.counters["samples_shaded"] = static_cast<double>(last.stats.samples_shaded);
  std::string methods;
  for (const MaterialChoice& m : last.materials)
    if (methods.find(m.method) == std::string::npos) methods += (methods.empty() ? "" : ",") + m.method;
  state.SetLabel("cosn=" + methods);
}

// prepare/...: stage 1 of a warm frame, the vertex pass and triangle setup + binning, on a pool of
// `threads` workers; per core = time x threads (the work that one core's time would buy).
void run_prepare(benchmark::State& state, Config c, int threads) {
  const Scene& scene = cached_scene(c.scene, c.lights);
  FrameOptions o = options_of(c);
  o.threads = threads;
  WorkerPool pool(threads);
  SceneFrame frame;
  frame.prepare(scene, o, &pool);  // the first frame allocates and faults in the arrays
  double vertex = 0, setup = 0, other = 0;
  for (auto _ : state) {
    frame.prepare(scene, o, &pool);
    vertex += frame.prepared().vertex_seconds;
    setup += frame.prepared().stats.setup_seconds;
    other += frame.prepared().wall_seconds - frame.prepared().vertex_seconds -
             frame.prepared().stats.setup_seconds;
  }
  double vertices = 0;
  for (const Instance& inst : scene.instances) vertices += static_cast<double>(scene.meshes[inst.mesh].positions.size());
  const double frames = static_cast<double>(state.iterations());
  const double triangles = static_cast<double>(frame.prepared().stats.triangles_in);
  state.counters["vertex_ns_per_vertex_core"] = vertex * 1e9 * threads / (frames * vertices);
  state.counters["setup_ns_per_triangle_core"] = setup * 1e9 * threads / (frames * triangles);
  state.counters["vertex_ms"] = vertex * 1e3 / frames;
  state.counters["setup_ms"] = setup * 1e3 / frames;
  // The rest of stage 1: options, camera, lights, the cos^n choice (methods prepared once, then
  // reused), materials.
  state.counters["other_us"] = other * 1e6 / frames;
}

void add(const Config& c, bool redraw = false) {
  const std::string name = std::string(redraw ? "redraw/" : "frame/") + c.scene + "/" + std::to_string(c.width) + "x" +
                           std::to_string(c.height) + "/lights:" + std::to_string(c.lights) +
                           "/n:" + std::to_string(static_cast<int>(c.n)) + "/" +
                           (c.model == ShadingModel::phong ? "phong" : "blinn") + "/" + c.cosn;
  benchmark::RegisterBenchmark(name.c_str(), run_frame, c, redraw)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(0.2);
}

// shade/...: the shade pass of pow-float (the fastest exact pow), auto and schlick (the floor),
// each prepared once and drawn in turn every iteration. Per method the fastest shade pass of
// all iterations (ms): on a shared machine the least disturbed frame is the repeatable figure.
//
// The fourth pass, no_highlight, is the same scene with ks = 0 under auto, which then skips every
// cos^n (nothing of S can show): the stage's fixed part (interpolation, the sample lists, N, V,
// N·L per light), the least any cos^n method could cost. Counter ceiling = pow-float /
// no_highlight is the most that any method can gain over the exact path here.
void run_shade_pass(benchmark::State& state, Config c) {
  const Scene& scene = cached_scene(c.scene, c.lights);
  Scene no_highlight = scene;
  for (Material& m : no_highlight.materials) m.ks = m.ks_tinted = glm::vec3(0.0f);
  const std::pair<const char*, const Scene*> passes[] = {
      {"pow-float", &scene}, {"auto", &scene}, {"schlick", &scene}, {"auto", &no_highlight}};
  std::vector<std::unique_ptr<PreparedScene>> prepared;
  for (const auto& [cosn, pass_scene] : passes) {
    c.cosn = cosn;
    prepared.push_back(std::make_unique<PreparedScene>(*pass_scene, options_of(c)));
  }
  std::vector<uint8_t> pixels;
  const raster::Target target = rgba8_target(c, pixels);
  std::vector<double> fastest(prepared.size(), std::numeric_limits<double>::infinity());
  for (auto _ : state) {
    for (size_t m = 0; m < prepared.size(); ++m) {
      fastest[m] = std::min(fastest[m], prepared[m]->render(target).stats.shade_seconds);
      benchmark::DoNotOptimize(pixels.data());
    }
  }
  state.counters["pow_float_ms"] = fastest[0] * 1e3;
  state.counters["auto_ms"] = fastest[1] * 1e3;
  state.counters["schlick_ms"] = fastest[2] * 1e3;
  state.counters["no_highlight_ms"] = fastest[3] * 1e3;
  state.counters["speedup"] = fastest[0] / fastest[1];
  state.counters["floor"] = fastest[0] / fastest[2];
  state.counters["ceiling"] = fastest[0] / fastest[3];
  std::string label;
  for (const MaterialChoice& m : prepared[1]->materials())
    if (label.find(m.method) == std::string::npos) label += (label.empty() ? "" : ",") + m.method;
  state.SetLabel("auto=" + label);
}

// shader/...: shade_phong_blinn alone on batches of eight samples of a unit sphere's half that
// faces the viewer (the default scene's lights, camera distance and a Blinn n = 32 material of
// the given method), ns per eight lanes. No interpolation, no tile work: the shader's own cost.
void run_shader(benchmark::State& state, int lights, std::string method) {
  const Scene& scene = cached_scene("default", lights);
  std::vector<ShadingLight> shading_lights;
  for (const Light& l : scene.lights) shading_lights.push_back(prepare_light(l, scene.exposure));
  Material material = scene.materials[8];  // blinn n = 32
  MaterialOverrides o;
  o.has_shininess = true;
  o.shininess = 32.0f;
  const ShadingMaterial m =
      prepare_material(material, scene.ambient, o, *cosn::find_method(method));
  Viewer viewer;
  viewer.position = {0.0f, 0.0f, 15.8f};
  // 64 x 64 batches of eight lanes over the visible half: normals of length 0.98..1 (as
  // interpolated between unit vertex normals), positions on the sphere.
  constexpr int kSide = 64;
  std::vector<SurfaceLanes> batches(kSide * kSide);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      alignas(32) float p[3][8], nn[3][8];
      for (int k = 0; k < 8; ++k) {
        const float u = ((i * 8 + k + 0.5f) / (kSide * 8)) * 2.0f - 1.0f;
        const float v = ((j + 0.5f) / kSide) * 2.0f - 1.0f;
        const float r2 = std::min(u * u + v * v, 1.0f);
        const glm::vec3 q(u, v, std::sqrt(1.0f - r2));
        const float len = 0.98f + 0.02f * static_cast<float>((i + j + k) % 5) / 4.0f;
        for (int a = 0; a < 3; ++a) p[a][k] = q[a], nn[a][k] = q[a] * len;
      }
      for (int a = 0; a < 3; ++a) {
        batches[j * kSide + i].position[a] = F8::load(p[a]);
        batches[j * kSide + i].normal[a] = F8::load(nn[a]);
      }
    }
  ScopedFlushDenormals ftz;
  for (auto _ : state) {
    for (const SurfaceLanes& s : batches) {
      F8 rgb[3];
      shade_phong_blinn(m, shading_lights, viewer, s, rgb);
      benchmark::DoNotOptimize(rgb);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(batches.size()));
  state.counters["ns_per_8"] = benchmark::Counter(
      static_cast<double>(state.iterations() * batches.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
  bool full = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--full") == 0) full = true;
    else args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  const std::vector<std::pair<int, int>> sizes = {{1280, 720}, {1920, 1080}};
  if (full) {
    for (const char* scene : {"default", "large", "sphere:1000", "sphere:100000", "sphere:1000000"})
      for (auto [w, h] : sizes)
        for (int lights : {1, 4})
          for (float n : {32.0f, 1000.0f})
            for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn})
              for (const char* cosn : {"exact", "pow-float", "auto"})
                for (bool redraw : {false, true}) add({scene, w, h, lights, n, model, cosn}, redraw);
  } else {
    for (const char* scene : {"sphere:1000", "sphere:100000", "sphere:1000000", "default"})
      for (auto [w, h] : sizes)
        for (const char* cosn : {"exact", "auto"})
          add({scene, w, h, 4, 32.0f, ShadingModel::blinn, cosn});
    // The auto-vs-exact comparison of the shading stage: the scene drawn again each time.
    // schlick (about 1 ns per eight lanes, the cheapest method) shows the floor: the shading
    // stage without the cost of cos^n, which no method can go below.
    for (const char* scene : {"default", "large"})
      for (int lights : {1, 4})
        for (float n : {32.0f, 1000.0f})
          for (const char* cosn : {"pow-float", "auto", "schlick"})
            add({scene, 1280, 720, lights, n, ShadingModel::blinn, cosn}, true);
    for (int lights : {1, 4}) add({"sphere:1000", 1280, 720, lights, 32.0f, ShadingModel::blinn, "pow-float"}, true);
    add({"sphere:1000", 1280, 720, 4, 32.0f, ShadingModel::phong, "pow-float"}, true);
  }
  for (const char* scene : {"sphere:1000000", "large", "default"})
    for (int threads : {1, 2}) {
      const std::string name = std::string("prepare/") + scene + "/1280x720/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(name.c_str(), run_prepare,
                                   Config{scene, 1280, 720, 4, 32.0f, ShadingModel::blinn, "auto"},
                                   threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  for (const char* scene : {"default", "large"})
    for (int lights : {1, 4})
      for (float n : {32.0f, 1000.0f}) {
        const std::string name = std::string("shade/") + scene + "/1280x720/lights:" +
                                 std::to_string(lights) + "/n:" + std::to_string(static_cast<int>(n)) +
                                 "/blinn";
        benchmark::RegisterBenchmark(name.c_str(), run_shade_pass,
                                     Config{scene, 1280, 720, lights, n, ShadingModel::blinn, ""})
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MinTime(2.0);
      }
  for (int lights : {1, 4})
    for (const char* method : {"pow-float", "exp2-poly-fast", "schlick"}) {
      const std::string name = "shader/lights:" + std::to_string(lights) + "/n:32/blinn/" + method;
      benchmark::RegisterBenchmark(name.c_str(), run_shader, lights, std::string(method))
          ->Unit(benchmark::kMicrosecond);
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
