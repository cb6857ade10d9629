// tovsim.Scenario: a loaded scenario's grasp evaluation (evaluate, evaluate_many) and its
// optimum (optimize), as `tovsim eval` and `tovsim optimize` give them.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "core/units.hpp"
#include "python/module.hpp"
#include "python/py_scenario.hpp"
#include "study/job_pool.hpp"
#include "study/optimize_report.hpp"
#include "study/tov_report.hpp"

namespace tov::python {

namespace {

using namespace pybind11::literals;

/// evaluate_many's grasps per job: with warm seeding the first of each block starts from the seed,
/// so the results do not depend on the thread count.
constexpr py::ssize_t kBlock = 64;

Pose graspOrDefault(const PyScenario& s, const std::optional<py::object>& grasp) {
  return poseFromArray(grasp ? graspArg(*grasp, "grasp") : s.scenario().grasp);
}

/// evaluate's result: what `tovsim eval --json` gives but the per-sample rows (q only).
py::dict evaluationDict(const PyScenario& s, const GraspEvaluation& e, const Pose& T_og) {
  const TovData& d = e.tov;
  const GraspEvaluator& ev = s.evaluator();
  const TovModel& model = ev.setup().model;
  const py::object none = py::none();
  py::dict out;
  out["grasp"] = poseArray(T_og);
  out["feasible"] = d.feasible;
  out["reason"] = infeasibilityName(d.reason);
  out["reason_detail"] = feasibilityText(ev.setup(), d);
  out["failed_s"] = d.feasible ? none : py::float_(d.failed_s);
  out["H"] = d.feasible ? finiteOrNone(d.H) : none;
  out["grad"] =
      d.feasible && model.options.gradient != GradientMethod::kNone ? py::object(vectorArray(d.grad.data(), 6)) : none;
  out["mean_radius"] = d.feasible ? finiteOrNone(d.mean_radius) : none;
  out["joint_velocity_integral"] = d.feasible ? finiteOrNone(d.joint_velocity_integral) : none;
  const bool sigma = d.min_singular_sample >= 0;
  out["min_singular_value"] = sigma ? finiteOrNone(d.min_singular_value) : none;
  out["min_singular_s"] = sigma ? py::float_(model.s[d.min_singular_sample]) : none;
  out["near_singularity"] = nearSingularity(model, d);
  out["ik_iterations"] = d.ik_iterations;
  const int dof = ev.setup().chain.dof();
  py::array_t<double> q({static_cast<py::ssize_t>(d.evaluated), static_cast<py::ssize_t>(dof)});
  for (int i = 0; i < d.evaluated; ++i) std::copy(d.q[i].data(), d.q[i].data() + dof, q.mutable_data(i, 0));
  out["q"] = q;
  for (std::size_t k = 0; k < ev.costs().size(); ++k) {
    const GraspCostEntry& entry = graspCostEntry(ev.costs()[k].kind);
    const GraspCostData& c = *e.costs[k];
    out[entry.name] = c.feasible ? finiteOrNone(c.value) : none;
    out[(std::string(entry.name) + "_grad").c_str()] = c.grad_valid ? py::object(vectorArray(c.grad.data(), 6)) : none;
  }
  return out;
}

py::dict evaluate(PyScenario& s, const std::optional<py::object>& grasp, bool min_singular_value) {
  const Pose T_og = graspOrDefault(s, grasp);
  s.evaluator().evaluate(s.data(), T_og, Seeding::kContinuation, min_singular_value);
  return evaluationDict(s, s.data(), T_og);
}

/// The rows of `grasps`, checked: an (N, 7) array, each row a grasp.
std::vector<Pose> graspRows(const py::object& grasps) {
  const DoubleArray a = DoubleArray::ensure(grasps);
  if (!a) throw py::value_error("grasps: expected an array of shape (N, 7)");
  if (a.ndim() != 2 || a.shape(1) != 7)
    throw py::value_error("grasps: expected shape (N, 7) (x y z qw qx qy qz per row), got shape " + shapeText(a));
  std::vector<Pose> rows;
  rows.reserve(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    try {
      rows.push_back(poseFromArray(
          checkedPose(std::vector<double>(a.data(i, 0), a.data(i, 0) + 7), "grasps[" + std::to_string(i) + "]")));
    } catch (const ConfigError& e) {
      throw py::value_error(e.what());
    }
  }
  return rows;
}

/// One float64 output of evaluate_many: its array (n rows of `width`) and where the workers write.
struct Column {
  Column(std::string name, py::ssize_t n, py::ssize_t width)
      : name(std::move(name)),
        array(width == 1 ? py::array_t<double>(n) : py::array_t<double>({n, width})),
        data(array.mutable_data()) {}
  std::string name;
  py::array_t<double> array;
  double* data;  // written by the workers without the GIL, each row by one
};

py::dict evaluateMany(PyScenario& s, const py::object& grasps, int threads, const std::string& seeding_name,
                      bool min_singular_value) {
  if (threads < 0) throw py::value_error("threads: must be >= 0 (0: all cores), got " + std::to_string(threads));
  const Seeding seeding = enumArg(kSeedingNames, seeding_name, "seeding");
  const std::vector<Pose> rows = graspRows(grasps);
  const GraspEvaluator& ev = s.evaluator();
  const py::ssize_t n = static_cast<py::ssize_t>(rows.size());
  const std::size_t costs = ev.costs().size();
  // The TOV's columns, then each cost's value and gradient, in the order of the returned dict.
  std::vector<Column> col;
  col.emplace_back("H", n, 1);
  col.emplace_back("grad", n, 6);
  col.emplace_back("min_singular_value", n, 1);
  col.emplace_back("mean_radius", n, 1);
  col.emplace_back("joint_velocity_integral", n, 1);
  for (const OwnedCost& c : ev.costs()) {
    const std::string name = graspCostEntry(c.kind).name;
    col.emplace_back(name, n, 1);
    col.emplace_back(name + "_grad", n, 6);
  }
  enum { kH, kGrad, kSigma, kRadius, kJvi, kCosts };
  py::array_t<bool> feasible(n);
  py::array_t<int> iterations(n);
  bool* pf = feasible.mutable_data();
  int* pi = iterations.mutable_data();
  std::vector<Infeasibility> reasons(rows.size());
  const bool gradient = ev.setup().model.options.gradient != GradientMethod::kNone;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto orNan = [nan](bool exists, double x) { return exists && std::isfinite(x) ? x : nan; };
  const std::size_t blocks = static_cast<std::size_t>((n + kBlock - 1) / kBlock);
  {
    py::gil_scoped_release release;
    std::vector<std::optional<GraspEvaluation>> data(static_cast<std::size_t>(resolveThreads(threads, blocks)));
    runJobPool(blocks, threads, [&](std::size_t b, int w) {
      if (!data[w]) data[w].emplace(ev.makeData());
      GraspEvaluation& e = *data[w];
      const py::ssize_t end = std::min(n, static_cast<py::ssize_t>(b + 1) * kBlock);
      for (py::ssize_t i = static_cast<py::ssize_t>(b) * kBlock; i < end; ++i) {
        const bool first = i % kBlock == 0;
        ev.evaluate(e, rows[i], first ? Seeding::kContinuation : seeding, min_singular_value);
        const TovData& d = e.tov;
        pf[i] = d.feasible;
        reasons[i] = d.reason;
        pi[i] = d.ik_iterations;
        col[kH].data[i] = orNan(d.feasible, d.H);
        col[kRadius].data[i] = orNan(d.feasible, d.mean_radius);
        col[kJvi].data[i] = orNan(d.feasible, d.joint_velocity_integral);
        col[kSigma].data[i] = orNan(d.min_singular_sample >= 0, d.min_singular_value);
        for (int c = 0; c < 6; ++c) col[kGrad].data[6 * i + c] = orNan(d.feasible && gradient, d.grad[c]);
        for (std::size_t k = 0; k < costs; ++k) {
          const GraspCostData& cd = *e.costs[k];
          col[kCosts + 2 * k].data[i] = orNan(cd.feasible, cd.value);
          for (int c = 0; c < 6; ++c) col[kCosts + 2 * k + 1].data[6 * i + c] = orNan(cd.grad_valid, cd.grad[c]);
        }
      }
    });
  }
  py::list reason;
  for (Infeasibility r : reasons) reason.append(infeasibilityName(r));
  py::dict out;
  for (const Column& c : col) out[c.name.c_str()] = c.array;
  out["feasible"] = feasible;
  out["reason"] = py::module_::import("numpy").attr("array")(reason, "dtype"_a = "str");
  out["ik_iterations"] = iterations;
  return out;
}

py::object optimize(PyScenario& s, const std::optional<py::object>& grasp, bool local) {
  const Pose T_start = graspOrDefault(s, grasp);
  OptimizeReport report;
  {
    py::gil_scoped_release release;
    report = optimizeReport(s.evaluator().setup(), T_start, local);
  }
  return fromJson(report.json);
}

py::dict check(const PyScenario& s, const py::object& grasp) {
  const GraspCheck c = checkGrasp(s.evaluator().admissibility(), poseFromArray(graspArg(grasp, "grasp")));
  py::dict out;
  out["admissible"] = c.admissible();
  out["fault"] = graspFaultName(c.fault);
  out["table_height"] = c.table_height;
  return out;
}

py::array_t<double> project(const PyScenario& s, const py::object& grasp) {
  return poseArray(projectGrasp(s.evaluator().admissibility(), poseFromArray(graspArg(grasp, "grasp"))));
}

std::vector<std::string> jointNames(const PyScenario& s) {
  std::vector<std::string> names;
  for (const ChainJoint& j : s.evaluator().setup().chain.joints) names.push_back(j.name);
  return names;
}

}  // namespace

py::array_t<double> perturb(const py::object& grasp, const py::object& x) {
  const DoubleArray a = DoubleArray::ensure(x);
  if (!a || a.ndim() != 1 || a.shape(0) != 6)
    throw py::value_error("x: expected shape (6,) (dt m, dtheta rad; object frame)" +
                          (a ? ", got shape " + shapeText(a) : std::string()));
  const Vec6 v = Vec6::Map(a.data());
  if (!v.allFinite()) throw py::value_error("x: not finite");
  return poseArray(perturbGrasp(poseFromArray(graspArg(grasp, "grasp")), v));
}

void bindScenario(py::module_& m) {
  m.def("perturb_grasp", &perturb, py::arg("grasp"), py::arg("x"),
        R"(The grasp moved by x = (dt, dtheta), shape (6,), as the gradients are taken: t_og += dt (m),
R_og <- exp([dtheta]x) R_og (rad; object frame). Returns x y z qw qx qy qz, shape (7,).)");
  py::class_<PyScenario, std::shared_ptr<PyScenario>>(m, "Scenario",
                                                      "A scenario file loaded by tovsim's strict loader (tovsim.load).")
      .def(py::init<std::string, std::vector<std::string>>(), py::arg("file"), py::arg("sets"))
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.scenario().name; }, "the scenario's name")
      .def_property_readonly("file", &PyScenario::file, "the file it was loaded from")
      .def_property_readonly("overrides", &PyScenario::sets, "its overrides, as --set key=value")
      .def_property_readonly(
          "grasp", [](const PyScenario& s) { return vectorArray(s.scenario().grasp.data(), 7); },
          "the scenario's grasp T_og: x y z qw qx qy qz, gripper pose in the object frame at T_ro(0) (m), shape (7,)")
      .def_property_readonly("joints", &jointNames, "the arm's joint names, base to tip")
      .def_property_readonly(
          "seed_q",
          [](const PyScenario& s) {
            const VecQ& q = s.evaluator().setup().seed_q;
            return vectorArray(q.data(), q.size());
          },
          "the IK seed at s = 0 (robot.seed_q_deg), rad, shape (dof,)")
      .def_property_readonly(
          "s",
          [](const PyScenario& s) {
            const std::vector<double>& v = s.evaluator().setup().model.s;
            return vectorArray(v.data(), static_cast<py::ssize_t>(v.size()));
          },
          "the path parameter's samples in [0, 1], shape (N,)")
      .def_property_readonly(
          "costs",
          [](const PyScenario& s) {
            std::vector<std::string> names;
            for (const OwnedCost& c : s.evaluator().costs()) names.push_back(graspCostEntry(c.kind).name);
            return names;
          },
          "the costs the scenario names beside the TOV (its `costs`)")
      .def("evaluate", &evaluate, py::arg("grasp") = py::none(), py::arg("min_singular_value") = true,
           R"(The TOV of one grasp and every cost the scenario names, as `tovsim eval --json`.

grasp: x y z qw qx qy qz, the gripper's pose in the object frame at T_ro(0) (m), shape (7,);
    default the scenario's. The quaternion must have unit norm.
min_singular_value: compute the exact sigma_min along the path (the singular threshold is
    checked either way).

Returns a dict: H (1; h = |J^-1 u_bar|^2 integrated over s), grad (dH/dx, shape (6,): per m (3),
per rad (3), object frame), min_singular_value and min_singular_s, feasible, reason (ok,
ik_failed, joint_limit, singular, ...), reason_detail, failed_s, mean_radius, joint_velocity_integral
(rad), near_singularity, ik_iterations, q (the joint path, rad, shape (samples evaluated, dof)), and
per cost <name> and <name>_grad (units: tovsim eval --json). Values that do not exist are None.)")
      .def("evaluate_many", &evaluateMany, py::arg("grasps"), py::arg("threads") = 0,
           py::arg("seeding") = "continuation", py::arg("min_singular_value") = true,
           R"(evaluate for each row of an (N, 7) array of grasps, on `threads` threads (0: all cores) with
the GIL released.

seeding: "continuation" (each grasp from the scenario's IK seed: the same numbers as evaluate), or
    "warm" (each from the previous row's joint path, for a sequence of nearby grasps; the first of
    every block of 64 rows from the seed, so the results do not depend on the thread count).

Returns a dict of arrays: H (N,), grad (N, 6), min_singular_value (N,), feasible (N,) bool, reason
(N,) str, mean_radius (N,), joint_velocity_integral (N,), ik_iterations (N,) int, and per cost
<name> (N,) and <name>_grad (N, 6). NaN where a value does not exist (an infeasible grasp).)")
      .def("trial", &newTrial, py::arg("operator") = py::none(), py::arg("condition") = "guided", py::arg("trial") = 0,
           py::arg("seed") = 1,
           R"(Trial `trial` of the scenario in `condition` (one of its haptic conditions: unguided, guided, ...),
stepped one haptic tick at a time (a tovsim.Trial, begun). operator: None for the scenario's own, seeded
as trial `trial` of a batch of seed `seed`; or a Python callable of the trial's state (see Trial).)")
      .def("check", &check, py::arg("grasp"),
           R"(Whether the grasp is admissible: the gripper's fingers close across a pair of the box's faces,
within the scenario's limits, clear of the table (core/grasp_admissibility.hpp). Returns a dict:
admissible, fault ("ok", or what is wrong), table_height (m, the lowest fingertip above the table).)")
      .def("project", &project, py::arg("grasp"),
           R"(A nearby admissible grasp (as the optimizer and the admissible cue project): x y z qw qx qy qz,
shape (7,). An admissible grasp comes back unchanged.)")
      .def("optimize", &optimize, py::arg("grasp") = py::none(), py::arg("local") = false,
           R"(The admissible grasp of least H at the scenario's placement, as `tovsim optimize --json`
gives it (a dict; "optimum" is None if no start reached a feasible admissible grasp).

grasp: the start, x y z qw qx qy qz (object frame, m); default the scenario's.
local: only the local descent from the start (else from it and its spread of starts).)");
}

}  // namespace tov::python
