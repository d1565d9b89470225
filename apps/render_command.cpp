// `specula render [SCENE] -o FILE`: renders a built-in scene or a glTF file to PNG (8-bit sRGB)
// or EXR (linear float) through raster/pipeline.h, and prints the file written and the time
// split. Options follow docs/design.md "Command line conventions".
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "apps/command.h"
#include "apps/image_output.h"
#include "apps/output_path.h"
#include "apps/scene_argument.h"
#include "renderer/scene_frame.h"
#include "renderer/worker_pool.h"
#include "scene/builtin_scenes.h"
#include "scene/scene_summary.h"
#include "shading/cosn/cosn.h"

namespace specula::cli {
namespace {

struct RenderArgs {
  std::string scene = "default";
  std::string output;
  int width = 1280, height = 720;
  std::string model;  // "" = the materials'
  std::string cosn = "auto";  // the library's default too (include/specula/renderer.h)
  double tolerance = 1.0;
  double shininess = 0.0;
  bool has_shininess = false;  // --shininess given
  int camera = -1;
  int scene_index = -1;
  bool strict = false;
  int threads = usable_cpus();  // the CPUs this process may run on, as the library's Renderer
  int ssaa = 1;
  double exposure = 1.0;
  bool info = false;
  bool stats = false;
};

FrameOptions to_options(const RenderArgs& a) {
  FrameOptions o;
  o.width = a.width;
  o.height = a.height;
  o.ssaa = a.ssaa;
  o.threads = a.threads;
  o.camera = a.camera;
  o.cosn = a.cosn;
  o.tolerance = a.tolerance;
  o.exposure = static_cast<float>(a.exposure);
  if (!a.model.empty()) {
    o.overrides.has_model = true;
    if (a.model == "phong") o.overrides.model = ShadingModel::phong;
    else if (a.model == "blinn") o.overrides.model = ShadingModel::blinn;
    else throw Failure("--model '" + a.model + "': use phong or blinn");
  }
  if (a.has_shininess) {
    o.overrides.has_shininess = true;
    o.overrides.shininess = static_cast<float>(a.shininess);
  }
  return o;
}

void print_choices(const std::vector<MaterialChoice>& choices) {
  for (const MaterialChoice& c : choices) {
    const cosn::Method* method = cosn::find_method(c.method);
    const std::string_view kind = method ? cosn::to_string(method->bound_kind) : "unknown";
    if (c.varying_n)
      std::printf("  material '%s': cosn %s, n per pixel in [%g, %g], bound over that range %.3g "
                  "%.*s (<= %.3g levels)",
                  c.material.c_str(), c.method.c_str(), c.n_lo, c.n_hi, c.bound,
                  static_cast<int>(kind.size()), kind.data(), c.bound_levels);
    else
      std::printf("  material '%s': cosn %s, n = %g, bound %.3g %.*s (<= %.3g levels)",
                  c.material.c_str(), c.method.c_str(), c.n, c.bound, static_cast<int>(kind.size()),
                  kind.data(), c.bound_levels);
    if (!c.unsupported_request.empty())
      std::printf(" (%s cannot take n per pixel)", c.unsupported_request.c_str());
    if (c.skip_below > 0) std::printf(", highlight skipped at x <= %.3g", c.skip_below);
    std::printf("\n");
  }
}

void run_render(const RenderArgs& a) {
  const FrameOptions options = to_options(a);
  try {
    validate_frame_options(options);  // before loading: bad values fail fast
  } catch (const std::invalid_argument& e) {
    throw Failure(e.what());
  }
  if (!a.info) {
    if (a.output.empty()) throw Failure("no output file: give -o FILE (.png or .exr)");
    image_format_for(a.output);
    check_output_path(a.output);
  }
  Scene scene = load_scene_argument(a.scene, a.scene_index, a.strict);
  try {
    validate_frame_options(scene, options);
  } catch (const std::invalid_argument& e) {
    throw Failure(e.what());
  }
  if (a.info) {
    std::printf("scene '%s'\n%s", a.scene.c_str(), describe_scene(scene).c_str());
    std::printf("cos^n per material (--cosn %s):\n", a.cosn.c_str());
    std::vector<ShininessRange> ranges;  // textured materials: n per pixel, as the render uses
    textured_shininess_ranges(scene, ranges);
    print_choices(choose_cosn_methods(scene, options, ranges));
    return;
  }
  if (a.output.empty()) throw Failure("no output file: give -o FILE (.png or .exr)");
  const std::filesystem::path out(a.output);
  const ImageFormat format = image_format_for(out);
  check_output_path(out);

  raster::Target target;
  std::vector<uint8_t> rgba8;
  std::vector<float> rgba32f;
  const size_t pixels = static_cast<size_t>(options.width) * options.height;
  if (format == ImageFormat::png_srgb8) {
    rgba8.assign(pixels * 4, 0);
    target.format = raster::Target::Format::rgba8_srgb;
    target.pixels = rgba8.data();
    target.row_stride_bytes = static_cast<size_t>(options.width) * 4;
  } else {
    rgba32f.assign(pixels * 4, 0.0f);
    target.format = raster::Target::Format::rgba32f_linear;
    target.pixels = rgba32f.data();
    target.row_stride_bytes = static_cast<size_t>(options.width) * 4 * sizeof(float);
  }
  RenderResult r;
  try {
    r = render_scene(scene, options, target);
  } catch (const std::invalid_argument& e) {
    throw Failure(e.what());
  }
  if (r.stats.triangles_invalid > 0)
    std::fprintf(stderr, "specula: warning: %llu triangles dropped (bad indices or positions)\n",
                 static_cast<unsigned long long>(r.stats.triangles_invalid));
  if (format == ImageFormat::png_srgb8)
    write_png_srgb8(out, options.width, options.height, rgba8.data());
  else
    write_exr_linear(out, options.width, options.height, rgba32f.data());

  std::error_code ec;
  const std::filesystem::path shown = std::filesystem::absolute(out, ec);
  std::printf("wrote %s (%dx%d, ssaa %d, %d thread%s)\n", (ec ? out : shown).c_str(), options.width,
              options.height, options.ssaa, options.threads, options.threads == 1 ? "" : "s");
  const raster::FrameStats& s = r.stats;
  const double setup = r.vertex_seconds + s.setup_seconds;
  std::printf("time: setup %.2f ms (vertices %.2f, triangles %.2f), raster %.2f ms, shading %.2f ms, "
              "resolve %.2f ms; total %.2f ms%s\n",
              setup * 1e3, r.vertex_seconds * 1e3, s.setup_seconds * 1e3, s.raster_seconds * 1e3,
              s.shade_seconds * 1e3, s.resolve_seconds * 1e3, r.wall_seconds * 1e3,
              options.threads > 1 ? " (stage times summed over threads)" : "");
  if (a.cosn == "auto" || a.stats) print_choices(r.materials);
  if (a.stats) {
    const double overdraw =
        s.samples_shaded ? static_cast<double>(s.samples_depth_passed) / s.samples_shaded : 0.0;
    std::printf("triangles: %llu in, %llu culled, %llu clipped, %llu rasterized, %llu invalid\n",
                static_cast<unsigned long long>(s.triangles_in),
                static_cast<unsigned long long>(s.triangles_culled),
                static_cast<unsigned long long>(s.triangles_clipped),
                static_cast<unsigned long long>(s.triangles_rasterized),
                static_cast<unsigned long long>(s.triangles_invalid));
    std::printf("samples: %llu shaded, %llu passed depth, overdraw %.3f\n",
                static_cast<unsigned long long>(s.samples_shaded),
                static_cast<unsigned long long>(s.samples_depth_passed), overdraw);
  }
}

void setup_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a built-in scene or a glTF file to PNG (8-bit sRGB) or EXR (linear float)");
  cmd->footer(builtin_scene_help() +
              ".\nExponents n are the material's own model's: a Blinn n is about 4x the Phong n "
              "of the same highlight size.");
  cmd->add_option("scene", args->scene, "default | large | sphere:N[:LIGHTS] | FILE.gltf/.glb")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "output image: .png (8-bit sRGB) or .exr (linear)");
  cmd->add_option("--width", args->width, "image width in pixels (1..16384)")->capture_default_str();
  cmd->add_option("--height", args->height, "image height in pixels (1..16384)")->capture_default_str();
  cmd->add_option("--model", args->model, "phong | blinn: override every material's model");
  cmd->add_option("--cosn", args->cosn, "cos^n method: exact, auto, or a method name")
      ->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "8-bit levels allowed by --cosn auto")
      ->capture_default_str();
  CLI::Option* shininess = cmd->add_option("--shininess", args->shininess,
                                           "override every material's exponent n (0..10000)");
  cmd->add_option("--camera", args->camera, "camera index in the scene, from 0 (default: the first)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--scene", args->scene_index, "scene index in a glTF file, from 0 (default: its own)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--strict", args->strict,
                "refuse a glTF file that breaks any rule of the glTF 2.0 specification (else a warning)");
  cmd->add_option("--threads", args->threads, "render threads (the image does not depend on it)")
      ->capture_default_str();
  cmd->add_option("--ssaa", args->ssaa, "supersampling: 1, 2 or 4 (n x n samples per pixel)")
      ->capture_default_str();
  cmd->add_option("--exposure", args->exposure, "multiplies every light")->capture_default_str();
  cmd->add_flag("--info", args->info, "describe the scene and the cos^n choices; render nothing");
  cmd->add_flag("--stats", args->stats, "print triangle and sample counts");
  cmd->callback([args, shininess] {
    args->has_shininess = shininess->count() > 0;
    run_render(*args);
  });
}

const CommandRegistration registration(10, setup_render);

}  // namespace
}  // namespace specula::cli
