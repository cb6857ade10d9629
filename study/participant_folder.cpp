#include "study/participant_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "config/yaml_strict.hpp"
#include "core/atomic_file.hpp"
#include "study/batch_folder.hpp"
#include "study/columns.hpp"
#include "study/csv.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStudyFile = "study.json";
constexpr const char* kStudyTrialsFolder = "trials";
constexpr const char* kWorkloadFolder = "workload";
constexpr const char* kSessionsFolder = "sessions";

/// The study's columns before the record's, and after the ratings.
const Columns<StudyTrial> kStudyHead = {
    field<&StudyTrial::participant>("participant", "participant"),
    field<&StudyTrial::trial>("trial", "trial"),
    field<&StudyTrial::scenario>("scenario", "scenario"),
    field<&StudyTrial::robot>("robot", "robot"),
    field<&StudyTrial::path>("path", "path"),
    {"condition", "condition", conditionCell<StudyTrial>, readCondition<StudyTrial>},
    field<&StudyTrial::practice>("practice", "practice"),
    field<&StudyTrial::repetition>("repetition", "repetition"),
};
const Columns<StudyTrial> kStudyTail = {
    field<&StudyTrial::clutch_ticks>("clutch_ticks", "clutch_ticks"),
    field<&StudyTrial::dropped_torque_ticks>("dropped_torque_ticks", "dropped_torque_ticks"),
    field<&StudyTrial::dropped_torque_peak>("dropped_torque_peak_Nm", "dropped_torque_peak"),
    field<&StudyTrial::started_at>("started_at", "started_at"),
    field<&StudyTrial::ended_at>("ended_at", "ended_at"),
    field<&StudyTrial::version>("version", "version"),
};

/// trials/<k>.json: every column of the study's record, head and tail.
const Columns<StudyTrial> kStudyRecord = [] {
  Columns<StudyTrial> c = kStudyHead;
  c.insert(c.end(), kStudyTail.begin(), kStudyTail.end());
  return c;
}();

/// `line`'s cells without those at `drop`, joined again.
std::string withoutCells(const std::string& line, const std::vector<std::size_t>& drop) {
  const std::vector<std::string> cells = csvSplit(line);
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (std::find(drop.begin(), drop.end(), i) != drop.end()) continue;
    out += (out.empty() ? "" : ",") + cells[i];
  }
  return out;
}

/// The workload cells of a row (ratings then the raw TLX; empty where none was given).
std::string workloadCells(const std::optional<Workload>& w) {
  std::ostringstream out;
  out.precision(10);
  for (int i = 0; i < kTlxScales; ++i) {
    if (i) out << ',';
    if (w) out << w->ratings[static_cast<std::size_t>(i)];
  }
  out << ',';
  if (w) out << w->raw();
  return out.str();
}

nlohmann::json statsJson(const Stats& s) { return {{"mean", s.mean}, {"std", s.std}, {"n", s.n}, {"ci95", s.ci95}}; }

/// The measured trials of each scenario, by name in order of first appearance.
std::vector<std::pair<std::string, std::vector<const DoneTrial*>>> byScenario(const std::vector<DoneTrial>& done) {
  std::vector<std::pair<std::string, std::vector<const DoneTrial*>>> out;
  for (const DoneTrial& d : done) {
    if (d.study.practice) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == d.study.scenario; });
    if (it == out.end()) it = out.insert(out.end(), {d.study.scenario, {}});
    it->second.push_back(&d);
  }
  return out;
}

/// Per condition of `trials`: each subscale's and the raw TLX's Stats over the rated trials.
nlohmann::json workloadJson(const std::vector<const DoneTrial*>& trials) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& named : kCueConditionNames) {
    std::vector<std::vector<double>> scale(kTlxScales);
    std::vector<double> raw;
    for (const DoneTrial* d : trials) {
      if (d->study.condition != named.value || !d->workload) continue;
      for (int i = 0; i < kTlxScales; ++i)
        scale[static_cast<std::size_t>(i)].push_back(d->workload->ratings[static_cast<std::size_t>(i)]);
      raw.push_back(d->workload->raw());
    }
    if (raw.empty()) continue;
    nlohmann::json c = {{"raw_tlx", statsJson(stats(raw))}};
    for (int i = 0; i < kTlxScales; ++i) c[kTlxScaleNames[i]] = statsJson(stats(scale[static_cast<std::size_t>(i)]));
    out[named.name] = c;
  }
  return out;
}

