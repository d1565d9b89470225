// The same specula Scene drawn by specula's public Renderer and by Mesa's llvmpipe (through
// OSMesa), one side per process, so that the two can be timed alternately and pinned alike
// (scripts/llvmpipe_matrix.py runs the matrix and writes the table).
//
//   bench_llvmpipe --side specula|llvmpipe --scene sphere:1000 [--lights L] [--n N]
//                  [--model phong|blinn] [--width W] [--height H] [--threads T]
//                  [--cosn METHOD] [--frames F] [--image out.pam]
//     prints one line: side=... first_ms=... ms=f1,f2,... (the frames after the first)
//   bench_llvmpipe --compare a.pam b.pam
//     prints: covered=... only_one=... psnr_db=... max_diff=... over the pixels both images
//     cover (alpha 255 in both; only_one counts the pixels just one of them covers)
//
// Equal work: both sides take the scene's triangles as they are (object-space positions and
// normals, index lists), the frame camera's clip_from_object matrix per instance (the float
// product the vertex pass uses), the lights in the shader's form (radiance with exposure, range
// window, spot cone) and each material's ambient, kd, ks and emissive with --model and --n applied
// to every material. The GLSL fragment shader evaluates docs/design.md's equations per pixel:
// normals interpolated and renormalised (flipped on back faces of double-sided materials),
// S = cosn(x, n) = x^n for x > 0 else 0, S = 0 where N·L <= 0; the colour is clamped and GL's
// sRGB framebuffer (GL_SRGB8_ALPHA8, GL_FRAMEBUFFER_SRGB) encodes it to 8 bits, which costs
// llvmpipe less than the sRGB curve in the shader. llvmpipe's pow is its own polynomial
// approximation. The shader is generated per row (fragment_shader) with the lights' types known.
// The llvmpipe side uploads the vertex and index buffers once (as a GL program would); each
// frame is clear, one draw per instance into a framebuffer object and glReadPixels into the
// caller's buffer (specula's frame ends with the image in the caller's memory too). The specula
// side calls Renderer::render once per frame, prepare included.
// --lights L keeps the first L lights of a scene (the sphere scenes are built with L lights).
// Threads: specula renders with --threads T workers (the calling thread included); llvmpipe gets
// LP_NUM_THREADS=T raster threads beside its calling thread. Pin both to the same T CPUs
// (taskset) to give them the same cores. On one CPU, LP_NUM_THREADS=1 is llvmpipe's faster choice
// (0, rasterising on the calling thread, was slower on the 1M-triangle sphere).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "renderer/cosn_choice.h"
#include "renderer/frame_camera.h"
#include "renderer/frame_options.h"
#include "scene/builtin_scenes.h"
#include "shading/shading_light.h"
#include "shading/shading_material.h"
#include "specula/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "bench_llvmpipe: " << what << "\n";
  std::exit(2);
}

struct Args {
  std::string side, scene = "sphere:1000", model = "blinn", cosn = "pow-float", image;
  int lights = 4, width = 1280, height = 720, threads = 1, frames = 20;
  float n = 32.0f;
  std::string compare_a, compare_b;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail(k + " needs a value");
      return argv[++i];
    };
    if (k == "--side") a.side = value();
    else if (k == "--scene") a.scene = value();
    else if (k == "--lights") a.lights = std::stoi(value());
    else if (k == "--n") a.n = std::stof(value());
    else if (k == "--model") a.model = value();
    else if (k == "--width") a.width = std::stoi(value());
    else if (k == "--height") a.height = std::stoi(value());
    else if (k == "--threads") a.threads = std::stoi(value());
    else if (k == "--cosn") a.cosn = value();
    else if (k == "--frames") a.frames = std::stoi(value());
    else if (k == "--image") a.image = value();
    else if (k == "--compare") a.compare_a = value(), a.compare_b = value();
    else fail("unknown argument " + k);
  }
  if (a.model != "phong" && a.model != "blinn") fail("--model must be phong or blinn");
  if (a.threads < 1 || a.frames < 1 || a.lights < 1) fail("--threads, --frames, --lights >= 1");
  return a;
}

// The scene of a row: sphere:N is built with L lights; other scenes keep their first L lights.
specula::Scene make_scene(const Args& a) {
  const bool sphere = a.scene.rfind("sphere:", 0) == 0 && a.scene.find(':', 7) == std::string::npos;
  specula::Scene scene =
      specula::make_builtin_scene(sphere ? a.scene + ":" + std::to_string(a.lights) : a.scene);
  if (scene.lights.size() > static_cast<size_t>(a.lights)) scene.lights.resize(a.lights);
  return scene;
}

