// `tovsim reproduce [--out DIR] [--no-video] [--trials N] [--study-trials N] [--cue-trials N] [--sweep-points N]
// [--video-fps F]`:
// every experiment of the registry into one folder (study/reproduce.hpp).
#include <memory>

#include "app/command.hpp"
#include "study/reproduce.hpp"

namespace tov {

Command addReproduceCommand(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  auto no_video = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("reproduce", "run the paper's experiments into a folder");
  cmd->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  cmd->add_option("--scenarios", args->scenarios_dir, "scenario folder (default: the data folder's, tovsim --version)");
  cmd->add_flag("--no-video", *no_video, "skip the videos");
  cmd->add_option("--trials", args->trials, "experiment 2: trials per path and condition")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--study-trials", args->study_trials, "the larger study: virtual operators per path and condition")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--cue-trials", args->cue_trials,
                  "the cue-law study: virtual operators and passive followers per path and condition")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "batch seed")->capture_default_str();
  cmd->add_option("--sweep-points", args->sweep_points,
                  "placements per axis of the scene-identification sweeps (0: 11 x 11, zoom 9 x 9)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--video-fps", args->video_config.fps,
                  "video frames per second of simulated time (fewer: a quick run)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return {cmd, [args, no_video] {
            return guardedCommand([&] {
              args->video = !*no_video;
              reproducePaper(*args);
              return kExitOk;
            });
          }};
}

}  // namespace tov
