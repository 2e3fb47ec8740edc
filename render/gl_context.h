// The process's one off-screen OpenGL context (OSMesa, RGBA, 24-bit depth), created on first use.
// Every renderer shares it; use it from one thread (the context is current per thread).
#pragma once

#include <string>

namespace invd {

class GlContext {
 public:
  // Creates the context on the first call. Throws std::runtime_error("OSMesa: could not create an
  // off-screen GL context: ...") if OSMesa is missing or broken (and again on every later call).
  static GlContext& instance();

  const std::string& renderer() const { return renderer_; }  // e.g. "llvmpipe (LLVM 15.0.6, ...)"
  const std::string& version() const { return version_; }    // GL_VERSION
  void makeCurrent();  // binds the context to the calling thread (cheap if already current)

  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

 private:
  GlContext();
  void* context_ = nullptr;
  unsigned char dummy_[16 * 16 * 4] = {};  // OSMesa's window buffer; rendering uses an FBO
  std::string renderer_, version_;
};

}  // namespace invd