specula::MaterialOverrides overrides_of(const Args& a) {
  specula::MaterialOverrides o;
  o.has_model = true;
  o.model = a.model == "phong" ? specula::ShadingModel::phong : specula::ShadingModel::blinn;
  o.has_shininess = true;
  o.shininess = a.n;
  return o;
}

void write_pam(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba) {
  std::ofstream f(path, std::ios::binary);
  f << "P7\nWIDTH " << w << "\nHEIGHT " << h << "\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n";
  f.write(reinterpret_cast<const char*>(rgba.data()), static_cast<std::streamsize>(rgba.size()));
  if (!f) fail("cannot write " + path);
}

std::vector<unsigned char> read_pam(const std::string& path, int& w, int& h) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail("cannot read " + path);
  std::string line;
  w = h = 0;
  while (std::getline(f, line) && line != "ENDHDR") {
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "WIDTH") s >> w;
    if (key == "HEIGHT") s >> h;
  }
  std::vector<unsigned char> rgba(static_cast<size_t>(w) * h * 4);
  f.read(reinterpret_cast<char*>(rgba.data()), static_cast<std::streamsize>(rgba.size()));
  if (!f) fail(path + " is not a PAM image of this program");
  return rgba;
}

int compare(const Args& a) {
  int wa, ha, wb, hb;
  const std::vector<unsigned char> x = read_pam(a.compare_a, wa, ha), y = read_pam(a.compare_b, wb, hb);
  if (wa != wb || ha != hb) fail("the images differ in size");
  uint64_t covered = 0, only_one = 0;
  double sum2 = 0;
  int max_diff = 0;
  for (size_t p = 0; p < x.size(); p += 4) {
    const bool cx = x[p + 3] == 255, cy = y[p + 3] == 255;
    if (cx != cy) ++only_one;
    if (!(cx && cy)) continue;
    ++covered;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int{x[p + c]} - int{y[p + c]});
      max_diff = std::max(max_diff, d);
      sum2 += double(d) * d;
    }
  }
  const double mse = covered ? sum2 / (3.0 * double(covered)) : 0.0;
  const double psnr = mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : INFINITY;
  std::printf("covered=%llu only_one=%llu psnr_db=%.2f max_diff=%d\n",
              static_cast<unsigned long long>(covered), static_cast<unsigned long long>(only_one),
              psnr, max_diff);
  return 0;
}

void print_times(const std::string& side, const std::vector<double>& ms) {
  std::printf("side=%s first_ms=%.3f ms=", side.c_str(), ms[0]);
  for (size_t i = 1; i < ms.size(); ++i) std::printf("%s%.3f", i > 1 ? "," : "", ms[i]);
  std::printf("\n");
}

int run_specula(const Args& a, const specula::Scene& scene) {
  specula::RendererOptions ro;
  ro.threads = a.threads;
  specula::Renderer renderer(ro);
  if (!renderer.status()) fail(renderer.status().error());
  specula::RenderOptions o;
  o.cosn = a.cosn;
  o.model = overrides_of(a).model;
  o.shininess = a.n;
  o.background = glm::vec4(0.0f);  // alpha = coverage, as the GL side's clear
  std::vector<unsigned char> rgba(static_cast<size_t>(a.width) * a.height * 4);
  specula::ImageView view{rgba.data(), a.width, a.height, static_cast<size_t>(a.width) * 4,
                          specula::PixelFormat::rgba8_srgb};
  std::vector<double> ms;
  for (int f = 0; f <= a.frames; ++f) {
    const Clock::time_point t0 = Clock::now();
    const specula::Status s = renderer.render(scene, o, view);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!s) fail(s.error());
  }
  if (!a.image.empty()) write_pam(a.image, a.width, a.height, rgba);
  print_times("specula", ms);
  return 0;
}

constexpr int kMaxLights = 8;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 clip_from_object;
uniform mat4 world;
uniform mat3 normal_matrix;
out vec3 world_position;
out vec3 world_normal;
void main() {
  gl_Position = clip_from_object * vec4(position, 1.0);
  world_position = vec3(world * vec4(position, 1.0));
  world_normal = normal_matrix * normal;
}
)";

