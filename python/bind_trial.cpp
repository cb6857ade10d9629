// tovsim.Trial: one haptic trial of a scenario as a steppable system (sim/haptic_trial_system.hpp),
// with the scenario's own operator or one written in Python, recorded like a batch's trials.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/object_path.hpp"
#include "python/module.hpp"
#include "python/py_scenario.hpp"
#include "sim/trial_loop.hpp"
#include "study/batch_folder.hpp"
#include "study/haptic_batch.hpp"
#include "study/haptic_results.hpp"

namespace tov::python {

namespace {

/// An operator written in Python: a callable of the trial's state (a dict) returning the hand's
/// wrench, or (wrench, buttons). Called at each haptic tick of the approach, under the GIL.
class PythonOperator final : public Operator {
 public:
  explicit PythonOperator(py::object fn) : fn_(std::move(fn)) {}

  Vec6 handWrench(const OperatorInput& in) override {
    py::dict state;
    state["t"] = in.t;
    state["dt"] = in.dt;
    state["phase"] = "approach";
    state["master_pose"] = poseArray(in.master->T_mh);
    state["master_twist"] = vectorArray(in.master->twist.data(), 6);
    state["cue_wrench"] = vectorArray(in.cue->wrench.data(), 6);
    state["grasp"] = poseArray(in.T_og);
    py::array_t<double> R({3, 3});
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) *R.mutable_data(r, c) = in.R_mo(r, c);
    state["R_mo"] = R;
    const py::object out = fn_(state);
    py::object wrench = out;
    if (py::isinstance<py::tuple>(out) && py::len(out) == 2) {
      const py::tuple t = out.cast<py::tuple>();
      wrench = t[0];
      buttons(t[1]);
    }
    const DoubleArray w = DoubleArray::ensure(wrench);
    if (!w || w.ndim() != 1 || w.shape(0) != 6)
      throw py::value_error("operator: the hand wrench must have shape (6,) (N, N m; master frame), got " +
                            (w ? "shape " + shapeText(w) : std::string(py::str(py::type::of(wrench)))));
    Vec6 v;
    for (int i = 0; i < 6; ++i) {
      v[i] = w.data()[i];
      if (!std::isfinite(v[i])) throw py::value_error("operator: the hand wrench is not finite");
    }
    return v;
  }
  OperatorState state() const override { return {-1, Pose::Identity(), false}; }

  /// The buttons pressed at the last call, emptied.
  std::vector<TrialButton> takeButtons() { return std::move(pending_); }

 private:
  py::object fn_;
  std::vector<TrialButton> pending_;

  void buttons(const py::handle& b) {
    if (b.is_none()) return;
    if (py::isinstance<py::str>(b)) {
      pending_.push_back(enumArg(kTrialButtonNames, b.cast<std::string>(), "operator: button"));
      return;
    }
    for (const py::handle& name : b) pending_.push_back(enumArg(kTrialButtonNames, py::str(name), "operator: button"));
  }
};

/// What tovsim.Trial adds to each step: a trial reset (by press or by its operator) begins again at
/// the next step, as a person at the device would; after it, the closes (the scenario operator's own
/// when it settles, the Python operator's buttons) and, every 1000 ticks, Python's signals (Ctrl-C).
class PyTrialHooks final : public OperatorCloses {
 public:
  PyTrialHooks(const Operator& op, PythonOperator* python) : OperatorCloses(op), python_(python) {}
  void beforeStep(HapticTrial& trial) override {
    if (trial.phase() == HapticPhase::kWaiting) trial.begin();
  }
  void afterStep(HapticTrial& trial) override {
    OperatorCloses::afterStep(trial);
    if (python_)
      for (TrialButton b : python_->takeButtons()) trial.press(b);
    if (++ticks_ % 1000 == 0 && PyErr_CheckSignals() != 0) throw py::error_already_set();
  }

 private:
  PythonOperator* python_;
  long ticks_ = 0;
};

class PyTrial {
 public:
  PyTrial(std::shared_ptr<PyScenario> scenario, const py::object& op, const std::string& condition, int trial,
          std::uint64_t seed)
      : scenario_(std::move(scenario)),
        ex_(scenario_->execution()),
        job_{trial, enumArg(kCueConditionNames, condition, "condition")},
        seed_(seed),
        haptic_(hapticOf(ex_, job_, seed)),
        setup_(hapticTrialSetup(ex_, haptic_)),
        cue_model_(makeTovModel(*ex_.path, haptic_.cue_tov)),
        data_(makeData(ex_.scene.model.get())) {
    if (trial < 0) throw py::value_error("trial: must be >= 0, got " + std::to_string(trial));
    if (op.is_none()) {
      op_ = makeOperator(ex_, job_, seed);
    } else {
      if (!PyCallable_Check(op.ptr())) throw py::type_error("operator: expected a callable or None");
      auto python = std::make_unique<PythonOperator>(op);
      python_ = python.get();
      op_ = std::move(python);
    }
    hooks_ = std::make_unique<PyTrialHooks>(*op_, python_);
    trial_ = std::make_unique<HapticTrial>(setup_, data_.get(), cue_model_, *op_, job_.condition);
    trial_->begin();
    rethrow();
  }

