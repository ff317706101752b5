// Data generation: drawing a pane's or a door's fittings (frame, bars, floor channel, clamps,
// handle) within the spec's probabilities and ranges, keeping only what the pane can carry.
#include "datagen_fittings.hpp"

#include <algorithm>

#include "glassbot/scenes/fittings.hpp"
#include "random_draws.hpp"

namespace glassbot::scenes::internal {
namespace {

// a handle may take at most this share of the pane's height or width
constexpr double kHandleShare = 0.8;

BarSpec SampleBars(const BarSample& s, double across, const Fittings& f,
                   const FittingsSample& spec, int material, std::mt19937_64& engine) {
  BarSpec bars;
  bars.count = s.count.Sample(engine);
  bars.face_width = s.face_width.Sample(engine);
  // in a frame the bars are the frame's profile, else their own
  bars.depth = f.frame ? f.frame->depth : spec.frame.depth.Sample(engine);
  bars.material = material;
  // fewer bars on a small pane, so glass stays between them
  while (bars.count > 1 && across / (bars.count + 1) <= bars.face_width) --bars.count;
  return bars;
}

ClampSpec SampleClamps(const ClampSample& s, const Fittings& f, double w, double h, int material,
                       std::mt19937_64& engine) {
  ClampSpec c;
  c.edges.clear();
  if (!f.floor_channel) c.edges.push_back(Edge::kBottom);
  if (Chance(s.p_top, engine)) c.edges.push_back(Edge::kTop);
  c.count = s.count.Sample(engine);
  c.length = s.length.Sample(engine);
  c.depth = s.depth.Sample(engine);
  c.height = std::min(s.height.Sample(engine), h / 3);
  const double inset = s.inset.Sample(engine);
  c.material = material;
  // as many as fit along the edge, the outer ones no nearer the corners than half their length
  while (c.count > 1 && c.count * c.length > w) --c.count;
  if (c.count > 1)
    c.inset = std::clamp(inset, c.length / 2, (w - (c.count - 1) * c.length) / 2);
  return c;
}

HandleSpec SampleHandle(const HandleSample& s, const Object& pane, int material,
                        std::mt19937_64& engine) {
  HandleSpec hs =
      HandleDefaults(s.types[std::uniform_int_distribution<std::size_t>(0, s.types.size() - 1)(
          engine)]);
  const double length = s.length.Sample(engine);
  const double height = s.height.Sample(engine);
  const double offset = s.offset.Sample(engine);
  const double w = pane.size.y(), h = pane.size.z();
  const double foot = pane.pose.xyz.z() - h / 2;
  if (hs.type != HandleType::kKnob) hs.length = std::min(length, kHandleShare * h);
  hs.width = std::min(hs.width, kHandleShare * w);
  const double half = hs.type == HandleType::kKnob ? hs.width / 2 : hs.length / 2;
  // at the drawn height where the glass reaches it, else as near as the glass allows
  hs.height = std::clamp(height, foot + half, foot + h - half);
  hs.offset = offset * std::max(0.0, w / 2 - hs.width / 2);
  hs.material = material;
  return hs;
}

// drops the fitting a problem names ("clamps.inset" drops the clamps), or all of them when it
// names none (the pane cannot carry any)
void Drop(const std::string& key, Fittings& f) {
  const std::string section = key.substr(0, key.find('.'));
  if (section == "frame") return f.frame.reset();
  if (section == "mullions") return f.mullions.reset();
  if (section == "transoms") return f.transoms.reset();
  if (section == "floor_channel") return f.floor_channel.reset();
  if (section == "clamps") return f.clamps.reset();
  if (section == "handle") return f.handle.reset();
  f = Fittings{};
}

}  // namespace

nlohmann::json SampleFittings(const FittingsSample& spec, bool door, int material,
                              std::mt19937_64& engine, Object& pane) {
  Fittings& f = pane.fittings;
  const double w = pane.size.y(), h = pane.size.z();
  const double lift = pane.pose.xyz.z() - h / 2;
  if (!door && Chance(spec.frame.p, engine))
    f.frame = SampleFrame(spec, lift, material, engine);
  if (Chance(spec.mullions.p, engine))
    f.mullions = SampleBars(spec.mullions, w, f, spec, material, engine);
  if (Chance(spec.transoms.p, engine))
    f.transoms = SampleBars(spec.transoms, h, f, spec, material, engine);
  const bool sill = f.frame && f.frame->sill;
  if (!door && !sill && Chance(spec.floor_channel.p, engine)) {
    FloorChannelSpec& c = f.floor_channel.emplace();
    c.height = std::min(spec.floor_channel.height.Sample(engine), h / 3);
    c.depth = spec.floor_channel.depth.Sample(engine);
    c.material = material;
  }
  // a frame holds the glass by itself; clamps hold a frameless one at its foot (and top)
  if (!door && !f.frame && Chance(spec.clamps.p, engine)) {
    ClampSpec c = SampleClamps(spec.clamps, f, w, h, material, engine);
    if (!c.edges.empty()) f.clamps = c;
  }
  if (Chance(spec.handle.p, engine)) f.handle = SampleHandle(spec.handle, pane, material, engine);
  while (const auto problem = CheckFittings(pane)) Drop(problem->key, f);
  return FittingsJson(f);
}

FrameSpec SampleFrame(const FittingsSample& spec, double lift, int material,
                           std::mt19937_64& engine) {
  FrameSpec frame;
  frame.face_width = spec.frame.face_width.Sample(engine);
  frame.depth = spec.frame.depth.Sample(engine);
  // a sill needs room under the glass; without one the jambs stand on the floor
  frame.sill = Chance(spec.frame.p_sill, engine) && lift >= frame.face_width;
  frame.to_floor = !frame.sill;
  frame.material = material;
  return frame;
}

nlohmann::json FittingsJson(const Fittings& f) {
  nlohmann::json j = nlohmann::json::object();
  if (const auto& fr = f.frame)
    j["frame"] = {{"face_width", fr->face_width},
                  {"depth", fr->depth},
                  {"sill", fr->sill},
                  {"head", fr->head},
                  {"to_floor", fr->to_floor}};
  for (const auto& [key, bars] : {std::pair{"mullions", &f.mullions}, {"transoms", &f.transoms}})
    if (*bars)
      j[key] = {{"count", (*bars)->count},
                {"face_width", (*bars)->face_width},
                {"depth", (*bars)->depth}};
  if (const auto& c = f.floor_channel) j["floor_channel"] = {{"height", c->height}, {"depth", c->depth}};
  if (const auto& c = f.clamps) {
    nlohmann::json edges = nlohmann::json::array();
    for (Edge e : c->edges) edges.push_back(ToString(e));
    j["clamps"] = {{"count", c->count},   {"edges", edges},         {"length", c->length},
                   {"depth", c->depth},   {"height", c->height},    {"inset", c->inset}};
  }
  if (const auto& hs = f.handle)
    j["handle"] = {{"type", ToString(hs->type)}, {"height", hs->height}, {"offset", hs->offset},
                   {"length", hs->length},       {"width", hs->width}};
  return j;
}

}  // namespace glassbot::scenes::internal
