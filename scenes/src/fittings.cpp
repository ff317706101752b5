// Fittings: the checks that a pane can carry what its file gives it, and the parts (boxes,
// cylinders, spheres in the pane's frame) they are made of.
#include "glassbot/scenes/fittings.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "glassbot/error.hpp"
#include "glassbot/scenes/primitives.hpp"

namespace glassbot::scenes {
namespace internal {
namespace {

constexpr double kTolerance = 1e-9;      // m or rad: below this, lengths and angles are equal
constexpr int kGripSegments = 16;        // a handle's grip
constexpr int kKnobSegments = 16;        // a knob
constexpr double kPostShare = 0.6;       // a pull bar's square posts: share of its diameter
constexpr double kSpindleShare = 0.4;    // a knob's square neck: share of its diameter
constexpr double kPlateTape_m = 0.001;   // a push plate sits on tape, not in the glass's plane

// One part in the pane's frame G: a box centred at p_G, a vertical cylinder with its base
// centre at p_G, or a sphere centred at p_G.
struct Part {
  std::string name;
  Fitting kind = Fitting::kNone;
  Shape shape = Shape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // box extents; (r, r, h); (r, r, r)
  Eigen::Vector3d p_G = Eigen::Vector3d::Zero();
  int material = 0;
};

std::string Num(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

bool Upright(const Object& pane) {
  return std::abs(pane.pose.roll) < kTolerance && std::abs(pane.pose.pitch) < kTolerance;
}

// the pane's half extents and the floor (z = 0) in its frame, for an upright pane
struct PaneFrame {
  double t, w, h, W, H, floor_z;
  explicit PaneFrame(const Object& pane)
      : t(pane.size.x()),
        w(pane.size.y()),
        h(pane.size.z()),
        W(w / 2),
        H(h / 2),
        floor_z(-pane.pose.xyz.z()) {}
};

// the centres of `count` blocks of `length` along an edge of `edge_length`, the outer ones
// `inset` from the corners (one block sits in the middle)
std::vector<double> AlongEdge(int count, double edge_length, double inset) {
  if (count == 1) return {0.0};
  std::vector<double> u;
  const double span = edge_length - 2 * inset;
  for (int k = 0; k < count; ++k) u.push_back(-edge_length / 2 + inset + span * k / (count - 1));
  return u;
}

const char* FirstKey(const Fittings& f) {
  if (f.frame) return "frame";
  if (f.mullions) return "mullions";
  if (f.transoms) return "transoms";
  if (f.floor_channel) return "floor_channel";
  if (f.clamps) return "clamps";
  return "handle";
}

std::optional<FittingProblem> Problem(std::string key, std::string what) {
  return FittingProblem{std::move(key), std::move(what)};
}

std::optional<FittingProblem> CheckDepth(const char* key, double depth, double thickness) {
  if (depth > thickness + kTolerance) return std::nullopt;
  return Problem(std::string(key) + ".depth",
                 "must be more than the pane's thickness (" + Num(thickness) +
                     " m), so the glass ends inside it");
}

std::optional<FittingProblem> CheckBars(const char* key, const BarSpec& bars, double across,
                                        const char* across_name) {
  if (across / (bars.count + 1) > bars.face_width + kTolerance) return std::nullopt;
  return Problem(std::string(key) + ".face_width",
                 std::to_string(bars.count) + " " + key + " " + Num(bars.face_width) +
                     " m wide leave no glass between them across the pane's " + Num(across) +
                     " m " + across_name);
}

std::optional<FittingProblem> CheckClamps(const ClampSpec& c, const Fittings& f,
                                          const PaneFrame& g) {
  for (const Edge edge : c.edges) {
    const bool framed = f.frame && ((edge == Edge::kBottom && f.frame->sill) ||
                                    (edge == Edge::kTop && f.frame->head) ||
                                    (edge == Edge::kLeft && f.frame->jamb_left) ||
                                    (edge == Edge::kRight && f.frame->jamb_right));
    if (framed)
      return Problem("clamps.edges", "the " + ToString(edge) + " edge is in the frame: it needs no clamps");
    if (edge == Edge::kBottom && f.floor_channel)
      return Problem("clamps.edges", "the bottom edge stands in the floor channel");
    const bool horizontal = edge == Edge::kBottom || edge == Edge::kTop;
    const double along = horizontal ? g.w : g.h, across = horizontal ? g.h : g.w;
    if (c.height >= across - kTolerance)
      return Problem("clamps.height", "covers the whole pane (" + Num(across) + " m) from the " +
                                          ToString(edge) + " edge");
    if (c.count == 1) {
      if (c.length > along + kTolerance)
        return Problem("clamps.length", "is longer than the " + ToString(edge) + " edge (" +
                                            Num(along) + " m)");
      continue;
    }
    if (c.inset < c.length / 2 - kTolerance)
      return Problem("clamps.inset", "must be at least half the clamp length (" +
                                         Num(c.length / 2) + " m): the clamps would overhang");
    const double spacing = (along - 2 * c.inset) / (c.count - 1);
    if (spacing < c.length - kTolerance)
      return Problem("clamps.inset",
                     std::to_string(c.count) + " clamps " + Num(c.length) + " m long do not fit " +
                         "along the " + Num(along) + " m " + ToString(edge) +
                         " edge between insets of " + Num(c.inset) + " m");
  }
  return CheckDepth("clamps", c.depth, g.t);
}

std::optional<FittingProblem> CheckHandle(const HandleSpec& hs, const Object& pane,
                                          const PaneFrame& g) {
  if (!Upright(pane))
    return Problem("handle.height", "is a height above the floor: the pane must stand upright "
                                    "(roll and pitch 0)");
  const double half_z = hs.type == HandleType::kKnob ? hs.width / 2 : hs.length / 2;
  const double z = hs.height + g.floor_z;
  const double bottom = pane.pose.xyz.z() - g.H, top = pane.pose.xyz.z() + g.H;
  if (z - half_z < -g.H - kTolerance || z + half_z > g.H + kTolerance)
    return Problem("handle.height", "puts the handle (" + Num(hs.height - half_z) + " to " +
                                        Num(hs.height + half_z) +
                                        " m above the floor) beyond the glass (" + Num(bottom) +
                                        " to " + Num(top) + " m)");
  if (std::abs(hs.offset) + hs.width / 2 > g.W + kTolerance)
    return Problem("handle.offset", "puts the handle beyond the pane's edge (" + Num(g.W) +
                                        " m from its middle)");
  if (hs.type == HandleType::kPushPlate) return std::nullopt;
  if (hs.projection <= hs.width + kTolerance)
    return Problem("handle.projection", "must exceed the handle's width (" + Num(hs.width) +
                                            " m), so that it stands clear of the glass");
  if (hs.type == HandleType::kPullBar && hs.length < 3 * hs.width - kTolerance)
    return Problem("handle.length", "must be at least 3 times the bar's width (" +
                                        Num(3 * hs.width) + " m) to carry its two posts");
  return std::nullopt;
}

void AddBox(std::vector<Part>& parts, std::string name, Fitting kind,
            const Eigen::Vector3d& size, const Eigen::Vector3d& centre, int material) {
  parts.push_back({std::move(name), kind, Shape::kBox, size, centre, material});
}

void FrameParts(const FrameSpec& f, const PaneFrame& g, std::vector<Part>& parts) {
  const double fw = f.face_width, d = f.depth;
  const double bottom = f.to_floor ? g.floor_z : -g.H;
  const int left = f.jamb_left, right = f.jamb_right;
  // head and sill span the jambs too, the jambs only the height between them: no overlap
  const Eigen::Vector3d rail(d, g.w + fw * (left + right), fw);
  const double rail_y = (left - right) * fw / 2;
  if (f.head) AddBox(parts, "frame_head", Fitting::kFrame, rail, {0, rail_y, g.H + fw / 2}, f.material);
  for (const int side : {1, -1}) {
    if (!(side > 0 ? f.jamb_left : f.jamb_right)) continue;
    AddBox(parts, side > 0 ? "frame_jamb_left" : "frame_jamb_right", Fitting::kFrame,
           {d, fw, g.H - bottom}, {0, side * (g.W + fw / 2), (bottom + g.H) / 2}, f.material);
  }
  if (f.sill) AddBox(parts, "frame_sill", Fitting::kFrame, rail, {0, rail_y, -g.H - fw / 2}, f.material);
}

// mullions run the glass's full height; transoms are cut between them
void BarParts(const Fittings& f, const PaneFrame& g, std::vector<Part>& parts) {
  std::vector<double> cuts = {-g.W};
  if (const auto& m = f.mullions) {
    for (int i = 0; i < m->count; ++i) {
      const double y = -g.W + g.w * (i + 1) / (m->count + 1);
      AddBox(parts, "mullion_" + std::to_string(i), Fitting::kMullion,
             {m->depth, m->face_width, g.h}, {0, y, 0}, m->material);
      cuts.push_back(y - m->face_width / 2);
      cuts.push_back(y + m->face_width / 2);
    }
  }
  cuts.push_back(g.W);
  const auto& t = f.transoms;
  if (!t) return;
  for (int j = 0; j < t->count; ++j) {
    const double z = -g.H + g.h * (j + 1) / (t->count + 1);
    for (std::size_t k = 0; k + 1 < cuts.size(); k += 2) {
      std::string name = "transom_" + std::to_string(j);
      if (cuts.size() > 2) name.append("_").append(std::to_string(k / 2));
      AddBox(parts, name, Fitting::kTransom, {t->depth, cuts[k + 1] - cuts[k], t->face_width},
             {0, (cuts[k] + cuts[k + 1]) / 2, z}, t->material);
    }
  }
}

void ClampParts(const ClampSpec& c, const PaneFrame& g, std::vector<Part>& parts) {
  for (const Edge edge : c.edges) {
    const bool horizontal = edge == Edge::kBottom || edge == Edge::kTop;
    const std::vector<double> u = AlongEdge(c.count, horizontal ? g.w : g.h, c.inset);
    for (std::size_t k = 0; k < u.size(); ++k) {
      const std::string name = "clamp_" + ToString(edge) + "_" + std::to_string(k);
      if (horizontal) {
        const double z = edge == Edge::kBottom ? -g.H + c.height / 2 : g.H - c.height / 2;
        AddBox(parts, name, Fitting::kClamp, {c.depth, c.length, c.height}, {0, u[k], z},
               c.material);
      } else {
        const double y = edge == Edge::kLeft ? g.W - c.height / 2 : -g.W + c.height / 2;
        AddBox(parts, name, Fitting::kClamp, {c.depth, c.height, c.length}, {0, y, u[k]},
               c.material);
      }
    }
  }
}

// posts (a bar) or a spindle (a knob) join the faces' handles through the glass; with one face
// they end in the middle of the glass
void JoinToGlass(const HandleSpec& hs, double reach, double side,
                 const std::string& name, double z, std::vector<Part>& parts) {
  const bool both = hs.front && hs.back;
  const double share = hs.type == HandleType::kKnob ? kSpindleShare : kPostShare;
  const double a = share * hs.width;
  const double length = both ? 2 * reach : reach;
  const double x = both ? 0.0 : side * reach / 2;
  AddBox(parts, name, Fitting::kHandle, {length, a, a}, {x, hs.offset, z}, hs.material);
}

void HandleParts(const HandleSpec& hs, const PaneFrame& g, std::vector<Part>& parts) {
  const double z = hs.height + g.floor_z;
  const double r = hs.width / 2;
  // the axis of a grip or the centre of a knob, from the glass's middle plane
  const double reach = g.t / 2 + hs.projection - r;
  double side_of_post = -1.0;
  for (const double side : {-1.0, 1.0}) {
    if (!(side < 0 ? hs.front : hs.back)) continue;
    side_of_post = side;
    const std::string name = side < 0 ? "handle_front" : "handle_back";
    switch (hs.type) {
      case HandleType::kPullBar:
        parts.push_back({name, Fitting::kHandle, Shape::kCylinder, {r, r, hs.length},
                         {side * reach, hs.offset, z - hs.length / 2}, hs.material});
        break;
      case HandleType::kKnob:
        parts.push_back({name, Fitting::kHandle, Shape::kSphere, {r, r, r},
                         {side * reach, hs.offset, z}, hs.material});
        break;
      case HandleType::kPushPlate:
        AddBox(parts, name, Fitting::kHandle, {hs.projection, hs.width, hs.length},
               {side * (g.t / 2 + kPlateTape_m + hs.projection / 2), hs.offset, z}, hs.material);
        break;
    }
  }
  if (hs.type == HandleType::kPullBar) {
    const double post_z = hs.length / 2 - hs.width;
    JoinToGlass(hs, reach, side_of_post, "handle_post_top", z + post_z, parts);
    JoinToGlass(hs, reach, side_of_post, "handle_post_bottom", z - post_z, parts);
  } else if (hs.type == HandleType::kKnob) {
    JoinToGlass(hs, reach, side_of_post, "handle_spindle", z, parts);
  }
}

std::vector<Part> Parts(const Object& pane) {
  const Fittings& f = pane.fittings;
  const PaneFrame g(pane);
  std::vector<Part> parts;
  if (f.frame) FrameParts(*f.frame, g, parts);
  BarParts(f, g, parts);
  if (const auto& c = f.floor_channel) {
    // it stands on the floor: under a lifted pane it is a kerb as tall as the lift
    const double bottom = std::min(g.floor_z, -g.H), top = -g.H + c->height;
    AddBox(parts, "floor_channel", Fitting::kFloorChannel, {c->depth, g.w, top - bottom},
           {0, 0, (bottom + top) / 2}, c->material);
  }
  if (f.clamps) ClampParts(*f.clamps, g, parts);
  if (f.handle) HandleParts(*f.handle, g, parts);
  return parts;
}

Mesh MeshOf(const Part& part) {
  switch (part.shape) {
    case Shape::kCylinder:
      return MakeCylinder(part.size.x(), part.size.z(), kGripSegments);
    case Shape::kSphere:
      return MakeSphere(part.size.x(), kKnobSegments);
    default:
      return MakeBox(part.size);
  }
}

}  // namespace
}  // namespace internal

HandleSpec HandleDefaults(HandleType type) {
  HandleSpec handle;
  handle.type = type;
  switch (type) {
    case HandleType::kPullBar:
      break;  // HandleSpec's own defaults
    case HandleType::kKnob:
      handle.length = 0.0;
      handle.width = 0.06;
      handle.projection = 0.07;
      break;
    case HandleType::kPushPlate:
      handle.width = 0.1;
      handle.projection = 0.003;
      break;
  }
  return handle;
}

std::optional<FittingProblem> CheckFittings(const Object& pane) {
  using internal::Num;
  using internal::Problem;
  const Fittings& f = pane.fittings;
  if (!f.Any()) return std::nullopt;
  const std::string first = internal::FirstKey(f);
  if (pane.shape != Shape::kPane)
    return Problem(first, "fittings hold panes (shape: pane), not a " + ToString(pane.shape));
  if (pane.physics == Physics::kDynamic)
    return Problem(first, "fittings hold static glass: a dynamic pane would leave them behind "
                          "when it moves");
  const internal::PaneFrame g(pane);
  const bool upright = internal::Upright(pane);
  if (const auto& fr = f.frame) {
    if (auto p = internal::CheckDepth("frame", fr->depth, g.t)) return p;
    if (fr->to_floor) {
      if (fr->sill) return Problem("frame.to_floor", "the jambs cannot run to the floor past a sill");
      if (!fr->jamb_left && !fr->jamb_right)
        return Problem("frame.to_floor", "the frame has no jambs to run to the floor");
      if (!upright)
        return Problem("frame.to_floor", "needs an upright pane (roll and pitch 0)");
      if (g.floor_z > -g.H + internal::kTolerance)
        return Problem("frame.to_floor", "the pane's foot is below the floor");
    }
    if (fr->sill && upright && pane.pose.xyz.z() - g.H - fr->face_width < -internal::kTolerance)
      return Problem("frame.sides", "the sill would reach " +
                                        Num(fr->face_width - (pane.pose.xyz.z() - g.H)) +
                                        " m below the floor: lift the pane by the frame's "
                                        "face_width or leave the sill out");
  }
  if (const auto& m = f.mullions) {
    if (auto p = internal::CheckDepth("mullions", m->depth, g.t)) return p;
    if (auto p = internal::CheckBars("mullions", *m, g.w, "width")) return p;
  }
  if (const auto& t = f.transoms) {
    if (auto p = internal::CheckDepth("transoms", t->depth, g.t)) return p;
    if (auto p = internal::CheckBars("transoms", *t, g.h, "height")) return p;
  }
  if (const auto& c = f.floor_channel) {
    if (f.frame && f.frame->sill)
      return Problem("floor_channel", "a pane in a frame with a sill stands on its sill");
    if (!upright)
      return Problem("floor_channel", "stands on the floor: the pane must stand upright (roll "
                                      "and pitch 0)");
    if (auto p = internal::CheckDepth("floor_channel", c->depth, g.t)) return p;
    if (c->height >= g.h - internal::kTolerance)
      return Problem("floor_channel.height", "covers the whole pane (" + Num(g.h) + " m)");
  }
  if (f.clamps)
    if (auto p = internal::CheckClamps(*f.clamps, f, g)) return p;
  if (f.handle)
    if (auto p = internal::CheckHandle(*f.handle, pane, g)) return p;
  return std::nullopt;
}

std::vector<Object> MakeFittings(const Object& pane) {
  if (const auto problem = CheckFittings(pane))
    throw Error(pane.name + ": " + (problem->key.empty() ? "" : problem->key + ": ") +
                problem->what);
  const Eigen::Isometry3d X_WG = pane.pose.ToIsometry();
  std::vector<Object> objects;
  for (const internal::Part& part : internal::Parts(pane)) {
    Object o;
    o.name = pane.name + "/" + part.name;
    o.shape = part.shape;
    o.role = Role::kStructure;
    o.size = part.size;
    o.pose = pane.pose;
    o.pose.xyz = X_WG * part.p_G;
    o.material = part.material;
    o.physics = Physics::kStatic;
    o.mesh = std::make_shared<const Mesh>(internal::MeshOf(part));
    o.fitting = part.kind;
    o.fitted_to = pane.name;
    objects.push_back(std::move(o));
  }
  return objects;
}

void RefitFittings(Scene& scene) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].fittings.Any()) continue;
    for (Object& part : MakeFittings(scene.objects[i])) {
      const auto it = std::find_if(scene.objects.begin(), scene.objects.end(), [&](const Object& o) {
        return o.name == part.name && o.fitted_to == part.fitted_to;
      });
      GLASSBOT_CHECK_MSG(it != scene.objects.end(), "fitting " << part.name << " is not in the scene");
      *it = std::move(part);
    }
  }
}

}  // namespace glassbot::scenes
