// The column table of a result record: a record type lists its columns once, and its CSV header,
// its CSV rows, its JSON object and the JSON's read-back (resume, merge) are all made from that
// list, so a quantity cannot be in one file and missing from the other, nor in one place in a
// header and in another in its rows.
//
// A column has a CSV name with the unit suffix ("max_tcp_error_m") and a JSON key without it
// ("max_tcp_error"), either null where the quantity is not in that file, and reads its value from
// a record. A run of numbers (a pose, joint angles, a twist) is one column: CSV cells named by the
// column's name and one suffix each, one JSON array. The CSV writes numbers as a stream with
// precision(10) does, booleans as 1 / 0, and text as it is or quoted; the JSON is nlohmann's.
// Where a value does not exist (H of an infeasible grasp), the column's `exists` says so and its
// CSV cells are empty; the JSON keeps the record's field as it is (never NaN), so a record reads
// back exactly; a summary's JSON (summaryJson, never read back) has null there instead. A column
// made `exactly()` writes its numbers as the JSON does (the shortest text that reads back to the
// same double) instead of to 10 significant digits. A JSON record that holds its CSV row (jobs/*.json) reads the
// columns without a JSON key back from that row (readCsvOnly).
#pragma once

#include <array>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "study/csv.hpp"

namespace tov {

/// A run of numbers inside a record (a pose, a joint vector), read in place.
struct Numbers {
  const double* data = nullptr;
  int size = 0;
};

/// One column's value in one record.
using Cell = std::variant<bool, int, double, std::string, Numbers>;

/// The name suffixes of a pose's seven cells: the position (m), then the unit quaternion.
inline constexpr const char* kPoseCells[] = {"_x_m", "_y_m", "_z_m", "_qw", "_qx", "_qy", "_qz"};

template <class R>
struct Column {
  const char* csv = nullptr;   ///< header name; of a run, its cells' prefix; null: not in the CSV
  const char* json = nullptr;  ///< key; null: not in the JSON
  Cell (*get)(const R&) = nullptr;
  /// Sets the record's field from its JSON value (or from its CSV cells, as JSON); null: never read
  /// back (a computed column, or a trace's Eigen vector).
  void (*read)(R&, const nlohmann::json&) = nullptr;
  bool (*exists)(const R&) = nullptr;     ///< false: empty CSV cells; null: the value always exists
  const char* const* suffixes = nullptr;  ///< a run's cell names, csv + suffix; null: one cell
  int cells = 1;                          ///< CSV cells in the header (a run: one per suffix)
  bool quoted = false;                    ///< text CSV-quoted (free text may hold commas)
  bool exact = false;                     ///< numbers as nlohmann::json dumps them, not to 10 digits

  /// This column, its CSV cells empty where `e` is false.
  Column when(bool (*e)(const R&)) const {
    Column c = *this;
    c.exists = e;
    return c;
  }
  /// This column as a run of CSV cells named csv + suffix. A row holds the record's numbers, an
  /// empty value `N` empty cells.
  template <size_t N>
  Column run(const char* const (&names)[N]) const {
    Column c = *this;
    c.suffixes = names;
    c.cells = static_cast<int>(N);
    return c;
  }
  /// This column as a run of the first `n` cells of `names` (a joint run, sized by the chain).
  Column run(const char* const* names, int n) const {
    Column c = *this;
    c.suffixes = names;
    c.cells = n;
    return c;
  }
  /// This text column, CSV-quoted.
  Column quote() const {
    Column c = *this;
    c.quoted = true;
    return c;
  }
  /// This number column, its CSV cells written as the JSON writes the numbers.
  Column exactly() const {
    Column c = *this;
    c.exact = true;
    return c;
  }
};

/// A record's columns in table order. A table lists them as columns and as fragments: another
/// struct's columns made for a member that holds it (field's member path), spliced in where the
/// fragment stands.
template <class R>
struct Columns : std::vector<Column<R>> {
  /// A column (a Column, or Column's first members), or a fragment of columns.
  struct Part {
    Part(const Column<R>& column) : columns{column} {}
    Part(const char* csv, const char* json, Cell (*get)(const R&), void (*read)(R&, const nlohmann::json&) = nullptr)
        : columns{Column<R>{csv, json, get, read}} {}
    Part(const std::vector<Column<R>>& fragment) : columns(fragment) {}
    std::vector<Column<R>> columns;
  };

