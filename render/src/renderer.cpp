// The renderer: scene upload (one vertex/index buffer, one texture per material), the opaque
// and glass passes into reusable framebuffers, and readback into reusable cv::Mat buffers.
// Programs (per light layout) and textures (per texture) are cached across SetScene calls.
// Frames that need no colour draw both passes with one flat program and read back only what
// was asked for.
#include "glassbot/render/renderer.hpp"

#include <algorithm>
#include <mutex>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "gl.hpp"
#include "glassbot/error.hpp"
#include "sensor.hpp"
#include "shaders.hpp"
#include "texture_tiles.hpp"

namespace glassbot::render {
namespace {

using Clock = std::chrono::steady_clock;

using namespace internal;  // uniform locations

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// Projection of the OpenCV pinhole camera into GL clip space. Window row v is image row v, so
// glReadPixels (which starts at window row 0) returns the image top row first: no flip needed.
Eigen::Matrix4d Projection(const CameraModel& c, double near_m, double far_m) {
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  // pixel centre (u, v) is window coordinate (u + 0.5, v + 0.5)
  P(0, 0) = 2.0 * c.fx / c.width;
  P(0, 2) = 2.0 * (c.cx + 0.5) / c.width - 1.0;
  P(1, 1) = 2.0 * c.fy / c.height;
  P(1, 2) = 2.0 * (c.cy + 0.5) / c.height - 1.0;
  P(2, 2) = (far_m + near_m) / (far_m - near_m);
  P(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  P(3, 2) = 1.0;
  return P;
}

// Cached textures beyond this many are dropped (about 260 kB each at 256 px): a data generator
// drawing thousands of scenes keeps its memory bounded.
constexpr std::size_t kMaxCachedTextures = 128;

// Everything MakeTextureTile reads, as a cache key.
std::string TextureKey(const scenes::Texture& t, int size_px) {
  char key[256];
  std::snprintf(key, sizeof(key), "%d|%a,%a,%a|%a,%a,%a|%llu|%d|", static_cast<int>(t.kind),
                t.color_a.x(), t.color_a.y(), t.color_a.z(), t.color_b.x(), t.color_b.y(),
                t.color_b.z(), static_cast<unsigned long long>(t.seed), size_px);
  return key + t.image;
}

struct DrawRange {
  GLint base_vertex = 0;
  GLsizei first_index = 0, index_count = 0;
  Eigen::Vector3d centre_O = Eigen::Vector3d::Zero();  // bounding-box centre, for sorting glass
};

}  // namespace

struct Renderer::Impl {
  const scenes::Scene* bound = nullptr;  // the scene drawn, set by Bind
  Options options;
  internal::GlContext context;
  internal::SensorModel sensor;

  // kept across scenes: programs by fragment source, textures by TextureKey
  std::map<std::string, GLuint> program_cache;
  std::map<std::string, GLuint> texture_cache;
  std::map<std::string, std::vector<cv::Mat>> prepared_tiles;  // mip chains made by PrepareTiles,
                                                               // uploaded by Texture

  GLuint plain_program = 0, textured_program = 0, glass_program = 0;
  GLuint flat_program = 0;  // instance and depth only, for frames without colour
  GLuint vao = 0, vbo = 0, ibo = 0;
  std::vector<DrawRange> ranges;                // per object
  std::vector<GLuint> material_textures;        // 0 for untextured materials
  std::vector<std::uint8_t> label_of_instance;  // instance value -> Label
  std::vector<int> opaque_objects, glass_objects;

  // size-dependent targets, rebuilt only when the camera size changes
  int width = 0, height = 0;
  GLuint color_tex = 0, background_tex = 0, instance_tex = 0, depth_tex = 0, depth_opaque_tex = 0,
         depth_rb = 0, opaque_fbo = 0, glass_fbo = 0, readback_fbo = 0;

  Frame frame;
  cv::Mat rgba;              // readback scratch
  std::vector<bool> closed;  // per object: a closed primitive whose back faces can be culled
  std::vector<int> opaque_order, glass_order;  // per-frame draw orders
  std::vector<double> distance;                // per-frame sort keys, per object
  std::vector<Eigen::Isometry3d> poses;        // per-frame X_WO

