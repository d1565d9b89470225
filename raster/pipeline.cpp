// Scene -> frame: camera, vertex transform, draws, materials and their cos^n methods, the
// Phong/Blinn shader adapter, threads. See raster/pipeline.h.
#include "raster/pipeline.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "scene/framing_camera.h"
#include "shading/cosn/cosn.h"
#include "shading/lanes.h"
#include "shading/phong_blinn.h"
#include "shading/shading_light.h"

namespace specula {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Varying layout per vertex (floats): world position (orthographic cameras only), world normal,
// then RGBA vertex colour when any mesh of the scene has colours. Under a perspective camera the
// shader rebuilds the world position from the sample and its w (PositionFromW): three varyings
// fewer to set up, fetch and interpolate.
struct VaryingLayout {
  int position = -1;  // first float of the world position; -1: rebuilt from w
  int normal = 0;
  int color = -1;     // first float of RGBA; -1: no colours
  int count = 3;
};

VaryingLayout varying_layout(bool position_from_w, bool has_colors) {
  VaryingLayout l;
  if (!position_from_w) l.position = 0, l.normal = 3;
  l.count = l.normal + 3;
  if (has_colors) l.color = l.count, l.count += 4;
  return l;
}

// The world position of a sample under a perspective projection, from its sample-grid centre
// (xs, ys) and its clip w:  p = eye + w·(g0 + gx·xs + gy·ys).
// Why: with rows m0, m1, m3 of clip_from_world (xyz parts R, w column t), a world point X has
// x_clip = xn·w, y_clip = yn·w, w_clip = w, i.e. R·X = w·(xn, yn, 1) − t, with the viewport's
// xn = 2·xs/Ws − 1, yn = 1 − 2·ys/Hs (raster/snap.h; Ws, Hs: the sample grid). So
// X = −R⁻¹t + w·R⁻¹(xn, yn, 1): affine in w·xs, w·ys and w. Exact in real arithmetic for the
// point the interpolated position would give (both lie on the sample's ray at the same w); R is
// invertible for any perspective projection (w depends on depth), not for an orthographic one.
struct PositionFromW {
  glm::vec3 eye{0.0f}, g0{0.0f}, gx{0.0f}, gy{0.0f};  // m, m per sample (gx, gy)
};

PositionFromW position_from_w(const glm::mat4& clip_from_world, int samples_x, int samples_y) {
  const glm::dmat4 m(clip_from_world);  // m[column][row]
  glm::dmat3 r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r[col][row] = m[col][row == 2 ? 3 : row];
  const glm::dmat3 inv = glm::inverse(r);
  PositionFromW out;
  out.eye = glm::vec3(-(inv * glm::dvec3(m[3][0], m[3][1], m[3][3])));
  out.g0 = glm::vec3(inv * glm::dvec3(-1.0, 1.0, 1.0));
  out.gx = glm::vec3(inv * glm::dvec3(2.0 / samples_x, 0.0, 0.0));
  out.gy = glm::vec3(inv * glm::dvec3(0.0, -2.0 / samples_y, 0.0));
  return out;
}

bool scene_has_vertex_colors(const Scene& scene) {
  for (const Instance& inst : scene.instances)
    if (!scene.meshes[inst.mesh].colors.empty()) return true;
  return false;
}

std::string material_label(const Scene& scene, size_t index) {
  const std::string& name = scene.materials[index].name;
  return name.empty() ? "material " + std::to_string(index) : name;
}

// Distance (m) from p to the axis-aligned box [lo, hi]; 0 inside.
float distance_to_box(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
  return glm::length(d);
}

struct InstanceBounds {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
};

std::vector<InstanceBounds> instance_bounds(const Scene& scene) {
  std::vector<InstanceBounds> out(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
      const glm::vec3 w = glm::vec3(inst.world * glm::vec4(p, 1.0f));
      out[i].lo = glm::min(out[i].lo, w);
      out[i].hi = glm::max(out[i].hi, w);
    }
  }
  return out;
}

std::vector<ShadingLight> prepare_lights(const Scene& scene, const RenderOptions& options) {
  std::vector<ShadingLight> lights;
  for (const Light& l : scene.lights) lights.push_back(prepare_light(l, scene.exposure * options.exposure));
  return lights;
}

