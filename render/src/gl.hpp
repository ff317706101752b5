// The one place GL headers are included: libOSMesa exports the core GL 4.5 entry points, so
// prototypes are linked directly (no loader needed).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h
#include <GL/glext.h>

#include <string>

namespace glassbot::render::internal {

// One OSMesa context with a tiny default framebuffer (all drawing goes to FBOs). Requests 4.5
// core; falls back to the highest core version offered. Throws Error(kInternal) if none works.
class GlContext {
 public:
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread (no-op if it already is).
  void MakeCurrent();
  const std::string& version() const { return version_; }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char dummy_[4 * 4 * 4] = {};
  std::string version_;
};

// Throws Error(kInternal) naming `where` and the GL error code if glGetError reports one.
void CheckGl(const char* where);

// Compiles and links a vertex + fragment program; throws Error(kInternal) with the info log.
GLuint BuildProgram(const char* name, const char* vertex_source, const char* fragment_source);

}  // namespace glassbot::render::internal