  explicit Impl(const Options& o) : options(o), sensor(o) {}
  ~Impl();
  const scenes::Scene& scene() const { return *bound; }
  // Makes `s` the scene drawn: validates it, uploads its meshes, picks its programs and textures
  // (compiling or generating only what the caches lack) and sets its light uniforms.
  void Bind(const scenes::Scene& s, const Options& o);
  // The CPU half of Bind, which needs no GL and so runs outside the GL lock: generates the
  // texture tiles and their mipmaps for the scene's materials that no texture of the cache
  // holds yet, one tile per worker thread.
  void PrepareTiles(const scenes::Scene& s, int size_px);
  GLuint Program(const char* name, const std::string& vertex, const std::string& fragment);
  GLuint Texture(const scenes::Material& material, int size_px);
  void Resize(int w, int h);
  void SetCameraUniforms(GLuint program, const Eigen::Matrix4d& P_CW, const Eigen::Isometry3d& X_CW,
                         const Eigen::Vector3d& eye_W);
  // The shaded program of `object` (flat frames draw every object with flat_program).
  GLuint ProgramOf(int object) const;
  // `order` = `objects` sorted by distance of their box centres from the eye; obstacles before
  // structure when front to back
  void SortByDistance(const std::vector<int>& objects, std::vector<int>& order,
                      const Eigen::Vector3d& eye_W, bool front_to_back);
  void Draw(int object, GLuint program);
};

Renderer::Impl::~Impl() {
  context.MakeCurrent();
  glDeleteFramebuffers(1, &opaque_fbo);
  glDeleteFramebuffers(1, &glass_fbo);
  glDeleteFramebuffers(1, &readback_fbo);
  const GLuint textures[] = {color_tex, background_tex, instance_tex, depth_tex, depth_opaque_tex};
  glDeleteTextures(5, textures);
  glDeleteRenderbuffers(1, &depth_rb);
  for (const auto& [key, tex] : texture_cache) glDeleteTextures(1, &tex);
  glDeleteBuffers(1, &vbo);
  glDeleteBuffers(1, &ibo);
  glDeleteVertexArrays(1, &vao);
  for (const auto& [source, program] : program_cache) glDeleteProgram(program);
}

GLuint Renderer::Impl::Program(const char* name, const std::string& vertex,
                               const std::string& fragment) {
  auto [it, inserted] = program_cache.try_emplace(fragment, 0);
  if (inserted) {
    try {
      it->second = BuildProgram(name, vertex.c_str(), fragment.c_str());
    } catch (...) {
      program_cache.erase(it);
      throw;
    }
  }
  return it->second;
}

bool IsTextured(const scenes::Material& material) {
  return !material.transparent && material.opaque.texture.kind != scenes::TextureKind::kNone;
}

void Renderer::Impl::PrepareTiles(const scenes::Scene& s, int size_px) {
  std::vector<std::pair<std::string, const scenes::Material*>> missing;
  for (const scenes::Material& material : s.materials) {
    if (!IsTextured(material)) continue;
    std::string key = TextureKey(material.opaque.texture, size_px);
    if (!texture_cache.contains(key) && !prepared_tiles.contains(key) &&
        std::none_of(missing.begin(), missing.end(), [&](const auto& m) { return m.first == key; }))
      missing.emplace_back(std::move(key), &material);
  }
  // one tile per worker: each is a pure function of its texture, so the order does not matter
  std::vector<std::vector<cv::Mat>> chains(missing.size());
  std::vector<std::exception_ptr> errors(missing.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(missing.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        chains[i] = internal::MipChain(TextureTile(*missing[i].second, size_px));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  });
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  for (std::size_t i = 0; i < missing.size(); ++i)
    prepared_tiles.emplace(std::move(missing[i].first), std::move(chains[i]));
}

GLuint Renderer::Impl::Texture(const scenes::Material& material, int size_px) {
  const std::string key = TextureKey(material.opaque.texture, size_px);
  if (const auto it = texture_cache.find(key); it != texture_cache.end()) return it->second;
  const auto prepared = prepared_tiles.find(key);
  const std::vector<cv::Mat> levels = prepared != prepared_tiles.end()
                                          ? std::move(prepared->second)
                                          : internal::MipChain(TextureTile(material, size_px));
  if (prepared != prepared_tiles.end()) prepared_tiles.erase(prepared);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexStorage2D(GL_TEXTURE_2D, static_cast<GLsizei>(levels.size()), GL_RGB8, levels[0].cols,
                 levels[0].rows);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const cv::Mat& level = levels[l];
    glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(level.step / level.elemSize()));
    glTexSubImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), 0, 0, level.cols, level.rows, GL_BGR,
                    GL_UNSIGNED_BYTE, level.data);
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  texture_cache.emplace(key, tex);
  return tex;
}

