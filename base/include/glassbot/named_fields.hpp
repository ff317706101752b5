// Numeric fields of an Options struct by name, from one table per struct: what lets a command
// line (`--option NAME=VALUE`) or a sweep file set any tunable without code for each.
#pragma once

#include <array>
#include <charconv>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "glassbot/error.hpp"

namespace glassbot {

template <typename Options>
struct NamedField {
  const char* name;
  std::variant<int Options::*, double Options::*, float Options::*, bool Options::*> field;
};

namespace internal {

// `text` as a T when it is wholly one (a bool: true, false, 1 or 0).
template <typename T>
bool ParseField(const std::string& text, T& out) {
  if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "1") out = true;
    else if (text == "false" || text == "0") out = false;
    else return false;
    return true;
  } else {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return !text.empty() && ec == std::errc() && ptr == end;
  }
}

}  // namespace internal

// Sets the field called `name` of `options` from the text `value`. Throws Error
// "WHAT option NAME = 'VALUE' is not an integer|a number|true, false, 1 or 0" for text that is
// not wholly a value of the field's type, and "WHAT option 'NAME' is unknown (known: ...)" for a name not in table.
template <typename Options, std::size_t N>
void SetNamedField(const std::array<NamedField<Options>, N>& table, const char* what,
                   Options& options, const std::string& name, const std::string& value) {
  for (const NamedField<Options>& named : table) {
    if (name != named.name) continue;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(options.*member)>;
          T parsed{};
          if (!internal::ParseField(value, parsed)) {
            throw Error(std::string(what) + " option " + name + " = '" + value + "' is not " +
                        (std::is_same_v<T, bool>    ? "true, false, 1 or 0"
                         : std::is_integral_v<T> ? "an integer"
                                                 : "a number"));
          }
          options.*member = parsed;
        },
        named.field);
    return;
  }
  std::string known;
  for (const NamedField<Options>& named : table) known += (known.empty() ? "" : ", ") + std::string(named.name);
  throw Error(std::string(what) + " option '" + name + "' is unknown (known: " + known + ")");
}

// The names in `table`, in its order.
template <typename Options, std::size_t N>
std::vector<std::string> NamedFieldNames(const std::array<NamedField<Options>, N>& table) {
  std::vector<std::string> names;
  for (const NamedField<Options>& named : table) names.emplace_back(named.name);
  return names;
}

// The check of one field that an Options struct's Validate makes, naming the struct:
//   const OptionCheck require{"planner"};
//   require(x > 0, "x", "> 0", x);  // throws Error "planner option x = -1 must be > 0"
class OptionCheck {
 public:
  explicit constexpr OptionCheck(const char* what) : what_(what) {}

  template <typename T>
  void operator()(bool ok, const char* field, const std::string& bound, T value) const {
    if (ok) return;
    std::ostringstream out;
    out << what_ << " option " << field << " = " << value << " must be " << bound;
    throw Error(out.str());
  }

 private:
  const char* what_;
};

}  // namespace glassbot