  void begin() {
    guard([&] {
      if (trial_->phase() != HapticPhase::kWaiting)
        throw py::value_error("begin: the trial is " + phase() + ", not waiting");
      trial_->begin();
    });
  }
  void step(long ticks) {
    guard([&] {
      for (long k = 0; k < ticks && !trial_->done(); ++k) {
        hooks_->beforeStep(*trial_);
        trial_->step();
        hooks_->afterStep(*trial_);
      }
    });
  }
  void run() {
    guard([&] {
      SimulatedClock clock;
      runTrialLoop(*trial_, clock, *hooks_);
    });
  }
  bool press(const std::string& button) {
    bool changed = false;
    guard([&] { changed = trial_->press(enumArg(kTrialButtonNames, button, "button")); });
    return changed;
  }
  std::string phase() const { return hapticPhaseName(trial_->phase()); }
  bool done() const { return trial_->done(); }
  double time() const {
    const HapticPhase p = trial_->phase();
    return p == HapticPhase::kWaiting || !trial_->started() ? 0.0 : trial_->loop().time();
  }
  TrialRecord record() const {
    return makeRecord(job_, trial_->result(), haptic_.execute, scenario_->scenario().costs);
  }
  py::object result() const { return fromJson(recordJson(record())); }

  /// Writes the finished trial into `dir`: a batch folder whose batch.json says what ran it.
  void save(const std::filesystem::path& path) const {
    const std::string dir = path.string();
    if (!trial_->done()) throw py::value_error("the trial is not done: run() it first");
    const BatchFolder folder(dir);
    folder.create();
    folder.claim(description());
    if (folder.finished(job_))
      throw ConfigError(dir + " holds trial " + BatchFolder::stem(job_) + " already; choose another folder or trial");
    folder.writeTrial(record(), trial_->result(), ex_.tov.chain.dof(), true);
    folder.writeTables(folder.records(), nullptr);
  }

 private:
  std::shared_ptr<PyScenario> scenario_;
  const ExecutionSetup& ex_;
  HapticJob job_;
  std::uint64_t seed_;
  HapticScenario haptic_;
  HapticTrialSetup setup_;
  TovModel cue_model_;
  MjDataPtr data_;
  std::unique_ptr<Operator> op_;
  PythonOperator* python_ = nullptr;
  std::unique_ptr<PyTrialHooks> hooks_;
  std::unique_ptr<HapticTrial> trial_;
  bool busy_ = false;      // in a step (guard)
  bool reported_ = false;  // the trial's error raised once

  static HapticScenario hapticOf(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
    if (!ex.scenario().haptic.present) throw ConfigError(ex.scenario().file + ": no 'haptic' section: no trial");
    return jobHaptic(ex, job, seed);
  }
  /// Runs `f` on the trial, then raises the error that ended the trial (a Python operator's
  /// exception comes back as itself), once. Not from inside the trial's own step: its operator
  /// (or another thread while the operator runs) must not step, press or begin it.
  template <typename F>
  void guard(F&& f) {
    if (busy_) throw std::runtime_error("the trial is being stepped: its operator cannot step, press or begin it");
    busy_ = true;
    try {
      f();
    } catch (...) {
      busy_ = false;
      throw;
    }
    busy_ = false;
    rethrow();
  }
  void rethrow() {
    if (trial_->error() && !reported_) {
      reported_ = true;
      std::rethrow_exception(trial_->error());
    }
  }
  nlohmann::json description() const {
    const Scenario& sc = scenario_->scenario();
    return {{"source", "python"}, {"scenario", std::filesystem::absolute(sc.file).lexically_normal().string()},
            {"name", sc.name},    {"overrides", scenario_->sets()},
            {"seed", seed_},      {"operator", python_ ? "python" : operatorEntry(sc.haptic.op).name}};
  }
};

}  // namespace

py::object newTrial(std::shared_ptr<PyScenario> scenario, const py::object& op, const std::string& condition, int trial,
                    std::uint64_t seed) {
  return py::cast(std::make_unique<PyTrial>(std::move(scenario), op, condition, trial, seed));
}

void bindTrial(py::module_& m) {
  py::class_<PyTrial>(m, "Trial", R"(One haptic trial of a scenario, stepped one haptic tick at a time.

Its phases: waiting, approach (one haptic tick per step), closed, executing (the next step runs
the post-grasp execution), done. The operator is the scenario's own (operator=None) or a Python
callable: at each tick of the approach it gets a dict of the trial's state, t (s), dt (s), phase,
master_pose (x y z qw qx qy qz of the handle, master frame, m), master_twist (v m/s, w rad/s,
master frame), cue_wrench (the cue felt: N, N m, master frame), grasp (the gripper's current
T_og, object frame), R_mo (the object frame in the master frame, 3 x 3); it returns the hand's
wrench on the handle (N, N m, master frame, shape (6,)), or (wrench, buttons) with buttons a
name or a list of names of close, execute, reset, quit, pressed after the tick. A reset trial
begins again at the next step. The error that ends a trial (the operator's exception, a bad
wrench) is raised once, from the call that met it. Made by Scenario.trial.)")
      .def("begin", &PyTrial::begin, "Begins the approach from waiting (after a reset; step and run do it too).")
      .def("step", &PyTrial::step, py::arg("ticks") = 1, "Steps the trial `ticks` haptic ticks (fewer if it ends).")
      .def("run", &PyTrial::run, "Steps the trial until it is done (Ctrl-C stops it, raising KeyboardInterrupt).")
      .def("press", &PyTrial::press, py::arg("button"),
           "Presses close, execute, reset or quit; returns whether it changed the trial.")
      .def_property_readonly("phase", &PyTrial::phase, "waiting, approach, closed, executing or done")
      .def_property_readonly("done", &PyTrial::done)
      .def_property_readonly("time", &PyTrial::time, "s since the approach began")
      .def("result", &PyTrial::result,
           "The trial's record (a dict: the jobs/<trial>_<condition>.json of a batch), complete once done.")
      .def("save", &PyTrial::save, py::arg("folder"),
           "Writes the finished trial into a batch folder (its record, traces, trials.csv, summary.json).");
}

}  // namespace tov::python
