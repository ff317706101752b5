// String forms of enums that appear in files and on the command line, from one table per enum.
#pragma once

#include <array>
#include <string>
#include <utility>

#include "glassbot/error.hpp"

namespace glassbot {

template <typename Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, const char*>, N>;

// The name of `value`; every enumerator must be in the table.
template <typename Enum, std::size_t N>
std::string EnumName(const EnumNames<Enum, N>& table, Enum value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  GLASSBOT_CHECK_MSG(false, "enumerator " << static_cast<int>(value) << " has no name");
}

// The enumerator named `text`; throws Error "WHAT: 'text' is not one of a, b, c" otherwise.
template <typename Enum, std::size_t N>
Enum EnumFromName(const EnumNames<Enum, N>& table, const std::string& text, const char* what) {
  std::string choices;
  for (const auto& [e, name] : table) {
    if (text == name) return e;
    choices += choices.empty() ? name : std::string(", ") + name;
  }
  throw Error(std::string(what) + ": '" + text + "' is not one of " + choices);
}

}  // namespace glassbot
