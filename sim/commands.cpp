#include "sim/commands.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/atomic_file.hpp"
#include "sim/command_support.hpp"
#include "sim/tov_report.hpp"
#include "sim/tov_setup.hpp"

#ifndef TOV_SOURCE_DIR
#define TOV_SOURCE_DIR "."
#endif

namespace tov {

std::string defaultScenariosDir() { return std::string(TOV_SOURCE_DIR) + "/scenarios"; }

int runEval(const EvalArgs& args) {
  return guardedCommand([&] {
    const TovSetup setup = makeTovSetup(loadScenario(args.scenario));
    const Pose T_og = poseFromArray(args.grasp ? parsePose(*args.grasp, "--grasp") : setup.scenario.grasp);
    TovData data(setup.chain, setup.model);
    evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
    if (args.json)
      std::cout << evalJson(setup, data, T_og).dump(2) << "\n";
    else
      std::cout << evalText(setup, data, T_og);
    return kExitOk;
  });
}

int runReproduce(const ReproduceArgs& args) {
  return guardedCommand([&] {
    namespace fs = std::filesystem;
    const std::string dir = args.scenarios_dir.empty() ? defaultScenariosDir() : args.scenarios_dir;
    nlohmann::json summary;
    std::ostringstream csv, md;
    csv << "path,feasible,reason,H,avg_radius,joint_velocity_integral_rad,min_singular_value,"
           "min_singular_s,near_singularity\n";
    md << "# TOV of the intuitive grasp on the paper's three post-grasp paths\n\n"
       << "| path | feasible | H | mean radius | joint-velocity integral (rad) | min sigma(J) at s |\n"
       << "|---|---|---|---|---|---|\n";
    for (const char* path : {"T1", "T2", "T3"}) {
      const std::string file = (fs::path(dir) / ("exp2_" + std::string(path) + ".yaml")).string();
      const TovSetup setup = makeTovSetup(loadScenario(file));
      const Pose T_og = poseFromArray(setup.scenario.grasp);
      TovData data(setup.chain, setup.model);
      evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
      const nlohmann::json j = evalJson(setup, data, T_og);
      summary["intuitive"][path] = {{"feasible", j["feasible"]}, {"reason", j["reason"]}, {"H", j["H"]},
                                    {"grad", j["grad"]}, {"avg_radius", j["avg_radius"]},
                                    {"joint_velocity_integral", j["joint_velocity_integral"]},
                                    {"min_singular_value", j["min_singular_value"]},
                                    {"min_singular_s", j["min_singular_s"]},
                                    {"near_singularity", j["near_singularity"]}};
      auto num = [](const nlohmann::json& v) { return v.is_null() ? std::string("") : v.dump(); };
      csv << path << "," << (data.feasible ? 1 : 0) << "," << j["reason"].get<std::string>() << ","
          << num(j["H"]) << "," << num(j["avg_radius"]) << "," << num(j["joint_velocity_integral"])
          << "," << num(j["min_singular_value"]) << "," << num(j["min_singular_s"]) << ","
          << (nearSingularity(setup.model, data) ? 1 : 0) << "\n";
      char row[512];
      std::snprintf(row, sizeof row, "| %s | %s | %.4f | %.4f | %.4f | %.4f at %.2f%s |\n", path,
                    data.feasible ? "yes" : infeasibilityName(data.reason), data.H,
                    data.mean_radius, data.joint_velocity_integral, data.min_singular_value,
                    data.min_singular_sample >= 0 ? setup.model.s[data.min_singular_sample] : -1.0,
                    nearSingularity(setup.model, data) ? " (near a singularity)" : "");
      md << row;
    }
    // The same paths executed in MuJoCo (T2 with its feasible tilted grasp, see execute_T2.yaml).
    md << "\n# Post-grasp execution in MuJoCo\n\n"
       << "| path | grasped | arrived | mean joint speed (rad/s) | core's prediction | peak (rad/s) | "
          "max TCP error (mm) | max slip (mm, deg) |\n|---|---|---|---|---|---|---|---|\n";
    for (const char* path : {"T1", "T2", "T3"}) {
      RunArgs run;
      run.scenario = (fs::path(dir) / ("execute_" + std::string(path) + ".yaml")).string();
      run.out_dir = args.out_dir + "/execution/" + path;
      run.render = args.video;
      const ExecutionResult r = executeTrials(run).front();
      summary["execution"][path] = {{"refused", r.refused}, {"grasped", r.grasped}, {"arrived", r.arrived},
                                    {"reason", r.reason}, {"mean_joint_speed", r.mean_joint_speed},
                                    {"predicted_mean_joint_speed", r.predicted_mean_joint_speed},
                                    {"peak_joint_speed", r.peak_joint_speed}, {"max_tcp_error", r.max_tcp_error},
                                    {"max_slip_position", r.max_slip_position},
                                    {"max_slip_angle_deg", r.max_slip_angle_deg}};
      char row[512];
      std::snprintf(row, sizeof row, "| %s | %s | %s | %.4f | %.4f | %.3f | %.2f | %.2f, %.2f |\n", path,
                    r.grasped ? "yes" : "no", r.arrived ? "yes" : "no", r.mean_joint_speed,
                    r.predicted_mean_joint_speed, r.peak_joint_speed, 1e3 * r.max_tcp_error,
                    1e3 * r.max_slip_position, r.max_slip_angle_deg);
      md << row;
    }
    writeFileAtomic(args.out_dir + "/tov_intuitive.csv", csv.str());
    writeFileAtomic(args.out_dir + "/report.md", md.str());
    writeFileAtomic(args.out_dir + "/summary.json", summary.dump(2) + "\n");
    std::cout << md.str() << "\nwrote " << args.out_dir << "/{report.md,tov_intuitive.csv,summary.json,execution/}\n";
    return kExitOk;
  });
}

}  // namespace tov
