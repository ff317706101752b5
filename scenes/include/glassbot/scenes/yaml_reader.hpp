// Typed, validating access to a yaml-cpp tree: every failure is one Error naming the file,
// the 1-based line and column, the key path (e.g. `objects[2].pose.yaw`) and the value. Shared
// by the scene loader and every other YAML file format (sweep files).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace glassbot::scenes::yaml {

// Edit distance, for "did you mean" suggestions.
int EditDistance(const std::string& a, const std::string& b);

// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

// Paths in a YAML file are relative to the file's folder.
std::string ResolvePath(const std::string& base_dir, const std::string& path);

// A node with the path that led to it. `fallback` is the mark used when the node has none
// (a missing key reports at its parent map).
class Value {
 public:
  Value(const std::string* source, YAML::Node node, std::string path, YAML::Mark fallback);

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return *source_; }
  YAML::Mark mark() const;

  // Throws Error "FILE:LINE:COL: PATH: WHAT, got VALUE".
  [[noreturn]] void Fail(const std::string& what) const;
  // The same without the value (for complaints about something absent).
  [[noreturn]] void FailWithoutValue(const std::string& what) const;

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }

  std::string String() const;                    // a non-empty scalar
  double Number() const;                         // a finite number
  double Positive() const;                       // finite, > 0
  double NonNegative() const;                    // finite, >= 0
  double InRange(double lo, double hi) const;    // finite, in [lo, hi]
  double OpenRange(double lo, double hi) const;  // finite, in (lo, hi)
  int PositiveInt() const;                       // an integer >= 1
  std::uint64_t Uint64() const;                  // an integer >= 0
  std::vector<Value> Items() const;              // a sequence (empty allowed)
  Eigen::VectorXd Numbers(int count) const;      // a sequence of `count` finite numbers
  Eigen::Vector3f Color() const;                 // [r, g, b], each in [0, 1]
  // The index of the value (a text) in `choices`; fails listing them, with a suggestion for a
  // near miss.
  int Choice(const std::vector<std::string>& choices) const;

  // A short rendering of the value for messages.
  std::string Describe() const;

 private:
  const std::string* source_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark fallback_;
};

// Parses YAML text into the root value (path ""); malformed YAML fails as
// "SOURCE:LINE:COL: what is wrong". `source` names the text in messages and must outlive the
// returned values.
Value ParseYaml(const std::string& text, const std::string* source);

// A list of `count` numbers, each > 0 (e.g. a box size).
Eigen::VectorXd PositiveNumbers(const Value& v, int count);

// A mapping whose keys are checked against the allowed set on construction: an unknown key
// (a typo) fails at that key's line with the closest allowed key suggested; a repeated key
// fails too.
class Map {
 public:
  Map(const Value& value, std::initializer_list<const char*> allowed);
  Map(const Value& value, const std::vector<std::string>& allowed);

  const Value& value() const { return value_; }
  bool Has(const std::string& key) const;
  std::optional<Value> Get(const std::string& key) const;
  Value Required(const std::string& key) const;  // fails at the map when missing
  // Fails at `key` when it is present: it does not apply (`why` says what would).
  void Forbid(const std::string& key, const std::string& why) const;

  double Number(const std::string& key, double fallback) const;
  double Positive(const std::string& key, double fallback) const;
  double NonNegative(const std::string& key, double fallback) const;
  double InRange(const std::string& key, double lo, double hi, double fallback) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  Eigen::Vector3f Color(const std::string& key, const Eigen::Vector3f& fallback) const;

 private:
  Value value_;
};

}  // namespace glassbot::scenes::yaml
