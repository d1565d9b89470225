// Scene -> frame: stage 1 of a Scene, and the tile loop of stages 2-4 (see
// renderer/scene_frame.h).
#include "renderer/scene_frame.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "shading/lanes.h"

namespace specula {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool scene_has_vertex_colors(const Scene& scene) {
  for (const Instance& inst : scene.instances)
    if (!scene.meshes[inst.mesh].colors.empty()) return true;
  return false;
}

// The uv sets and tangents the scene's textured materials read (none: the layout of an
// untextured scene, unchanged).
TextureNeeds texture_needs(const Scene& scene) {
  TextureNeeds t;
  for (const Instance& inst : scene.instances) {
    const Mesh& mesh = scene.meshes[inst.mesh];
    const Material& m = scene.materials[mesh.material];
    if (!m.has_textures()) continue;
    for (const TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture,
                                    &m.normal_texture, &m.occlusion_texture, &m.emissive_texture}) {
      if (!slot->used()) continue;
      (slot->texcoord == 1 ? t.uv1 : t.uv0) = true;
    }
    if (m.normal_texture.used() && !mesh.tangents.empty()) t.tangents = true;
  }
  return t;
}

// `range` is the material's cos^n choice over its range of n (CosnChooser); where the choice is
// uniform (a --shininess override), `uniform`, the method prepared for that n as for untextured
// materials.
TexturedMaterial textured_material(const Material& m, glm::vec3 ambient_light,
                                   const MaterialOverrides& o, const MaterialChoice& choice,
                                   const cosn::PreparedRange& range, const cosn::Prepared& uniform) {
  TexturedMaterial t;
  t.base = textured_slot(m.base_color_texture, m.base_color_texture.texture);
  t.metallic_roughness = textured_slot(m.metallic_roughness_texture, m.metallic_roughness_texture.texture);
  t.normal = textured_slot(m.normal_texture, m.normal_texture.texture);
  t.occlusion = textured_slot(m.occlusion_texture, m.occlusion_texture.texture);
  t.emissive = textured_slot(m.emissive_texture, m.emissive_texture.texture);
  t.base_color = m.base_color;
  t.metallic = m.metallic;
  t.roughness = m.roughness;
  t.emissive_factor = m.emissive;
  t.ambient_light = ambient_light;
  t.model = effective_model(m, o);
  t.has_shininess = o.has_shininess;
  t.shininess = effective_shininess(m, o);
  t.cosn = range;
  t.uniform_n = !(choice.varying_n && range.method);
  t.uniform = uniform;
  return t;
}

bool same_desc(const raster::FrameDesc& a, const raster::FrameDesc& b) {
  return a.width == b.width && a.height == b.height && a.ssaa == b.ssaa &&
         a.num_varyings == b.num_varyings && a.needs_derivatives == b.needs_derivatives &&
         a.far_plane == b.far_plane && a.background == b.background;
}

void check_scene_indices(const Scene& scene) {
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (inst.mesh >= scene.meshes.size())
      throw std::invalid_argument("instance " + std::to_string(i) + " names mesh " +
                                  std::to_string(inst.mesh) + ", which does not exist");
    const Mesh& mesh = scene.meshes[inst.mesh];
    if (mesh.material >= scene.materials.size())
      throw std::invalid_argument("mesh " + std::to_string(inst.mesh) + " names material " +
                                  std::to_string(mesh.material) + ", which does not exist");
    if (mesh.normals.size() != mesh.positions.size())
      throw std::invalid_argument("mesh " + std::to_string(inst.mesh) + " has " +
                                  std::to_string(mesh.normals.size()) + " normals for " +
                                  std::to_string(mesh.positions.size()) + " positions");
    for (const auto* attribute : {&mesh.uvs, &mesh.uvs1})
      if (!attribute->empty() && attribute->size() != mesh.positions.size())
        throw std::invalid_argument("mesh " + std::to_string(inst.mesh) + " has " +
                                    std::to_string(attribute->size()) + " uvs for " +
                                    std::to_string(mesh.positions.size()) + " positions");
    if (!mesh.tangents.empty() && mesh.tangents.size() != mesh.positions.size())
      throw std::invalid_argument("mesh " + std::to_string(inst.mesh) + " has " +
                                  std::to_string(mesh.tangents.size()) + " tangents for " +
                                  std::to_string(mesh.positions.size()) + " positions");
    if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size())
      throw std::invalid_argument("mesh " + std::to_string(inst.mesh) + " has " +
                                  std::to_string(mesh.colors.size()) + " colours for " +
                                  std::to_string(mesh.positions.size()) + " positions");
  }
}

