#include "study/experiment_paper.hpp"

#include <stdexcept>
#include <string>

namespace tov {

nlohmann::json paperJson(std::string_view path) {
  for (const PaperExperiment2& p : kPaperExperiment2) {
    if (p.path != path) continue;
    nlohmann::json j = {{"H_reduction_pct", p.H_reduction_pct},
                        {"jointvel_reduction_pct", p.joint_speed_reduction_pct},
                        {"trials", kPaperTrials}};
    if (!p.note.empty()) j["note"] = std::string(p.note);
    return j;
  }
  throw std::out_of_range("the paper has no path '" + std::string(path) + "'");
}

}  // namespace tov