void Renderer::Impl::Bind(const scenes::Scene& s, const Options& o) {
  if (s.objects.size() >= 65535)
    throw Error("render: scene has " + std::to_string(s.objects.size()) +
                " objects; instance ids allow at most 65534");
  // validate before touching any state, so a bad scene leaves the previous one drawable
  for (const scenes::Object& object : s.objects) {
    if (object.material < 0 || object.material >= static_cast<int>(s.materials.size()))
      throw Error("render: object '" + object.name + "' has material index " +
                  std::to_string(object.material) + " but the scene has " +
                  std::to_string(s.materials.size()) + " materials");
    if (!object.mesh) throw Error("render: object '" + object.name + "' has no mesh");
    const scenes::Mesh& mesh = *object.mesh;
    if (mesh.normals.size() != mesh.positions.size() || mesh.uvs.size() != mesh.positions.size() ||
        mesh.indices.size() % 3 != 0)
      throw Error("render: mesh of object '" + object.name +
                  "' needs one normal and uv per position and three indices per triangle");
    for (std::uint32_t index : mesh.indices)
      if (index >= mesh.positions.size())
        throw Error("render: mesh of object '" + object.name + "' has index " +
                    std::to_string(index) + " past its " + std::to_string(mesh.positions.size()) +
                    " positions");
  }
  context.MakeCurrent();
  if (texture_cache.size() > kMaxCachedTextures) {
    // keep the textures of the scene drawn now: it stays drawable if this one fails
    for (auto it = texture_cache.begin(); it != texture_cache.end();) {
      if (std::find(material_textures.begin(), material_textures.end(), it->second) !=
          material_textures.end()) {
        ++it;
        continue;
      }
      glDeleteTextures(1, &it->second);
      it = texture_cache.erase(it);
    }
  }
  const scenes::Scene& scene = s;
  // what can fail (shader compilation, an unreadable image texture) comes before any state
  // of the previous scene is replaced
  const Lighting lighting = LightingOf(scene, kMaxLights, o.bake_lights);
  const std::string vertex = VertexShader();
  const GLuint plain =
      Program("opaque", vertex, OpaqueFragmentShader(lighting, false, kPointLightRange_m));
  const GLuint textured =
      Program("textured", vertex, OpaqueFragmentShader(lighting, true, kPointLightRange_m));
  const GLuint glass = Program("glass", vertex, GlassFragmentShader(lighting, kPointLightRange_m));
  const GLuint flat = Program("flat", vertex, FlatFragmentShader());
  // one mipmapped, repeating texture per textured material (gamma-2 decoded in the shader)
  std::vector<GLuint> textures(scene.materials.size(), 0);
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    if (IsTextured(scene.materials[m])) textures[m] = Texture(scene.materials[m], o.texture_size_px);
  prepared_tiles.clear();

  options = o;
  sensor = internal::SensorModel(o);
  bound = &s;
  plain_program = plain;
  textured_program = textured;
  glass_program = glass;
  flat_program = flat;
  material_textures = std::move(textures);
  if (!lighting.baked) {
    for (GLuint program : {plain_program, textured_program, glass_program}) {
      glProgramUniform3fv(program, kLocAmbient, 1, lighting.ambient.data());
      for (std::size_t i = 0; i < lighting.vectors.size(); ++i) {
        glProgramUniform3fv(program, kLocLightVector + static_cast<GLint>(i), 1,
                            lighting.vectors[i].data());
        glProgramUniform3fv(program, kLocLightColor + static_cast<GLint>(i), 1,
                            lighting.colors[i].data());
      }
    }
    glProgramUniform3fv(glass_program, kLocEnvUp, 1, lighting.env_up.data());
  }

  // meshes: one interleaved buffer (position, normal, uv), shared meshes uploaded once
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  std::map<const scenes::Mesh*, DrawRange> uploaded;
  ranges.clear();
  closed.clear();
  opaque_objects.clear();
  glass_objects.clear();
  label_of_instance.assign(scene.objects.size() + 1, kLabelBackground);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scenes::Object& object = scene.objects[i];
    const scenes::Mesh& mesh = *object.mesh;
    auto [it, inserted] = uploaded.try_emplace(&mesh);
    if (inserted) {
      DrawRange& range = it->second;
      range.base_vertex = static_cast<GLint>(vertices.size() / 8);
      range.first_index = static_cast<GLsizei>(indices.size());
      range.index_count = static_cast<GLsizei>(mesh.indices.size());
      Eigen::AlignedBox3f box;
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const auto& p = mesh.positions[v];
        const auto& n = mesh.normals[v];
        const auto& uv = mesh.uvs[v];
        vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), uv.x(), uv.y()});
        box.extend(p);
      }
      if (!box.isEmpty()) range.centre_O = box.center().cast<double>();
      indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    }
    ranges.push_back(it->second);
    // mesh files may wind inconsistently and a plane has one side: draw both faces of those
    closed.push_back(object.shape != scenes::Shape::kMesh && object.shape != scenes::Shape::kPlane);
    const bool glass = scene.IsTransparent(object);
    (glass ? glass_objects : opaque_objects).push_back(static_cast<int>(i));
    label_of_instance[i + 1] = glass                                    ? kLabelTransparent
                               : object.role == scenes::Role::kObstacle ? kLabelOpaque
                                                                        : kLabelBackground;
  }
  // classic bind-to-edit calls: libOSMesa exports GL <= 4.3 entry points, not the 4.5 DSA ones
  if (vao == 0) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ibo);
  }
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t), indices.data(),
               GL_STATIC_DRAW);
  const GLint sizes[] = {3, 3, 2};
  for (GLuint a = 0, offset = 0; a < 3; offset += sizes[a], ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                          reinterpret_cast<const void*>(offset * sizeof(float)));
  }
  glBindVertexArray(0);

  CheckGl("scene upload");
}

