#include "study/haptic_study.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include <unistd.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/atomic_file.hpp"
#include "renders/trial_video.hpp"
#include "study/execution_batch.hpp"
#include "study/interrupt.hpp"
#include "study/job_pool.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

std::string jobStem(const HapticJob& job) { return std::to_string(job.trial) + "_" + conditionName(job.condition); }

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// FNV-1a 64 of the bytes of the files a batch reads (the scenario, its bases, its device and
/// operator files: Scenario::files), as hex: an edit of any of them makes a different batch.
std::string contentHash(const Scenario& sc) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const std::string& f : sc.files) {
    for (unsigned char c : readText(f)) h = (h ^ c) * 0x100000001b3ull;
    h = (h ^ 0xff) * 0x100000001b3ull;  // file separator
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json batchJson(const Scenario& sc, const StudyArgs& args) {
  nlohmann::json conditions = nlohmann::json::array();
  for (CueCondition c : sc.haptic.conditions) conditions.push_back(conditionName(c));
  return {{"scenario", fs::absolute(args.scenario).lexically_normal().string()},
          {"content_hash", contentHash(sc)},
          {"traces", args.traces},
          {"name", sc.name},
          {"seed", args.seed},
          {"trials", args.trials},
          {"conditions", conditions},
          {"shard", {args.shard_index, args.shard_count}}};
}

/// The batch description without the shard (what all shards of one batch share).
nlohmann::json withoutShard(nlohmann::json j) {
  j.erase("shard");
  return j;
}

/// Job order: trial-major, conditions in the scenario's order.
void sortRecords(std::vector<TrialRecord>& records, const nlohmann::json& conditions) {
  auto rank = [&](CueCondition c) {
    for (size_t i = 0; i < conditions.size(); ++i)
      if (conditions[i].get<std::string>() == conditionName(c)) return static_cast<int>(i);
    return 99;
  };
  std::sort(records.begin(), records.end(), [&](const TrialRecord& a, const TrialRecord& b) {
    return a.trial != b.trial ? a.trial < b.trial : rank(a.condition) < rank(b.condition);
  });
}

nlohmann::json summaryFor(const std::vector<TrialRecord>& records, const nlohmann::json& batch) {
  nlohmann::json summary = hapticSummaryJson(records);
  summary["scenario"] = batch["name"];
  summary["seed"] = batch["seed"];
  summary["trials"] = batch["trials"];
  return summary;
}

std::string duration(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

}  // namespace

void parseShard(const std::string& text, const std::string& what, int& index, int& count) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    size_t a = 0, b = 0;
    index = std::stoi(text.substr(0, slash), &a);
    count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw ConfigError(what + ": expected K/N (shard K of N, 0 <= K < N), got '" + text + "'");
  }
  if (count < 1 || index < 0 || index >= count) throw ConfigError(what + ": need 0 <= K < N, got '" + text + "'");
}