// docs/design.md "The shading model", specialised per frame as a GL program would specialise
// its shader permutations: the light loop is unrolled with each light's type and range window
// known when the shader is compiled, and Phong or Blinn chosen then (llvmpipe runs a uniform
// branch with masks, so both sides of it would cost every fragment).
std::string fragment_shader(const std::vector<specula::ShadingLight>& lights, bool blinn) {
  std::ostringstream s;
  s << R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
out vec4 color;
uniform vec3 light_radiance[8];
uniform vec3 light_position[8];
uniform vec3 light_to_light[8];
uniform float light_inv_range4[8];
uniform float light_cone_scale[8];
uniform float light_cone_offset[8];
uniform vec3 eye;
uniform bool orthographic;
uniform vec3 to_viewer;
uniform float n;
uniform bool double_sided;
uniform vec3 ambient, kd, ks, emissive;
float cosn(float x) { return (x > 0.0 && n > 0.0) ? pow(x, n) : 0.0; }
void main() {
  vec3 v = orthographic ? to_viewer : eye - world_position;
  v = dot(v, v) > 1e-20 ? normalize(v) : vec3(0.0);
  vec3 nn = world_normal;
  nn = dot(nn, nn) > 1e-20 ? normalize(nn) : v;
  if (double_sided && !gl_FrontFacing) nn = -nn;
  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
)";
  for (size_t k = 0; k < lights.size(); ++k) {
    const specula::ShadingLight& light = lights[k];
    s << "  {\n    const int i = " << k << ";\n    vec3 l = light_to_light[i];\n"
      << "    float attenuation = 1.0;\n";
    if (light.type != specula::LightType::directional) {
      s << "    vec3 d = light_position[i] - world_position;\n    float d2 = dot(d, d);\n"
        << "    l = d2 > 1e-20 ? d / sqrt(d2) : vec3(0.0);\n"
        << "    attenuation = d2 > 1e-20 ? 1.0 / d2 : 0.0;\n";
      if (light.inv_range4 > 0.0f)
        s << "    attenuation *= clamp(1.0 - d2 * d2 * light_inv_range4[i], 0.0, 1.0);\n";
      if (light.type == specula::LightType::spot)
        s << "    float cone = clamp(dot(l, light_to_light[i]) * light_cone_scale[i] + "
          << "light_cone_offset[i], 0.0, 1.0);\n    attenuation *= cone * cone;\n";
    }
    s << "    float ndl = dot(nn, l);\n    if (ndl > 0.0) {\n"
      << "      diffuse += light_radiance[i] * (ndl * attenuation);\n";
    if (blinn)
      s << "      vec3 h = l + v;\n      float x = dot(h, h) > 1e-20 ? dot(nn, normalize(h)) : 0.0;\n";
    else
      s << "      float x = 2.0 * ndl * dot(nn, v) - dot(l, v);\n";
    s << "      specular += light_radiance[i] * (attenuation * cosn(x));\n    }\n  }\n";
  }
  s << R"(  vec3 c = ambient + kd * diffuse + ks * specular + emissive;
  color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
)";
  return s.str();
}

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    fail(std::string("GLSL: ") + log);
  }
  return s;
}