void Renderer::Impl::Resize(int w, int h) {
  if (w == width && h == height) return;
  glDeleteFramebuffers(1, &opaque_fbo);
  glDeleteFramebuffers(1, &glass_fbo);
  glDeleteFramebuffers(1, &readback_fbo);
  const GLuint old[] = {color_tex, background_tex, instance_tex, depth_tex, depth_opaque_tex};
  glDeleteTextures(5, old);
  glDeleteRenderbuffers(1, &depth_rb);
  width = w;
  height = h;

  const auto make_target = [&](GLenum format, GLint filter) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexStorage2D(GL_TEXTURE_2D, 1, format, w, h);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return tex;
  };
  color_tex = make_target(GL_RGBA8, GL_LINEAR);
  background_tex = make_target(GL_RGBA8, GL_LINEAR);
  instance_tex = make_target(GL_R16UI, GL_NEAREST);
  depth_tex = make_target(GL_R32F, GL_NEAREST);
  depth_opaque_tex = make_target(GL_R32F, GL_NEAREST);
  glGenRenderbuffers(1, &depth_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);

  // both passes write colour, instance and first-surface depth; depth_opaque is copied from
  // depth between the passes (cheaper than a fourth output on every opaque fragment)
  const GLuint targets[] = {color_tex, instance_tex, depth_tex, depth_opaque_tex};
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                            GL_COLOR_ATTACHMENT3};
  const auto make_fbo = [&](int attachments) {
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    for (int i = 0; i < attachments; ++i)
      glFramebufferTexture2D(GL_FRAMEBUFFER, buffers[i], GL_TEXTURE_2D, targets[i], 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    glDrawBuffers(attachments, buffers);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error(
          "render: framebuffer incomplete at " + std::to_string(w) + "x" + std::to_string(h),
          Error::Kind::kInternal);
    return fbo;
  };
  opaque_fbo = make_fbo(3);
  glass_fbo = make_fbo(3);
  glGenFramebuffers(1, &readback_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, readback_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, depth_opaque_tex, 0);

  rgba.create(h, w, CV_8UC4);
  CheckGl("framebuffer setup");
}