namespace {

/// One batch being run: its setup, its folder, the jobs still to run and the records so far.
struct Batch {
  StudyArgs args;
  std::unique_ptr<ExecutionSetup> ex;
  TovModel cue_model;
  nlohmann::json batch;
  fs::path out;
  std::vector<HapticJob> todo;
  std::vector<size_t> todo_slot;  ///< todo[t]'s place in `records`
  std::vector<TrialRecord> records;
  StudyOutcome outcome;
  size_t finished = 0;
  std::chrono::steady_clock::time_point start;
};

/// Loads the batch's scenario (without traces if it skips them) and the cue's TOV model.
std::unique_ptr<Batch> loadBatch(const StudyArgs& args) {
  if (args.trials < 1) throw ConfigError("--trials must be at least 1");
  Scenario loaded = loadScenario(args.scenario);
  if (!args.traces) {
    loaded.haptic.loop.trace_every = 0;
    loaded.execution.config.trace_every = 0;
  }
  auto b = std::make_unique<Batch>();
  b->args = args;
  b->ex = std::make_unique<ExecutionSetup>(makeExecutionSetup(loaded));
  const Scenario& sc = b->ex->scenario();
  if (!sc.haptic.present) throw ConfigError(sc.file + ": no 'haptic' section: no haptic trials to run");
  b->cue_model = makeTovModel(*b->ex->path, sc.haptic.cue_tov);
  b->start = std::chrono::steady_clock::now();
  b->batch = batchJson(sc, args);
  b->out = args.out_dir;
  return b;
}

/// Claims the folder for the batch b.batch describes, or checks that it holds that batch already
/// (a rerun resumes it). Throws ConfigError if it holds another.
void claimFolder(const Batch& b) {
  const fs::path batch_file = b.out / "batch.json";
  // Claimed exclusively (a temporary hard-linked into place: link() fails if the name exists), so
  // two runs started into one folder at once cannot both take it for a new batch.
  fs::create_directories(b.out);
  const fs::path claim = b.out / ("batch.json.tmp." + std::to_string(::getpid()) + ".claim");
  writeFileAtomic(claim.string(), b.batch.dump(2) + "\n");
  const bool claimed = ::link(claim.c_str(), batch_file.c_str()) == 0;
  const int link_error = errno;
  fs::remove(claim);
  if (claimed) return;
  if (link_error != EEXIST)
    throw std::runtime_error(batch_file.string() + ": cannot create (" + std::strerror(link_error) + ")");
  nlohmann::json existing;
  try {
    existing = nlohmann::json::parse(readText(batch_file));
  } catch (const std::exception&) {
    throw ConfigError(batch_file.string() + ": unreadable; remove it or choose another --out");
  }
  if (existing != b.batch)
    throw ConfigError(b.args.out_dir + " holds another batch (" + existing.dump() +
                      "); choose another --out or remove it");
}

/// This shard's jobs: those with a record in jobs/ are loaded (resumed), the others are to run.
void planJobs(Batch& b) {
  // A run killed mid-write (SIGKILL, a crash) leaves its temporaries: not results, so not kept.
  removeStaleTemporaries(b.out.string());
  removeStaleTemporaries((b.out / "jobs").string());
  std::vector<HapticJob> mine;
  for (const HapticJob& job : hapticJobs(b.ex->scenario(), b.args.trials))
    if (job.trial % b.args.shard_count == b.args.shard_index) mine.push_back(job);
  b.records.resize(mine.size());
  for (size_t i = 0; i < mine.size(); ++i) {
    const fs::path f = b.out / "jobs" / (jobStem(mine[i]) + ".json");
    if (fs::exists(f)) {
      try {
        b.records[i] = recordFromJson(nlohmann::json::parse(readText(f)));
        ++b.outcome.resumed;
        continue;
      } catch (const std::exception&) {
        // A damaged record (cannot happen with atomic writes, but a disk can fill): redo it.
      }
    }
    b.todo.push_back(mine[i]);
    b.todo_slot.push_back(i);
  }
  if (b.outcome.resumed > 0 && !b.args.quiet)
    std::cerr << "resuming: " << b.outcome.resumed << " of " << mine.size() << " trials already done\n";
}

/// Runs job t of the batch in `d` (with its video, for a rendered batch); never throws.
HapticTrialResult runBatchJob(const Batch& b, mjData* d, size_t t) {
  const HapticJob& job = b.todo[t];
  if (!b.args.render) return runHapticJob(*b.ex, d, b.cue_model, job, b.args.seed);
  try {  // the video (ffmpeg, the GL context) can fail too
    TrialVideo renderer(b.ex->scene, b.args.out_dir + "/trial_" + jobStem(job), hapticOverlays(*b.ex->path),
                        b.args.video);
    HapticTrialResult r =
        runHapticJob(*b.ex, d, b.cue_model, job, b.args.seed,
                     [&](const mjData* dd, double time, const Cue& cue) { renderer.observe(dd, time, cue); });
    renderer.finish(d);
    return r;
  } catch (const std::exception& e) {
    return failedTrial(job.condition, e.what());
  }
}

/// Writes a finished job's traces and record (serialised by the caller) and reports progress.
void recordJob(Batch& b, size_t t, HapticTrialResult& r, double seconds) {
  const HapticJob& job = b.todo[t];
  const std::string stem = jobStem(job);
  if (b.args.traces) writeFileAtomic((b.out / ("trace_" + stem + ".csv")).string(), hapticTraceCsv(r.trace));
  if (b.args.traces && !r.execution_trace.empty())
    writeFileAtomic((b.out / ("execution_" + stem + ".csv")).string(),
                    traceCsv(r.execution_trace, b.ex->scene.chain.dof()));
  TrialRecord rec = makeRecord(job, r, b.ex->scenario().haptic.execute);
  // The traces are on disk: do not keep them in memory for the rest of a large batch.
  std::vector<HapticTraceRow>().swap(r.trace);
  std::vector<TraceRow>().swap(r.execution_trace);
  writeFileAtomic((b.out / "jobs" / (stem + ".json")).string(), recordJson(rec).dump() + "\n");
  b.records[b.todo_slot[t]] = std::move(rec);
  ++b.finished;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - b.start).count();
  if (b.finished == b.todo.size()) b.outcome.wall_seconds = elapsed;
  if (!b.args.quiet) {
    const double rate = b.finished / std::max(elapsed, 1e-9);
    std::cerr << "[" << b.finished << "/" << b.todo.size() << "] trial " << job.trial << " "
              << conditionName(job.condition) << ": " << r.reason << ", H "
              << (r.feasible ? std::to_string(r.H) : std::string("-")) << " (" << seconds << " s) | " << rate
              << " trials/s, ETA " << duration((b.todo.size() - b.finished) / rate) << "\n";
  }
}

