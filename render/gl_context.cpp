#include "render/gl_context.h"

#include <memory>
#include <mutex>
#include <stdexcept>

#include "render/gl_api.h"

namespace invd {
namespace {

std::mutex g_mutex;
std::unique_ptr<GlApi> g_api;
GlContext* g_context = nullptr;  // deliberately never destroyed: Mesa dislikes exit-time teardown
std::string g_error;

}  // namespace

GlContext::GlContext() {
  g_api = std::make_unique<GlApi>(loadGlApi());
  const GlApi& api = *g_api;
  OSMesaContext ctx = api.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesaCreateContextExt failed");
  context_ = ctx;
  if (!api.OSMesaMakeCurrent(ctx, dummy_, GL_UNSIGNED_BYTE, 16, 16))
    throw std::runtime_error("OSMesaMakeCurrent failed");
  auto str = [&api](GLenum e) {
    const GLubyte* s = api.glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  renderer_ = str(GL_RENDERER);
  version_ = str(GL_VERSION);
  if (version_.empty() || version_[0] < '2')
    throw std::runtime_error("need OpenGL 2.1 or newer, got '" + version_ + "'");
}

GlContext& GlContext::instance() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_context) return *g_context;
  if (g_error.empty()) {
    try {
      g_context = new GlContext();
      return *g_context;
    } catch (const std::exception& e) {
      g_error = e.what();
    }
  }
  throw std::runtime_error("OSMesa: could not create an off-screen GL context: " + g_error);
}

void GlContext::makeCurrent() {
  const GlApi& api = *g_api;
  if (api.OSMesaGetCurrentContext() != context_)
    api.OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), dummy_, GL_UNSIGNED_BYTE, 16, 16);
}

const GlApi& gl() {
  GlContext::instance();
  return *g_api;
}

}  // namespace invd