  Columns() = default;
  Columns(std::initializer_list<Part> parts) {
    for (const Part& p : parts) this->insert(this->end(), p.columns.begin(), p.columns.end());
  }
};

/// A column's CSV name and JSON key, as Column has them (either null: not in that file).
struct ColumnName {
  const char* csv = nullptr;
  const char* json = nullptr;
};

/// j as a T, read back from a record or batch file: an integer field takes only an integer in T's
/// range (nlohmann's get<int>() of 1e84 converts out of range, which is undefined; found by
/// fuzzing). Throws std::invalid_argument or std::out_of_range otherwise, and what get<T>()
/// throws for the rest.
template <typename T>
T jsonValue(const nlohmann::json& j) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (!j.is_number_integer()) throw std::invalid_argument("an integer field holds " + j.dump());
    if (j.is_number_unsigned()
            ? j.get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<T>::max())
            : j.get<long long>() < static_cast<long long>(std::numeric_limits<T>::min()) ||
                  j.get<long long>() > static_cast<long long>(std::numeric_limits<T>::max()))
      throw std::out_of_range("an integer field holds " + j.dump() + ", out of range");
    return static_cast<T>(j.get<long long>());
  } else {
    return j.get<T>();
  }
}

namespace columns_detail {

template <class M>
struct MemberOf;
template <class R, class T>
struct MemberOf<T R::*> {
  using Record = R;
};
/// The record whose member the member pointer M is.
template <auto M>
using RecordOf = typename MemberOf<decltype(M)>::Record;

inline Cell cellOf(bool v) { return v; }
inline Cell cellOf(int v) { return v; }
inline Cell cellOf(double v) { return v; }
inline Cell cellOf(const std::string& v) { return v; }
template <size_t N>
Cell cellOf(const std::array<double, N>& v) {
  return Numbers{v.data(), static_cast<int>(N)};
}
template <class D>
Cell cellOf(const Eigen::PlainObjectBase<D>& v) {
  return Numbers{v.data(), static_cast<int>(v.size())};
}

template <class R>
void writeRow(std::ostream& out, const Columns<R>& columns, const R& r) {
  bool first = true;
  auto cell = [&]() -> std::ostream& {
    if (!first) out << ',';
    first = false;
    return out;
  };
  for (const Column<R>& c : columns) {
    if (!c.csv) continue;
    if (c.exists && !c.exists(r)) {
      for (int i = 0; i < c.cells; ++i) cell();
      continue;
    }
    auto number = [&](double x) {
      if (c.exact)
        cell() << nlohmann::json(x).dump();
      else
        cell() << x;
    };
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Numbers>) {
            for (int i = 0; i < v.size; ++i) number(v.data[i]);
          } else if constexpr (std::is_same_v<T, std::string>) {
            cell() << (c.quoted ? csvQuote(v) : v);
          } else if constexpr (std::is_same_v<T, double>) {
            number(v);
          } else {
            cell() << v;
          }
        },
        c.get(r));
  }
  out << '\n';
}

inline double csvNumber(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw std::runtime_error("'" + text + "' is not a finite number");
  return v;
}

/// The JSON value of a column's `n` CSV cells from fields[at], of the kind `like` is. Throws on a
/// cell that is not a finite number where one is due; other malformed text (a boolean "2") reads
/// as some value, and readCsvOnly's check of the whole row refuses it.
inline nlohmann::json cellsJson(const std::vector<std::string>& fields, size_t at, int n, const Cell& like,
                                bool quoted) {
  const std::string& f = fields[at];
  return std::visit(
      [&](const auto& v) -> nlohmann::json {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Numbers>) {
          nlohmann::json a = nlohmann::json::array();
          for (int i = 0; i < n; ++i) a.push_back(csvNumber(fields[at + i]));
          return a;
        } else if constexpr (std::is_same_v<T, std::string>) {
          return quoted ? csvUnquote(f) : f;
        } else if constexpr (std::is_same_v<T, bool>) {
          return f == "1";
        } else {
          return static_cast<T>(csvNumber(f));
        }
      },
      like);
}

}  // namespace columns_detail