void Renderer::Impl::SetCameraUniforms(GLuint program, const Eigen::Matrix4d& P_CW,
                                       const Eigen::Isometry3d& X_CW,
                                       const Eigen::Vector3d& eye_W) {
  const Eigen::Matrix4f P = P_CW.cast<float>();
  const Eigen::Vector4f z_row = X_CW.matrix().row(2).transpose().cast<float>();
  const Eigen::Vector3f eye = eye_W.cast<float>();
  glProgramUniformMatrix4fv(program, kLocPCW, 1, GL_FALSE, P.data());
  glProgramUniform4fv(program, kLocZRow, 1, z_row.data());
  if (program != flat_program) glProgramUniform3fv(program, kLocEye, 1, eye.data());  // unlit
}

void Renderer::Impl::SortByDistance(const std::vector<int>& objects, std::vector<int>& order,
                                    const Eigen::Vector3d& eye_W, bool front_to_back) {
  const scenes::Scene& scene = *bound;
  order = objects;
  distance.resize(scene.objects.size());
  for (int object : order) {
    distance[object] = (poses[object] * ranges[object].centre_O - eye_W).norm();
    if (front_to_back && scene.objects[object].role == scenes::Role::kStructure)
      distance[object] += 1e6;
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (distance[a] != distance[b])
      return front_to_back ? distance[a] < distance[b] : distance[a] > distance[b];
    return a < b;
  });
}

GLuint Renderer::Impl::ProgramOf(int object) const {
  const scenes::Scene& scene = *bound;
  const scenes::Object& o = scene.objects[object];
  if (scene.IsTransparent(o)) return glass_program;
  return material_textures[o.material] != 0 ? textured_program : plain_program;
}

void Renderer::Impl::Draw(int object, GLuint program) {
  const Eigen::Matrix4f X_WO = poses[object].matrix().cast<float>();
  const DrawRange& range = ranges[object];
  glProgramUniformMatrix4fv(program, kLocXWO, 1, GL_FALSE, X_WO.data());
  glProgramUniform1ui(program, kLocInstance, static_cast<GLuint>(object + 1));
  glDrawElementsBaseVertex(GL_TRIANGLES, range.index_count, GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(range.first_index * sizeof(std::uint32_t)),
                           range.base_vertex);
}

namespace {

// Every GL call of the process runs under this lock (see Renderer): llvmpipe contexts in two
// threads must never work at once.
std::mutex& GlLock() {
  static std::mutex lock;
  return lock;
}

}  // namespace

Renderer::Renderer(const scenes::Scene& scene, Options options) {
  options.Validate();
  {
    std::lock_guard lock(GlLock());
    impl_ = std::make_unique<Impl>(options);
  }
  try {
    SetScene(scene, options);
  } catch (...) {
    std::lock_guard lock(GlLock());  // no destructor runs for a renderer never made
    impl_.reset();
    throw;
  }
}

void Renderer::SetScene(const scenes::Scene& scene, const Options& options) {
  options.Validate();
  impl_->PrepareTiles(scene, options.texture_size_px);
  std::lock_guard lock(GlLock());
  impl_->Bind(scene, options);
}

void Renderer::SetScene(const scenes::Scene& scene) {
  // a copy: Bind replaces impl_->options
  SetScene(scene, Options(impl_->options));
}

Renderer::~Renderer() {
  std::lock_guard lock(GlLock());
  impl_.reset();
}

std::string Renderer::GlVersion() const { return impl_->context.version(); }