/// trials.csv and summary.json of a batch (`batch`: its batch.json) from its records.
void writeTables(const fs::path& out, const std::vector<TrialRecord>& records, const nlohmann::json& batch) {
  writeFileAtomic((out / "trials.csv").string(), trialsCsv(records));
  writeFileAtomic((out / "summary.json").string(), summaryFor(records, batch).dump(2) + "\n");
}

/// timing.json: this run's wall time on `threads` threads, the trials run and resumed, and the
/// approach time simulated in all the records.
void writeTiming(const Batch& b, int threads) {
  double simulated = 0.0;
  for (const TrialRecord& r : b.records) simulated += r.approach_time;
  const nlohmann::json timing = {{"wall_s", b.outcome.wall_seconds},
                                 {"threads", threads},
                                 {"ran", b.outcome.ran},
                                 {"resumed", b.outcome.resumed},
                                 {"approach_simulated_s", simulated}};
  writeFileAtomic((b.out / "timing.json").string(), timing.dump(2) + "\n");
}

/// Runs the batches' jobs through one pool of `threads` threads (0: all cores); returns the
/// threads used. The rendered jobs (the longest) start first and run one at a time beside the
/// others (runJobPoolWithSolos says why). On SIGINT / SIGTERM the trials under way finish, no
/// new one starts, and Interrupted is thrown.
int runJobs(const std::vector<std::unique_ptr<Batch>>& batches, int threads) {
  std::vector<std::pair<size_t, size_t>> jobs;  // (batch, job)
  std::vector<bool> rendered;
  for (size_t b = 0; b < batches.size(); ++b)
    for (size_t t = 0; t < batches[b]->todo.size(); ++t) {
      jobs.emplace_back(b, t);
      rendered.push_back(batches[b]->args.render);
    }
  const int n = resolveThreads(threads, jobs.size());
  // One mjData per worker and batch (each batch has its own model), made on first use.
  std::vector<std::vector<MjDataPtr>> data(static_cast<size_t>(n));
  for (auto& per_worker : data) per_worker.resize(batches.size());
  std::mutex record_mutex;
  const BatchSignals signals;  // SIGINT / SIGTERM: finish the trials under way, take no new one
  runJobPoolWithSolos(
      rendered, n,
      [&](size_t j, int w) {
        Batch& b = *batches[jobs[j].first];
        MjDataPtr& d = data[static_cast<size_t>(w)][jobs[j].first];
        if (!d) d = makeData(b.ex->scene.model.get());
        const auto t0 = std::chrono::steady_clock::now();
        HapticTrialResult r = runBatchJob(b, d.get(), jobs[j].second);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(record_mutex);
        recordJob(b, jobs[j].second, r, seconds);
      },
      [] { return stopSignal() != 0; });
  if (const int signo = stopSignal()) {
    size_t finished = 0;
    for (const auto& b : batches) finished += b->finished;
    std::string folders;
    for (const auto& b : batches) folders += (folders.empty() ? "" : ", ") + b->args.out_dir;
    throw Interrupted(signo, std::string(signo == SIGINT ? "SIGINT" : "SIGTERM") + ": stopped after " +
                                 std::to_string(finished) + " of " + std::to_string(jobs.size()) +
                                 " trials, each kept in its folder's jobs/ (" + folders +
                                 "); run the same command again to resume");
  }
  return n;
}

/// The finished batch's tables and timing, reported on stderr unless quiet.
StudyOutcome closeBatch(Batch& b, int threads) {
  StudyOutcome& outcome = b.outcome;
  outcome.ran = static_cast<int>(b.todo.size());
  outcome.records = b.records;
  writeTables(b.out, b.records, b.batch);
  writeTiming(b, threads);
  if (!b.args.quiet)
    std::cerr << "wrote " << b.args.out_dir << "/{trials.csv,summary.json,trace_*,jobs/} (" << outcome.ran << " run, "
              << outcome.resumed << " resumed) in " << outcome.wall_seconds << " s\n";
  return outcome;
}

}  // namespace

