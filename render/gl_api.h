// Internal to render/: the OpenGL and OSMesa entry points, loaded at run time from libOSMesa so a
// machine without it fails with one clear error instead of at program start. Not a public header.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <string>

namespace invd {

// clang-format off
#define INVD_GL_FUNCTIONS(X)                                                                  \
  X(glGetString) X(glGetError) X(glGetIntegerv) X(glViewport) X(glScissor) X(glEnable)        \
  X(glDisable) X(glClear) X(glClearColor) X(glDepthMask) X(glDepthFunc) X(glBlendFunc)        \
  X(glDrawArrays) X(glReadPixels) X(glPixelStorei) X(glFinish) X(glGenBuffers)                \
  X(glBindBuffer) X(glBufferData) X(glDeleteBuffers) X(glCreateShader) X(glShaderSource)      \
  X(glCompileShader) X(glGetShaderiv) X(glGetShaderInfoLog) X(glCreateProgram)                \
  X(glAttachShader) X(glBindAttribLocation) X(glLinkProgram) X(glGetProgramiv)                \
  X(glGetProgramInfoLog) X(glUseProgram) X(glGetUniformLocation) X(glUniformMatrix4fv)        \
  X(glUniform1f) X(glUniform3f) X(glEnableVertexAttribArray) X(glVertexAttribPointer)         \
  X(glDeleteProgram) X(glDeleteShader) X(glGenFramebuffers) X(glBindFramebuffer)              \
  X(glFramebufferRenderbuffer) X(glCheckFramebufferStatus) X(glGenRenderbuffers)              \
  X(glBindRenderbuffer) X(glRenderbufferStorage) X(glDeleteFramebuffers)                      \
  X(glDeleteRenderbuffers)

#define INVD_OSMESA_FUNCTIONS(X) \
  X(OSMesaCreateContextExt) X(OSMesaMakeCurrent) X(OSMesaGetProcAddress) X(OSMesaGetCurrentContext)
// clang-format on

struct GlApi {
#define INVD_GL_MEMBER(name) decltype(&::name) name = nullptr;
  INVD_OSMESA_FUNCTIONS(INVD_GL_MEMBER)
  INVD_GL_FUNCTIONS(INVD_GL_MEMBER)
#undef INVD_GL_MEMBER
};

// Loads libOSMesa (the environment variable INVD_OSMESA_LIBRARY, if set, names the only file to
// try) and every entry point; throws std::runtime_error naming what is missing.
GlApi loadGlApi();

// The process's table; creates the GL context (GlContext::instance()) on first use.
const GlApi& gl();

}  // namespace invd
