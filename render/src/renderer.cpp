// The renderer: scene upload (one vertex/index buffer, one texture per material), the mirror
// and environment passes that give glass and glossy floors the scene to reflect, the opaque and
// glass passes into reusable framebuffers, and readback into reusable cv::Mat buffers.
// Programs (per light layout) and textures (per texture) are cached across SetScene calls.
// Frames that need no colour draw both passes with one flat program, mirror nothing and read
// back only what was asked for.
#include "glassbot/render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <numbers>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "gl.hpp"
#include "glassbot/error.hpp"
#include "glassbot/scenes/dirt.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "mirrors.hpp"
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
// A glass mesh whose vertices all lie within this of one plane mirrors the scene in it.
constexpr double kFlatTolerance_m = 0.02;
// Mirror images keep what lies up to this far behind their plane (m): the floor under a pane, a
// frame around it.
constexpr double kMirrorClipSlack_m = 0.002;
constexpr int kLampSegments = 12;
// Mipmap levels of the image behind the glass: blur radii up to 2^(levels) px are sampled from
// them. A glass blur above kMipBlur_px makes a frame build the levels.
constexpr int kBackgroundLevels = 6;
constexpr float kMipBlur_px = 3.0f;
// Layers of the mirror-image target: Options::max_mirrors is at most this.
constexpr int kMaxMirrorLayers = 8;

// Everything MakeTextureTile reads, as a cache key.
std::string TextureKey(const scenes::Texture& t, int size_px) {
  char key[256];
  std::snprintf(key, sizeof(key), "%d|%a,%a,%a|%a,%a,%a|%llu|%d|", static_cast<int>(t.kind),
                t.color_a.x(), t.color_a.y(), t.color_a.z(), t.color_b.x(), t.color_b.y(),
                t.color_b.z(), static_cast<unsigned long long>(t.seed), size_px);
  return key + t.image;
}

// Everything MakeDirtTile reads, as a cache key (apart from every TextureKey).
std::string DirtKey(const scenes::Dirt& d, int size_px) {
  char key[128];
  std::snprintf(key, sizeof(key), "dirt|%a|%a|%a|%llu|%d", d.dust, d.fingerprints, d.scale_m,
                static_cast<unsigned long long>(d.seed), size_px);
  return key;
}

bool IsTextured(const scenes::Material& material) {
  return !material.transparent && material.opaque.texture.kind != scenes::TextureKind::kNone;
}
bool HasDirt(const scenes::Material& material) {
  return material.transparent && material.glass.dirt.Any();
}
bool IsReflective(const scenes::Material& material) {
  return !material.transparent && material.opaque.reflectivity > 0.0f;
}

struct DrawRange {
  GLint base_vertex = 0;
  GLsizei first_index = 0, index_count = 0;
  Eigen::AlignedBox3d box_O;  // mesh bounds: sorting by the centre, finding mirrors on screen
};

// A viewpoint of one pass: the frame's camera, its mirror image in a plane, or a cube face.
struct View {
  Eigen::Matrix4d P_CW;   // projection * world-to-camera
  Eigen::Matrix4d X_CW;   // world-to-camera (a mirror's or a cube face's has determinant -1)
  Eigen::Vector3d eye_W;  // the (virtual) eye, for the view vector of the lighting
  bool mirrored() const { return X_CW.topLeftCorner<3, 3>().determinant() < 0.0; }
};

}  // namespace

struct Renderer::Impl {
  const scenes::Scene* bound = nullptr;  // the scene drawn, set by Bind
  Options options;
  internal::GlContext context;
  internal::SensorModel sensor;

  // kept across scenes: programs by fragment source, textures by TextureKey / DirtKey
  std::map<std::string, GLuint> program_cache;
  std::map<std::string, GLuint> texture_cache;
  std::map<std::string, std::vector<cv::Mat>> prepared_tiles;  // mip chains made by PrepareTiles,
                                                               // uploaded by Texture

  // programs of the bound scene: opaque ones by [textured][linear] (linear: for the half-float
  // mirror and environment targets), reflective ones by [textured] (0 when the scene has no
  // reflective material)
  GLuint opaque_program[2][2] = {}, reflective_program[2] = {}, glass_program = 0;
  GLuint lamp_program[2] = {};  // by [linear]
  GLuint flat_program = 0;      // instance and depth only, for frames without colour
  GLuint vao = 0, vbo = 0, ibo = 0;
  std::vector<DrawRange> ranges;                // per object
  DrawRange lamp_range;                         // a unit sphere, scaled to each lamp
  std::vector<GLuint> material_textures;        // 0 for untextured materials
  std::vector<GLuint> material_dirt;            // 0 for clean glass and opaque materials
  std::vector<std::uint8_t> label_of_instance;  // instance value -> Label
  std::vector<int> opaque_objects, glass_objects;
  std::vector<bool> closed;  // per object: a closed primitive whose back faces can be culled

