// OSMesa context creation and small GL helpers (error checks, shader compilation).
#include "gl.hpp"

#include <array>
#include <iostream>
#include <mutex>
#include <sstream>

#include "glassbot/error.hpp"

namespace glassbot::render::internal {
namespace {

// Mesa's context creation and destruction touch process-wide state; serialise them.
std::mutex& ContextMutex() {
  static std::mutex mutex;
  return mutex;
}

OSMesaContext CreateCoreContext(int major, int minor) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         major,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         minor,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}

}  // namespace

GlContext::GlContext() {
  {
    std::lock_guard lock(ContextMutex());
    // 4.5 is what the shaders are written for; 4.3 still has everything they use
    constexpr std::array<std::array<int, 2>, 3> kVersions{{{4, 5}, {4, 3}, {3, 3}}};
    for (const auto& [major, minor] : kVersions) {
      context_ = CreateCoreContext(major, minor);
      if (context_ != nullptr) {
        if (major != 4 || minor != 5)
          std::cerr << "glassbot render: OpenGL 4.5 core not offered, using " << major << "."
                    << minor << " core\n";
        break;
      }
    }
  }
  if (context_ == nullptr)
    throw Error("render: cannot create an OSMesa OpenGL core context (need Mesa with llvmpipe)",
                Error::Kind::kInternal);
  MakeCurrent();
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  version_ = version != nullptr ? version : "?";
}

GlContext::~GlContext() {
  std::lock_guard lock(ContextMutex());
  OSMesaDestroyContext(context_);
}

void GlContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, dummy_, GL_UNSIGNED_BYTE, 4, 4))
    throw Error("render: OSMesaMakeCurrent failed", Error::Kind::kInternal);
}

void CheckGl(const char* where) {
  const GLenum code = glGetError();
  if (code == GL_NO_ERROR) return;
  std::ostringstream out;
  out << "render: GL error 0x" << std::hex << code << " in " << where;
  throw Error(out.str(), Error::Kind::kInternal);
}

namespace {

GLuint CompileShader(const char* name, GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::array<char, 4096> log{};
    glGetShaderInfoLog(shader, log.size(), nullptr, log.data());
    glDeleteShader(shader);
    throw Error(std::string("render: shader ") + name + " does not compile: " + log.data(),
                Error::Kind::kInternal);
  }
  return shader;
}

}  // namespace

GLuint BuildProgram(const char* name, const char* vertex_source, const char* fragment_source) {
  const GLuint vs = CompileShader(name, GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = CompileShader(name, GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::array<char, 4096> log{};
    glGetProgramInfoLog(program, log.size(), nullptr, log.data());
    glDeleteProgram(program);
    throw Error(std::string("render: program ") + name + " does not link: " + log.data(),
                Error::Kind::kInternal);
  }
  return program;
}

}  // namespace glassbot::render::internal