/// "m +- h" to `digits` decimals, or "-" for no values.
std::string meanCi(const Stats& s, int digits) {
  if (s.n == 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f +- %.*f", digits, s.mean, digits, s.ci95);
  return buf;
}

}  // namespace

bool isParticipantFolder(const std::string& dir) { return fs::is_regular_file(fs::path(dir) / kStudyFile); }

std::string wallClockNow() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long ms =
      static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &utc);
  char out[80];
  std::snprintf(out, sizeof out, "%s.%03ldZ", buf, ms);
  return out;
}

void ParticipantFolder::claim(const nlohmann::json& study) const {
  const fs::path dir(dir_);
  // A folder of something else (a batch, an older session) is not taken over: its files would be
  // overwritten by trials of the same names.
  std::error_code ec;
  if (!fs::exists(dir / kStudyFile) && fs::is_directory(dir) && !fs::is_empty(dir, ec))
    throw ConfigError(dir_ + ": holds files but no study.json: record a study into a new folder");
  // study.json first, so that a folder is either empty or a study's.
  const fs::path file = dir / kStudyFile;
  if (!fs::exists(file)) createFileExclusive(file.string(), study.dump(2) + "\n");  // false: another took it
  nlohmann::json held;
  try {
    held = readJsonFile(file.string());
  } catch (const std::exception&) {
    throw ConfigError(file.string() + ": unreadable; not a participant folder");
  }
  if (held != study)
    throw ConfigError(dir_ + ": holds another study (" + held.value("participant", std::string("?")) +
                      ", another schedule, overrides or scenario files): record into another folder");
  for (const char* sub : {"jobs", kStudyTrialsFolder, kWorkloadFolder, kSessionsFolder})
    fs::create_directories(dir / sub);
  for (const char* sub : {"", "jobs", kStudyTrialsFolder, kWorkloadFolder, kSessionsFolder})
    removeStaleTemporaries((dir / sub).string());
}

ParticipantFolder::Lock::~Lock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
}

ParticipantFolder::Lock ParticipantFolder::lock() const {
  const std::string file = (fs::path(dir_) / kStudyFile).string();
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ConfigError(file + ": cannot open (" + std::strerror(errno) + ")");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw ConfigError(dir_ + ": another session is recording into it");
  }
  return Lock(fd);
}

std::vector<DoneTrial> ParticipantFolder::done() const {
  std::vector<DoneTrial> out;
  const fs::path trials = fs::path(dir_) / kStudyTrialsFolder;
  if (!fs::is_directory(trials)) return out;
  const BatchFolder batch(dir_);
  for (const auto& e : fs::directory_iterator(trials)) {
    if (e.path().extension() != ".json") continue;
    DoneTrial d;
    try {
      d.study = fromJson(kStudyRecord, readJsonFile(e.path().string()));
    } catch (const std::exception&) {
      continue;  // a damaged file (a full disk) is no done trial: it is run again
    }
    const std::optional<TrialRecord> record = batch.finished({d.study.trial, d.study.condition});
    if (!record) continue;
    d.record = *record;
    d.workload = readWorkload(d.study.trial);  // damaged: unrated, the trial itself is done
    out.push_back(std::move(d));
  }
  std::sort(out.begin(), out.end(),
            [](const DoneTrial& a, const DoneTrial& b) { return a.study.trial < b.study.trial; });
  return out;
}

