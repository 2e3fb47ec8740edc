#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/dynamic_scene.h"
#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/static_scene.h"
#include "sim/world/frames.h"

namespace invd {
namespace {

const char* kVertexShader = R"(#version 120
attribute vec3 a_pos;
attribute vec4 a_col;
uniform mat4 u_mvp;
uniform mat4 u_mv;
varying vec4 v_col;
varying float v_dist;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  v_col = a_col;
  v_dist = length((u_mv * vec4(a_pos, 1.0)).xyz);
})";

const char* kFragmentShader = R"(#version 120
uniform float u_fog;
uniform vec3 u_fog_col;
uniform float u_bright;
uniform float u_shadow;
varying vec4 v_col;
varying float v_dist;
void main() {
  float t = exp(-u_fog * v_dist);
  float e = v_col.a;
  vec3 c = v_col.rgb * mix(u_bright, 1.0, e);
  vec3 o = mix(u_fog_col, c, mix(t, sqrt(t), e));
  if (u_shadow > 0.5) o = mix(vec3(1.0), v_col.rgb, t);
  gl_FragColor = vec4(o, 1.0);
})";

using Mat4f = Eigen::Matrix4f;

// Sky colours by elevation (degrees). Below the horizon the clear colour (the horizon's, or the
// fog's) shows wherever the ground does not reach, so the dome costs no fragments there.
struct SkyBand {
  double elevation;
  Rgb colour;
};
constexpr SkyBand kSky[] = {{0, {200, 214, 228}},  {6, {182, 204, 228}},  {15, {160, 190, 226}},
                            {30, {130, 170, 220}}, {60, {100, 145, 210}}, {90, {95, 140, 208}}};

std::vector<Vertex> skyDome() {
  std::vector<Vertex> v;
  const int n = 24;
  const double r = 50;
  auto vertex = [&](int i, int band) {
    const double az = 2 * kPi * i / n, el = kSky[band].elevation * kPi / 180;
    const Rgb c = kSky[band].colour;
    return Vertex{float(r * std::cos(el) * std::cos(az)),
                  float(r * std::cos(el) * std::sin(az)),
                  float(r * std::sin(el)),
                  c.r,
                  c.g,
                  c.b,
                  0};
  };
  for (int b = 0; b + 1 < int(std::size(kSky)); ++b)
    for (int i = 0; i < n; ++i) {
      const Vertex a = vertex(i, b), c = vertex(i + 1, b), d = vertex(i + 1, b + 1),
                   e = vertex(i, b + 1);
      v.insert(v.end(), {a, c, d, a, d, e});
    }
  return v;
}

// Frustum planes (a, b, c, d) of a clip matrix; a point is inside when all are >= 0.
std::array<Eigen::Vector4f, 6> frustum(const Mat4f& m) {
  std::array<Eigen::Vector4f, 6> p;
  for (int i = 0; i < 3; ++i) {
    p[2 * i] = (m.row(3) + m.row(i)).transpose();
    p[2 * i + 1] = (m.row(3) - m.row(i)).transpose();
  }
  return p;
}

bool boxVisible(const std::array<Eigen::Vector4f, 6>& planes, const Eigen::Vector3f& lo,
                const Eigen::Vector3f& hi) {
  for (const auto& pl : planes) {
    const Eigen::Vector3f pos((pl.x() > 0 ? hi : lo).x(), (pl.y() > 0 ? hi : lo).y(),
                              (pl.z() > 0 ? hi : lo).z());
    if (pl.head<3>().dot(pos) + pl.w() < 0) return false;
  }
  return true;
}

}  // namespace

Eigen::Vector3d RenderConfig::sunDirection() const {
  const double el = sun_elevation * kPi / 180, az = sun_azimuth * kPi / 180;
  return {std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
}

Eigen::Matrix4d glProjection(const Camera& cam, double n, double f) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2 * cam.fx / cam.width;
  p(0, 2) = 1 - 2 * cam.cx / cam.width;
  p(1, 1) = 2 * cam.fy / cam.height;
  p(1, 2) = 2 * cam.cy / cam.height - 1;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = -1;
  return p;
}