/// The column of the field r.*First.*Rest... (a member, or a member's member) with CSV name `csv`
/// and JSON key `json`, read back from the JSON (but for Eigen vectors, which only traces hold).
template <auto First, auto... Rest>
Column<typename columns_detail::MemberOf<decltype(First)>::Record> field(const char* csv, const char* json = nullptr) {
  using R = typename columns_detail::MemberOf<decltype(First)>::Record;
  using T = std::decay_t<decltype(((std::declval<R&>().*First).*....*Rest))>;
  Column<R> c;
  c.csv = csv;
  c.json = json;
  c.get = [](const R& r) { return columns_detail::cellOf(((r.*First).*....*Rest)); };
  if constexpr (!std::is_base_of_v<Eigen::EigenBase<T>, T>)
    c.read = [](R& r, const nlohmann::json& j) { ((r.*First).*....*Rest) = jsonValue<T>(j); };
  return c;
}

/// The header line (with its newline).
template <class R>
std::string csvHeader(const Columns<R>& columns) {
  std::string header;
  for (const Column<R>& c : columns) {
    if (!c.csv) continue;
    for (int i = 0; i < c.cells; ++i)
      header += (header.empty() ? "" : ",") + std::string(c.csv) + (c.suffixes ? c.suffixes[i] : "");
  }
  return header + "\n";
}

/// One record's row (with its newline).
template <class R>
std::string csvRow(const Columns<R>& columns, const R& r) {
  std::ostringstream out;
  out.precision(10);
  columns_detail::writeRow(out, columns, r);
  return out.str();
}

/// The header and a row per record, numbers with 10 significant digits.
template <class R>
std::string csvTable(const Columns<R>& columns, const std::vector<R>& records) {
  std::ostringstream out;
  out.precision(10);
  out << csvHeader(columns);
  for (const R& r : records) columns_detail::writeRow(out, columns, r);
  return out.str();
}

/// The record as a JSON object: every column with a key.
template <class R>
nlohmann::json toJson(const Columns<R>& columns, const R& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const Column<R>& c : columns) {
    if (!c.json) continue;
    j[c.json] = std::visit(
        [](const auto& v) -> nlohmann::json {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Numbers>)
            return std::vector<double>(v.data, v.data + v.size);
          else
            return v;
        },
        c.get(r));
  }
  return j;
}

/// The record as a summary's JSON object: every column with a key, null where `exists` says the
/// value does not exist. Not read back (fromJson wants the record's fields).
template <class R>
nlohmann::json summaryJson(const Columns<R>& columns, const R& r) {
  nlohmann::json j = toJson(columns, r);
  for (const Column<R>& c : columns)
    if (c.json && c.exists && !c.exists(r)) j[c.json] = nullptr;
  return j;
}

/// The record a JSON object holds: every column with a key and a reader; the others keep R's
/// defaults. Throws nlohmann::json::exception on a missing key or a value of the wrong type.
template <class R>
R fromJson(const Columns<R>& columns, const nlohmann::json& j) {
  R r;
  for (const Column<R>& c : columns)
    if (c.json && c.read) c.read(r, j.at(c.json));
  return r;
}

/// Reads into `r`, from the row `row` csvRow wrote, the columns without a JSON key; `r` must hold
/// the others already (`exists` may depend on them). Throws std::runtime_error unless `row` is
/// the row `r` then writes.
template <class R>
void readCsvOnly(const Columns<R>& columns, const std::string& row, R& r) {
  const bool newline = !row.empty() && row.back() == '\n';
  const std::vector<std::string> fields = csvSplit(row.substr(0, row.size() - newline));
  size_t at = 0;
  for (const Column<R>& c : columns) {
    if (!c.csv) continue;
    if (at + c.cells > fields.size()) throw std::runtime_error("too few cells in the row");
    if (!c.json && c.read && !(c.exists && !c.exists(r)))
      c.read(r, columns_detail::cellsJson(fields, at, c.cells, c.get(r), c.quoted));
    at += c.cells;
  }
  if (csvRow(columns, r) != row) throw std::runtime_error("the row is not the record's");
}

}  // namespace tov
