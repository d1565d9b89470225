// The cost of texturing. Two kinds of benchmark, one thread:
//   sample/FILTER/TEXTURES     sample_texture alone on eight-lane batches (a 1024x1024 RGBA
//                              texture with mip levels, uv and derivatives of a textured quad
//                              filling a 1920x1080 frame at about one texel per pixel): counter
//                              ns_per_8_lanes_per_texture (target: trilinear <= 80);
//   quad/FILTER/TEXTURES       a full-screen textured quad at 1920x1080, the shade pass alone
//                              (FrameStats::shade_seconds) of the textured material and of the
//                              same quad untextured drawn in turn: counter
//                              ns_per_sample_texturing = (textured - untextured) / samples;
//   duck/1920x1080             the Duck sample model's frame, textured and with its textures
//                              removed, drawn in turn: counter ratio (target <= 2).
// FILTER is nearest, bilinear or trilinear; TEXTURES 1 or 4 (base colour, metallic-roughness,
// occlusion, emissive on one uv set).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "renderer/scene_frame.h"
#include "scene/gltf_import.h"
#include "shading/texture_sampling.h"

namespace {

using namespace specula;

Texture checker_texture(int size, Sampler::Filter filter, bool mipmaps) {
  Texture t;
  t.width = t.height = size;
  t.channels = 4;
  std::mt19937 rng(3);
  t.texels.resize(size_t(size) * size * 4);
  for (uint16_t& v : t.texels) v = uint16_t(rng());
  t.sampler.mag_filter = t.sampler.min_filter = filter;
  t.sampler.mipmaps = mipmaps;
  if (mipmaps) build_mipmaps(t);
  return t;
}

struct FilterCase {
  const char* name;
  Sampler::Filter filter;
  bool mipmaps;
};
const FilterCase kFilters[] = {{"nearest", Sampler::Filter::nearest, false},
                               {"bilinear", Sampler::Filter::linear, false},
                               {"trilinear", Sampler::Filter::linear, true}};

void bench_sample(benchmark::State& state, FilterCase f, int textures) {
  std::vector<Texture> owned;
  for (int i = 0; i < textures; ++i) owned.push_back(checker_texture(1024, f.filter, f.mipmaps));
  std::vector<TextureView> views;
  for (const Texture& t : owned) views.push_back(texture_view(t));
  // A row of a full-screen quad: u across 1920 pixels, v fixed per batch; derivatives of a
  // slightly minified texture (lod about 0.3) so trilinear blends two levels.
  constexpr int kBatches = 240;  // 1920 / 8
  const float du = 1.23f / 1920.0f;
  F8 sink = F8::zero();
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    for (int b = 0; b < kBatches; ++b) {
      const F8 u = (F8::step() + F8(float(b * 8))) * F8(du);
      const F8 v(0.37f);
      for (const TextureView& view : views) {
        const F8 lod = texture_lod(view, F8(du), F8(0.0f), F8(0.0f), F8(du));
        F8 out[4];
        sample_texture(view, u, v, lod, M8(true), out);
        sink += out[0] + out[3];
      }
    }
    benchmark::DoNotOptimize(sink);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state.counters["ns_per_8_lanes_per_texture"] =
      seconds * 1e9 / (double(state.iterations()) * kBatches * textures);  // wall clock
}

// A quad filling the frame (camera at z = 1 looking down -Z, yfov 90 degrees, quad at z = 0).
Scene quad_scene(FilterCase f, int textures) {
  Scene s;
  for (int i = 0; i < 4; ++i) s.textures.push_back(checker_texture(1024, f.filter, f.mipmaps));
  Material m;
  m.base_color = glm::vec4(1.0f);
  m.metallic = 0.5f, m.roughness = 0.5f;
  TextureSlot* slots[] = {&m.base_color_texture, &m.metallic_roughness_texture,
                          &m.occlusion_texture, &m.emissive_texture};
  for (int i = 0; i < textures; ++i) slots[i]->texture = i;
  m.emissive = glm::vec3(0.1f);
  s.materials.push_back(m);
  Mesh mesh;
  mesh.positions = {{-2, -1.2f, 0}, {2, -1.2f, 0}, {2, 1.2f, 0}, {-2, 1.2f, 0}};
  mesh.normals.assign(4, glm::vec3(0, 0, 1));
  mesh.uvs = {{0, 2.2f}, {2.2f, 2.2f}, {2.2f, 0}, {0, 0}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  s.meshes.push_back(mesh);
  s.instances.push_back({});
  Light l;
  l.type = LightType::directional;
  l.direction = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
  s.lights.push_back(l);
  Camera c;
  c.world[3] = glm::vec4(0, 0, 1, 1);
  c.yfov = 1.5708f;
  s.cameras.push_back(c);
  return s;
}

Scene untextured(Scene s) {
  for (Material& m : s.materials) {
    m.base_color_texture = m.metallic_roughness_texture = m.normal_texture = m.occlusion_texture =
        m.emissive_texture = TextureSlot{};
  }
  return s;
}

// Shade-pass seconds (or whole-frame seconds) of a and b drawn in turn; the fastest of each.
std::pair<double, double> alternate(benchmark::State& state, const Scene& a, const Scene& b,
                                    bool shade_only, uint64_t* samples) {
  FrameOptions o;
  o.width = 1920, o.height = 1080, o.threads = 1;
  const PreparedScene pa(a, o), pb(b, o);
  std::vector<uint8_t> pixels(size_t(o.width) * o.height * 4);
  raster::Target target;
  target.pixels = pixels.data();
  target.row_stride_bytes = size_t(o.width) * 4;
  double best_a = 1e30, best_b = 1e30;
  for (auto _ : state) {
    const RenderResult ra = pa.render(target), rb = pb.render(target);
    best_a = std::min(best_a, shade_only ? ra.stats.shade_seconds : ra.wall_seconds);
    best_b = std::min(best_b, shade_only ? rb.stats.shade_seconds : rb.wall_seconds);
    *samples = ra.stats.samples_shaded;
  }
  return {best_a, best_b};
}

void bench_quad(benchmark::State& state, FilterCase f, int textures) {
  const Scene textured = quad_scene(f, textures);
  uint64_t samples = 0;
  const auto [t, u] = alternate(state, textured, untextured(textured), true, &samples);
  state.counters["ns_per_sample_texturing"] = (t - u) / double(std::max<uint64_t>(samples, 1)) * 1e9;
  state.counters["ns_per_8_lanes_per_texture"] = (t - u) / double(std::max<uint64_t>(samples, 1)) * 8e9 / textures;
  state.counters["shade_ms_textured"] = t * 1e3;
  state.counters["shade_ms_untextured"] = u * 1e3;
}

void bench_duck(benchmark::State& state) {
  const std::filesystem::path file =
      std::filesystem::path(SPECULA_MODELS_DIR) / "Duck" / "glTF" / "Duck.gltf";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("Duck not found in SPECULA_MODELS_DIR");
    return;
  }
  std::vector<std::string> warnings;
  const Scene duck = import_gltf(file, GltfImportOptions{}, warnings);
  uint64_t samples = 0;
  const auto [t, u] = alternate(state, duck, untextured(duck), false, &samples);
  state.counters["frame_ms_textured"] = t * 1e3;
  state.counters["frame_ms_untextured"] = u * 1e3;
  state.counters["ratio"] = t / u;
}

const bool registered = [] {
  for (const FilterCase& f : kFilters)
    for (int n : {1, 4}) {
      benchmark::RegisterBenchmark(("sample/" + std::string(f.name) + "/" + std::to_string(n)).c_str(),
                                   bench_sample, f, n);
      benchmark::RegisterBenchmark(("quad/" + std::string(f.name) + "/" + std::to_string(n)).c_str(),
                                   bench_quad, f, n)->Iterations(8);
    }
  benchmark::RegisterBenchmark("duck/1920x1080", bench_duck)->Iterations(10);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