void ParticipantFolder::writeTrial(const StudyTrial& study, const TrialRecord& record, const HapticTrialResult& result,
                                   int joints) const {
  BatchFolder(dir_).writeTrial(record, result, joints, true);
  writeJsonFile((fs::path(dir_) / kStudyTrialsFolder / (std::to_string(study.trial) + ".json")).string(),
                toJson(kStudyRecord, study));
}

void ParticipantFolder::writeWorkload(int trial, const Workload& w) const {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < kTlxScales; ++i) j[kTlxScaleNames[i]] = w.ratings[static_cast<std::size_t>(i)];
  writeJsonFile(workloadFile(trial), j);
}

std::string ParticipantFolder::workloadFile(int trial) const {
  return (fs::path(dir_) / kWorkloadFolder / (std::to_string(trial) + ".json")).string();
}

std::optional<Workload> ParticipantFolder::readWorkload(int trial) const {
  const std::string file = workloadFile(trial);
  if (!fs::exists(file)) return std::nullopt;
  try {
    const nlohmann::json j = readJsonFile(file);
    Workload w;
    for (int i = 0; i < kTlxScales; ++i)
      w.ratings[static_cast<std::size_t>(i)] = jsonValue<double>(j.at(kTlxScaleNames[i]));
    return w;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void ParticipantFolder::writeTables(const std::vector<DoneTrial>& done) const {
  const fs::path dir(dir_);
  writeFileAtomic((dir / "trials.csv").string(), studyTrialsCsv(done));
  writeJsonFile((dir / "summary.json").string(), studySummaryJson(done));
  writeFileAtomic((dir / "report.md").string(), studyReportMarkdown(done));
}

int ParticipantFolder::newSession(const nlohmann::json& session) const {
  const fs::path dir = fs::path(dir_) / kSessionsFolder;
  fs::create_directories(dir);
  for (int n = 0;; ++n)
    if (createFileExclusive((dir / (std::to_string(n) + ".json")).string(), session.dump(2) + "\n")) return n;
}

void ParticipantFolder::writeSession(int n, const nlohmann::json& session) const {
  writeJsonFile((fs::path(dir_) / kSessionsFolder / (std::to_string(n) + ".json")).string(), session);
}

std::string studyTrialsCsv(const std::vector<DoneTrial>& done) {
  std::vector<TrialRecord> records;
  std::vector<StudyTrial> studies;
  for (const DoneTrial& d : done) {
    records.push_back(d.record);
    studies.push_back(d.study);
  }
  const std::vector<std::string> head = csvLines(csvTable(kStudyHead, studies));
  const std::vector<std::string> tail = csvLines(csvTable(kStudyTail, studies));
  const std::vector<std::string> rec = csvLines(trialsCsv(records));
  // The record's own trial and condition are the study's (its first two cells).
  const std::vector<std::size_t> drop{0, 1};
  std::string tlx_header;
  for (int i = 0; i < kTlxScales; ++i) tlx_header += std::string("tlx_") + kTlxScaleNames[i] + ",";
  tlx_header += "tlx_raw";
  std::string out = head[0] + "," + withoutCells(rec[0], drop) + "," + tlx_header + "," + tail[0] + "\n";
  for (std::size_t i = 0; i < done.size(); ++i)
    out += head[i + 1] + "," + withoutCells(rec[i + 1], drop) + "," + workloadCells(done[i].workload) + "," +
           tail[i + 1] + "\n";
  return out;
}

nlohmann::json studySummaryJson(const std::vector<DoneTrial>& done) {
  nlohmann::json out = {
      {"participant", done.empty() ? "" : done.front().study.participant},
      {"done", done.size()},
      {"practice", std::count_if(done.begin(), done.end(), [](const DoneTrial& d) { return d.study.practice; })}};
  nlohmann::json scenarios = nlohmann::json::object();
  for (const auto& [name, trials] : byScenario(done)) {
    std::vector<TrialRecord> records;
    for (const DoneTrial* d : trials) records.push_back(d->record);
    nlohmann::json s = hapticSummaryJson(records);
    s["workload"] = workloadJson(trials);
    scenarios[name] = s;
  }
  out["scenarios"] = scenarios;
  return out;
}

std::string studyReportMarkdown(const std::vector<DoneTrial>& done) {
  std::set<std::string> participants;
  for (const DoneTrial& d : done) participants.insert(d.study.participant);
  std::ostringstream out;
  if (participants.size() == 1)
    out << "# Participant " << *participants.begin() << ": measured trials (practice left out)\n\n";
  else
    out << "# " << participants.size() << " participants: measured trials (practice left out)\n\n";
  out << "Means with 95 % confidence half-widths (Student t). H: of the admissible and feasible grasps. Raw TLX: "
         "the mean of the six NASA-TLX ratings (0..100).\n\n"
      << "| scenario | condition | trials | admissible | executed | H | raw TLX |";
  for (int i = 0; i < kTlxScales; ++i) out << ' ' << kTlxScaleNames[i] << " |";
  out << "\n|---|---|---:|---:|---:|---|---|";
  for (int i = 0; i < kTlxScales; ++i) out << "---|";
  out << '\n';
  for (const auto& [name, trials] : byScenario(done))
    for (const auto& named : kCueConditionNames) {
      std::vector<double> H, raw;
      std::vector<std::vector<double>> scale(kTlxScales);
      int n = 0, admissible = 0, executed = 0;
      for (const DoneTrial* d : trials) {
        if (d->study.condition != named.value) continue;
        ++n;
        admissible += d->record.admissible;
        executed += d->record.executed;
        if (d->record.admissible && d->record.feasible) H.push_back(d->record.tov.H);
        if (!d->workload) continue;
        raw.push_back(d->workload->raw());
        for (int i = 0; i < kTlxScales; ++i)
          scale[static_cast<std::size_t>(i)].push_back(d->workload->ratings[static_cast<std::size_t>(i)]);
      }
      if (n == 0) continue;
      out << "| " << name << " | " << named.name << " | " << n << " | " << admissible << " | " << executed << " | "
          << meanCi(stats(H), 3) << " | " << meanCi(stats(raw), 1) << " |";
      for (int i = 0; i < kTlxScales; ++i) out << ' ' << meanCi(stats(scale[static_cast<std::size_t>(i)]), 1) << " |";
      out << '\n';
    }
  return out.str();
}

void mergeStudies(const std::string& out_dir, const std::vector<std::string>& dirs) {
  std::map<std::string, std::string> seen;  // participant -> folder
  for (const std::string& d : dirs) {
    if (!isParticipantFolder(d)) throw ConfigError(d + ": no study.json: not a participant folder");
    std::string participant;
    try {
      participant = readJsonFile((fs::path(d) / kStudyFile).string()).at("participant").get<std::string>();
    } catch (const std::exception&) {
      throw ConfigError((fs::path(d) / kStudyFile).string() + ": unreadable or not a study description");
    }
    if (participant.empty()) throw ConfigError(d + ": recorded without --participant: no participant to merge it as");
    if (!seen.emplace(participant, d).second)
      throw ConfigError(d + ": participant " + participant + " is in " + seen[participant] + " too");
    if (fs::exists(fs::path(out_dir) / participant))
      throw ConfigError(out_dir + ": holds participant " + participant + " already");
  }
  for (const auto& [participant, d] : seen) {
    fs::create_directories(out_dir);
    fs::copy(d, fs::path(out_dir) / participant, fs::copy_options::recursive);
  }
  // The study's report over every participant it holds now (each keeps their own).
  std::vector<DoneTrial> all;
  for (const auto& e : fs::directory_iterator(out_dir))
    if (e.is_directory() && isParticipantFolder(e.path().string()))
      for (DoneTrial& t : ParticipantFolder(e.path().string()).done()) all.push_back(std::move(t));
  writeFileAtomic((fs::path(out_dir) / "report.md").string(), studyReportMarkdown(all));
  writeJsonFile((fs::path(out_dir) / "summary.json").string(), studySummaryJson(all));
}

}  // namespace tov