namespace {

// One camera's viewport of the window depth buffer (origin bottom left, at x0, y0) as metric
// depth along the optical axis: the inverse of glProjection's depth mapping.
void readDepth(const std::vector<float>& window, int window_w, int x0, int y0, const Camera& cam,
               const RenderConfig& cfg, CameraDepth* out) {
  out->camera = cam.name;
  out->width = cam.width;
  out->height = cam.height;
  out->metres.resize(size_t(cam.width) * cam.height);
  const double n = cfg.near, f = cfg.far;
  for (int r = 0; r < cam.height; ++r) {
    const float* src = &window[size_t(y0 + cam.height - 1 - r) * window_w + size_t(x0)];
    float* dst = &out->metres[size_t(r) * cam.width];
    for (int c = 0; c < cam.width; ++c) {
      const double ndc = 2.0 * src[c] - 1.0;
      dst[c] = src[c] >= 1.0f ? 0.0f : float(2 * f * n / ((f + n) - ndc * (f - n)));
    }
  }
}

}  // namespace

struct SceneRenderer::Gpu {
  const GlApi& g;
  GLuint program = 0, vbo_static = 0, vbo_dynamic = 0, vbo_shadow = 0, vbo_sky = 0;
  GLuint fbo = 0, rb_colour = 0, rb_depth = 0;
  int fbo_w = 0, fbo_h = 0, max_size = 0;
  GLint u_mvp = -1, u_mv = -1, u_fog = -1, u_fog_col = -1, u_bright = -1, u_shadow = -1;
  int sky_count = 0;
  bool has_map = false;
  Vec2 origin{0, 0}, terrain_lo{0, 0}, terrain_hi{0, 0};
  std::vector<TiledMesh::Tile> tiles;
  size_t static_vertices = 0;
  std::vector<DebugMarker> markers;
  DynamicGeometry dynamic;
  std::vector<uint8_t> pixels;
  std::vector<float> depth;  // window depth in [0, 1] of the last batch
  RenderStats stats;

  explicit Gpu(const GlApi& api) : g(api) {}
  ~Gpu() {
    GLuint buffers[] = {vbo_static, vbo_dynamic, vbo_shadow, vbo_sky};
    g.glDeleteBuffers(4, buffers);
    g.glDeleteFramebuffers(1, &fbo);
    GLuint rbs[] = {rb_colour, rb_depth};
    g.glDeleteRenderbuffers(2, rbs);
    g.glDeleteProgram(program);
  }