// Per material: max over channels of Σi ks·IPi, IPi at the material's nearest geometry to light i
// (DESIGN.md: an error e in S moves a linear channel by at most e times this).
std::vector<double> specular_scale_per_material(const Scene& scene,
                                                const std::vector<ShadingLight>& lights) {
  const std::vector<InstanceBounds> bounds = instance_bounds(scene);
  std::vector<double> scale(scene.materials.size(), 0.0);
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    glm::dvec3 sum(0.0);
    for (const ShadingLight& light : lights) {
      float nearest = std::numeric_limits<float>::infinity();
      for (size_t i = 0; i < scene.instances.size(); ++i) {
        if (scene.meshes[scene.instances[i].mesh].material != m) continue;
        nearest = std::min(nearest, distance_to_box(light.position, bounds[i].lo, bounds[i].hi));
      }
      if (nearest == std::numeric_limits<float>::infinity()) continue;  // material unused
      const double ip = max_irradiance(light, nearest);
      sum += glm::dvec3(scene.materials[m].ks) * ip;
    }
    scale[m] = std::max({sum.x, sum.y, sum.z});
  }
  return scale;
}

constexpr double kLevelsPerLinearUnit = 255.0 * 12.92;  // steepest slope of the sRGB curve

std::vector<const cosn::Method*> methods_by_cost() {
  std::vector<const cosn::Method*> v(cosn::all_methods().begin(), cosn::all_methods().end());
  std::stable_sort(v.begin(), v.end(), [](const cosn::Method* a, const cosn::Method* b) {
    return a->nominal_ns < b->nominal_ns;
  });
  return v;
}

struct ChosenMethods {
  std::vector<MaterialChoice> choices;
  std::vector<const cosn::Method*> methods;  // per material
};

ChosenMethods choose_methods(const Scene& scene, const RenderOptions& options,
                             const std::vector<ShadingLight>& lights) {
  ChosenMethods out;
  const std::vector<double> scale = specular_scale_per_material(scene, lights);
  const bool automatic = options.cosn == "auto";
  const cosn::Method* named = automatic ? nullptr : cosn::find_method(options.cosn);
  const std::vector<const cosn::Method*> candidates =
      automatic ? methods_by_cost() : std::vector<const cosn::Method*>{};
  const cosn::Method* exact = cosn::find_method("exact");
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    const double n = effective_shininess(scene.materials[m], options.overrides);
    // The exponent the shader hands the method (Blinn: n/2 of (N·H)^2), whose bound is S's.
    const double shader_n = cosn_exponent(effective_model(scene.materials[m], options.overrides), n);
    const cosn::Method* pick = automatic ? exact : named;  // auto's fallback: nothing cheaper fits
    double bound = -1.0, skip_below = 0.0;  // bound < 0: pick not prepared yet
    for (const cosn::Method* c : candidates) {  // empty unless automatic
      const double b = c->prepare(shader_n).bound;
      if (b * scale[m] * kLevelsPerLinearUnit <= options.tolerance) {
        pick = c;
        bound = b;
        break;
      }
    }
    if (bound < 0.0) bound = pick->prepare(shader_n).bound;
    if (automatic && shader_n > 0.0) {
      // The highlight tail x^n <= half the tolerance is not shown (S = 0 there, not evaluated).
      // A lane is either skipped or evaluated, so its error is the tail's or the method's.
      // scale 0 (no ks, or unlit): nothing of S shows, all of it is skipped at no error.
      const double tail = 0.5 * options.tolerance / (scale[m] * kLevelsPerLinearUnit);
      skip_below = tail >= 1.0 ? 1.0 : std::pow(tail, 1.0 / shader_n);
      if (scale[m] > 0.0) bound = std::max(bound, std::pow(skip_below, shader_n));
    }
    out.methods.push_back(pick);
    out.choices.push_back({material_label(scene, m), std::string(pick->name), n, bound,
                           bound * scale[m] * kLevelsPerLinearUnit, skip_below});
  }
  return out;
}

// What the shader needs per draw (one draw per instance).
struct DrawShading {
  uint32_t material = 0;
  bool flip_back_normals = false;  // double-sided: shade the back face with -N
  bool discard_by_alpha = false;   // MASK with vertex colours: alpha varies per pixel
  float alpha = 1.0f, alpha_cutoff = 0.5f;
};

// The adapter between the rasterizer's PixelBatch and shade_phong_blinn.
class SceneShader {
 public:
  std::vector<ShadingMaterial> materials;
  std::vector<DrawShading> draws;
  std::vector<ShadingLight> lights;
  Viewer viewer;
  VaryingLayout layout;
  PositionFromW from_w;  // when layout.position < 0