void check_textures(const Scene& scene) {
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    const std::string what = "texture " + std::to_string(i);
    if (t.width <= 0 || t.height <= 0 || t.channels < 1 || t.channels > 4 ||
        t.texels.size() != size_t(t.width) * size_t(t.height) * size_t(t.channels))
      throw std::invalid_argument(what + " needs width, height > 0, channels 1..4 and width x "
                                  "height x channels texels");
    for (const TextureLevel& l : t.mip_levels)
      if (l.width <= 0 || l.height <= 0 ||
          l.texels.size() != size_t(l.width) * size_t(l.height) * size_t(t.channels))
        throw std::invalid_argument(what + " has a mip level whose texels do not match its size");
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    for (const TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture,
                                    &m.normal_texture, &m.occlusion_texture, &m.emissive_texture})
      if (slot->texture >= int(scene.textures.size()) || slot->texture < -1 ||
          (slot->used() && slot->texcoord != 0 && slot->texcoord != 1))
        throw std::invalid_argument("material " + std::to_string(i) + " names texture " +
                                    std::to_string(slot->texture) + " on uv set " +
                                    std::to_string(slot->texcoord) + ", which does not exist");
  }
}

}  // namespace

struct SceneFrame::Workers {
  std::vector<raster::TileWorker> tiles;  // one per pool worker
};

SceneFrame::SceneFrame() : workers_(std::make_unique<Workers>()) {}
SceneFrame::~SceneFrame() = default;
SceneFrame::SceneFrame(SceneFrame&&) noexcept = default;
SceneFrame& SceneFrame::operator=(SceneFrame&&) noexcept = default;

int SceneFrame::tile_rows_in_pixels() const { return raster::kTileSize / frame_->desc().ssaa; }

namespace {

// The frame's setup threads: the pool's workers.
raster::SetupThreads setup_threads(WorkerPool* pool) {
  raster::SetupThreads threads;
  if (pool == nullptr) return threads;
  threads.count = pool->size();
  threads.pool = pool;
  threads.run = [](const void* p, const void* job, void (*call)(const void* job, int worker)) {
    const_cast<WorkerPool*>(static_cast<const WorkerPool*>(p))->run([&](int w) { call(job, w); });
  };
  return threads;
}

// Part `part` of `parts` of [0, n).
size_t part_begin(size_t n, int part, int parts) {
  return n * static_cast<size_t>(part) / static_cast<size_t>(parts);
}

// What the cos^n choice starts an instance's bounds from (renderer/cosn_choice.cpp).
Bounds no_bounds() {
  Bounds b;
  b.min = glm::vec3(std::numeric_limits<float>::max());
  b.max = glm::vec3(-std::numeric_limits<float>::max());
  return b;
}

// World bounds of vertices [begin, end) of an instance that is not drawn (the cos^n choice
// counts it all the same).
void widen_by_world_positions(const Mesh& mesh, const glm::mat4& world, size_t begin, size_t end,
                              Bounds& b) {
  for (size_t v = begin; v < end; ++v) {
    const glm::vec3 w = glm::vec3(world * glm::vec4(mesh.positions[v], 1.0f));
    b.min = glm::min(b.min, w);
    b.max = glm::max(b.max, w);
  }
}

}  // namespace

