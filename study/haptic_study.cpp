#include "study/haptic_study.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "renders/trial_video.hpp"
#include "study/batch_folder.hpp"
#include "study/interrupt.hpp"
#include "study/job_pool.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

/// FNV-1a 64 of the bytes of the files a batch reads (the scenario, its bases, its device and
/// operator files: Scenario::files), then of its overrides, as hex: an edit of any of them, or
/// another --set, makes a different batch.
std::string contentHash(const Scenario& sc) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto add = [&h](const auto& bytes) {
    for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
    h = (h ^ 0xff) * 0x100000001b3ull;  // separator
  };
  for (const std::string& f : sc.files) add(readFileBytes(f));
  for (const std::string& set : sc.overrides) add(set);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json batchJson(const Scenario& sc, const StudyArgs& args) {
  nlohmann::json conditions = nlohmann::json::array();
  for (CueCondition c : sc.haptic.conditions) conditions.push_back(conditionName(c));
  nlohmann::json batch = {{"scenario", fs::absolute(args.scenario).lexically_normal().string()},
                          {"content_hash", contentHash(sc)},
                          {"traces", args.traces},
                          {"name", sc.name},
                          {"seed", args.seed},
                          {"trials", args.trials},
                          {"conditions", conditions},
                          {"shard", {args.shard_index, args.shard_count}}};
  if (!sc.overrides.empty()) batch["overrides"] = sc.overrides;  // absent without: older folders still resume
  return batch;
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
  BatchFolder folder{""};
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
  Scenario loaded = loadScenario(args.scenario, args.sets);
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
  b->folder = BatchFolder(args.out_dir);
  return b;
}

/// This shard's jobs: those with a record in jobs/ are loaded (resumed), the others are to run.
void planJobs(Batch& b) {
  b.folder.removeStaleTemporaries();
  std::vector<HapticJob> mine;
  for (const HapticJob& job : hapticJobs(b.ex->scenario(), b.args.trials))
    if (job.trial % b.args.shard_count == b.args.shard_index) mine.push_back(job);
  b.records.resize(mine.size());
  for (size_t i = 0; i < mine.size(); ++i) {
    if (std::optional<TrialRecord> done = b.folder.finished(mine[i])) {
      b.records[i] = std::move(*done);
      ++b.outcome.resumed;
      continue;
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
    TrialVideo renderer(b.ex->scene, b.folder.videoStem(job), hapticOverlays(*b.ex->path), b.args.video);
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
  TrialRecord rec = makeRecord(job, r, b.ex->scenario().haptic.execute, b.ex->scenario().costs);
  b.folder.writeTrial(rec, r, b.ex->scene.chain.dof(), b.args.traces);
  // The traces are on disk: do not keep them in memory for the rest of a large batch.
  std::vector<HapticTraceRow>().swap(r.trace);
  std::vector<TraceRow>().swap(r.execution_trace);
  b.records[b.todo_slot[t]] = std::move(rec);
  ++b.finished;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - b.start).count();
  if (b.finished == b.todo.size()) b.outcome.wall_seconds = elapsed;
  if (!b.args.quiet) {
    const double rate = b.finished / std::max(elapsed, 1e-9);
    std::cerr << "[" << b.finished << "/" << b.todo.size() << "] trial " << job.trial << " "
              << conditionName(job.condition) << ": " << r.reason << ", H "
              << (r.feasible ? std::to_string(r.tov.H) : std::string("-")) << " (" << seconds << " s) | " << rate
              << " trials/s, ETA " << duration((b.todo.size() - b.finished) / rate) << "\n";
  }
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
  b.folder.writeTiming(timing);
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
  b.folder.writeTables(b.records, b.batch);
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
    batches.back()->folder.claim(batches.back()->batch);
    planJobs(*batches.back());
  }
  const int n = runJobs(batches, threads);
  std::vector<StudyOutcome> outcomes;
  for (auto& b : batches) outcomes.push_back(closeBatch(*b, n));
  return outcomes;
}

StudyOutcome runStudy(const StudyArgs& args) { return runStudies({args}, args.threads).front(); }

}  // namespace tov