  // reflections of the bound scene
  struct Mirror {
    int object = 0;
    Plane plane_O;  // in the object's frame
  };
  std::vector<Mirror> mirrors;                     // flat glass and reflective opaque surfaces
  std::vector<MirrorCandidate> mirror_candidates;  // per frame: the mirrors in the world
  std::vector<int> env_slot;                       // per object: its environment map, or -1
  std::vector<GLuint> env_maps;                    // cube maps, one per curved glass object
  std::vector<Eigen::Isometry3d> env_poses;        // X_WO of the capture; empty = not captured

  // size-dependent targets, rebuilt only when the camera size changes
  int width = 0, height = 0;
  GLuint color_tex = 0, background_tex = 0, instance_tex = 0, depth_tex = 0, depth_opaque_tex = 0,
         depth_rb = 0, opaque_fbo = 0, glass_fbo = 0, readback_fbo = 0;
  int background_levels = 1;  // mipmap levels of background_tex, for wide blur behind glass
  int mirror_w = 0, mirror_h = 0;  // the mirror images' size
  GLuint mirror_tex = 0, mirror_depth_rb = 0, mirror_fbo[kMaxMirrorLayers] = {};
  int cube_px = 0;
  GLuint cube_fbo = 0, cube_depth_rb = 0;

  Frame frame;
  cv::Mat rgba;                                // readback scratch
  std::vector<int> opaque_order, glass_order;  // per-frame draw orders
  std::vector<double> distance;                // per-frame sort keys, per object
  std::vector<Eigen::Isometry3d> poses;        // per-frame X_WO
  std::vector<int> mirror_layer;               // per-frame, per object: its mirror image or -1

  explicit Impl(const Options& o) : options(o), sensor(o) {}
  ~Impl();
  const scenes::Scene& scene() const { return *bound; }
  // Makes `s` the scene drawn: validates it, uploads its meshes, picks its programs and textures
  // (compiling or generating only what the caches lack), sets its light uniforms and finds its
  // mirrors and curved glass.
  void Bind(const scenes::Scene& s, const Options& o);
  // The CPU half of Bind, which needs no GL and so runs outside the GL lock: generates the
  // texture and dirt tiles and their mipmaps that no texture of the cache holds yet, one tile per
  // worker thread.
  void PrepareTiles(const scenes::Scene& s, int size_px);
  GLuint Program(const char* name, const std::string& vertex, const std::string& fragment);
  // The cached texture of `key`, uploaded from its prepared tiles (or from `make` when none were
  // prepared); `format` is the tile's channel order.
  GLuint Texture(const std::string& key, const std::function<cv::Mat()>& make, GLenum format);
  void Resize(int w, int h);
  // Whether a glass material of the scene may blur wider than kMipBlur_px at this camera (its
  // blur, its scatter or its dirt), so the frame needs the background's mipmap levels.
  bool WideBlur(const CameraModel& camera) const;
  // Halves background_tex level by level (a 2x2 box each) by glGenerateMipmap: llvmpipe's own
  // mipmap path, a fifth of the CPU time of one framebuffer blit per level.
  void BuildBackgroundLevels();
  void ResizeMirrors(int w, int h);  // kMaxMirrorLayers layers
  void SetViewUniforms(GLuint program, const View& view);
  // `order` = `objects` sorted by distance of their box centres from the eye; obstacles before
  // structure when front to back
  void SortByDistance(const std::vector<int>& objects, std::vector<int>& order,
                      const Eigen::Vector3d& eye_W, bool front_to_back);
  void Draw(const DrawRange& range, const Eigen::Matrix4f& X_WO, GLuint program, GLuint instance);
  void Draw(int object, GLuint program);
  // Every opaque object and lamp from `view` into the bound framebuffer, shaded (`linear`: for
  // a half-float target; reflective materials mirror only in the frame's own view) or flat.
  void DrawOpaque(const View& view, bool shaded, bool linear);
  void DrawLamps(const View& view, GLuint program, bool shaded);
  // The mirror image of each plane this frame mirrors into a layer of mirror_tex, and
  // mirror_layer for the objects on it.
  void RenderMirrors(const CameraModel& camera, const View& view, const Eigen::Matrix4d& P);
  // Captures the environment map of every curved glass object where none is current.
  void CaptureEnvironments();
  bool EnvironmentsCurrent() const;
};

