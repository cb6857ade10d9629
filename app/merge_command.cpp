// `tovsim merge OUT SHARD...`: joins the shard folders of one haptic batch (study/batch_folder.hpp),
// or participant folders into one study folder (study/participant_folder.hpp).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "study/batch_folder.hpp"
#include "study/participant_folder.hpp"

namespace tov {

Command addMergeCommand(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  auto shards = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd =
      app.add_subcommand("merge", "join the shard folders of one haptic batch, or participants' folders into a study");
  cmd->add_option("out", *out, "output folder")->required();
  cmd->add_option("shards", *shards, "the shard folders (tovsim run --shard K/N --out ...), or participant folders")
      ->required();
  return {cmd, [out, shards] {
            return guardedCommand([&] {
              if (isParticipantFolder(shards->front())) {
                mergeStudies(*out, *shards);
                std::cerr << "merged " << shards->size() << " participants into " << *out << "\n";
                return kExitOk;
              }
              mergeShards(*out, *shards);
              std::cerr << "merged " << shards->size() << " shards into " << *out << "\n";
              return kExitOk;
            });
          }};
}

}  // namespace tov
