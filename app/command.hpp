// The tovsim subcommands, one file each (app/<name>_command.cpp): each adds its subcommand and
// options to the CLI11 app and returns what runs it. Also their shared plumbing: exit codes and
// the one-line error guard (docs/design.md section 7).
#pragma once

#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/yaml_strict.hpp"
#include "sim/mujoco_model.hpp"
#include "study/interrupt.hpp"

namespace tov {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Runs `body`, turning every input error (bad file, key, value, model) into one line on stderr
/// and exit code 2, a batch stopped by a signal into one line and 128 + the signal (130 for
/// SIGINT, 143 for SIGTERM), and any other failure into one line and exit code 1.
template <typename Body>
int guardedCommand(Body&& body) {
  try {
    return body();
  } catch (const Interrupted& e) {
    std::cerr << "tovsim: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const ConfigError& e) {
    std::cerr << "tovsim: error: " << e.what() << "\n";
  } catch (const ModelError& e) {
    std::cerr << "tovsim: error: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "tovsim: error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "tovsim: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitBadInput;
}

/// `--set key=value` (repeatable) on a command that reads scenarios: overrides of any key,
/// parsed as YAML and checked by the scenario's schema (config/scenario.hpp loadScenario).
inline void addSetOption(CLI::App* cmd, std::vector<std::string>& sets) {
  cmd->add_option("--set", sets,
                  "override a scenario key, e.g. --set haptic.cue_gains.rotation=0.05 (repeatable; the value is "
                  "YAML; the last one wins)")
      ->allow_extra_args(false);
}

/// A registered subcommand: `parsed` is set once CLI11 has chosen it, then `run` returns the
/// process exit code.
struct Command {
  CLI::App* parsed = nullptr;
  std::function<int()> run;
};

Command addEvalCommand(CLI::App& app);
Command addOptimizeCommand(CLI::App& app);
Command addSweepCommand(CLI::App& app);
Command addRunCommand(CLI::App& app);
Command addMergeCommand(CLI::App& app);
Command addCollectCommand(CLI::App& app);
Command addKeysCommand(CLI::App& app);
Command addReproduceCommand(CLI::App& app);
Command addLiveCommand(CLI::App& app);

}  // namespace tov