std::vector<StudyOutcome> runStudies(const std::vector<StudyArgs>& studies, int threads) {
  std::vector<std::unique_ptr<Batch>> batches;
  for (const StudyArgs& args : studies) {
    batches.push_back(loadBatch(args));
    claimFolder(*batches.back());
    planJobs(*batches.back());
  }
  const int n = runJobs(batches, threads);
  std::vector<StudyOutcome> outcomes;
  for (auto& b : batches) outcomes.push_back(closeBatch(*b, n));
  return outcomes;
}

StudyOutcome runStudy(const StudyArgs& args) { return runStudies({args}, args.threads).front(); }

void mergeStudies(const std::string& out_dir, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw ConfigError("merge: no shard folders given");
  if (fs::exists(fs::path(out_dir) / "batch.json"))
    throw ConfigError(out_dir + " already holds a batch; merge into a new folder");
  fs::create_directories(out_dir);
  nlohmann::json common;
  int count = -1;
  std::set<int> shards;
  std::vector<TrialRecord> records;
  const fs::path out(out_dir);
  for (const std::string& dir : shard_dirs) {
    const fs::path batch_file = fs::path(dir) / "batch.json";
    if (!fs::exists(batch_file)) throw ConfigError(dir + ": no batch.json: not a batch folder");
    if (fs::exists(out) && fs::equivalent(out, dir))
      throw ConfigError(dir + ": merge into a new folder, not a shard's");
    nlohmann::json b;
    int k = 0, n = 0;
    try {
      b = nlohmann::json::parse(readText(batch_file));
      k = b.at("shard").at(0).get<int>();
      n = b.at("shard").at(1).get<int>();
      b.at("trials").get<int>();
      b.at("conditions").size();
    } catch (const std::exception&) {
      throw ConfigError(batch_file.string() + ": unreadable or not a batch description");
    }
    if (common.is_null())
      common = withoutShard(b);
    else if (withoutShard(b) != common)
      throw ConfigError(dir + ": a shard of another batch");
    if (count >= 0 && n != count) throw ConfigError(dir + ": shard count " + std::to_string(n) + " differs");
    count = n;
    if (!shards.insert(k).second) throw ConfigError(dir + ": shard " + std::to_string(k) + " given twice");
    if (fs::exists(fs::path(dir) / "jobs"))
      for (const auto& entry : fs::directory_iterator(fs::path(dir) / "jobs")) {
        if (entry.path().extension() != ".json") continue;
        TrialRecord rec;
        try {
          rec = recordFromJson(nlohmann::json::parse(readText(entry.path())));
        } catch (const std::exception& e) {
          throw ConfigError(entry.path().string() + ": " + e.what());
        }
        if (rec.trial < 0 || rec.trial >= common["trials"].get<int>() || rec.trial % n != k)
          throw ConfigError(entry.path().string() + ": trial " + std::to_string(rec.trial) +
                            " does not belong to shard " + std::to_string(k) + "/" + std::to_string(n));
        records.push_back(rec);
        fs::create_directories(out / "jobs");
        fs::copy_file(entry.path(), out / "jobs" / entry.path().filename(), fs::copy_options::overwrite_existing);
      }
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() &&
          (name.rfind("trace_", 0) == 0 || name.rfind("execution_", 0) == 0 || name.rfind("trial_", 0) == 0))
        fs::copy_file(entry.path(), out / name, fs::copy_options::overwrite_existing);
    }
  }
  if (static_cast<int>(shards.size()) != count)
    throw ConfigError("merge: " + std::to_string(shards.size()) + " of " + std::to_string(count) + " shards given");
  const int expected = common["trials"].get<int>() * static_cast<int>(common["conditions"].size());
  if (static_cast<int>(records.size()) != expected)
    throw ConfigError("merge: " + std::to_string(records.size()) + " of " + std::to_string(expected) +
                      " trials finished; rerun the unfinished shards (they resume)");
  sortRecords(records, common["conditions"]);
  for (size_t i = 1; i < records.size(); ++i)
    if (records[i].trial == records[i - 1].trial && records[i].condition == records[i - 1].condition)
      throw ConfigError("merge: trial " + std::to_string(records[i].trial) + " " + conditionName(records[i].condition) +
                        " appears twice");
  nlohmann::json batch = common;
  batch["shard"] = {0, 1};
  writeFileAtomic((out / "batch.json").string(), batch.dump(2) + "\n");
  writeTables(out, records, batch);
}

}  // namespace tov
