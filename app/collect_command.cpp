// `tovsim collect DIR... --out FILE`: every trial of the haptic batches below the folders in one
// tidy table (study/collect.hpp).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "core/atomic_file.hpp"
#include "study/collect.hpp"

namespace tov {

Command addCollectCommand(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("trials.csv");
  auto traces = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("collect", "every trial of the batches below folders in one table, a row each");
  cmd->add_option("dirs", *dirs, "folders holding batches (run, sweep, reproduce, shards), searched below")->required();
  cmd->add_option("--out", *out, "the table (CSV)")->capture_default_str();
  cmd->add_option("--traces", *traces, "also every trial's haptic trace, a row per trace row, into this CSV");
  return {cmd, [dirs, out, traces] {
            return guardedCommand([&] {
              const CollectedTrials t = collectTrials(*dirs, !traces->empty());
              writeFileAtomic(*out, t.csv);
              std::cerr << "collected " << t.rows << " trials of " << t.batches << " batches into " << *out << "\n";
              if (!traces->empty()) {
                writeFileAtomic(*traces, t.traces_csv);
                std::cerr << "collected " << t.trace_rows << " trace rows into " << *traces << "\n";
              }
              return kExitOk;
            });
          }};
}

}  // namespace tov
