#include "render/gl_api.h"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace invd {

GlApi loadGlApi() {
  std::string tried;
  void* lib = nullptr;
  std::vector<const char*> names = {INVD_OSMESA_LIBRARY, "libOSMesa.so.8", "libOSMesa.so.6",
                                    "libOSMesa.so"};
  if (const char* forced = std::getenv("INVD_OSMESA_LIBRARY")) names = {forced};
  for (const char* name : names) {
    if (!*name) continue;
    lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (lib) break;
    tried += std::string(tried.empty() ? "" : "; ") + dlerror();
  }
  if (!lib) throw std::runtime_error("libOSMesa not found (" + tried + ")");
  GlApi api;
  std::string missing;
#define INVD_GL_LOAD(name)                                                            \
  api.name = reinterpret_cast<decltype(api.name)>(dlsym(lib, #name));                 \
  if (!api.name && api.OSMesaGetProcAddress)                                          \
    api.name = reinterpret_cast<decltype(api.name)>(api.OSMesaGetProcAddress(#name)); \
  if (!api.name) missing += std::string(missing.empty() ? "" : ", ") + #name;
  INVD_OSMESA_FUNCTIONS(INVD_GL_LOAD)
  INVD_GL_FUNCTIONS(INVD_GL_LOAD)
#undef INVD_GL_LOAD
  if (!missing.empty()) throw std::runtime_error("libOSMesa lacks entry points: " + missing);
  return api;
}

}  // namespace invd
