#include "study/collect.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "study/batch_folder.hpp"
#include "study/csv.hpp"
#include "study/grasp_search.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

/// The file describing a batch folder `d`: batch.json, or a participant folder's study.json; ""
/// for none.
fs::path description(const fs::path& d) {
  for (const char* name : {"batch.json", "study.json"})
    if (fs::is_regular_file(d / name)) return d / name;
  return {};
}

/// The batch folders at and below `dir`, sorted.
std::vector<fs::path> batchFolders(const fs::path& dir) {
  std::vector<fs::path> found;
  auto isBatch = [](const fs::path& d) { return !description(d).empty() && fs::is_regular_file(d / "trials.csv"); };
  if (isBatch(dir)) found.push_back(dir);
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_directory() && e.path().filename() != "jobs" && isBatch(e.path())) found.push_back(e.path());
  std::sort(found.begin(), found.end());
  return found;
}

/// A table's rows under one context: the cells every row shares (by column), then its own columns.
struct Block {
  std::map<std::string, std::string> context;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// A CSV file as a block (no context); errors name the file and line.
Block readCsv(const fs::path& file) {
  Block b;
  const std::vector<std::string> rows = csvLines(readFileBytes(file.string()));
  if (rows.empty()) throw ConfigError(file.string() + ": no header");
  b.columns = csvSplit(rows.front());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    b.rows.push_back(csvSplit(rows[i]));
    if (b.rows.back().size() != b.columns.size())
      throw ConfigError(file.string() + ":" + std::to_string(i + 1) + ": " + std::to_string(b.rows.back().size()) +
                        " fields under a header of " + std::to_string(b.columns.size()));
  }
  return b;
}

/// A batch folder's context cells (folder, scenario, robot, path, seed, overrides and each
/// overridden key) and its trials.
Block readBatch(const fs::path& folder, const std::string& name) {
  const fs::path file = description(folder);
  nlohmann::json batch;
  try {
    batch = readJsonFile(file.string());
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file.string() + ": not a batch description (" + e.what() + ")");
  }
  if (!batch.is_object()) throw ConfigError(file.string() + ": not a batch description");
  std::vector<std::string> sets;
  for (const auto& s : batch.value("overrides", nlohmann::json::array())) sets.push_back(s.get<std::string>());
  std::string joined;
  for (const std::string& s : sets) joined += (joined.empty() ? "" : ";") + s;
  Block b = readCsv(folder / "trials.csv");
  b.context = {{"folder", name}, {"scenario", batch.value("name", "")}, {"overrides", joined}};
  if (batch.contains("seed")) b.context["seed"] = batch["seed"].dump();  // a participant folder has none
  for (const std::string& s : sets) b.context[s.substr(0, s.find('='))] = s.substr(s.find('=') + 1);
  const std::string scenario = batch.value("scenario", "");
  if (fs::is_regular_file(scenario)) {
    const Scenario sc = loadScenario(scenario, sets);
    b.context["scenario"] = sc.name;
    b.context["robot"] = fs::path(sc.robot.model).stem().string();
    b.context["path"] = pathLabel(sc, 1, false);
  }
  return b;
}

/// The haptic trace of each trial of `batch` (folder/trace_<trial>_<condition>.csv) that was
/// written, each a block under the batch's context, its own columns led by trial and condition.
std::vector<Block> readTraces(const fs::path& folder, const Block& batch) {
  const auto column = [&](const char* name) {
    const auto it = std::find(batch.columns.begin(), batch.columns.end(), name);
    if (it == batch.columns.end()) throw ConfigError((folder / "trials.csv").string() + ": no '" + name + "' column");
    return static_cast<std::size_t>(it - batch.columns.begin());
  };
  const std::size_t trial = column("trial"), condition = column("condition");
  std::vector<Block> traces;
  for (const std::vector<std::string>& row : batch.rows) {
    const fs::path file = folder / ("trace_" + row[trial] + "_" + csvUnquote(row[condition]) + ".csv");
    if (!fs::is_regular_file(file)) continue;
    Block t = readCsv(file);
    t.context = batch.context;
    t.columns.insert(t.columns.begin(), {"trial", "condition"});
    for (std::vector<std::string>& r : t.rows) r.insert(r.begin(), {row[trial], row[condition]});
    traces.push_back(std::move(t));
  }
  return traces;
}

/// The blocks as one CSV: the columns `leading`, then every context column, then every block's own
/// columns, each in the order first seen; a cell a block does not have is empty. Context cells are
/// quoted, a block's own as they were. Adds the rows to `*rows`.
std::string unionCsv(std::vector<std::string> columns, const std::vector<Block>& blocks, int* rows) {
  auto add = [&columns](const std::string& c) {
    if (std::find(columns.begin(), columns.end(), c) == columns.end()) columns.push_back(c);
  };
  for (const Block& b : blocks)
    for (const auto& [column, value] : b.context) add(column);
  for (const Block& b : blocks)
    for (const std::string& c : b.columns) add(c);
  std::ostringstream csv;
  for (std::size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << columns[i];
  csv << '\n';
  for (const Block& b : blocks) {
    std::vector<int> own(columns.size(), -1);  // the block's column of each output column
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const auto t = std::find(b.columns.begin(), b.columns.end(), columns[i]);
      if (t != b.columns.end()) own[i] = static_cast<int>(t - b.columns.begin());
    }
    for (const std::vector<std::string>& row : b.rows) {
      for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i) csv << ',';
        if (own[i] >= 0)
          csv << row[static_cast<std::size_t>(own[i])];
        else if (const auto c = b.context.find(columns[i]); c != b.context.end())
          csv << csvQuote(c->second);
      }
      csv << '\n';
      ++*rows;
    }
  }
  return csv.str();
}

}  // namespace

CollectedTrials collectTrials(const std::vector<std::string>& dirs, bool traces) {
  std::vector<Block> batches, trace_blocks;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw ConfigError(dir + ": not a folder");
    const std::vector<fs::path> found = batchFolders(dir);
    if (found.empty()) throw ConfigError(dir + ": no batch folder (batch.json and trials.csv) in it or below it");
    for (const fs::path& f : found) {
      const fs::path below = fs::relative(f, dir);
      batches.push_back(readBatch(f, below == "." ? dir : (fs::path(dir) / below).lexically_normal().string()));
      if (traces)
        for (Block& t : readTraces(f, batches.back())) trace_blocks.push_back(std::move(t));
    }
  }
  const std::vector<std::string> leading{"folder", "scenario", "robot", "path", "seed", "overrides"};
  CollectedTrials out;
  out.batches = static_cast<int>(batches.size());
  out.csv = unionCsv(leading, batches, &out.rows);
  if (traces) out.traces_csv = unionCsv(leading, trace_blocks, &out.trace_rows);
  return out;
}

}  // namespace tov