  GLuint compile(GLenum type, const char* src) {
    const GLuint s = g.glCreateShader(type);
    g.glShaderSource(s, 1, &src, nullptr);
    g.glCompileShader(s);
    GLint ok = 0;
    g.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024] = {};
      g.glGetShaderInfoLog(s, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("render: shader does not compile: ") + log);
    }
    return s;
  }

  void init() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = g.glCreateProgram();
    g.glAttachShader(program, vs);
    g.glAttachShader(program, fs);
    g.glBindAttribLocation(program, 0, "a_pos");
    g.glBindAttribLocation(program, 1, "a_col");
    g.glLinkProgram(program);
    g.glDeleteShader(vs);
    g.glDeleteShader(fs);
    GLint ok = 0;
    g.glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("render: shader program does not link");
    u_mvp = g.glGetUniformLocation(program, "u_mvp");
    u_mv = g.glGetUniformLocation(program, "u_mv");
    u_fog = g.glGetUniformLocation(program, "u_fog");
    u_fog_col = g.glGetUniformLocation(program, "u_fog_col");
    u_bright = g.glGetUniformLocation(program, "u_bright");
    u_shadow = g.glGetUniformLocation(program, "u_shadow");
    GLuint b[4];
    g.glGenBuffers(4, b);
    vbo_static = b[0], vbo_dynamic = b[1], vbo_shadow = b[2], vbo_sky = b[3];
    const std::vector<Vertex> sky = skyDome();
    upload(vbo_sky, sky, GL_STATIC_DRAW);
    sky_count = int(sky.size());
    g.glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    GLint dims[2] = {0, 0};
    g.glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    max_size = std::min(max_size, std::min(dims[0], dims[1]));
  }

  void upload(GLuint vbo, const std::vector<Vertex>& v, GLenum usage) {
    g.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    g.glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)),
                   v.empty() ? nullptr : v.data(), usage);
  }

  void ensureFramebuffer(int w, int h) {
    if (w == fbo_w && h == fbo_h) return;
    if (!fbo) {
      g.glGenFramebuffers(1, &fbo);
      g.glGenRenderbuffers(1, &rb_colour);
      g.glGenRenderbuffers(1, &rb_depth);
    }
    g.glBindRenderbuffer(GL_RENDERBUFFER, rb_colour);
    g.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    g.glBindRenderbuffer(GL_RENDERBUFFER, rb_depth);
    g.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    g.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    g.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_colour);
    g.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_depth);
    if (g.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("render: off-screen framebuffer " + std::to_string(w) + "x" +
                               std::to_string(h) + " is incomplete");
    fbo_w = w, fbo_h = h;
  }

  void bindVertices(GLuint vbo) {
    g.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    g.glEnableVertexAttribArray(0);
    g.glEnableVertexAttribArray(1);
    g.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    g.glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                            reinterpret_cast<const void*>(12));
  }

  void draw(GLint first, GLsizei count) {
    if (count <= 0) return;
    g.glDrawArrays(GL_TRIANGLES, first, count);
    stats.last_vertices_drawn += size_t(count);
    ++stats.last_draw_calls;
  }

  void setMatrices(const Eigen::Matrix4d& mvp, const Eigen::Matrix4d& mv) {
    const Mat4f a = mvp.cast<float>(), b = mv.cast<float>();
    g.glUniformMatrix4fv(u_mvp, 1, GL_FALSE, a.data());
    g.glUniformMatrix4fv(u_mv, 1, GL_FALSE, b.data());
  }

  // Draws the ranges whose bounds meet the view frustum, merging neighbours into one call.
  void drawVisible(GLuint vbo, const std::vector<TiledMesh::Tile>& ranges,
                   const Eigen::Matrix4d& proj, const Eigen::Matrix4d& mv) {
    const Eigen::Matrix4d mvp = proj * mv;
    setMatrices(mvp, mv);
    bindVertices(vbo);
    const auto planes = frustum(mvp.cast<float>());
    int first = 0, count = 0;
    for (const auto& t : ranges) {
      if (!boxVisible(planes, t.lo, t.hi)) continue;
      if (first + count != t.first) draw(first, count), first = t.first, count = 0;
      count += t.count;
    }
    draw(first, count);
  }

  void drawCamera(const Camera& cam, const Scene& scene, const RenderConfig& cfg, double fog,
                  const Vec2& dyn_origin, size_t n_shadow) {
    const Eigen::Matrix4d flip = Eigen::Vector4d(1, -1, -1, 1).asDiagonal();
    const Eigen::Matrix4d proj = glProjection(cam, cfg.near, cfg.far);
    const Eigen::Matrix4d w2c = worldToCamera(cam, scene.ego.pose);
    Eigen::Matrix4d sky_view = Eigen::Matrix4d::Identity();
    sky_view.topLeftCorner<3, 3>() = w2c.topLeftCorner<3, 3>();
    sky_view = flip * sky_view;
    g.glDisable(GL_DEPTH_TEST);
    g.glDepthMask(GL_FALSE);
    g.glUniform1f(u_fog, float(2 * fog));
    setMatrices(proj * sky_view, sky_view);
    bindVertices(vbo_sky);
    draw(0, sky_count);
    g.glEnable(GL_DEPTH_TEST);
    g.glDepthMask(GL_TRUE);
    g.glUniform1f(u_fog, float(fog));
    auto local = [&](const Vec2& o) {
      Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
      t(0, 3) = o.x(), t(1, 3) = o.y();
      return Eigen::Matrix4d(flip * w2c * t);
    };
    if (has_map) drawVisible(vbo_static, tiles, proj, local(origin));
    const Eigen::Matrix4d mv = local(dyn_origin);
    drawVisible(vbo_dynamic, dynamic.objects, proj, mv);
    if (n_shadow) {
      g.glEnable(GL_BLEND);
      g.glBlendFunc(GL_ZERO, GL_SRC_COLOR);
      g.glDepthMask(GL_FALSE);
      g.glUniform1f(u_shadow, 1.0f);
      bindVertices(vbo_shadow);
      draw(0, GLsizei(n_shadow));
      g.glUniform1f(u_shadow, 0.0f);
      g.glDepthMask(GL_TRUE);
      g.glDisable(GL_BLEND);
    }
  }
};

