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
// With `split_lamps`, the specular of the lights drawn as lamps goes to a third sum, so glass
// that mirrors the lamps can leave it out (the mirror image is that highlight).
std::string FragmentHeader(const Lighting& lighting, double point_range_m,
                           bool split_lamps = false) {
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
         " out vec3 specular"
      << (split_lamps ? ", out vec3 lamp_specular" : "")
      << ") {\n"
         "  diffuse = "
      << ambient
      << ";\n"
         "  specular = vec3(0.0);\n"
      << (split_lamps ? "  lamp_specular = vec3(0.0);\n" : "")
      << "  vec3 L, lc; float ndl, d2;\n";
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
           "    diffuse += lc * ndl;\n";
    out << (split_lamps && lighting.lamp[i] ? "    lamp_specular" : "    specular")
        << " += lc * pow(max(dot(n, normalize(L + V)), 0.0), shininess);\n";
    out << "  }\n";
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
    lighting.lamp.push_back(point && light.radius_m > 0.0);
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
         "layout(location = "
      << kLocClipPlane
      << ") uniform vec4 u_clip_plane;\n"
         "out vec3 v_p_W;\nout vec3 v_n_W;\nout vec2 v_uv;\nout float v_z;\n"
         "void main() {\n"
         "  vec4 p_W = u_X_WO * vec4(a_position, 1.0);\n"
         "  gl_ClipDistance[0] = dot(u_clip_plane, p_W);  // used by mirror passes only\n"
         "  v_p_W = p_W.xyz;\n"
         "  v_n_W = mat3(u_X_WO) * a_normal;\n"
         "  v_uv = a_uv;\n"
         "  v_z = dot(u_z_row, p_W);\n"
         "  gl_Position = u_P_CW * p_W;\n"
         "}\n";
  return out.str();
}

std::string OpaqueFragmentShader(const Lighting& lighting, OpaqueVariant variant,
                                 double point_range_m) {
  std::ostringstream out;
  out << FragmentHeader(lighting, point_range_m) << "layout(location = " << kLocTexture
      << ") uniform sampler2D u_texture;\n"
      << "layout(location = " << kLocAlbedo << ") uniform vec3 u_albedo;\n"
      << "layout(location = " << kLocUvScale << ") uniform float u_uv_scale;\n"
      << "layout(location = " << kLocSpecular << ") uniform vec2 u_specular;\n";
  if (variant.reflective)
    out << "layout(location = " << kLocReflection << ") uniform sampler2DArray u_reflection;\n"
        << "layout(location = " << kLocMirror << ") uniform vec4 u_mirror;\n"
        << "layout(location = " << kLocInvSize << ") uniform vec2 u_inv_size;\n";
  out << R"glsl(layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_instance;
layout(location = 2) out float o_depth;
void main() {
  vec3 n = normalize(v_n_W);
  vec3 V = normalize(u_eye_W - v_p_W);
  // two-sided: planes and walls seen from behind are lit from the camera's side
  if (dot(n, V) < 0.0) n = -n;
  vec3 albedo = u_albedo;
)glsl";
  if (variant.textured)
    out << "  vec3 t = texture(u_texture, v_uv * u_uv_scale).rgb;\n  albedo *= t * t;\n";
  out << R"glsl(  vec3 diffuse, specular;
  Lights(v_p_W, n, V, u_specular.y, diffuse, specular);
  vec3 c = albedo * diffuse + u_specular.x * specular;
)glsl";
  if (variant.reflective)
    out << R"glsl(  // a polished dielectric floor (F0 = 0.04) mirrors the scene, scaled by its reflectivity;
  // its roughness blurs the mirror image over four taps
  if (u_mirror.x == 1.0) {
    float F = u_mirror.z * (0.04 + 0.96 * pow(1.0 - max(dot(n, V), 0.0), 5.0));
    vec2 uv = gl_FragCoord.xy * u_inv_size, d = u_mirror.w * u_inv_size;
    vec3 mirrored = 0.25 * (texture(u_reflection, vec3(uv + vec2(d.x, d.y), u_mirror.y)).rgb +
                            texture(u_reflection, vec3(uv + vec2(-d.x, d.y), u_mirror.y)).rgb +
                            texture(u_reflection, vec3(uv + vec2(d.x, -d.y), u_mirror.y)).rgb +
                            texture(u_reflection, vec3(uv + vec2(-d.x, -d.y), u_mirror.y)).rgb);
    c = mix(c, mirrored, F);
  }
)glsl";
  out << (variant.linear ? "  o_color = vec4(c, 1.0);\n" : "  o_color = vec4(sqrt(c), 1.0);\n")
      << R"glsl(  o_instance = u_instance;
  o_depth = v_z;
}
)glsl";
  return out.str();
}

