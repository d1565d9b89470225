// glTF import speed: the ~1M-triangle MetalRoughSpheresNoTextures (target: under one second on
// one core; the importer is single-threaded), a small textured model (Duck) and Avocado (three
// 2048x2048 PNG textures: decode, unorm16 conversion and mip levels), from the shared models
// folder. Each iteration is a full import_gltf: file read, JSON parse, validation, decode.
//   build/bin/bench_gltf_import --benchmark_repetitions=5
// The models folder is the CMake cache variable SPECULA_MODELS_DIR (as for the tests).
#include "scene/gltf_import.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

void import_model(benchmark::State& state, const char* relative) {
  const std::filesystem::path file = std::filesystem::path(SPECULA_MODELS_DIR) / relative;
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("model not found: " + file.string() +
                         " (get the Khronos glTF-Sample-Assets models and configure with "
                         "-DSPECULA_MODELS_DIR=/path/to/models)")
                            .c_str());
    return;
  }
  uint64_t triangles = 0;
  for (auto _ : state) {
    std::vector<std::string> warnings;
    const specula::Scene scene = specula::import_gltf(file, {}, warnings);
    triangles = specula::triangle_count(scene);
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["triangles"] = double(triangles);
  state.counters["triangles_per_s"] =
      benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(import_model, MetalRoughSpheresNoTextures,
                  "MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(import_model, Duck, "Duck/glTF/Duck.gltf")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(import_model, Avocado, "Avocado/glTF/Avocado.gltf")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