  void shade(const raster::PixelBatch& b, F8 rgb[3]) const {
    const DrawShading& d = draws[b.draw];
    SurfaceLanes s;
    if (layout.position < 0) {
      const F8 xs = to_float(b.x) + F8(0.5f), ys = to_float(b.y) + F8(0.5f);
      for (int i = 0; i < 3; ++i) {
        const F8 ray = fma(F8(from_w.gx[i]), xs, fma(F8(from_w.gy[i]), ys, F8(from_w.g0[i])));
        s.position[i] = fma(b.w, ray, F8(from_w.eye[i]));
      }
    } else {
      for (int i = 0; i < 3; ++i) s.position[i] = b.varying[layout.position + i];
    }
    for (int i = 0; i < 3; ++i) s.normal[i] = b.varying[layout.normal + i];
    if (d.flip_back_normals) {
      for (F8& c : s.normal) c = select(b.front_facing, c, -c);
    }
    if (layout.color >= 0) {
      for (int i = 0; i < 3; ++i) s.color[i] = b.varying[layout.color + i];
      s.has_color = true;
    }
    shade_phong_blinn(materials[d.material], lights, viewer, s, rgb);
  }

  M8 discard(const raster::PixelBatch& b) const {
    const DrawShading& d = draws[b.draw];
    if (!d.discard_by_alpha) return M8(false);
    return F8(d.alpha) * b.varying[layout.color + 3] < F8(d.alpha_cutoff);
  }
};

}  // namespace

FrameCamera frame_camera(const Scene& scene, const RenderOptions& options) {
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  const Camera cam = scene.cameras.empty() ? framing_camera(scene, aspect)
                                           : scene.cameras[options.camera < 0 ? 0 : options.camera];
  FrameCamera out;
  glm::mat4 projection;
  if (cam.type == Camera::Type::perspective) {
    if (cam.zfar > cam.znear) {
      projection = glm::perspective(cam.yfov, aspect, cam.znear, cam.zfar);
    } else {
      projection = glm::infinitePerspective(cam.yfov, aspect, cam.znear);
      out.far_plane = false;
    }
  } else {
    const float zfar = cam.zfar > cam.znear ? cam.zfar : cam.znear + 1e6f;
    projection = glm::ortho(-cam.xmag, cam.xmag, -cam.ymag, cam.ymag, cam.znear, zfar);
  }
  out.clip_from_world = projection * glm::inverse(cam.world);
  out.viewer.position = glm::vec3(cam.world[3]);
  out.viewer.orthographic = cam.type == Camera::Type::orthographic;
  out.viewer.to_viewer = glm::normalize(glm::vec3(cam.world[2]));
  return out;
}

glm::mat4 clip_from_object(const FrameCamera& camera, const Instance& instance) {
  return camera.clip_from_world * instance.world;
}

namespace {

// Clip-space positions and varyings of one instance.
struct InstanceVertices {
  std::vector<glm::vec4> clip;
  std::vector<float> varyings;
};

void transform_instance(const Mesh& mesh, const glm::mat4& world, const glm::mat4& clip_matrix,
                        const VaryingLayout& layout, InstanceVertices& out) {
  const int num_varyings = layout.count;
  const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(world));
  const size_t count = mesh.positions.size();
  out.clip.resize(count);
  out.varyings.resize(count * num_varyings);
  for (size_t v = 0; v < count; ++v) {
    const glm::vec4 p(mesh.positions[v], 1.0f);
    out.clip[v] = clip_matrix * p;
    float* o = &out.varyings[v * num_varyings];
    const glm::vec3 w = glm::vec3(world * p);
    const glm::vec3 n = normal_matrix * mesh.normals[v];
    if (layout.position >= 0)
      o[layout.position + 0] = w.x, o[layout.position + 1] = w.y, o[layout.position + 2] = w.z;
    o[layout.normal + 0] = n.x, o[layout.normal + 1] = n.y, o[layout.normal + 2] = n.z;
    if (layout.color >= 0) {
      const glm::vec4 c = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v];
      o[layout.color + 0] = c.r, o[layout.color + 1] = c.g, o[layout.color + 2] = c.b, o[layout.color + 3] = c.a;
    }
  }
}

}  // namespace

