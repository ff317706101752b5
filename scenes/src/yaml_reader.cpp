// Validating access to yaml-cpp nodes, with messages a user can act on.
#include "glassbot/scenes/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "glassbot/error.hpp"

namespace glassbot::scenes::yaml {
namespace {

// YAML 1.2 spellings of infinity and not-a-number, which strtod does not know
bool IsYamlNonFinite(const std::string& text) {
  static const std::set<std::string> kForms = {".nan",  ".NaN",  ".NAN",  ".inf",
                                               ".Inf",  ".INF",  "+.inf", "+.Inf",
                                               "+.INF", "-.inf", "-.Inf", "-.INF"};
  return kForms.count(text) != 0;
}

std::string Join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 1 << 30;
  for (const auto& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  // a typo changes a few letters; beyond that the suggestion would only confuse
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  return best_distance <= limit ? best : "";
}

Value ParseYaml(const std::string& text, const std::string* source) {
  try {
    return Value(source, YAML::Load(text), "", YAML::Mark());
  } catch (const YAML::Exception& e) {
    std::string message = *source;
    if (!e.mark.is_null())
      message += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw Error(message + ": malformed YAML: " + e.msg);
  }
}

Eigen::VectorXd PositiveNumbers(const Value& v, int count) {
  const Eigen::VectorXd numbers = v.Numbers(count);
  const std::vector<Value> items = v.Items();
  for (int i = 0; i < count; ++i)
    if (numbers[i] <= 0.0) items[i].Fail("must be > 0");
  return numbers;
}

std::string ResolvePath(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

Value::Value(const std::string* source, YAML::Node node, std::string path, YAML::Mark fallback)
    : source_(source), node_(std::move(node)), path_(std::move(path)), fallback_(fallback) {}

YAML::Mark Value::mark() const {
  if (node_.IsDefined()) {
    const YAML::Mark m = node_.Mark();
    if (!m.is_null()) return m;
  }
  return fallback_;
}

void Value::FailWithoutValue(const std::string& what) const {
  const YAML::Mark m = mark();
  std::ostringstream out;
  out << *source_;
  if (!m.is_null()) out << ":" << m.line + 1 << ":" << m.column + 1;
  out << ": ";
  if (!path_.empty()) out << path_ << ": ";
  out << what;
  throw Error(out.str());
}

void Value::Fail(const std::string& what) const { FailWithoutValue(what + ", got " + Describe()); }

std::string Value::Describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  YAML::Emitter emitter;
  emitter << YAML::Flow << node_;
  std::string text = emitter.c_str();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return (node_.IsMap() ? "the mapping " : "the list ") + text;
}

std::string Value::String() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) Fail("expected a text value");
  return node_.Scalar();
}

double Value::Number() const {
  if (!node_.IsScalar()) Fail("expected a number");
  const std::string& text = node_.Scalar();
  if (IsYamlNonFinite(text)) Fail("must be a finite number");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) Fail("expected a number");
  if (!std::isfinite(v)) Fail("must be a finite number");
  return v;
}

double Value::Positive() const {
  const double v = Number();
  if (v <= 0.0) Fail("must be > 0");
  return v;
}

double Value::NonNegative() const {
  const double v = Number();
  if (v < 0.0) Fail("must be >= 0");
  return v;
}

double Value::InRange(double lo, double hi) const {
  const double v = Number();
  if (v < lo || v > hi) {
    std::ostringstream out;
    out << "must be in [" << lo << ", " << hi << "]";
    Fail(out.str());
  }
  return v;
}

double Value::OpenRange(double lo, double hi) const {
  const double v = Number();
  if (v <= lo || v >= hi) {
    std::ostringstream out;
    out << "must be in (" << lo << ", " << hi << ")";
    Fail(out.str());
  }
  return v;
}

int Value::PositiveInt() const {
  if (!node_.IsScalar()) Fail("expected a whole number");
  const std::string& text = node_.Scalar();
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) Fail("expected a whole number");
  if (v < 1) Fail("must be >= 1");
  return v;
}

std::uint64_t Value::Uint64() const {
  if (!node_.IsScalar()) Fail("expected a whole number >= 0");
  const std::string& text = node_.Scalar();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) Fail("expected a whole number >= 0");
  return v;
}