std::string GlassFragmentShader(const Lighting& lighting, double point_range_m) {
  std::ostringstream out;
  out << FragmentHeader(lighting, point_range_m, /*split_lamps=*/true)
      << "layout(location = " << kLocBackground << ") uniform sampler2D u_background;\n"
      << "layout(location = " << kLocDepthOpaque << ") uniform sampler2D u_depth_opaque;\n"
      << "layout(location = " << kLocReflection << ") uniform sampler2DArray u_reflection;\n"
      << "layout(location = " << kLocEnvironment << ") uniform samplerCube u_environment;\n"
      << "layout(location = " << kLocDirt << ") uniform sampler2D u_dirt;\n"
      << "layout(location = " << kLocTint << ") uniform vec3 u_tint;\n"
      << "// opacity, F0, refraction offset (px), blur radius (px)\n"
      << "layout(location = " << kLocGlass << ") uniform vec4 u_glass;\n"
      << "layout(location = " << kLocHighlight
      << ") uniform vec2 u_highlight;  // gain, shininess\n"
      << "layout(location = " << kLocRCW << ") uniform mat3 u_R_CW;\n"
      << "layout(location = " << kLocInvSize << ") uniform vec2 u_inv_size;\n"
      << "layout(location = " << kLocBlend << ") uniform vec2 u_blend;  // alpha, ripple\n"
      << "layout(location = " << kLocMirror << ") uniform vec4 u_mirror;\n"
      << "layout(location = " << kLocEdge << ") uniform vec4 u_edge;\n"
      << "layout(location = " << kLocScatter << ") uniform vec2 u_scatter;\n"
      << "layout(location = " << kLocMark << ") uniform vec4 u_mark;\n"
      << "layout(location = " << kLocMark2 << ") uniform vec2 u_mark2;\n"
      << "layout(location = " << kLocMarkColor << ") uniform vec3 u_mark_color;\n"
      << "layout(location = " << kLocDirtParams << ") uniform vec2 u_dirt_params;\n"
      << "layout(location = " << kLocXOW << ") uniform mat4 u_X_OW;\n"
      << (lighting.baked
              ? "const vec3 u_env_up = " + Vec3(lighting.env_up) + ";\n"
              : "layout(location = " + std::to_string(kLocEnvUp) + ") uniform vec3 u_env_up;\n")
      << R"glsl(layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_instance;
layout(location = 2) out float o_depth;

vec3 Decoded(vec2 uv) { vec3 c = textureLod(u_background, uv, 0.0).rgb; return c * c; }
float MaxOf(vec3 c) { return max(c.r, max(c.g, c.b)); }

// what is seen through the glass: four bilinear taps on a diagonal cross (a ~4x4 box blur); a
// blur wider than 3 px takes its taps from the mipmap levels (which the renderer builds for
// materials that blur that wide), texels of 2/3 the radius with the taps half a radius out (a
// smooth blur about as wide); a sharp one (<= 0.25 px) puts all four on the pixel. One path with
// its offset and level selected, no branch: llvmpipe runs every side of a branch whose condition
// varies over the pixels (the radius does behind scattering glass and dirt), and the branched
// form cost two_panes_gap's glass pass a fifth more at 320x240
vec3 Background(vec2 uv, float radius) {
  float reach = radius <= 0.25 ? 0.0 : radius <= 3.0 ? radius : 0.5 * radius;
  float lod = radius <= 3.0 ? 0.0 : log2(radius / 1.5);
  vec2 d = reach * u_inv_size;
  vec3 a = textureLod(u_background, uv + vec2(d.x, d.y), lod).rgb;
  vec3 b = textureLod(u_background, uv + vec2(-d.x, d.y), lod).rgb;
  vec3 c = textureLod(u_background, uv + vec2(d.x, -d.y), lod).rgb;
  vec3 e = textureLod(u_background, uv + vec2(-d.x, -d.y), lod).rgb;
  return 0.25 * (a * a + b * b + c * c + e * e);
}

// what the surface mirrors along R: its plane's mirror image (sampled where the fragment is,
// wobbled by the ripple), its environment map, or where neither exists the sky colour above the
// horizon and a dimmer floor below
vec3 Reflected(vec3 R, vec2 wobble) {
  if (u_mirror.x == 1.0)
    return texture(u_reflection, vec3(gl_FragCoord.xy * u_inv_size + wobble, u_mirror.y)).rgb;
  if (u_mirror.x == 2.0) return texture(u_environment, R).rgb;
  return mix(0.45 * u_env_up, u_env_up, smoothstep(-0.25, 0.25, R.z));
}

// coverage of the safety markings at this point: bands or rows of dots centred on the heights;
// `along` runs along the surface (a pane's width)
float Marking(float along_m) {
  if (u_mark.x == 0.0) return 0.0;
  float aa = max(fwidth(v_p_W.z), 1e-4);
  float half_band = 0.5 * u_mark.w, m = 0.0;
  for (int i = 0; i < 2; ++i) {
    float h = i == 0 ? u_mark.y : u_mark.z;
    if (h < 0.0) continue;
    float dz = v_p_W.z - h;
    if (u_mark.x == 1.0) {
      m = max(m, 1.0 - smoothstep(half_band - aa, half_band + aa, abs(dz)));
    } else {
      float along = (fract(along_m / u_mark2.x) - 0.5) * u_mark2.x;
      m = max(m, 1.0 - smoothstep(half_band - aa, half_band + aa, length(vec2(along, dz))));
    }
  }
  return m * u_mark2.y;
}

void main() {
  vec3 n = normalize(v_n_W);
  vec3 V = normalize(u_eye_W - v_p_W);
  float ndv = dot(n, V);
  if (ndv < 0.0) { n = -n; ndv = -ndv; }
  bool pane = u_edge.w > 0.5;
  bool edge = pane && abs(dot(n, u_edge.xyz)) < 0.5;  // a face along the pane's thickness
  // surface coordinates (m): across and up a pane on both its faces, else the mesh's uv
  vec2 surface = pane ? (u_X_OW * vec4(v_p_W, 1.0)).yz : v_uv;

  // dust and streaks anywhere, fingerprints mostly at hand height
  float haze = 0.0;
  if (u_dirt_params.x > 0.0) {
    vec2 d = texture(u_dirt, surface * u_dirt_params.y).rg;
    float hand = smoothstep(0.6, 0.9, v_p_W.z) * (1.0 - smoothstep(1.5, 1.8, v_p_W.z));
    haze = clamp(d.r + d.g * (0.15 + 0.85 * hand), 0.0, 1.0);
  }

  // refraction: the image behind shifts with the normal's image-plane component; the ripple is
  // the waviness of real panes and moulded plastic, fixed to the surface
  vec2 n_C = (u_R_CW * n).xy;
  vec2 ripple = u_blend.y * vec2(sin(dot(v_p_W, vec3(9.0, 7.0, 11.0))),
                                 sin(dot(v_p_W, vec3(-7.0, 10.0, 8.0))));
  vec2 uv0 = gl_FragCoord.xy * u_inv_size;
  vec2 uv = uv0 + (n_C + ripple) * (u_glass.z * u_inv_size);
  float z_behind = texture(u_depth_opaque, uv).r;
  if (z_behind > 0.0 && z_behind < v_z) uv = uv0;  // never show what stands in front of the glass
  // a scattering surface (frost, dirt) spreads each ray over an angle: a point D behind it blurs
  // over D tan(angle), which the camera at distance v_z sees as fx tan(angle) D / (v_z + D) px
  float D = z_behind > 0.0 ? max(z_behind - v_z, 0.0) : 1e3;
  float spread = u_scatter.x + 0.03 * haze;
  float radius = u_glass.w + spread * u_scatter.y * D / (v_z + D);
  vec3 transmitted = Background(uv, radius) * u_tint;

  vec3 lit, specular, lamp_specular;
  Lights(v_p_W, n, V, u_highlight.y, lit, specular, lamp_specular);
  // a lamp's highlight is its mirror image where the surface mirrors the scene, else Blinn-Phong
  if (u_mirror.x == 0.0) specular += lamp_specular;
  specular *= u_highlight.x;
  float F1 = u_glass.y + (1.0 - u_glass.y) * pow(1.0 - ndv, 5.0);  // Schlick, one surface
  float F = pane ? 2.0 * F1 / (1.0 + F1) : F1;  // both faces of a thin slab, incoherently
  vec3 reflected = Reflected(reflect(-V, n), 0.002 * ripple);
  // light that arrives is reflected (F) or goes on (1 - F), of which the material's haze scatters
  // a share towards the camera (half of it absorbed, as tinted plastic does) and the dirt's dust
  // another (albedo 0.8) instead of passing straight: so what leaves never exceeds what arrives
  vec3 on = mix(transmitted, 0.5 * u_tint * lit, u_glass.x);
  on = mix(on, 0.8 * lit, 0.5 * haze);
  vec3 c = (1.0 - F) * on + F * reflected + specular;
  float alpha = clamp(u_blend.x + MaxOf(specular) + max(MaxOf(F * reflected) - 1.0, 0.0) +
                      0.5 * haze, 0.0, 1.0);
  // markings: frosted or coloured vinyl, a diffuse surface under the same Fresnel reflection
  float m = Marking(surface.x);
  c = mix(c, (1.0 - F) * u_mark_color * lit * 0.9 + F * reflected, m);
  alpha = max(alpha, m);
  if (edge) {
    // edge-on glass: light that travelled along the sheet, dark and strongly tinted
    vec3 deep = pow(u_tint, vec3(12.0));
    c = deep * (0.45 * Decoded(uv0) + 0.2 * lit) + F1 * reflected;
    alpha = 1.0;
  }
  o_color = vec4(sqrt(c), alpha);
  o_instance = u_instance;
  o_depth = v_z;
}
)glsl";
  return out.str();
}