void validate_render_options(const Scene& scene, const RenderOptions& o) {
  validate_render_options(o);
  if (o.camera >= static_cast<int>(scene.cameras.size()) || o.camera < -1)
    throw std::invalid_argument("camera " + std::to_string(o.camera) +
                                " does not exist (the scene has " +
                                std::to_string(scene.cameras.size()) +
                                " camera(s), numbered from 0)");
}

void validate_render_options(const RenderOptions& o) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (o.width < 1 || o.width > raster::kMaxViewport)
    fail("width " + std::to_string(o.width) + " is outside 1.." + std::to_string(raster::kMaxViewport));
  if (o.height < 1 || o.height > raster::kMaxViewport)
    fail("height " + std::to_string(o.height) + " is outside 1.." + std::to_string(raster::kMaxViewport));
  if (o.ssaa != 1 && o.ssaa != 2 && o.ssaa != 4)
    fail("ssaa " + std::to_string(o.ssaa) + " is not 1, 2 or 4");
  if (static_cast<int64_t>(o.width) * o.ssaa > raster::kMaxViewport ||
      static_cast<int64_t>(o.height) * o.ssaa > raster::kMaxViewport)
    fail("width and height times ssaa " + std::to_string(o.ssaa) + " exceed " +
         std::to_string(raster::kMaxViewport) + " samples per side");
  if (o.threads < 1 || o.threads > 1024)
    fail("threads " + std::to_string(o.threads) + " is outside 1..1024");
  if (o.cosn != "auto" && !cosn::find_method(o.cosn)) {
    std::string names;
    for (const cosn::Method* m : cosn::all_methods()) names += (names.empty() ? "" : ", ") + std::string(m->name);
    fail("unknown cos^n method '" + o.cosn + "' (methods: auto, " + names + ")");
  }
  if (o.cosn == "auto" && !cosn::find_method("exact"))
    fail("--cosn auto needs the 'exact' method, which this build lacks");
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    fail("tolerance " + std::to_string(o.tolerance) + " must be a positive number of levels");
  if (!(o.exposure >= 0.0f) || !std::isfinite(o.exposure))
    fail("exposure " + std::to_string(o.exposure) + " must be a finite number >= 0");
  if (o.overrides.has_shininess &&
      (!(o.overrides.shininess >= 0.0f) || !(o.overrides.shininess <= 10000.0f)))
    fail("shininess " + std::to_string(o.overrides.shininess) + " is outside [0, 10000]");
}

std::vector<MaterialChoice> choose_cosn_methods(const Scene& scene, const RenderOptions& options) {
  validate_render_options(scene, options);
  return choose_methods(scene, options, prepare_lights(scene, options)).choices;
}

struct PreparedScene::State {
  SceneShader shader;
  raster::Frame frame;
  RenderResult prepared;  // setup counters and times, the material choices
  int threads = 1;
  explicit State(const raster::FrameDesc& desc) : frame(desc) {}
};

