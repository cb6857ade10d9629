// The extension module tovsim._tovsim: its exceptions and conversions; the classes and functions
// are bound by python/bind_*.cpp.
#include "python/module.hpp"

#include <sstream>
#include <vector>

#include "config/scenario.hpp"
#include "config/yaml_strict.hpp"
#include "sim/mujoco_model.hpp"
#include "study/interrupt.hpp"

namespace tov::python {

std::string shapeText(const py::array& a) {
  std::ostringstream out;
  out << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out << (i ? ", " : "") << a.shape(i);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

Pose7 graspArg(const py::handle& obj, const std::string& what) {
  const DoubleArray a = DoubleArray::ensure(obj);
  if (!a) throw py::value_error(what + ": expected 7 numbers x y z qw qx qy qz");
  if (a.ndim() != 1 || a.shape(0) != 7)
    throw py::value_error(what + ": expected shape (7,) (x y z qw qx qy qz), got shape " + shapeText(a));
  try {
    return checkedPose(std::vector<double>(a.data(), a.data() + 7), what);
  } catch (const ConfigError& e) {
    throw py::value_error(e.what());
  }
}

py::array_t<double> vectorArray(const double* v, py::ssize_t n) {
  py::array_t<double> out(n);
  std::copy(v, v + n, out.mutable_data());
  return out;
}

py::array_t<double> poseArray(const Pose& T) {
  const Pose7 p = poseToArray(T);
  return vectorArray(p.data(), 7);
}

py::object fromJson(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace tov::python

PYBIND11_MODULE(_tovsim, m) {
  namespace py = pybind11;
  m.doc() = "tovsim's C++ core (import tovsim, not this module)";
  // The loader's and the model's errors, with the message the command line prints after
  // "tovsim: error: " (file:line:column and what is wrong).
  py::register_exception<tov::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<tov::ModelError>(m, "ModelError", PyExc_ValueError);
  // A batch stopped by SIGINT (finished trials are on disk; a rerun resumes).
  py::register_exception<tov::Interrupted>(m, "Interrupted", PyExc_KeyboardInterrupt);
  tov::python::bindScenario(m);
  tov::python::bindTrial(m);
  tov::python::bindStudy(m);
}