SceneRenderer::SceneRenderer(const RenderConfig& config) : config_(config) {
  validateResolution(config.width, config.height);
  if (!(config.near > 0 && config.far > config.near))
    throw std::invalid_argument("render: need 0 < near < far");
  if (!(config.fog >= 0) || !(config.brightness >= 0))
    throw std::invalid_argument("render: fog and brightness must be >= 0");
  const GlApi& api = gl();  // throws without OSMesa
  GlContext::instance().makeCurrent();
  gpu_ = std::make_unique<Gpu>(api);
  gpu_->init();
}

SceneRenderer::~SceneRenderer() {
  if (gpu_) GlContext::instance().makeCurrent();
}

void SceneRenderer::setStaticMap(const std::vector<MapElement>& elements,
                                 const DrivableArea& area) {
  GlContext::instance().makeCurrent();
  StaticScene s = buildStaticScene(elements, area, config_.sunDirection());
  gpu_->has_map = !s.mesh.vertices.empty();
  gpu_->origin = s.origin;
  gpu_->terrain_lo = s.terrain_lo;
  gpu_->terrain_hi = s.terrain_hi;
  gpu_->tiles = s.mesh.tiles;
  gpu_->static_vertices = s.mesh.vertices.size();
  gpu_->upload(gpu_->vbo_static, s.mesh.vertices, GL_STATIC_DRAW);
}

void SceneRenderer::addDebugMarker(const Eigen::Vector3d& world, Rgb colour, double size) {
  gpu_->markers.push_back({world, colour, size});
}

void SceneRenderer::clearDebugMarkers() { gpu_->markers.clear(); }

RenderStats SceneRenderer::stats() const {
  RenderStats s = gpu_->stats;
  s.static_vertices = gpu_->static_vertices;
  s.static_tiles = gpu_->tiles.size();
  return s;
}

std::vector<CameraImage> SceneRenderer::render(const Scene& scene, const CameraRig& rig) {
  std::vector<CameraImage> out;
  render(scene, rig, &out);
  return out;
}