Renderer::Impl::~Impl() {
  context.MakeCurrent();
  glDeleteFramebuffers(1, &opaque_fbo);
  glDeleteFramebuffers(1, &glass_fbo);
  glDeleteFramebuffers(1, &readback_fbo);
  glDeleteFramebuffers(kMaxMirrorLayers, mirror_fbo);
  glDeleteFramebuffers(1, &cube_fbo);
  const GLuint textures[] = {color_tex,        background_tex, instance_tex, depth_tex,
                             depth_opaque_tex, mirror_tex};
  glDeleteTextures(6, textures);
  glDeleteRenderbuffers(1, &depth_rb);
  glDeleteRenderbuffers(1, &mirror_depth_rb);
  glDeleteRenderbuffers(1, &cube_depth_rb);
  if (!env_maps.empty()) glDeleteTextures(static_cast<GLsizei>(env_maps.size()), env_maps.data());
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

void Renderer::Impl::PrepareTiles(const scenes::Scene& s, int size_px) {
  std::vector<std::pair<std::string, std::function<cv::Mat()>>> missing;
  const auto want = [&](std::string key, std::function<cv::Mat()> make) {
    if (!texture_cache.contains(key) && !prepared_tiles.contains(key) &&
        std::none_of(missing.begin(), missing.end(), [&](const auto& m) { return m.first == key; }))
      missing.emplace_back(std::move(key), std::move(make));
  };
  for (const scenes::Material& material : s.materials) {
    if (IsTextured(material))
      want(TextureKey(material.opaque.texture, size_px),
           [&material, size_px] { return TextureTile(material, size_px); });
    if (HasDirt(material))
      want(DirtKey(material.glass.dirt, size_px),
           [&material, size_px] { return scenes::MakeDirtTile(material.glass.dirt, size_px); });
  }
  // one tile per worker: each is a pure function of its texture, so the order does not matter
  std::vector<std::vector<cv::Mat>> chains(missing.size());
  std::vector<std::exception_ptr> errors(missing.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(missing.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        chains[i] = internal::MipChain(missing[i].second());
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

GLuint Renderer::Impl::Texture(const std::string& key, const std::function<cv::Mat()>& make,
                               GLenum format) {
  if (const auto it = texture_cache.find(key); it != texture_cache.end()) return it->second;
  const auto prepared = prepared_tiles.find(key);
  const std::vector<cv::Mat> levels = prepared != prepared_tiles.end()
                                          ? std::move(prepared->second)
                                          : internal::MipChain(make());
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
    glTexSubImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), 0, 0, level.cols, level.rows, format,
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
      const auto in_use = [&](const std::vector<GLuint>& textures) {
        return std::find(textures.begin(), textures.end(), it->second) != textures.end();
      };
      if (in_use(material_textures) || in_use(material_dirt)) {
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
  const bool reflective =
      std::any_of(scene.materials.begin(), scene.materials.end(), IsReflective) && o.reflections;
  GLuint opaque[2][2] = {}, reflecting[2] = {}, lamps[2] = {};
  for (int textured = 0; textured < 2; ++textured) {
    for (int linear = 0; linear < 2; ++linear)
      opaque[textured][linear] = Program(
          "opaque", vertex,
          OpaqueFragmentShader(lighting, {textured == 1, false, linear == 1}, kPointLightRange_m));
    if (reflective)
      reflecting[textured] =
          Program("reflective", vertex,
                  OpaqueFragmentShader(lighting, {textured == 1, true, false}, kPointLightRange_m));
  }
  for (int linear = 0; linear < 2; ++linear)
    lamps[linear] = Program("lamp", vertex, EmitterFragmentShader(linear == 1));
  const GLuint glass = Program("glass", vertex, GlassFragmentShader(lighting, kPointLightRange_m));
  const GLuint flat = Program("flat", vertex, FlatFragmentShader());
  // one mipmapped, repeating texture per textured material (gamma-2 decoded in the shader), one
  // dirt layer per dirty glass
  std::vector<GLuint> textures(scene.materials.size(), 0), dirt(scene.materials.size(), 0);
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const scenes::Material& material = scene.materials[m];
    if (IsTextured(material))
      textures[m] = Texture(TextureKey(material.opaque.texture, o.texture_size_px),
                            [&] { return TextureTile(material, o.texture_size_px); }, GL_BGR);
    if (HasDirt(material))
      dirt[m] = Texture(DirtKey(material.glass.dirt, o.texture_size_px),
                        [&] { return scenes::MakeDirtTile(material.glass.dirt, o.texture_size_px); },
                        GL_RGB);
  }
  prepared_tiles.clear();

  options = o;
  sensor = internal::SensorModel(o);
  bound = &s;
  std::copy(&opaque[0][0], &opaque[0][0] + 4, &opaque_program[0][0]);
  std::copy(reflecting, reflecting + 2, reflective_program);
  std::copy(lamps, lamps + 2, lamp_program);
  glass_program = glass;
  flat_program = flat;
  material_textures = std::move(textures);
  material_dirt = std::move(dirt);
  if (!lighting.baked) {
    std::vector<GLuint> lit = {glass_program};
    for (GLuint p : {opaque[0][0], opaque[0][1], opaque[1][0], opaque[1][1], reflecting[0],
                     reflecting[1]})
      if (p != 0) lit.push_back(p);
    for (GLuint program : lit) {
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

  // meshes: one interleaved buffer (position, normal, uv), shared meshes uploaded once, then the
  // lamps' sphere
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  const auto upload = [&](const scenes::Mesh& mesh) {
    DrawRange range;
    range.base_vertex = static_cast<GLint>(vertices.size() / 8);
    range.first_index = static_cast<GLsizei>(indices.size());
    range.index_count = static_cast<GLsizei>(mesh.indices.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const auto& p = mesh.positions[v];
      const auto& n = mesh.normals[v];
      const auto& uv = mesh.uvs[v];
      vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), uv.x(), uv.y()});
      range.box_O.extend(p.cast<double>());
    }
    if (range.box_O.isEmpty()) range.box_O.extend(Eigen::Vector3d::Zero());
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    return range;
  };
  std::map<const scenes::Mesh*, DrawRange> uploaded;
  ranges.clear();
  closed.clear();
  opaque_objects.clear();
  glass_objects.clear();
  mirrors.clear();
  env_slot.assign(scene.objects.size(), -1);
  int curved_glass = 0;
  label_of_instance.assign(scene.objects.size() + 1, kLabelBackground);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scenes::Object& object = scene.objects[i];
    const scenes::Mesh& mesh = *object.mesh;
    auto [it, inserted] = uploaded.try_emplace(&mesh);
    if (inserted) it->second = upload(mesh);
    ranges.push_back(it->second);
    // mesh files may wind inconsistently and a plane has one side: draw both faces of those
    closed.push_back(object.shape != scenes::Shape::kMesh && object.shape != scenes::Shape::kPlane);
    const bool glass = scene.IsTransparent(object);
    (glass ? glass_objects : opaque_objects).push_back(static_cast<int>(i));
    label_of_instance[i + 1] = glass                                    ? kLabelTransparent
                               : object.role == scenes::Role::kObstacle ? kLabelOpaque
                                                                        : kLabelBackground;
    // what it reflects: flat glass its plane's mirror image, curved glass its environment map,
    // a reflective opaque surface the mirror image in its top face
    if (!o.reflections) continue;
    if (glass) {
      if (const auto plane = FlatPlaneOf(mesh, kFlatTolerance_m))
        mirrors.push_back({static_cast<int>(i), *plane});
      else if (curved_glass < kMaxEnvironmentMaps)
        env_slot[i] = curved_glass++;
    } else if (IsReflective(scene.MaterialOf(object))) {
      mirrors.push_back({static_cast<int>(i), TopPlaneOf(mesh)});
    }
  }
  lamp_range = upload(scenes::MakeSphere(1.0, kLampSegments));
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

  // environment maps: half-float cube maps, captured on the first frame that needs them
  if (static_cast<int>(env_maps.size()) != curved_glass || cube_px != o.environment_px) {
    if (!env_maps.empty()) glDeleteTextures(static_cast<GLsizei>(env_maps.size()), env_maps.data());
    env_maps.assign(curved_glass, 0);
    if (curved_glass > 0) glGenTextures(curved_glass, env_maps.data());
    for (GLuint tex : env_maps) {
      glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
      glTexStorage2D(GL_TEXTURE_CUBE_MAP, 1, GL_RGBA16F, o.environment_px, o.environment_px);
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glDeleteFramebuffers(1, &cube_fbo);
    glDeleteRenderbuffers(1, &cube_depth_rb);
    cube_fbo = cube_depth_rb = 0;
    cube_px = o.environment_px;
    if (curved_glass > 0) {
      glGenRenderbuffers(1, &cube_depth_rb);
      glBindRenderbuffer(GL_RENDERBUFFER, cube_depth_rb);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, cube_px, cube_px);
      glGenFramebuffers(1, &cube_fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, cube_fbo);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                cube_depth_rb);
      const GLenum buffer = GL_COLOR_ATTACHMENT0;
      glDrawBuffers(1, &buffer);
    }
  }
  env_poses.clear();
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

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

  const auto make_target = [&](GLenum format, GLint filter, int levels = 1) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexStorage2D(GL_TEXTURE_2D, levels, format, w, h);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    filter == GL_LINEAR_MIPMAP_LINEAR ? GL_LINEAR : filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return tex;
  };
  color_tex = make_target(GL_RGBA8, GL_LINEAR);
  // levels down to 1 px at most (GL halves, rounding down)
  background_levels = 1;
  while (background_levels < kBackgroundLevels && (std::max(w, h) >> background_levels) > 0)
    ++background_levels;
  background_tex = make_target(GL_RGBA8, GL_LINEAR_MIPMAP_LINEAR, background_levels);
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

