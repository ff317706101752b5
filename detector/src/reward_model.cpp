// Reward-model file: versioned JSON, loaded with a check of every key, size and range.
#include "glassbot/detector/reward_model.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "glassbot/enum_names.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::detector {

namespace {

constexpr const char* kFormat = "glassbot-reward-model";
constexpr int kMaxBins = 4096;

using Json = nlohmann::json;

// Reads typed values from one JSON object, naming file and key path in every error.
class Reader {
 public:
  Reader(const Json& json, std::string source, std::string path)
      : json_(json), source_(std::move(source)), path_(std::move(path)) {
    if (!json_.is_object()) Fail(path_.empty() ? "(top level)" : path_, "is not an object");
  }

  Reader Child(const std::string& key) const { return Reader(At(key), source_, Key(key)); }

  double Number(const std::string& key, double lo, double hi) const {
    const Json& value = At(key);
    if (!value.is_number()) Fail(Key(key), "value " + value.dump() + " is not a number");
    const double x = value.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      Fail(Key(key), "value " + value.dump() + " is outside [" + Format(lo) + ", " + Format(hi) + "]");
    }
    return x;
  }

  std::string String(const std::string& key) const {
    const Json& value = At(key);
    if (!value.is_string()) Fail(Key(key), "value " + value.dump() + " is not a string");
    return value.get<std::string>();
  }

  // The enumerator of `table` named by the string at `key`; `choices` says which names are.
  template <typename Enum, std::size_t N>
  Enum Enumerator(const std::string& key, const EnumNames<Enum, N>& table,
                  const std::string& choices) const {
    const std::string text = String(key);
    for (const auto& [e, name] : table)
      if (text == name) return e;
    Fail(Key(key), "value '" + text + "' is not " + choices);
  }

  std::vector<double> Numbers(const std::string& key, size_t min_size, size_t max_size, double lo,
                              double hi) const {
    const Json& value = Array(key, min_size, max_size);
    std::vector<double> numbers;
    for (size_t i = 0; i < value.size(); ++i) {
      const std::string name = Key(key) + "[" + std::to_string(i) + "]";
      if (!value[i].is_number()) Fail(name, "value " + value[i].dump() + " is not a number");
      const double x = value[i].get<double>();
      if (!std::isfinite(x) || x < lo || x > hi) {
        Fail(name, "value " + value[i].dump() + " is outside [" + Format(lo) + ", " + Format(hi) + "]");
      }
      numbers.push_back(x);
    }
    return numbers;
  }

  bool Has(const std::string& key) const { return json_.contains(key); }

  // The objects of the array at `key`, each a Reader named key[i].
  std::vector<Reader> Objects(const std::string& key, size_t min_size, size_t max_size) const {
    const Json& value = Array(key, min_size, max_size);
    std::vector<Reader> readers;
    for (size_t i = 0; i < value.size(); ++i)
      readers.emplace_back(value[i], source_, Key(key) + "[" + std::to_string(i) + "]");
    return readers;
  }

  // The array at `key`, with between min_size and max_size entries.
  const Json& Array(const std::string& key, size_t min_size, size_t max_size) const {
    const Json& value = At(key);
    if (!value.is_array()) Fail(Key(key), "is not an array");
    if (value.size() < min_size || value.size() > max_size) {
      Fail(Key(key), "has " + std::to_string(value.size()) + " entries, expected " +
                         (min_size == max_size ? std::to_string(min_size)
                                               : std::to_string(min_size) + " to " + std::to_string(max_size)));
    }
    return value;
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw Error(source_ + ": key '" + key + "' " + what);
  }
  std::string Key(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const Json& At(const std::string& key) const {
    if (!json_.contains(key)) Fail(Key(key), "is missing");
    return json_.at(key);
  }
  static std::string Format(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  }

  const Json& json_;
  std::string source_, path_;
};

RewardTable ReadTable(const Reader& parent, const std::string& key) {
  const Reader reader = parent.Child(key);
  RewardTable table;
  table.lo = reader.Number("lo", -1e6, 1e6);
  table.hi = reader.Number("hi", -1e6, 1e6);
  if (table.hi <= table.lo) reader.Fail(reader.Key("hi"), "must exceed lo");
  table.values = reader.Numbers("values", 1, kMaxBins, 0.0, 1.0);
  return table;
}

constexpr EnumNames<Feature, 6> kFeatureNames{{
    {Feature::kHighlight, "highlight"},
    {Feature::kCr, "cr"},
    {Feature::kCb, "cb"},
    {Feature::kSaturation, "saturation"},
    {Feature::kIntensity, "intensity"},
    {Feature::kCrossCorrelation, "ncc"},
}};

constexpr EnumNames<Ensemble::Kind, 2> kEnsembleKinds{{
    {Ensemble::Kind::kLogistic, "logistic"},
    {Ensemble::Kind::kBoosted, "boosted"},
}};

constexpr std::size_t kMaxStumps = 1000;

Json WriteTable(const RewardTable& table) {
  return Json{{"lo", table.lo}, {"hi", table.hi}, {"values", table.values}};
}

}  // namespace

std::string ToString(Feature feature) { return EnumName(kFeatureNames, feature); }
std::string ToString(Ensemble::Kind kind) { return EnumName(kEnsembleKinds, kind); }
Ensemble::Kind EnsembleKindFromString(const std::string& text) {
  return EnumFromName(kEnsembleKinds, text, "ensemble");
}
Feature FeatureFromString(const std::string& text) { return EnumFromName(kFeatureNames, text, "cue"); }