void SceneRenderer::render(const Scene& scene, const CameraRig& rig,
                           std::vector<CameraImage>* images, std::vector<CameraDepth>* depths) {
  Gpu& G = *gpu_;
  const GlApi& g = G.g;
  GlContext::instance().makeCurrent();
  const int n = int(rig.cameras.size());
  images->resize(size_t(n));
  if (depths) depths->resize(size_t(n));
  if (n == 0) return;
  int cw = 0, ch = 0;
  for (const Camera& c : rig.cameras) {
    validateResolution(c.width, c.height);
    cw = std::max(cw, c.width), ch = std::max(ch, c.height);
  }
  int cols = std::min(n, 3), rows = (n + cols - 1) / cols;
  if (cols * cw > G.max_size || rows * ch > G.max_size || double(cols * cw) * rows * ch > 3.2e7)
    cols = rows = 1;
  G.ensureFramebuffer(cols * cw, rows * ch);

  const Vec2 ego = scene.ego.pose.position();
  const Vec2 dyn_origin = G.has_map ? G.origin : Vec2((ego / 1000).array().round() * 1000);
  const Eigen::Vector3d sun = config_.sunDirection();
  const bool on_terrain = G.has_map && (ego.array() - config_.far > G.terrain_lo.array()).all() &&
                          (ego.array() + config_.far < G.terrain_hi.array()).all();
  buildDynamicScene(scene, G.markers, sun, dyn_origin, config_.far, !on_terrain, &G.dynamic);
  G.upload(G.vbo_dynamic, G.dynamic.opaque, GL_STREAM_DRAW);
  G.upload(G.vbo_shadow, G.dynamic.shadows, GL_STREAM_DRAW);

  const double fog = config_.fog / 25.0, haze = std::min(1.0, config_.fog);
  const double b = config_.brightness / 255.0;
  const float fog_col[3] = {float((200 + (192 - 200) * haze) * b),
                            float((214 + (194 - 214) * haze) * b),
                            float((228 + (198 - 228) * haze) * b)};
  G.stats.last_vertices_drawn = G.stats.last_draw_calls = 0;
  g.glBindFramebuffer(GL_FRAMEBUFFER, G.fbo);
  g.glUseProgram(G.program);
  g.glUniform3f(G.u_fog_col, fog_col[0], fog_col[1], fog_col[2]);
  g.glUniform1f(G.u_bright, float(config_.brightness));
  g.glUniform1f(G.u_shadow, 0.0f);
  g.glDisable(GL_DITHER);
  g.glDisable(GL_CULL_FACE);
  g.glDepthFunc(GL_LEQUAL);
  G.pixels.resize(size_t(G.fbo_w) * G.fbo_h * 4);
  const int per_batch = cols * rows;
  for (int start = 0; start < n; start += per_batch) {
    g.glViewport(0, 0, G.fbo_w, G.fbo_h);
    g.glClearColor(fog_col[0], fog_col[1], fog_col[2], 1.0f);
    g.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const int end = std::min(n, start + per_batch);
    for (int k = start; k < end; ++k) {
      const Camera& cam = rig.cameras[size_t(k)];
      const int col = (k - start) % cols, row = (k - start) / cols;
      g.glViewport(col * cw, (rows - 1 - row) * ch, cam.width, cam.height);
      G.drawCamera(cam, scene, config_, fog, dyn_origin, G.dynamic.shadows.size());
    }
    g.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    g.glReadPixels(0, 0, G.fbo_w, G.fbo_h, GL_RGBA, GL_UNSIGNED_BYTE, G.pixels.data());
    if (depths) {
      G.depth.resize(size_t(G.fbo_w) * G.fbo_h);
      g.glReadPixels(0, 0, G.fbo_w, G.fbo_h, GL_DEPTH_COMPONENT, GL_FLOAT, G.depth.data());
    }
    for (int k = start; k < end; ++k) {
      const Camera& cam = rig.cameras[size_t(k)];
      const int col = (k - start) % cols, row = (k - start) / cols;
      CameraImage& im = (*images)[size_t(k)];
      im.camera = cam.name;
      im.width = cam.width;
      im.height = cam.height;
      im.rgb.resize(size_t(cam.width) * cam.height * 3);
      for (int r = 0; r < cam.height; ++r) {
        const int gl_row = (rows - 1 - row) * ch + cam.height - 1 - r;
        const uint8_t* src = &G.pixels[(size_t(gl_row) * G.fbo_w + size_t(col) * cw) * 4];
        uint8_t* dst = &im.rgb[size_t(r) * cam.width * 3];
        for (int c = 0; c < cam.width; ++c) {
          dst[3 * c] = src[4 * c];
          dst[3 * c + 1] = src[4 * c + 1];
          dst[3 * c + 2] = src[4 * c + 2];
        }
      }
      if (depths)
        readDepth(G.depth, G.fbo_w, col * cw, (rows - 1 - row) * ch, cam, config_,
                  &(*depths)[size_t(k)]);
    }
  }
  g.glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace invd
