// The Python module's shared pieces (python/tovsim/__init__.py is its front): conversions between
// numpy arrays and the project's types, and the three parts each file binds.
//
// Grasps cross as 7 floats x y z qw qx qy qz (gripper pose in the object frame at T_ro(0), m);
// gradients as 6 floats (per m, per rad; object frame); wrenches as 6 (N, N m; master frame).
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "core/enum_names.hpp"
#include "core/se3.hpp"

namespace tov::python {

namespace py = pybind11;

/// A C-contiguous float64 view of `obj` (converted if need be).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// "(3, 2)": an array's shape as Python writes it.
std::string shapeText(const py::array& a);

/// A grasp from an array-like of shape (7,): finite, its quaternion of unit norm (as --grasp).
/// Throws ValueError naming `what` and, for a bad shape, the shape.
Pose7 graspArg(const py::handle& obj, const std::string& what);

/// The value named `name` in `table`, or ValueError naming `what` and listing the names.
template <typename T, std::size_t N>
T enumArg(const Named<T> (&table)[N], const std::string& name, const std::string& what) {
  if (const T* v = valueIn(table, name)) return *v;
  std::string names;
  for (const Named<T>& e : table) names += (names.empty() ? "" : ", ") + std::string(e.name);
  throw py::value_error(what + ": '" + name + "' is not one of " + names);
}

/// `x` as a Python float, None where it is not finite (as the JSON writer's null).
inline py::object finiteOrNone(double x) {
  return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
}

/// A new float64 array of `n` values.
py::array_t<double> vectorArray(const double* v, py::ssize_t n);
py::array_t<double> poseArray(const Pose& T);

/// The Python value of a JSON document (dicts, lists, floats, ints, str, None).
py::object fromJson(const nlohmann::json& j);

void bindScenario(py::module_& m);
void bindTrial(py::module_& m);
void bindStudy(py::module_& m);

}  // namespace tov::python
