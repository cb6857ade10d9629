// How a configuration struct declares the keys of its file section, once, in the manner of
// Drake's Serialize: a member template
//
//   template <typename Archive>
//   void Serialize(Archive* a) {
//     a->Visit(TOV_NVP(duration), unit("s").range(0.1, 600.0));     // key "duration"
//     a->Visit("rate_hz", rate, unit("Hz").range(100.0, 10000.0));  // key and member named apart
//     a->Visit(TOV_NVP(quadrature), kQuadratureNames);              // an enum, by its name table
//     a->Require(samples % 2 == 1, "samples", "needs an odd number of samples");  // across keys
//   }
//
// names every key with its unit, its allowed values and its conversion to the member. The
// member's initializer is the key's default: the value kept when no file names the key. An
// archive walks the template: config/yaml_read_archive.hpp reads a YAML file strictly (the only
// code that knows YAML; this header knows none). The archive interface:
//   Visit(key, member, spec)          a number, integer, bool, string, list, pose, or a struct
//                                     (a nested mapping; with spec.file(), a file holding it)
//   Visit(key, member, names, spec)   an enum (or a list of them) spelled by a Named table
//   Section(key, f, spec)             a nested mapping whose keys f(archive) visits (members of
//                                     this struct grouped under one key in the file)
//   Present(flag)                     sets flag: this struct's section was given
//   Require(ok, key, message)         a rule across keys; fails at `key` unless ok
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "core/units.hpp"

namespace tov {

/// A key spelled like its member: a->Visit(TOV_NVP(duration), spec) visits key "duration".
#define TOV_NVP(member) #member, member

/// What one key accepts and how its value becomes the member. Numbers are checked (range) in the
/// file's unit, then converted; for lists, each number.
struct KeySpec {
  enum class Form {
    kValue,
    kPose,       ///< [x y z qw qx qy qz] with a unit quaternion (m)
    kDirection,  ///< a 3-vector that is not zero
    kFile,       ///< a file name resolved against the file stating it; on a struct, the struct's file
  };
  const char* unit = "";  ///< in the file ("m", "deg", ...), for messages
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself is excluded
  bool is_required = false;
  bool is_nonempty = false;  ///< a list needs at least one item
  Form form = Form::kValue;
  double (*convert)(double) = nullptr;  ///< file value -> member value; null: as it is
  /// For a struct: a top-level section whose keys this one inherits (it overrides them).
  const char* extends_section = nullptr;
  /// One line for the key reference (`tovsim keys`): what the key means.
  const char* help = "";

  constexpr KeySpec range(double low, double high) const {
    KeySpec s = *this;
    s.lo = low;
    s.hi = high;
    return s;
  }
  constexpr KeySpec min(double low) const { return range(low, hi); }
  constexpr KeySpec positive() const {
    KeySpec s = range(0.0, hi);
    s.lo_open = true;
    return s;
  }
  constexpr KeySpec required(bool yes = true) const {
    KeySpec s = *this;
    s.is_required = yes;
    return s;
  }
  constexpr KeySpec nonEmpty() const {
    KeySpec s = *this;
    s.is_nonempty = true;
    return s;
  }
  constexpr KeySpec as(Form f) const {
    KeySpec s = *this;
    s.form = f;
    return s;
  }
  constexpr KeySpec pose() const { return as(Form::kPose); }
  constexpr KeySpec direction() const { return as(Form::kDirection); }
  constexpr KeySpec file() const { return as(Form::kFile); }
  constexpr KeySpec convertedBy(double (*f)(double)) const {
    KeySpec s = *this;
    s.convert = f;
    return s;
  }
  /// A `_deg` key of a member in radians: degToRad.
  constexpr KeySpec degrees() const {
    KeySpec s = convertedBy(&degToRad);
    s.unit = "deg";
    return s;
  }
  constexpr KeySpec doc(const char* text) const {
    KeySpec s = *this;
    s.help = text;
    return s;
  }
  constexpr KeySpec extends(const char* section) const {
    KeySpec s = *this;
    s.extends_section = section;
    return s;
  }
};

/// A range's bound as people write it: 100000 rather than 1e+05, inf.
inline std::string boundText(double v) {
  std::ostringstream out;
  if (std::isfinite(v) && v == std::round(v) && std::abs(v) < 1e15)
    out << static_cast<long long>(v);
  else
    out << v;
  return out.str();
}

/// A key's range as messages and the key reference write it: "[lo, hi]", "(0, inf)" and the like.
inline std::string rangeText(const KeySpec& s) {
  return (s.lo_open || std::isinf(s.lo) ? "(" : "[") + boundText(s.lo) + ", " + boundText(s.hi) +
         (std::isinf(s.hi) ? ")" : "]");
}

/// A key in `name` (the file's unit): unit("s").range(0.1, 600.0).
constexpr KeySpec unit(const char* name) {
  KeySpec s;
  s.unit = name;
  return s;
}

/// A key without a unit that every file must give.
constexpr KeySpec required() { return KeySpec().required(); }

/// Degrees to radians as deg * (pi / 180): the operator file's grasp-spread angles have always
/// been scaled by that factor, which may differ from degToRad in the last bit.
constexpr double degToRadByFactor(double deg) { return deg * degToRad(1.0); }

}  // namespace tov
