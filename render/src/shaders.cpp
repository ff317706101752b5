// Generates the shaders of a scene's lighting (see shaders.hpp for what is baked in and why).
#include "shaders.hpp"

#include <algorithm>
#include <sstream>

namespace glassbot::render::internal {
namespace {

std::string Vec3(const Eigen::Vector3f& v) {
  std::ostringstream out;
  out.precision(9);
  out << "vec3(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

// Inputs of every fragment shader and a function that sums the scene's lights:
// diffuse (incl. ambient) and Blinn-Phong specular irradiance at p with normal n, view V. The
// loop over the lights is unrolled; their values are constants or uniforms (see shaders.hpp).
std::string FragmentHeader(const Lighting& lighting, double point_range_m) {
  std::ostringstream out;
  out.precision(9);
  out << "#version 450 core\n"
         "in vec3 v_p_W;\nin vec3 v_n_W;\nin vec2 v_uv;\nin float v_z;\n"
         "layout(location = "
      << kLocEye
      << ") uniform vec3 u_eye_W;\n"
         "layout(location = "
      << kLocInstance << ") uniform uint u_instance;\n";
  // a value: a literal when baked, else a plain uniform (llvmpipe reads those faster than the
  // elements of a uniform array)
  const auto value = [&](const std::string& name, int location, const Eigen::Vector3f& v) {
    if (lighting.baked) return Vec3(v);
    out << "layout(location = " << location << ") uniform vec3 " << name << ";\n";
    return name;
  };
  const std::string ambient = value("u_ambient", kLocAmbient, lighting.ambient);
  const int n = static_cast<int>(lighting.point.size());
  std::vector<std::string> vectors, colors;
  for (int i = 0; i < n; ++i) {
    vectors.push_back(
        value("u_light_vector" + std::to_string(i), kLocLightVector + i, lighting.vectors[i]));
    colors.push_back(
        value("u_light_color" + std::to_string(i), kLocLightColor + i, lighting.colors[i]));
  }
  out << "void Lights(vec3 p, vec3 n, vec3 V, float shininess, out vec3 diffuse,"
         " out vec3 specular) {\n"
         "  diffuse = "
      << ambient
      << ";\n"
         "  specular = vec3(0.0);\n"
         "  vec3 L, lc; float ndl, d2;\n";
  for (int i = 0; i < n; ++i) {
    if (!lighting.point[i]) {
      out << "  L = " << vectors[i] << ";\n"
          << "  lc = " << colors[i] << ";\n";
    } else {
      out << "  L = " << vectors[i] << " - p;\n"
          << "  d2 = dot(L, L);\n  L *= inversesqrt(d2);\n"
          << "  lc = " << colors[i] << " / (1.0 + d2 * " << 1.0 / (point_range_m * point_range_m)
          << ");\n";
    }
    out << "  ndl = dot(n, L);\n"
           "  if (ndl > 0.0) {\n"
           "    diffuse += lc * ndl;\n"
           "    specular += lc * pow(max(dot(n, normalize(L + V)), 0.0), shininess);\n"
           "  }\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace

Lighting LightingOf(const scenes::Scene& scene, int max_lights, bool baked) {
  Lighting lighting;
  lighting.baked = baked;
  lighting.ambient = scene.ambient;
  lighting.env_up = scene.sky;
  const int n = std::min<int>(max_lights, static_cast<int>(scene.lights.size()));
  for (int i = 0; i < n; ++i) {
    const scenes::Light& light = scene.lights[i];
    const bool point = light.type == scenes::Light::Type::kPoint;
    lighting.point.push_back(point);
    lighting.vectors.push_back(
        point ? Eigen::Vector3f(light.position.cast<float>())
              : Eigen::Vector3f((-light.direction.normalized()).cast<float>()));
    lighting.colors.push_back(light.color * light.intensity);
  }
  return lighting;
}

std::string VertexShader() {
  std::ostringstream out;
  out << "#version 450 core\n"
         "layout(location = 0) in vec3 a_position;\n"
         "layout(location = 1) in vec3 a_normal;\n"
         "layout(location = 2) in vec2 a_uv;\n"
         "layout(location = "
      << kLocPCW
      << ") uniform mat4 u_P_CW;\n"
         "layout(location = "
      << kLocZRow
      << ") uniform vec4 u_z_row;\n"
         "layout(location = "
      << kLocXWO
      << ") uniform mat4 u_X_WO;\n"
         "out vec3 v_p_W;\nout vec3 v_n_W;\nout vec2 v_uv;\nout float v_z;\n"
         "void main() {\n"
         "  vec4 p_W = u_X_WO * vec4(a_position, 1.0);\n"
         "  v_p_W = p_W.xyz;\n"
         "  v_n_W = mat3(u_X_WO) * a_normal;\n"
         "  v_uv = a_uv;\n"
         "  v_z = dot(u_z_row, p_W);\n"
         "  gl_Position = u_P_CW * p_W;\n"
         "}\n";
  return out.str();
}

std::string OpaqueFragmentShader(const Lighting& lighting, bool textured, double point_range_m) {
  std::ostringstream out;
  out << FragmentHeader(lighting, point_range_m) << "layout(location = " << kLocTexture
      << ") uniform sampler2D u_texture;\n"
      << "layout(location = " << kLocAlbedo << ") uniform vec3 u_albedo;\n"
      << "layout(location = " << kLocUvScale << ") uniform float u_uv_scale;\n"
      << "layout(location = " << kLocSpecular << ") uniform vec2 u_specular;\n"
      << R"glsl(layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_instance;
layout(location = 2) out float o_depth;
void main() {
  vec3 n = normalize(v_n_W);
  vec3 V = normalize(u_eye_W - v_p_W);
  // two-sided: planes and walls seen from behind are lit from the camera's side
  if (dot(n, V) < 0.0) n = -n;
  vec3 albedo = u_albedo;
)glsl";
  if (textured)
    out << "  vec3 t = texture(u_texture, v_uv * u_uv_scale).rgb;\n  albedo *= t * t;\n";
  out << R"glsl(  vec3 diffuse, specular;
  Lights(v_p_W, n, V, u_specular.y, diffuse, specular);
  o_color = vec4(sqrt(albedo * diffuse + u_specular.x * specular), 1.0);
  o_instance = u_instance;
  o_depth = v_z;
}
)glsl";
  return out.str();
}

std::string GlassFragmentShader(const Lighting& lighting, double point_range_m) {
  std::ostringstream out;
  out << FragmentHeader(lighting, point_range_m) << "layout(location = " << kLocBackground
      << ") uniform sampler2D u_background;\n"
      << "layout(location = " << kLocDepthOpaque << ") uniform sampler2D u_depth_opaque;\n"
      << "layout(location = " << kLocTint << ") uniform vec3 u_tint;\n"
      << "// opacity, F0, refraction offset (px), blur radius (px)\n"
      << "layout(location = " << kLocGlass << ") uniform vec4 u_glass;\n"
      << "layout(location = " << kLocHighlight
      << ") uniform vec2 u_highlight;  // gain, shininess\n"
      << "layout(location = " << kLocRCW << ") uniform mat3 u_R_CW;\n"
      << "layout(location = " << kLocInvSize << ") uniform vec2 u_inv_size;\n"
      << "layout(location = " << kLocBlend << ") uniform vec2 u_blend;  // alpha, ripple\n"
      << (lighting.baked
              ? "const vec3 u_env_up = " + Vec3(lighting.env_up) + ";\n"
              : "layout(location = " + std::to_string(kLocEnvUp) + ") uniform vec3 u_env_up;\n")
      << R"glsl(layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_instance;
layout(location = 2) out float o_depth;

vec3 Decoded(vec2 uv) { vec3 c = texture(u_background, uv).rgb; return c * c; }

// what is seen through the glass: four bilinear taps on a diagonal cross (a ~4x4 box blur)
vec3 Background(vec2 uv, float radius) {
  if (radius <= 0.25) return Decoded(uv);
  vec2 d = radius * u_inv_size;
  return 0.25 * (Decoded(uv + vec2(d.x, d.y)) + Decoded(uv + vec2(-d.x, d.y)) +
                 Decoded(uv + vec2(d.x, -d.y)) + Decoded(uv + vec2(-d.x, -d.y)));
}

void main() {
  vec3 n = normalize(v_n_W);
  vec3 V = normalize(u_eye_W - v_p_W);
  float ndv = dot(n, V);
  if (ndv < 0.0) { n = -n; ndv = -ndv; }

  // refraction: the image behind shifts with the normal's image-plane component; the ripple is
  // the waviness of real panes and moulded plastic, fixed to the surface
  vec2 n_C = (u_R_CW * n).xy;
  vec2 ripple = u_blend.y * vec2(sin(dot(v_p_W, vec3(9.0, 7.0, 11.0))),
                                 sin(dot(v_p_W, vec3(-7.0, 10.0, 8.0))));
  vec2 uv0 = gl_FragCoord.xy * u_inv_size;
  vec2 uv = uv0 + (n_C + ripple) * (u_glass.z * u_inv_size);
  float z_behind = texture(u_depth_opaque, uv).r;
  if (z_behind > 0.0 && z_behind < v_z) uv = uv0;  // never show what stands in front of the glass
  vec3 transmitted = Background(uv, u_glass.w) * u_tint;

  vec3 lit, specular;
  Lights(v_p_W, n, V, u_highlight.y, lit, specular);
  specular *= u_highlight.x;
  float F = u_glass.y + (1.0 - u_glass.y) * pow(1.0 - ndv, 5.0);  // Schlick
  // the environment a pane reflects: the sky colour above the horizon, a dimmer floor below
  vec3 env = mix(0.45 * u_env_up, u_env_up, smoothstep(-0.25, 0.25, reflect(-V, n).z));
  // the surface's own scattered light (dust, the material): half of the light falling on it
  vec3 c = mix(mix(transmitted, 0.5 * u_tint * lit, u_glass.x), env, F) + specular;
  // a highlight covers what is behind it, so it saturates towards white
  float alpha = clamp(u_blend.x + max(specular.r, max(specular.g, specular.b)), 0.0, 1.0);
  o_color = vec4(sqrt(c), alpha);
  o_instance = u_instance;
  o_depth = v_z;
}
)glsl";
  return out.str();
}

std::string FlatFragmentShader() {
  std::ostringstream out;
  out << "#version 450 core\n"
         "in vec3 v_p_W;\nin vec3 v_n_W;\nin vec2 v_uv;\nin float v_z;\n"
         "layout(location = "
      << kLocInstance << ") uniform uint u_instance;\n"
      << R"glsl(layout(location = 1) out uint o_instance;
layout(location = 2) out float o_depth;
void main() {
  o_instance = u_instance;
  o_depth = v_z;
}
)glsl";
  return out.str();
}

}  // namespace glassbot::render::internal
