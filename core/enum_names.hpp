// Value <-> name tables. Every enum that a file spells (a scenario key, a CSV or JSON column) has
// one table of {value, name} next to its definition; the parser and the name function both read
// that table, so a name is written once.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace tov {

/// One value and how files spell it.
template <typename T>
struct Named {
  T value;
  const char* name;
};

/// The name of `value` in `table`, "unknown" if the table has none.
template <typename T, std::size_t N>
constexpr const char* nameIn(const Named<T> (&table)[N], const T& value) {
  for (const Named<T>& entry : table)
    if (entry.value == value) return entry.name;
  return "unknown";
}

/// The value spelled `name` in `table`, null if none is.
template <typename T, std::size_t N>
constexpr const T* valueIn(const Named<T> (&table)[N], std::string_view name) {
  for (const Named<T>& entry : table)
    if (name == entry.name) return &entry.value;
  return nullptr;
}

/// The names of `table`, joined by ", " (for a message listing what is allowed).
template <typename T, std::size_t N>
std::string namesIn(const Named<T> (&table)[N]) {
  std::string out;
  for (const Named<T>& entry : table) out += (out.empty() ? "" : ", ") + std::string(entry.name);
  return out;
}

/// The {kind, name} table of a registry (a table of entries with members `kind` and `name`).
template <typename Kind, std::size_t N>
struct RegistryNames {
  Named<Kind> names[N];
};

/// Entry i of `entries` has kind i, so that a kind indexes its entry.
template <typename Entry, std::size_t N>
constexpr bool kindsInOrder(const Entry (&entries)[N]) {
  for (std::size_t i = 0; i < N; ++i)
    if (static_cast<std::size_t>(entries[i].kind) != i) return false;
  return true;
}

/// The names of `entries`, in order: a registry's name table is made from the registry.
template <typename Kind, typename Entry, std::size_t N>
constexpr RegistryNames<Kind, N> registryNames(const Entry (&entries)[N]) {
  RegistryNames<Kind, N> t{};
  for (std::size_t i = 0; i < N; ++i) t.names[i] = {entries[i].kind, entries[i].name};
  return t;
}

}  // namespace tov
