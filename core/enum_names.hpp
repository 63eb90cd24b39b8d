#pragma once
/// Name tables for enums: the one place where an enum value and the word a user writes for it meet.
/// Code branches on the enum; only the configuration reader, the echoes and the docs see the words.
///   enum class OrbitType { kCircular, kKeplerian, kTle };
///   inline constexpr std::array<EnumName<OrbitType>, 3> kOrbitTypeNames{{
///       {OrbitType::kCircular, "circular"}, {OrbitType::kKeplerian, "keplerian"}, {OrbitType::kTle, "tle"}}};
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/check.hpp"

namespace magsim {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// The word of `value`; every enum value must be in its table (an always-on check).
template <class E>
std::string_view NameOf(E value, std::span<const EnumName<E>> names) {
  for (const EnumName<E>& n : names) {
    if (n.value == value) return n.name;
  }
  MAGSIM_CHECK(false, "an enum value is missing from its name table");
}

template <class E, std::size_t N>
std::string_view NameOf(E value, const std::array<EnumName<E>, N>& names) {
  return NameOf(value, std::span<const EnumName<E>>(names));
}

/// The value named `word`, or nothing.
template <class E>
std::optional<E> ValueNamed(std::string_view word, std::span<const EnumName<E>> names) {
  for (const EnumName<E>& n : names) {
    if (n.name == word) return n.value;
  }
  return std::nullopt;
}

/// "a, b or c" for messages and docs.
template <class E>
std::string NameList(std::span<const EnumName<E>> names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += i + 1 == names.size() ? " or " : ", ";
    list += names[i].name;
  }
  return list;
}

}  // namespace magsim