std::vector<Value> Value::Items() const {
  if (!node_.IsSequence()) Fail("expected a list");
  std::vector<Value> items;
  for (std::size_t i = 0; i < node_.size(); ++i)
    items.emplace_back(source_, node_[i], path_ + "[" + std::to_string(i) + "]", mark());
  return items;
}

Eigen::VectorXd Value::Numbers(int count) const {
  if (!node_.IsSequence() || static_cast<int>(node_.size()) != count)
    Fail("expected a list of " + std::to_string(count) + " numbers");
  Eigen::VectorXd v(count);
  const std::vector<Value> items = Items();
  for (int i = 0; i < count; ++i) v[i] = items[i].Number();
  return v;
}

Eigen::Vector3f Value::Color() const {
  if (!node_.IsSequence() || node_.size() != 3) Fail("expected a colour [r, g, b] in [0, 1]");
  Eigen::Vector3f c;
  const std::vector<Value> items = Items();
  for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(items[i].InRange(0.0, 1.0));
  return c;
}

int Value::Choice(const std::vector<std::string>& choices) const {
  const std::string text = String();
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (text == choices[i]) return static_cast<int>(i);
  const std::string guess = ClosestMatch(text, choices);
  Fail("expected one of " + Join(choices) +
       (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
}

Map::Map(const Value& value, std::initializer_list<const char*> allowed)
    : Map(value, std::vector<std::string>(allowed.begin(), allowed.end())) {}

Map::Map(const Value& value, const std::vector<std::string>& keys) : value_(value) {
  if (!value.IsMap()) value.Fail("expected a mapping (key: value)");
  std::set<std::string> seen;
  for (const auto& entry : value.node()) {
    const Value key(&value.source(), entry.first, value.path(), value.mark());
    if (!entry.first.IsScalar()) key.Fail("expected a key");
    const std::string name = entry.first.Scalar();
    const std::string where = value.path().empty() ? name : value.path() + "." + name;
    const Value at(&value.source(), entry.first, where, value.mark());
    if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
      const std::string guess = ClosestMatch(name, keys);
      at.FailWithoutValue(
          "unknown key '" + name + "'" +
          (guess.empty() ? "; expected one of: " + Join(keys) : "; did you mean '" + guess + "'?"));
    }
    if (!seen.insert(name).second) at.FailWithoutValue("key '" + name + "' given twice");
  }
}

bool Map::Has(const std::string& key) const { return value_.node()[key].IsDefined(); }

std::optional<Value> Map::Get(const std::string& key) const {
  const YAML::Node child = value_.node()[key];
  if (!child.IsDefined()) return std::nullopt;
  return Value(&value_.source(), child, value_.path().empty() ? key : value_.path() + "." + key,
               value_.mark());
}

Value Map::Required(const std::string& key) const {
  if (auto v = Get(key)) return *v;
  value_.FailWithoutValue("missing required key '" + key + "'");
}

void Map::Forbid(const std::string& key, const std::string& why) const {
  if (auto v = Get(key)) v->FailWithoutValue("'" + key + "' does not apply here: " + why);
}

double Map::Number(const std::string& key, double fallback) const {
  const auto v = Get(key);
  return v ? v->Number() : fallback;
}
double Map::Positive(const std::string& key, double fallback) const {
  const auto v = Get(key);
  return v ? v->Positive() : fallback;
}
double Map::NonNegative(const std::string& key, double fallback) const {
  const auto v = Get(key);
  return v ? v->NonNegative() : fallback;
}
double Map::InRange(const std::string& key, double lo, double hi, double fallback) const {
  const auto v = Get(key);
  return v ? v->InRange(lo, hi) : fallback;
}
std::string Map::String(const std::string& key, const std::string& fallback) const {
  const auto v = Get(key);
  return v ? v->String() : fallback;
}
Eigen::Vector3f Map::Color(const std::string& key, const Eigen::Vector3f& fallback) const {
  const auto v = Get(key);
  return v ? v->Color() : fallback;
}

}  // namespace glassbot::scenes::yaml