void Renderer::Impl::ResizeMirrors(int w, int h) {
  constexpr int layers = kMaxMirrorLayers;
  if (w == mirror_w && h == mirror_h && mirror_tex != 0) return;
  glDeleteFramebuffers(layers, mirror_fbo);
  glDeleteTextures(1, &mirror_tex);
  glDeleteRenderbuffers(1, &mirror_depth_rb);
  mirror_w = w;
  mirror_h = h;
  glGenTextures(1, &mirror_tex);
  glBindTexture(GL_TEXTURE_2D_ARRAY, mirror_tex);
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA16F, w, h, layers);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenRenderbuffers(1, &mirror_depth_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, mirror_depth_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glGenFramebuffers(layers, mirror_fbo);
  const GLenum buffer = GL_COLOR_ATTACHMENT0;
  for (int layer = 0; layer < layers; ++layer) {
    glBindFramebuffer(GL_FRAMEBUFFER, mirror_fbo[layer]);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, mirror_tex, 0, layer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              mirror_depth_rb);
    glDrawBuffers(1, &buffer);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("render: mirror framebuffer incomplete at " + std::to_string(w) + "x" +
                      std::to_string(h),
                  Error::Kind::kInternal);
  }
  CheckGl("mirror target setup");
}

void Renderer::Impl::SetViewUniforms(GLuint program, const View& view) {
  const Eigen::Matrix4f P = view.P_CW.cast<float>();
  const Eigen::Vector4f z_row = view.X_CW.row(2).transpose().cast<float>();
  const Eigen::Vector3f eye = view.eye_W.cast<float>();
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
    distance[object] = (poses[object] * ranges[object].box_O.center() - eye_W).norm();
    if (front_to_back && scene.objects[object].role == scenes::Role::kStructure)
      distance[object] += 1e6;
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (distance[a] != distance[b])
      return front_to_back ? distance[a] < distance[b] : distance[a] > distance[b];
    return a < b;
  });
}