void SceneFrame::prepare(const Scene& scene, const FrameOptions& options, WorkerPool* pool) {
  const Clock::time_point start = Clock::now();
  validate_frame_options(scene, options);
  check_scene_indices(scene);
  check_textures(scene);
  // Setup runs FTZ+DAZ like the render threads (docs/design.md floating-point mode).
  ScopedFlushDenormals ftz;
  const FrameCamera camera = frame_camera(scene, options);

  SceneShader& shader = shader_;
  prepare_frame_lights(scene, options, shader.lights);
  shader.viewer = camera.viewer;
  const bool rebuild_position = !camera.viewer.orthographic;
  const TextureNeeds needs = texture_needs(scene);
  shader.layout = varying_layout(rebuild_position, scene_has_vertex_colors(scene), needs);
  shader.textures.clear();
  for (const Texture& t : scene.textures) shader.textures.push_back(texture_view(t));
  shader.from_w = {};
  if (rebuild_position)
    shader.from_w = position_from_w(camera.clip_from_world, options.width * options.ssaa,
                                    options.height * options.ssaa);

  raster::FrameDesc desc;
  desc.width = options.width;
  desc.height = options.height;
  desc.ssaa = options.ssaa;
  desc.num_varyings = shader.layout.count;
  desc.needs_derivatives = needs.any();
  desc.far_plane = camera.far_plane;
  desc.background = options.background;
  if (frame_ && same_desc(frame_->desc(), desc))
    frame_->reset();
  else
    frame_.emplace(desc);

  RenderResult& result = prepared_;
  result.stats = {};
  result.vertex_seconds = result.wall_seconds = 0;
  result.width = options.width;
  result.height = options.height;

  // The draws (one per instance not wholly discarded) and their vertex arrays sized, on this
  // thread; then the vertex pass split over the pool, every worker a part of every instance.
  const Clock::time_point vertex_start = Clock::now();
  const size_t num_instances = scene.instances.size();
  vertices_.resize(num_instances);
  transforms_.resize(num_instances);
  drawn_.resize(num_instances);
  shader.draws.clear();
  size_t total_vertices = 0;
  for (size_t i = 0; i < num_instances; ++i) {
    const Instance& inst = scene.instances[i];
    const Mesh& mesh = scene.meshes[inst.mesh];
    const Material& mat = scene.materials[mesh.material];
    transforms_[i] = instance_transform(inst.world, clip_from_object(camera, inst));
    total_vertices += mesh.positions.size();
    const bool mask = mat.alpha_mode == AlphaMode::mask;
    drawn_[i] = !(mask && mesh.colors.empty() && mat.alpha < mat.alpha_cutoff);  // all discarded
    if (drawn_[i]) size_instance_vertices(mesh, shader.layout, vertices_[i]);
  }
  constexpr size_t kVerticesPerWorker = 4096;  // fewer are not worth waking a thread for
  const int workers = pool == nullptr ? 1
                      : static_cast<int>(std::min<size_t>(pool->size(),
                                                          std::max<size_t>(1, total_vertices / kVerticesPerWorker)));
  part_bounds_.assign(static_cast<size_t>(workers) * num_instances, no_bounds());
  const auto vertex_job = [&](int w) {
    if (w >= workers) return;
    for (size_t i = 0; i < num_instances; ++i) {
      const Mesh& mesh = scene.meshes[scene.instances[i].mesh];
      const size_t n = mesh.positions.size();
      const size_t b = part_begin(n, w, workers), e = part_begin(n, w + 1, workers);
      Bounds& bounds = part_bounds_[static_cast<size_t>(w) * num_instances + i];
      if (drawn_[i])
        transform_vertices(mesh, transforms_[i], shader.layout, b, e, vertices_[i], bounds);
      else
        widen_by_world_positions(mesh, transforms_[i].world, b, e, bounds);
    }
  };
  if (workers == 1) vertex_job(0);
  else pool->run(vertex_job);
  instance_bounds_.assign(num_instances, no_bounds());
  for (int w = 0; w < workers; ++w)
    for (size_t i = 0; i < num_instances; ++i) {
      const Bounds& part = part_bounds_[static_cast<size_t>(w) * num_instances + i];
      instance_bounds_[i].min = glm::min(instance_bounds_[i].min, part.min);
      instance_bounds_[i].max = glm::max(instance_bounds_[i].max, part.max);
    }

  result.vertex_seconds = seconds_since(vertex_start);

  textured_shininess_ranges(scene, shader.shininess_ranges);
  chooser_.choose(scene, options, shader.lights, chosen_, shader.shininess_ranges,
                  &instance_bounds_);
  shader.textured.clear();
  std::vector<int>& textured_index = shader.textured_of_material;
  textured_index.assign(scene.materials.size(), -1);
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    if (!scene.materials[m].has_textures()) continue;
    textured_index[m] = int(shader.textured.size());
    shader.textured.push_back(textured_material(scene.materials[m], scene.ambient, options.overrides,
                                                chosen_.choices[m], chosen_.prepared_range[m],
                                                chosen_.prepared[m]));
  }
  shader.materials.clear();
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    ShadingMaterial material =
        prepare_material(scene.materials[m], scene.ambient, options.overrides, chosen_.prepared[m]);
    if (chosen_.choices[m].skip_below > material.cosn.zero_below)  // auto's tail
      skip_specular_at_or_below(material, chosen_.choices[m].skip_below);
    shader.materials.push_back(material);
  }
  result.materials.resize(chosen_.choices.size());
  std::copy(chosen_.choices.begin(), chosen_.choices.end(), result.materials.begin());

  for (size_t i = 0; i < num_instances; ++i) {
    if (!drawn_[i]) continue;
    const Instance& inst = scene.instances[i];
    const Mesh& mesh = scene.meshes[inst.mesh];
    const Material& mat = scene.materials[mesh.material];
    DrawShading d;
    d.material = mesh.material;
    d.flip_back_normals = mat.double_sided;
    d.alpha = mat.alpha;
    d.alpha_cutoff = mat.alpha_cutoff;
    const bool mask = mat.alpha_mode == AlphaMode::mask;
    d.textured = textured_index[mesh.material];
    d.has_uv0 = !mesh.uvs.empty() && shader.layout.uv0 >= 0;
    d.has_uv1 = !mesh.uvs1.empty() && shader.layout.uv1 >= 0;
    d.has_tangents = !mesh.tangents.empty() && shader.layout.tangent >= 0;
    d.discard_by_alpha = mask && (!mesh.colors.empty() || mat.base_color_texture.used());
    raster::DrawInput draw;
    draw.positions = vertices_[i].clip;
    draw.varyings = vertices_[i].varyings;
    draw.indices = mesh.indices;
    draw.cull = mat.double_sided ? raster::CullMode::none : raster::CullMode::back;
    draw.front_ccw = glm::determinant(glm::mat3(inst.world)) >= 0.0f;
    draw.draw_id = static_cast<uint32_t>(shader.draws.size());
    draw.needs_discard = d.discard_by_alpha;
    shader.draws.push_back(d);
    frame_->add_draw(draw);
  }
  frame_->prepare(setup_threads(pool));
  result.stats = frame_->stats();
  result.wall_seconds = seconds_since(start);
}