PreparedScene::PreparedScene(const Scene& scene, const RenderOptions& options) {
  const Clock::time_point start = Clock::now();
  validate_render_options(scene, options);
  // Setup runs FTZ+DAZ like the render threads (DESIGN.md floating-point mode).
  ScopedFlushDenormals ftz;
  const FrameCamera camera = frame_camera(scene, options);

  SceneShader shader;
  shader.lights = prepare_lights(scene, options);
  shader.viewer = camera.viewer;
  const bool rebuild_position = !camera.viewer.orthographic;
  shader.layout = varying_layout(rebuild_position, scene_has_vertex_colors(scene));
  if (rebuild_position)
    shader.from_w = position_from_w(camera.clip_from_world, options.width * options.ssaa,
                                    options.height * options.ssaa);
  const ChosenMethods chosen = choose_methods(scene, options, shader.lights);
  const glm::vec3 ambient = scene.ambient;
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    ShadingMaterial material =
        prepare_material(scene.materials[m], ambient, options.overrides, *chosen.methods[m]);
    if (chosen.choices[m].skip_below > material.cosn.zero_below)  // auto's tail
      skip_specular_at_or_below(material, chosen.choices[m].skip_below);
    shader.materials.push_back(std::move(material));
  }

  raster::FrameDesc desc;
  desc.width = options.width;
  desc.height = options.height;
  desc.ssaa = options.ssaa;
  desc.num_varyings = shader.layout.count;
  desc.far_plane = camera.far_plane;
  desc.background = options.background;
  state_ = std::make_unique<State>(desc);
  State& st = *state_;
  st.shader = std::move(shader);
  st.threads = options.threads;
  RenderResult& result = st.prepared;
  result.width = options.width;
  result.height = options.height;
  result.materials = chosen.choices;

  const Clock::time_point vertex_start = Clock::now();
  std::vector<InstanceVertices> vertices(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    const Mesh& mesh = scene.meshes[inst.mesh];
    if (mesh.material >= scene.materials.size())
      throw std::invalid_argument("mesh " + std::to_string(inst.mesh) + " names material " +
                                  std::to_string(mesh.material) + ", which does not exist");
    const Material& mat = scene.materials[mesh.material];
    DrawShading d;
    d.material = mesh.material;
    d.flip_back_normals = mat.double_sided;
    d.alpha = mat.alpha;
    d.alpha_cutoff = mat.alpha_cutoff;
    const bool mask = mat.alpha_mode == AlphaMode::mask;
    if (mask && mesh.colors.empty() && mat.alpha < mat.alpha_cutoff) continue;  // all discarded
    d.discard_by_alpha = mask && !mesh.colors.empty();
    transform_instance(mesh, inst.world, clip_from_object(camera, inst), st.shader.layout,
                       vertices[i]);
    raster::DrawInput draw;
    draw.positions = vertices[i].clip;
    draw.varyings = vertices[i].varyings;
    draw.indices = mesh.indices;
    draw.cull = mat.double_sided ? raster::CullMode::none : raster::CullMode::back;
    draw.front_ccw = glm::determinant(glm::mat3(inst.world)) >= 0.0f;
    draw.draw_id = static_cast<uint32_t>(st.shader.draws.size());
    draw.needs_discard = d.discard_by_alpha;
    st.shader.draws.push_back(d);
    st.frame.add_draw(draw);
  }
  result.vertex_seconds = seconds_since(vertex_start);
  st.frame.prepare();
  result.stats = st.frame.stats();
  result.wall_seconds = seconds_since(start);
}

PreparedScene::~PreparedScene() = default;
PreparedScene::PreparedScene(PreparedScene&&) noexcept = default;
PreparedScene& PreparedScene::operator=(PreparedScene&&) noexcept = default;

const std::vector<MaterialChoice>& PreparedScene::materials() const { return state_->prepared.materials; }
const RenderResult& PreparedScene::prepared() const { return state_->prepared; }

RenderResult PreparedScene::render(const raster::Target& target) const {
  const Clock::time_point start = Clock::now();
  const State& st = *state_;
  // Render threads (this one included) run FTZ+DAZ (DESIGN.md floating-point mode).
  ScopedFlushDenormals ftz;
  const int tiles = st.frame.num_tiles();
  const int threads = std::min(st.threads, std::max(tiles, 1));
  // Tiles are independent (per-tile state only), so the bytes do not depend on which thread
  // takes which tile.
  std::atomic<int> next{0};
  std::vector<raster::TileWorker> workers(threads);
  const auto run = [&](raster::TileWorker& worker) {
    ScopedFlushDenormals thread_ftz;
    for (int t = next.fetch_add(1); t < tiles; t = next.fetch_add(1))
      st.frame.render_tiles(st.shader, target, t, t + 1, worker);
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(run, std::ref(workers[i]));
  run(workers[0]);
  for (std::thread& t : pool) t.join();
  RenderResult result = st.prepared;
  result.stats.setup_seconds = 0;
  result.vertex_seconds = 0;
  for (const raster::TileWorker& w : workers) result.stats += w.stats();
  result.wall_seconds = seconds_since(start);
  return result;
}

RenderResult render_scene(const Scene& scene, const RenderOptions& options,
                          const raster::Target& target) {
  const PreparedScene prepared(scene, options);
  RenderResult result = prepared.render(target);
  result.stats.setup_seconds = prepared.prepared().stats.setup_seconds;
  result.vertex_seconds = prepared.prepared().vertex_seconds;
  result.wall_seconds += prepared.prepared().wall_seconds;
  return result;
}

Rgba8Image render_rgba8(const Scene& scene, const RenderOptions& options) {
  validate_render_options(scene, options);
  Rgba8Image image;
  image.width = options.width;
  image.height = options.height;
  image.pixels.assign(static_cast<size_t>(options.width) * options.height * 4, 0);
  raster::Target target;
  target.format = raster::Target::Format::rgba8_srgb;
  target.pixels = image.pixels.data();
  target.row_stride_bytes = static_cast<size_t>(options.width) * 4;
  image.result = render_scene(scene, options, target);
  return image;
}

}  // namespace specula