int run_llvmpipe(const Args& a, const specula::Scene& scene) {
  setenv("LP_NUM_THREADS", std::to_string(a.threads).c_str(), 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) fail("OSMesaCreateContextAttribs failed (no GL 3.3 core context)");
  // The frame is drawn into a framebuffer object and read back with glReadPixels, not into
  // OSMesa's own buffer: OSMesa copies that one out pixel by pixel on every glFinish, at a cost
  // of tens of ms a frame that a program of its own would not pay.
  unsigned char window[4];
  if (!OSMesaMakeCurrent(ctx, window, GL_UNSIGNED_BYTE, 1, 1)) fail("OSMesaMakeCurrent failed");
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (renderer.find("llvmpipe") == std::string::npos) fail("the GL renderer is " + renderer);
  GLuint fbo, buffers_rb[2];
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(2, buffers_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, buffers_rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, a.width, a.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers_rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, buffers_rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, a.width, a.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers_rb[1]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("incomplete framebuffer");
  std::vector<unsigned char> rgba(static_cast<size_t>(a.width) * a.height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);

  specula::FrameOptions fo;
  fo.width = a.width;
  fo.height = a.height;
  fo.overrides = overrides_of(a);
  const specula::FrameCamera camera = specula::frame_camera(scene, fo);
  std::vector<specula::ShadingLight> lights;
  specula::prepare_frame_lights(scene, fo, lights);
  if (lights.size() > kMaxLights) fail("more than 8 lights");
  const bool blinn = fo.overrides.model == specula::ShadingModel::blinn;
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, kVertexShader));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment_shader(lights, blinn).c_str()));
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) fail("GLSL program does not link");
  glUseProgram(program);
  glEnable(GL_FRAMEBUFFER_SRGB);  // GL encodes sRGB on write, as a GL program would
  auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
  const int nl = static_cast<int>(lights.size());
  for (int i = 0; i < nl; ++i) {
    const specula::ShadingLight& l = lights[i];
    auto at = [&](const char* name) {
      char full[64];
      std::snprintf(full, sizeof full, "%s[%d]", name, i);
      return loc(full);
    };
    glUniform3fv(at("light_radiance"), 1, glm::value_ptr(l.radiance));
    glUniform3fv(at("light_position"), 1, glm::value_ptr(l.position));
    glUniform3fv(at("light_to_light"), 1, glm::value_ptr(l.to_light));
    glUniform1f(at("light_inv_range4"), l.inv_range4);
    glUniform1f(at("light_cone_scale"), l.cone_scale);
    glUniform1f(at("light_cone_offset"), l.cone_offset);
  }
  glUniform3fv(loc("eye"), 1, glm::value_ptr(camera.viewer.position));
  glUniform1i(loc("orthographic"), camera.viewer.orthographic);
  glUniform3fv(loc("to_viewer"), 1, glm::value_ptr(camera.viewer.to_viewer));

  struct Draw {
    GLuint vao = 0;
    GLsizei count = 0;
    glm::mat4 clip_from_object, world;
    glm::mat3 normal_matrix;
    uint32_t material = 0;
    bool ccw = true;
  };
  std::vector<Draw> draws;
  for (const specula::Instance& inst : scene.instances) {
    const specula::Mesh& mesh = scene.meshes[inst.mesh];
    if (!mesh.colors.empty()) fail("vertex colours are not drawn by the GL side");
    Draw d;
    glGenVertexArrays(1, &d.vao);
    glBindVertexArray(d.vao);
    GLuint buffers[3];
    glGenBuffers(3, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, mesh.positions.size() * sizeof(glm::vec3), mesh.positions.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, mesh.normals.size() * sizeof(glm::vec3), mesh.normals.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(uint32_t), mesh.indices.data(), GL_STATIC_DRAW);
    d.count = static_cast<GLsizei>(mesh.indices.size());
    d.clip_from_object = specula::clip_from_object(camera, inst);
    d.world = inst.world;
    d.normal_matrix = glm::inverseTranspose(glm::mat3(inst.world));
    d.material = mesh.material;
    d.ccw = glm::determinant(glm::mat3(inst.world)) >= 0.0f;
    draws.push_back(d);
  }
  glBindVertexArray(0);
  glViewport(0, 0, a.width, a.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);  // a later triangle at equal depth wins, as in specula's >= on reversed-Z
  glClearColor(0, 0, 0, 0);
  glCullFace(GL_BACK);

  std::vector<double> ms;
  for (int f = 0; f <= a.frames; ++f) {
    const Clock::time_point t0 = Clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const Draw& d : draws) {
      const specula::Material& m = scene.materials[d.material];
      glUniformMatrix4fv(loc("clip_from_object"), 1, GL_FALSE, glm::value_ptr(d.clip_from_object));
      glUniformMatrix4fv(loc("world"), 1, GL_FALSE, glm::value_ptr(d.world));
      glUniformMatrix3fv(loc("normal_matrix"), 1, GL_FALSE, glm::value_ptr(d.normal_matrix));
      glUniform1f(loc("n"), specula::effective_shininess(m, fo.overrides));
      glUniform1i(loc("double_sided"), m.double_sided);
      const glm::vec3 ambient = scene.ambient * m.ka;
      glUniform3fv(loc("ambient"), 1, glm::value_ptr(ambient));
      glUniform3fv(loc("kd"), 1, glm::value_ptr(m.kd));
      glUniform3fv(loc("ks"), 1, glm::value_ptr(m.ks));
      glUniform3fv(loc("emissive"), 1, glm::value_ptr(m.emissive));
      if (m.double_sided) glDisable(GL_CULL_FACE);
      else glEnable(GL_CULL_FACE);
      glFrontFace(d.ccw ? GL_CCW : GL_CW);
      glBindVertexArray(d.vao);
      glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
    }
    // Into the caller's memory, as specula's resolve writes it (rows bottom-up: flipped below).
    glReadPixels(0, 0, a.width, a.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  if (glGetError() != GL_NO_ERROR) fail("GL error");
  const size_t row = static_cast<size_t>(a.width) * 4;
  for (int y = 0; y < a.height / 2; ++y)
    std::swap_ranges(rgba.begin() + y * row, rgba.begin() + (y + 1) * row,
                     rgba.begin() + (a.height - 1 - y) * row);
  if (!a.image.empty()) write_pam(a.image, a.width, a.height, rgba);
  print_times("llvmpipe", ms);
  OSMesaDestroyContext(ctx);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  if (!a.compare_a.empty()) return compare(a);
  const specula::Scene scene = make_scene(a);
  if (a.side == "specula") return run_specula(a, scene);
  if (a.side == "llvmpipe") return run_llvmpipe(a, scene);
  fail("--side must be specula or llvmpipe (or --compare A B)");
}