DrawResult SceneFrame::draw(const raster::Target& target, WorkerPool& pool, TileRows rows,
                            const std::atomic<bool>* cancel) const {
  const Clock::time_point start = Clock::now();
  const raster::Frame& frame = *frame_;
  const int tile_rows = tile_rows_in_pixels();
  const int first_tile_row = std::max(rows.first_row, 0) / tile_rows;
  const int end_tile_row =
      std::min(frame.tiles_y(), (std::min(rows.end_row, frame.desc().height) + tile_rows - 1) / tile_rows);
  const int first = first_tile_row * frame.tiles_x();
  const int last = std::max(first, end_tile_row * frame.tiles_x());
  std::vector<raster::TileWorker>& tile_workers = workers_->tiles;
  if (static_cast<int>(tile_workers.size()) < pool.size()) tile_workers.resize(pool.size());
  for (raster::TileWorker& w : tile_workers) {
    w.reset_stats();
    w.reserve_for(frame);
  }
  // Tiles are independent (per-tile state only), so the bytes do not depend on which worker
  // takes which tile. Workers take runs of `chunk` consecutive tiles: neighbours share the
  // triangles that cross their edge (whose records are then still in this core's cache) and
  // render_tiles prefetches the next tile's records within a run. At least 8 runs per worker
  // are kept for the balance at the end of the frame.
  const int chunk = std::clamp((last - first) / (8 * pool.size()), 1, 8);
  std::atomic<int> next{first};
  std::atomic<bool> stopped{false};
  std::exception_ptr failure;  // the first exception of any worker, rethrown on this thread
  std::mutex failure_mutex;
  const auto job = [&](int w) {
    try {
      for (int t = next.fetch_add(chunk); t < last; t = next.fetch_add(chunk)) {
        if (stopped.load(std::memory_order_relaxed) ||
            (cancel && cancel->load(std::memory_order_relaxed))) {
          stopped.store(true, std::memory_order_relaxed);
          return;
        }
        frame.render_tiles(shader_, target, t, std::min(t + chunk, last), tile_workers[w]);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stopped.store(true, std::memory_order_relaxed);
    }
  };
  pool.run(job);
  if (failure) std::rethrow_exception(failure);
  DrawResult result;
  for (int w = 0; w < pool.size(); ++w) result.stats += tile_workers[w].stats();
  result.cancelled = stopped.load();
  result.wall_seconds = seconds_since(start);
  return result;
}

PreparedScene::PreparedScene(const Scene& scene, const FrameOptions& options) {
  // As many workers as the frame has tiles, at most (the tile count checked only for a valid size).
  const auto tiles = [](int pixels, int ssaa) {
    return std::max(1, (pixels * ssaa + raster::kTileSize - 1) / raster::kTileSize);
  };
  const bool sized = options.width >= 1 && options.height >= 1 && options.width <= raster::kMaxViewport &&
                     options.height <= raster::kMaxViewport && options.ssaa >= 1 && options.ssaa <= 4;
  const int num_tiles = sized ? tiles(options.width, options.ssaa) * tiles(options.height, options.ssaa) : 1;
  pool_ = std::make_unique<WorkerPool>(std::max(1, std::min(options.threads, num_tiles)));
  frame_.prepare(scene, options, pool_.get());
}

RenderResult PreparedScene::render(const raster::Target& target) const {
  const DrawResult drawn = frame_.draw(target, *pool_);
  RenderResult result = frame_.prepared();
  result.stats.setup_seconds = 0;
  result.vertex_seconds = 0;
  result.stats += drawn.stats;
  result.wall_seconds = drawn.wall_seconds;
  return result;
}

RenderResult render_scene(const Scene& scene, const FrameOptions& options,
                          const raster::Target& target) {
  const PreparedScene prepared(scene, options);
  RenderResult result = prepared.render(target);
  result.stats.setup_seconds = prepared.prepared().stats.setup_seconds;
  result.vertex_seconds = prepared.prepared().vertex_seconds;
  result.wall_seconds += prepared.prepared().wall_seconds;
  return result;
}

}  // namespace specula
