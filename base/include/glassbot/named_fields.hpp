// Numeric fields of an Options struct by name, from one table per struct: what lets a command
// line (`--option NAME=VALUE`) or a sweep file set any tunable without code for each.
#pragma once

#include <array>
#include <charconv>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "glassbot/error.hpp"

namespace glassbot {

template <typename Options>
struct NamedField {
  const char* name;
  std::variant<int Options::*, double Options::*> field;
};

// Sets the field called `name` of `options` from the text `value`. Throws Error
// "WHAT option NAME = 'VALUE' is not an integer|a number" for text that is not wholly a number
// of the field's type, and "WHAT option 'NAME' is unknown (known: ...)" for a name not in table.
template <typename Options, std::size_t N>
void SetNamedField(const std::array<NamedField<Options>, N>& table, const char* what,
                   Options& options, const std::string& name, const std::string& value) {
  for (const NamedField<Options>& named : table) {
    if (name != named.name) continue;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(options.*member)>;
          T parsed{};
          const char* end = value.data() + value.size();
          const auto [ptr, ec] = std::from_chars(value.data(), end, parsed);
          if (value.empty() || ec != std::errc() || ptr != end) {
            throw Error(std::string(what) + " option " + name + " = '" + value + "' is not " +
                        (std::is_integral_v<T> ? "an integer" : "a number"));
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

}  // namespace glassbot
