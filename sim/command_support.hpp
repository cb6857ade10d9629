// Shared plumbing of the tovsim subcommands: exit codes and the one-line error guard.
#pragma once

#include <iostream>
#include <stdexcept>

#include "sim/interrupt.hpp"
#include "sim/mujoco_model.hpp"
#include "sim/yaml_strict.hpp"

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

}  // namespace tov