void Renderer::Impl::Draw(const DrawRange& range, const Eigen::Matrix4f& X_WO, GLuint program,
                          GLuint instance) {
  glProgramUniformMatrix4fv(program, kLocXWO, 1, GL_FALSE, X_WO.data());
  glProgramUniform1ui(program, kLocInstance, instance);
  glDrawElementsBaseVertex(GL_TRIANGLES, range.index_count, GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(range.first_index * sizeof(std::uint32_t)),
                           range.base_vertex);
}

void Renderer::Impl::Draw(int object, GLuint program) {
  Draw(ranges[object], poses[object].matrix().cast<float>(), program,
       static_cast<GLuint>(object + 1));
}

void Renderer::Impl::DrawLamps(const View& view, GLuint program, bool shaded) {
  const scenes::Scene& scene = *bound;
  const int n = std::min<int>(kMaxLights, static_cast<int>(scene.lights.size()));
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const scenes::Light& light = scene.lights[i];
    if (light.type != scenes::Light::Type::kPoint || !(light.radius_m > 0.0)) continue;
    if (!any) {
      glUseProgram(program);
      SetViewUniforms(program, view);
      any = true;
    }
    if (shaded) {
      const double gain = std::pow(kPointLightRange_m / light.radius_m, 2.0);
      const Eigen::Vector3f radiance = light.color * static_cast<float>(light.intensity * gain);
      glProgramUniform3fv(program, kLocEmission, 1, radiance.data());
    }
    Eigen::Affine3f X_WL = Eigen::Affine3f::Identity();
    X_WL.translate(light.position.cast<float>());
    X_WL.scale(static_cast<float>(light.radius_m));
    Draw(lamp_range, X_WL.matrix(), program, 0);
  }
}

void Renderer::Impl::DrawOpaque(const View& view, bool shaded, bool linear) {
  const scenes::Scene& scene = *bound;
  // the mirror image of the camera winds every triangle the other way
  glFrontFace(view.mirrored() ? GL_CCW : GL_CW);  // the image-down projection mirrors too
  glCullFace(GL_BACK);
  if (shaded) {
    for (GLuint program : {opaque_program[0][linear], opaque_program[1][linear],
                           reflective_program[0], reflective_program[1]}) {
      if (program == 0) continue;
      SetViewUniforms(program, view);
      glProgramUniform1i(program, kLocTexture, kUnitMain);
    }
  } else {
    SetViewUniforms(flat_program, view);
  }
  glActiveTexture(GL_TEXTURE0 + kUnitMain);
  // obstacles before structure and near before far, so the depth test rejects hidden pixels
  // before they are shaded; closed primitives drop their back faces
  SortByDistance(opaque_objects, opaque_order, view.eye_W, /*front_to_back=*/true);
  GLuint bound_program = 0;
  int bound_material = -1;
  bool culling = false;
  glDisable(GL_CULL_FACE);
  for (int object : opaque_order) {
    const int m = scene.objects[object].material;
    const bool textured = material_textures[m] != 0;
    // mirrors only in the frame's own view: a mirror image does not mirror again
    const bool mirrors = !linear && !mirror_layer.empty() && mirror_layer[object] >= 0 &&
                         reflective_program[textured] != 0;
    const GLuint program = !shaded  ? flat_program
                           : mirrors ? reflective_program[textured]
                                     : opaque_program[textured][linear];
    if (program != bound_program) {
      glUseProgram(program);
      bound_program = program;
      bound_material = -1;
    }
    if (shaded && m != bound_material) {
      const scenes::OpaqueMaterial& mat = scene.materials[m].opaque;
      glBindTexture(GL_TEXTURE_2D, material_textures[m]);
      glProgramUniform3fv(program, kLocAlbedo, 1, mat.color.data());
      glProgramUniform1f(program, kLocUvScale,
                         static_cast<float>(1.0 / std::max(1e-6, mat.texture.scale_m)));
      glProgramUniform2f(program, kLocSpecular, mat.specular, mat.shininess);
      bound_material = m;
    }
    if (mirrors) {
      const float blur_px = scene.materials[m].opaque.gloss_blur_px * width / 640.0f;
      glProgramUniform4f(program, kLocMirror, 1.0f, static_cast<float>(mirror_layer[object]),
                         scene.materials[m].opaque.reflectivity, blur_px);
    }
    if (closed[object] != culling) {
      culling = closed[object];
      culling ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
    }
    Draw(object, program);
  }
  glDisable(GL_CULL_FACE);
  DrawLamps(view, shaded ? lamp_program[linear] : flat_program, shaded);
}