void RewardTable::ThrowEmpty() { throw Error("reward table: no bins"); }

RewardModel::RewardModel() {
  cr = RewardTable{0.0, 64.0, std::vector<double>(32, 0.5)};
  cb = RewardTable{0.0, 64.0, std::vector<double>(32, 0.5)};
  saturation = RewardTable{-1.5, 1.5, std::vector<double>(32, 0.5)};
}

RewardModel RewardModel::Load(const std::string& path) { return Parse(ReadFile(path), path); }

RewardModel RewardModel::Parse(const std::string& json_text, const std::string& source_name) {
  Json json;
  try {
    json = Json::parse(json_text);
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (1e999; found by fuzzing)
    throw Error(source_name + ": not valid JSON (" + e.what() + ")");
  }
  const Reader root(json, source_name, "");
  if (root.String("format") != kFormat) {
    root.Fail("format", "value '" + root.String("format") + "' is not '" + kFormat + "'");
  }
  const double version = root.Number("version", 0, 1e9);
  if (version != kVersion) {
    root.Fail("version", "value " + std::to_string(static_cast<long>(version)) +
                             " is not the supported version " + std::to_string(kVersion));
  }
  RewardModel model;
  const Reader tables = root.Child("tables");
  model.cr = ReadTable(tables, "cr");
  model.cb = ReadTable(tables, "cb");
  model.saturation = ReadTable(tables, "saturation");

  const Reader hand = root.Child("hand_set");
  model.hand_set.highlight_sigma_px = hand.Number("highlight_sigma_px", 1e-3, 1e4);
  model.hand_set.michelson_lowering = hand.Number("michelson_lowering", 0.0, 1.0);
  model.hand_set.michelson_min_exterior = hand.Number("michelson_min_exterior", 0.0, 1.0);
  model.hand_set.ncc_low = hand.Number("ncc_low", -1.0, 1.0);
  model.hand_set.ncc_high = hand.Number("ncc_high", -1.0, 1.0);
  if (model.hand_set.ncc_high < model.hand_set.ncc_low) {
    hand.Fail(hand.Key("ncc_high"), "must be at least ncc_low");
  }

  const Reader ensemble = root.Child("ensemble");
  // a model without "kind" is logistic (the files written before boosting existed)
  if (ensemble.Has("kind"))
    model.ensemble.kind = ensemble.Enumerator("kind", kEnsembleKinds, "'logistic' or 'boosted'");
  if (model.ensemble.kind == Ensemble::Kind::kBoosted) {
    for (const Reader& stump : ensemble.Objects("stumps", 1, kMaxStumps)) {
      Stump s;
      s.cue = stump.Enumerator("cue", kFeatureNames, "a cue");
      s.threshold = stump.Number("threshold", -1e4, 1e4);
      s.below = stump.Number("below", -1e3, 1e3);
      s.above = stump.Number("above", -1e3, 1e3);
      model.ensemble.stumps.push_back(s);
    }
  } else {
    const Reader weights = ensemble.Child("weights");
    for (int f = 0; f < kFeatureCount; ++f) {
      model.ensemble.weights[f] = weights.Number(ToString(static_cast<Feature>(f)), -1e4, 1e4);
    }
    model.ensemble.bias = ensemble.Number("bias", -1e4, 1e4);
  }
  model.ensemble.threshold = ensemble.Number("threshold", 0.0, 1.0);

  const Reader provenance = root.Child("provenance");
  model.provenance.dataset = provenance.String("dataset");
  model.provenance.seed = provenance.String("seed");
  model.provenance.command = provenance.String("command");
  return model;
}

std::string RewardModel::ToJson() const {
  Json ensemble_json = {{"kind", ToString(ensemble.kind)}, {"threshold", ensemble.threshold}};
  if (ensemble.kind == Ensemble::Kind::kBoosted) {
    Json stumps = Json::array();
    for (const Stump& s : ensemble.stumps)
      stumps.push_back({{"cue", ToString(s.cue)}, {"threshold", s.threshold}, {"below", s.below}, {"above", s.above}});
    ensemble_json["stumps"] = stumps;
  } else {
    Json weights = Json::object();
    for (int f = 0; f < kFeatureCount; ++f) weights[ToString(static_cast<Feature>(f))] = ensemble.weights[f];
    ensemble_json["weights"] = weights;
    ensemble_json["bias"] = ensemble.bias;
  }
  const Json json = {
      {"format", kFormat},
      {"version", kVersion},
      {"provenance",
       {{"dataset", provenance.dataset}, {"seed", provenance.seed}, {"command", provenance.command}}},
      {"tables", {{"cr", WriteTable(cr)}, {"cb", WriteTable(cb)}, {"saturation", WriteTable(saturation)}}},
      {"hand_set",
       {{"highlight_sigma_px", hand_set.highlight_sigma_px},
        {"michelson_lowering", hand_set.michelson_lowering},
        {"michelson_min_exterior", hand_set.michelson_min_exterior},
        {"ncc_low", hand_set.ncc_low},
        {"ncc_high", hand_set.ncc_high}}},
      {"ensemble", ensemble_json},
  };
  return json.dump(2) + "\n";
}

void RewardModel::Save(const std::string& path) const { WriteFileAtomically(path, ToJson()); }

std::string DefaultModelPath() { return std::string(GLASSBOT_DETECTOR_MODEL_DIR) + "/default.json"; }

}  // namespace glassbot::detector
