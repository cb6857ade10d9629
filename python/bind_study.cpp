// The batch functions: run a scenario's haptic batch into a folder (`tovsim run`), and read
// folders of batches back as one table (`tovsim collect`).
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "python/module.hpp"
#include "study/collect.hpp"
#include "study/data_folder.hpp"
#include "study/haptic_study.hpp"

namespace tov::python {

namespace {

py::dict run(const std::string& scenario, const std::string& out, int trials, std::uint64_t seed, int threads,
             const std::vector<std::string>& sets, bool traces, bool quiet) {
  if (trials < 1) throw py::value_error("trials: must be >= 1, got " + std::to_string(trials));
  if (threads < 0) throw py::value_error("threads: must be >= 0 (0: all cores), got " + std::to_string(threads));
  StudyArgs args;
  args.scenario = scenario;
  args.sets = sets;
  args.out_dir = out;
  args.trials = trials;
  args.seed = seed;
  args.threads = threads;
  args.traces = traces;
  args.quiet = quiet;
  StudyOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = runStudy(args);
  }
  py::dict d;
  d["folder"] = out;
  d["ran"] = outcome.ran;
  d["resumed"] = outcome.resumed;
  d["wall_seconds"] = outcome.wall_seconds;
  return d;
}

py::dict collect(const std::vector<std::string>& dirs, bool traces) {
  CollectedTrials t;
  {
    py::gil_scoped_release release;
    t = collectTrials(dirs, traces);
  }
  py::dict d;
  d["csv"] = t.csv;
  d["traces_csv"] = t.traces_csv;
  d["batches"] = t.batches;
  d["rows"] = t.rows;
  return d;
}

}  // namespace

void bindStudy(py::module_& m) {
  m.def("_run", &run, py::arg("scenario"), py::arg("out"), py::arg("trials"), py::arg("seed"), py::arg("threads"),
        py::arg("sets"), py::arg("traces"), py::arg("quiet"));
  m.def("_collect", &collect, py::arg("dirs"), py::arg("traces"));
  m.def("_data_folder", &dataFolder);
}

}  // namespace tov::python
