// tovsim: the command-line front end (docs/design.md section 7). Each subcommand lives in its own
// app/<name>_command.cpp.
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <CLI/CLI.hpp>

#include "app/command.hpp"
#include "study/data_folder.hpp"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) would kill the process by SIGXFSZ in the middle of a write.
  // Ignored, the write fails with EFBIG instead, which the atomic writers report as they report
  // a full disk: one error line, no truncated file, and a resume once the limit is lifted.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"tovsim: haptic shared-control grasping testbed (TOV cost, MuJoCo 2.2)"};
  app.set_version_flag("--version", std::string("tovsim ") + TOV_VERSION + " (MuJoCo " + mj_versionString() +
                                        "); data folder " + tov::dataFolder());
  app.require_subcommand(1);
  const std::vector<tov::Command> commands = {
      tov::addEvalCommand(app), tov::addOptimizeCommand(app),  tov::addSweepCommand(app),
      tov::addRunCommand(app),  tov::addMergeCommand(app),     tov::addCollectCommand(app),
      tov::addKeysCommand(app), tov::addReproduceCommand(app), tov::addLiveCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tovsim: error: " << e.what() << " (see tovsim --help)\n";
    return tov::kExitBadInput;
  }
  for (const tov::Command& c : commands)
    if (*c.parsed) return c.run();
  return tov::kExitBadInput;
}