void Renderer::Impl::RenderMirrors(const CameraModel& camera, const View& view,
                                   const Eigen::Matrix4d& P) {
  mirror_layer.assign(bound->objects.size(), -1);
  if (mirrors.empty() || options.max_mirrors == 0) return;
  const scenes::Scene& scene = *bound;
  mirror_candidates.resize(mirrors.size());
  for (std::size_t k = 0; k < mirrors.size(); ++k) {
    const int object = mirrors[k].object;
    MirrorCandidate& candidate = mirror_candidates[k];
    candidate.object = object;
    candidate.plane_W = Transformed(poses[object], mirrors[k].plane_O);
    candidate.box_W.setEmpty();
    for (int i = 0; i < 8; ++i)
      candidate.box_W.extend(poses[object] * ranges[object].box_O.corner(
                                                 static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  }
  const std::vector<MirrorGroup> groups = SelectMirrors(
      mirror_candidates, camera, Eigen::Isometry3d(view.X_CW), options.near_m, options.max_mirrors);
  if (groups.empty()) return;
  const int w = std::max(1, static_cast<int>(std::ceil(camera.width * options.mirror_scale)));
  const int h = std::max(1, static_cast<int>(std::ceil(camera.height * options.mirror_scale)));
  ResizeMirrors(w, h);
  const double sx = static_cast<double>(w) / camera.width, sy = static_cast<double>(h) / camera.height;
  glViewport(0, 0, w, h);
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_CLIP_DISTANCE0);
  const Eigen::Vector3f sky = scene.sky;
  const GLfloat sky_linear[4] = {sky.x(), sky.y(), sky.z(), 1.0f};
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const MirrorGroup& group = groups[g];
    for (int object : group.objects) mirror_layer[object] = static_cast<int>(g);
    glBindFramebuffer(GL_FRAMEBUFFER, mirror_fbo[g]);
    // the region the mirror covers on screen, a little wider for the ripple and the gloss blur
    const int pad = 3;
    const int x0 = std::max(0, static_cast<int>(std::floor(group.roi_px.min().x() * sx)) - pad);
    const int y0 = std::max(0, static_cast<int>(std::floor(group.roi_px.min().y() * sy)) - pad);
    const int x1 = std::min(w, static_cast<int>(std::ceil(group.roi_px.max().x() * sx)) + pad);
    const int y1 = std::min(h, static_cast<int>(std::ceil(group.roi_px.max().y() * sy)) + pad);
    glScissor(x0, y0, x1 - x0, y1 - y0);
    glClearBufferfv(GL_COLOR, 0, sky_linear);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
    // the scene mirrored in the plane, seen from the frame's camera: what lies behind the plane
    // is clipped away
    const Eigen::Matrix4d M = MirrorMatrix(group.plane_W);
    View mirrored;
    mirrored.X_CW = view.X_CW * M;
    mirrored.P_CW = P * mirrored.X_CW;
    mirrored.eye_W = (M * view.eye_W.homogeneous()).head<3>();
    Eigen::Vector4f clip = group.plane_W.cast<float>();
    clip.w() += static_cast<float>(kMirrorClipSlack_m);
    for (GLuint program : {opaque_program[0][1], opaque_program[1][1]})
      glProgramUniform4fv(program, kLocClipPlane, 1, clip.data());
    glProgramUniform4fv(lamp_program[1], kLocClipPlane, 1, clip.data());
    DrawOpaque(mirrored, /*shaded=*/true, /*linear=*/true);
  }
  glDisable(GL_CLIP_DISTANCE0);
  glDisable(GL_SCISSOR_TEST);
  // llvmpipe clips by a written gl_ClipDistance even with GL_CLIP_DISTANCE0 disabled: a plane
  // every point lies in front of keeps the next passes (environment maps) whole
  const Eigen::Vector4f none(0.0f, 0.0f, 0.0f, 1.0f);
  for (GLuint program : {opaque_program[0][1], opaque_program[1][1], lamp_program[1]})
    glProgramUniform4fv(program, kLocClipPlane, 1, none.data());
}

bool Renderer::Impl::WideBlur(const CameraModel& camera) const {
  const scenes::Scene& scene = *bound;
  for (int object : glass_objects) {
    const scenes::GlassMaterial& g = scene.MaterialOf(scene.objects[object]).glass;
    if (g.blur_px * camera.width / 640.0f > kMipBlur_px || g.scatter_deg > 0.0f || g.dirt.Any())
      return true;
  }
  return false;
}

void Renderer::Impl::BuildBackgroundLevels() {
  glActiveTexture(GL_TEXTURE0 + kUnitMain);
  glBindTexture(GL_TEXTURE_2D, background_tex);
  glGenerateMipmap(GL_TEXTURE_2D);
}

bool Renderer::Impl::EnvironmentsCurrent() const {
  if (env_poses.empty()) return false;
  for (int object : opaque_objects) {
    const Eigen::Isometry3d& a = env_poses[object];
    const Eigen::Isometry3d& b = poses[object];
    if ((a.translation() - b.translation()).norm() > kEnvironmentRefresh_m ||
        (a.linear() - b.linear()).cwiseAbs().maxCoeff() > kEnvironmentRefresh_m)
      return false;
  }
  return true;
}