std::string EmitterFragmentShader(bool linear) {
  std::ostringstream out;
  out << "#version 450 core\n"
         "in vec3 v_p_W;\nin vec3 v_n_W;\nin vec2 v_uv;\nin float v_z;\n"
         "layout(location = "
      << kLocInstance << ") uniform uint u_instance;\n"
      << "layout(location = " << kLocEye << ") uniform vec3 u_eye_W;\n"
      << "layout(location = " << kLocEmission << ") uniform vec3 u_emission;\n"
      << R"glsl(layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_instance;
layout(location = 2) out float o_depth;
void main() {
  // a frosted bulb: brightest at its centre, dimming to a third at the limb, so its images are
  // round glows rather than flat discs
  float facing = abs(dot(normalize(v_n_W), normalize(u_eye_W - v_p_W)));
  vec3 radiance = u_emission * (0.33 + 0.67 * facing * facing);
)glsl"
      // the mirror images hold at most 64 times white, so that a lamp imaged on one texel
      // does not saturate every pixel its bilinear footprint reaches
      << (linear ? "  o_color = vec4(min(radiance, vec3(64.0)), 1.0);\n"
                 : "  o_color = vec4(sqrt(min(radiance, vec3(1.0))), 1.0);\n")
      << R"glsl(  o_instance = u_instance;  // 0: lamps are background in the labels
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