const Frame& Renderer::Render(const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                              std::span<const Eigen::Isometry3d> X_WO, std::uint64_t seed,
                              Outputs outputs) {
  Impl& r = *impl_;
  const scenes::Scene& scene = r.scene();
  camera.Validate();
  if (!outputs.Any()) throw Error("render: no output asked for (colour, labels or depth)");
  if (!X_WO.empty() && X_WO.size() != scene.objects.size())
    throw Error("render: X_WO has " + std::to_string(X_WO.size()) + " poses but the scene has " +
                std::to_string(scene.objects.size()) + " objects");
  if (!X_WC.matrix().allFinite()) throw Error("render: camera pose X_WC is not finite");
  std::unique_lock lock(GlLock());
  const Clock::time_point t0 = Clock::now();
  r.context.MakeCurrent();
  r.Resize(camera.width, camera.height);
  // without colour, both passes draw flat: no lighting, textures or refraction
  const bool shaded = outputs.color;

  r.poses.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    r.poses[i] = X_WO.empty() ? scene.objects[i].pose.ToIsometry() : X_WO[i];
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  const Eigen::Matrix4d P_CW =
      Projection(camera, r.options.near_m, r.options.far_m) * X_CW.matrix();
  const Eigen::Vector3d eye_W = X_WC.translation();

  // opaque pass
  glViewport(0, 0, camera.width, camera.height);
  glBindVertexArray(r.vao);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glBindFramebuffer(GL_FRAMEBUFFER, r.opaque_fbo);
  const Eigen::Vector4f sky(std::sqrt(scene.sky.x()), std::sqrt(scene.sky.y()),
                            std::sqrt(scene.sky.z()), 1.0f);  // gamma-2 encoded
  const GLuint no_instance[4] = {0, 0, 0, 0};
  const GLfloat no_depth[4] = {0, 0, 0, 0};
  if (shaded) glClearBufferfv(GL_COLOR, 0, sky.data());
  glClearBufferuiv(GL_COLOR, 1, no_instance);
  glClearBufferfv(GL_COLOR, 2, no_depth);
  glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
  if (shaded) {
    for (GLuint program : {r.plain_program, r.textured_program}) {
      r.SetCameraUniforms(program, P_CW, X_CW, eye_W);
      glProgramUniform1i(program, kLocTexture, 0);
    }
  } else {
    r.SetCameraUniforms(r.flat_program, P_CW, X_CW, eye_W);
  }
  glActiveTexture(GL_TEXTURE0);
  // obstacles before structure and near before far, so the depth test rejects hidden pixels
  // before they are shaded; closed primitives drop their back faces
  r.SortByDistance(r.opaque_objects, r.opaque_order, eye_W, /*front_to_back=*/true);
  glFrontFace(GL_CW);  // the image-down projection mirrors the winding
  glCullFace(GL_BACK);
  GLuint bound_program = 0;
  int bound_material = -1;
  bool culling = false;
  for (int object : r.opaque_order) {
    const GLuint program = shaded ? r.ProgramOf(object) : r.flat_program;
    if (program != bound_program) {
      glUseProgram(program);
      bound_program = program;
      bound_material = -1;
    }
    const int m = scene.objects[object].material;
    if (shaded && m != bound_material) {
      const scenes::OpaqueMaterial& mat = scene.materials[m].opaque;
      glBindTexture(GL_TEXTURE_2D, r.material_textures[m]);
      glProgramUniform3fv(program, kLocAlbedo, 1, mat.color.data());
      glProgramUniform1f(program, kLocUvScale,
                         static_cast<float>(1.0 / std::max(1e-6, mat.texture.scale_m)));
      glProgramUniform2f(program, kLocSpecular, mat.specular, mat.shininess);
      bound_material = m;
    }
    if (r.closed[object] != culling) {
      culling = r.closed[object];
      culling ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
    }
    r.Draw(object, program);
  }
  if (r.options.sync_passes) glFinish();
  const Clock::time_point t1 = Clock::now();

  // glass pass, back to front, over a copy of the opaque image that it refracts
  if (!r.glass_objects.empty()) {
    if (shaded)
      glCopyImageSubData(r.color_tex, GL_TEXTURE_2D, 0, 0, 0, 0, r.background_tex, GL_TEXTURE_2D, 0,
                         0, 0, 0, camera.width, camera.height, 1);
    if (shaded || outputs.depth)
      glCopyImageSubData(r.depth_tex, GL_TEXTURE_2D, 0, 0, 0, 0, r.depth_opaque_tex, GL_TEXTURE_2D,
                         0, 0, 0, 0, camera.width, camera.height, 1);
    r.SortByDistance(r.glass_objects, r.glass_order, eye_W, /*front_to_back=*/false);
    glBindFramebuffer(GL_FRAMEBUFFER, r.glass_fbo);
    // glass writes depth so the instance and first-surface depth hold the nearest glass; back
    // faces are dropped so a closed glass body blends its front surface once
    glEnable(GL_CULL_FACE);
    if (shaded) {
      glEnablei(GL_BLEND, 0);
      glBlendFunci(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glUseProgram(r.glass_program);
      const GLuint p = r.glass_program;
      r.SetCameraUniforms(p, P_CW, X_CW, eye_W);
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, r.depth_opaque_tex);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, r.background_tex);
      glProgramUniform1i(p, kLocBackground, 0);
      glProgramUniform1i(p, kLocDepthOpaque, 1);
      const Eigen::Matrix3f R_CW = X_CW.linear().cast<float>();
      glProgramUniformMatrix3fv(p, kLocRCW, 1, GL_FALSE, R_CW.data());
      glProgramUniform2f(p, kLocInvSize, 1.0f / camera.width, 1.0f / camera.height);
      glProgramUniform2f(p, kLocBlend, r.options.refraction_alpha, r.options.ripple);
      const float px_scale = camera.width / 640.0f;  // material pixel sizes are given at 640 px
      for (int object : r.glass_order) {
        const scenes::GlassMaterial& g = scene.MaterialOf(scene.objects[object]).glass;
        const float f0 = ((g.ior - 1.0f) / (g.ior + 1.0f)) * ((g.ior - 1.0f) / (g.ior + 1.0f));
        glProgramUniform3fv(p, kLocTint, 1, g.tint.data());
        glProgramUniform4f(p, kLocGlass, g.opacity, f0, g.refraction_px * px_scale,
                           g.blur_px * px_scale);
        glProgramUniform2f(p, kLocHighlight, g.specular * r.options.highlight_gain, g.shininess);
        r.Draw(object, p);
      }
      glDisablei(GL_BLEND, 0);
    } else {
      glUseProgram(r.flat_program);
      for (int object : r.glass_order) r.Draw(object, r.flat_program);
    }
    glDisable(GL_CULL_FACE);
    if (r.options.sync_passes) glFinish();
  }
  const Clock::time_point t2 = Clock::now();

  // readback of what was asked for, straight into the frame's buffers (image row 0 is window
  // row 0); the rest is released so a stale buffer cannot pass for this frame's
  glBindFramebuffer(GL_READ_FRAMEBUFFER, r.opaque_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const int w = camera.width, h = camera.height;
  Frame& f = r.frame;
  if (outputs.color) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, r.rgba.data);
  }
  if (outputs.labels) {
    f.instance.create(h, w, CV_16UC1);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, f.instance.data);
  } else {
    f.instance.release();
  }
  if (outputs.depth) {
    f.depth.create(h, w, CV_32FC1);
    f.depth_opaque.create(h, w, CV_32FC1);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, f.depth.data);
    if (r.glass_objects.empty()) {
      f.depth.copyTo(f.depth_opaque);
    } else {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, r.readback_fbo);
      glReadBuffer(GL_COLOR_ATTACHMENT0);
      glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, f.depth_opaque.data);
    }
  } else {
    f.depth.release();
    f.depth_opaque.release();
  }
  CheckGl("render");
  lock.unlock();  // the rest is CPU work on this renderer's own buffers
  if (outputs.color) {
    cv::cvtColor(r.rgba, f.bgr, cv::COLOR_RGBA2BGR);
    r.sensor.Apply(f.bgr, seed);
  } else {
    f.bgr.release();
  }
  if (outputs.labels) {
    f.labels.create(h, w, CV_8UC1);
    const std::uint16_t* instance = f.instance.ptr<std::uint16_t>();
    std::uint8_t* labels = f.labels.ptr<std::uint8_t>();
    for (std::size_t i = 0, n = f.labels.total(); i < n; ++i)
      labels[i] = r.label_of_instance[instance[i]];
  } else {
    f.labels.release();
  }
  const Clock::time_point t3 = Clock::now();
  f.timing = {Ms(t0, t1), Ms(t1, t2), Ms(t2, t3), Ms(t0, t3)};
  return f;
}

void UseWorkerThreadRasterisation(int workers) {
  if (workers > 1) setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);  // a user's value wins
}

}  // namespace glassbot::render
