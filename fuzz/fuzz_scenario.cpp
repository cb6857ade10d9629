// libFuzzer harness of the strict scenario loader: YAML text in, a scenario or one ConfigError /
// ModelError out. The text is written as scenarios/input.yaml of a private folder that mirrors the
// source tree's (bases/, devices/, operators/, ../models), so that the seeds' relative paths resolve.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "config/scenario.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

std::string inputPath() {
  namespace fs = std::filesystem;
  static const std::string path = [] {
    const fs::path root = fs::temp_directory_path() / ("tov_fuzz_scenario_" + std::to_string(::getpid()));
    fs::create_directories(root / "scenarios");
    const fs::path src(TOV_SOURCE_DIR);
    std::error_code ec;
    fs::create_directory_symlink(src / "models", root / "models", ec);
    fs::create_directory_symlink(src / "scenarios" / "devices", root / "scenarios" / "devices", ec);
    fs::create_directory_symlink(src / "scenarios" / "operators", root / "scenarios" / "operators", ec);
    fs::create_directory_symlink(src / "scenarios" / "bases", root / "scenarios" / "bases", ec);
    return (root / "scenarios" / "input.yaml").string();
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string& path = inputPath();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), size);
  try {
    const tov::Scenario sc = tov::loadScenario(path);
    tov::fuzz::requireFinite(sc.grasp, "a scenario with a non-finite grasp");
    tov::fuzz::requireFinite(sc.object.pose, "a scenario with a non-finite object pose");
  } catch (const tov::ConfigError&) {
  } catch (const tov::ModelError&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    tov::fuzz::finding(e.what());
  }
  return 0;
}