void Renderer::Impl::CaptureEnvironments() {
  const scenes::Scene& scene = *bound;
  const Eigen::Matrix4d P =
      Projection(CameraModel{cube_px, cube_px, cube_px / 2.0, cube_px / 2.0,
                             (cube_px - 1) / 2.0, (cube_px - 1) / 2.0},
                 options.near_m, options.far_m);
  const Eigen::Vector3f sky = scene.sky;
  const GLfloat sky_linear[4] = {sky.x(), sky.y(), sky.z(), 1.0f};
  glBindFramebuffer(GL_FRAMEBUFFER, cube_fbo);
  glViewport(0, 0, cube_px, cube_px);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (env_slot[i] < 0) continue;
    const Eigen::Vector3d centre_W = poses[i] * ranges[i].box_O.center();
    for (int face = 0; face < 6; ++face) {
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                             GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, env_maps[env_slot[i]], 0);
      glClearBufferfv(GL_COLOR, 0, sky_linear);
      glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
      View view;
      view.X_CW = CubeFaceView(face, centre_W);
      view.P_CW = P * view.X_CW;
      view.eye_W = centre_W;
      DrawOpaque(view, /*shaded=*/true, /*linear=*/true);
    }
  }
  env_poses = poses;
  CheckGl("environment capture");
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
  // without colour, both passes draw flat: no lighting, textures, reflections or refraction
  const bool shaded = outputs.color;

  r.poses.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    r.poses[i] = X_WO.empty() ? scene.objects[i].pose.ToIsometry() : X_WO[i];
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  const Eigen::Matrix4d P = Projection(camera, r.options.near_m, r.options.far_m);
  View view;
  view.X_CW = X_CW.matrix();
  view.P_CW = P * view.X_CW;
  view.eye_W = X_WC.translation();

  glBindVertexArray(r.vao);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  // reflections: environment maps where the scene has moved, the mirror image of each plane
  r.mirror_layer.clear();
  if (shaded && r.options.reflections) {
    if (!r.env_maps.empty() && !r.EnvironmentsCurrent()) r.CaptureEnvironments();
    r.RenderMirrors(camera, view, P);
  }
  if (r.options.sync_passes) glFinish();
  const Clock::time_point t_mirrors = Clock::now();

  // opaque pass
  glViewport(0, 0, camera.width, camera.height);
  glBindFramebuffer(GL_FRAMEBUFFER, r.opaque_fbo);
  const Eigen::Vector4f sky(std::sqrt(scene.sky.x()), std::sqrt(scene.sky.y()),
                            std::sqrt(scene.sky.z()), 1.0f);  // gamma-2 encoded
  const GLuint no_instance[4] = {0, 0, 0, 0};
  const GLfloat no_depth[4] = {0, 0, 0, 0};
  if (shaded) glClearBufferfv(GL_COLOR, 0, sky.data());
  glClearBufferuiv(GL_COLOR, 1, no_instance);
  glClearBufferfv(GL_COLOR, 2, no_depth);
  glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
  const Eigen::Vector2f inv_size(1.0f / camera.width, 1.0f / camera.height);
  if (shaded && !r.mirror_layer.empty()) {
    glActiveTexture(GL_TEXTURE0 + kUnitReflection);
    glBindTexture(GL_TEXTURE_2D_ARRAY, r.mirror_tex);
    for (GLuint program : r.reflective_program) {
      if (program == 0) continue;
      glProgramUniform1i(program, kLocReflection, kUnitReflection);
      glProgramUniform2fv(program, kLocInvSize, 1, inv_size.data());
    }
  }
  r.DrawOpaque(view, shaded, /*linear=*/false);
  if (r.options.sync_passes) glFinish();
  const Clock::time_point t1 = Clock::now();

  // glass pass, back to front, over a copy of the opaque image that it refracts
  if (!r.glass_objects.empty()) {
    if (shaded) {
      glCopyImageSubData(r.color_tex, GL_TEXTURE_2D, 0, 0, 0, 0, r.background_tex, GL_TEXTURE_2D, 0,
                         0, 0, 0, camera.width, camera.height, 1);
      if (r.WideBlur(camera)) r.BuildBackgroundLevels();
    }
    if (shaded || outputs.depth)
      glCopyImageSubData(r.depth_tex, GL_TEXTURE_2D, 0, 0, 0, 0, r.depth_opaque_tex, GL_TEXTURE_2D,
                         0, 0, 0, 0, camera.width, camera.height, 1);
    r.SortByDistance(r.glass_objects, r.glass_order, view.eye_W, /*front_to_back=*/false);
    glBindFramebuffer(GL_FRAMEBUFFER, r.glass_fbo);
    glFrontFace(GL_CW);
    // glass writes depth so the instance and first-surface depth hold the nearest glass; back
    // faces are dropped so a closed glass body blends its front surface once
    glEnable(GL_CULL_FACE);
    if (shaded) {
      glEnablei(GL_BLEND, 0);
      glBlendFunci(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glUseProgram(r.glass_program);
      const GLuint p = r.glass_program;
      r.SetViewUniforms(p, view);
      glActiveTexture(GL_TEXTURE0 + kUnitDepthOpaque);
      glBindTexture(GL_TEXTURE_2D, r.depth_opaque_tex);
      glActiveTexture(GL_TEXTURE0 + kUnitReflection);
      glBindTexture(GL_TEXTURE_2D_ARRAY, r.mirror_tex);
      glActiveTexture(GL_TEXTURE0 + kUnitMain);
      glBindTexture(GL_TEXTURE_2D, r.background_tex);
      glProgramUniform1i(p, kLocBackground, kUnitMain);
      glProgramUniform1i(p, kLocDepthOpaque, kUnitDepthOpaque);
      glProgramUniform1i(p, kLocReflection, kUnitReflection);
      glProgramUniform1i(p, kLocEnvironment, kUnitEnvironment);
      glProgramUniform1i(p, kLocDirt, kUnitDirt);
      const Eigen::Matrix3f R_CW = X_CW.linear().cast<float>();
      glProgramUniformMatrix3fv(p, kLocRCW, 1, GL_FALSE, R_CW.data());
      glProgramUniform2fv(p, kLocInvSize, 1, inv_size.data());
      glProgramUniform2f(p, kLocBlend, r.options.refraction_alpha, r.options.ripple);
      const float px_scale = camera.width / 640.0f;  // material pixel sizes are given at 640 px
      for (int object : r.glass_order) {
        const scenes::Object& o = scene.objects[object];
        const scenes::GlassMaterial& g = scene.MaterialOf(o).glass;
        const float f0 = ((g.ior - 1.0f) / (g.ior + 1.0f)) * ((g.ior - 1.0f) / (g.ior + 1.0f));
        glProgramUniform3fv(p, kLocTint, 1, g.tint.data());
        glProgramUniform4f(p, kLocGlass, g.opacity, f0, g.refraction_px * px_scale,
                           g.blur_px * px_scale);
        glProgramUniform2f(p, kLocHighlight, g.specular * r.options.highlight_gain, g.shininess);
        // what it mirrors: its plane's image, its environment map, or the sky gradient
        const int layer = r.mirror_layer.empty() ? -1 : r.mirror_layer[object];
        const int env = r.options.reflections ? r.env_slot[object] : -1;
        if (env >= 0) {
          glActiveTexture(GL_TEXTURE0 + kUnitEnvironment);
          glBindTexture(GL_TEXTURE_CUBE_MAP, r.env_maps[env]);
        }
        glProgramUniform4f(p, kLocMirror, layer >= 0 ? 1.0f : env >= 0 ? 2.0f : 0.0f,
                           static_cast<float>(std::max(layer, 0)), 0.0f, 0.0f);
        // a pane's thin axis tells its edge faces from its faces
        const Eigen::Vector3f thin_W = r.poses[object].linear().col(0).cast<float>();
        glProgramUniform4f(p, kLocEdge, thin_W.x(), thin_W.y(), thin_W.z(),
                           o.shape == scenes::Shape::kPane ? 1.0f : 0.0f);
        glProgramUniform2f(p, kLocScatter,
                           std::tan(g.scatter_deg * std::numbers::pi_v<float> / 180.0f),
                           static_cast<float>(camera.fx));
        const scenes::Manifestation& mark = g.manifestation;
        const float kind = mark.kind == scenes::Manifestation::Kind::kBand   ? 1.0f
                           : mark.kind == scenes::Manifestation::Kind::kDots ? 2.0f
                                                                             : 0.0f;
        const auto height = [&](std::size_t i) {
          return i < mark.heights_m.size() ? static_cast<float>(mark.heights_m[i]) : -1.0f;
        };
        glProgramUniform4f(p, kLocMark, kind, height(0), height(1),
                           static_cast<float>(mark.band_m));
        glProgramUniform2f(p, kLocMark2, static_cast<float>(mark.dot_pitch_m), mark.opacity);
        glProgramUniform3fv(p, kLocMarkColor, 1, mark.color.data());
        const GLuint dirt = r.material_dirt[o.material];
        if (dirt != 0) {
          glActiveTexture(GL_TEXTURE0 + kUnitDirt);
          glBindTexture(GL_TEXTURE_2D, dirt);
        }
        glProgramUniform2f(p, kLocDirtParams, dirt != 0 ? 1.0f : 0.0f,
                           static_cast<float>(1.0 / g.dirt.scale_m));
        const Eigen::Matrix4f X_OW = r.poses[object].inverse().matrix().cast<float>();
        glProgramUniformMatrix4fv(p, kLocXOW, 1, GL_FALSE, X_OW.data());
        r.Draw(object, p);
      }
      glActiveTexture(GL_TEXTURE0 + kUnitMain);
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
  f.timing = {Ms(t0, t_mirrors), Ms(t_mirrors, t1), Ms(t1, t2), Ms(t2, t3), Ms(t0, t3)};
  return f;
}

Frame Renderer::ReleaseFrame() {
  Frame frame = std::move(impl_->frame);
  impl_->frame = Frame();
  return frame;
}

void UseWorkerThreadRasterisation(int workers) {
  if (workers > 1) setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);  // a user's value wins
}

}  // namespace glassbot::render
