// The tovsim command run as a user would: outputs, exit codes, one-line errors.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_files.hpp"

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

CliRun tovsim(const std::string& args, const std::string& exe = TOVSIM_EXE) {
  namespace fs = std::filesystem;
  static int counter = 0;
  // One folder per test process: ctest runs the tests of this binary in parallel processes.
  const fs::path dir = fs::temp_directory_path() / ("tov_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / ("out" + std::to_string(counter) + ".txt")).string();
  const std::string err = (dir / ("err" + std::to_string(counter++) + ".txt")).string();
  const std::string cmd = exe + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream o(out), e(err);
  std::stringstream so, se;
  so << o.rdbuf();
  se << e.rdbuf();
  r.out = so.str();
  r.err = se.str();
  return r;
}

std::string scenario(const std::string& name) { return std::string(TOV_SOURCE_DIR) + "/scenarios/" + name; }

/// No NaN or infinity anywhere in a JSON document.
void expectAllFinite(const nlohmann::json& j, const std::string& where = "") {
  if (j.is_number_float()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  }
  if (j.is_structured())
    for (auto it = j.begin(); it != j.end(); ++it)
      expectAllFinite(*it, where + "/" + (j.is_object() ? it.key() : std::string("#")));
}

TEST(Cli, EvalJsonHasEveryKeyOfTheDesign) {
  const CliRun r = tovsim("eval " + scenario("exp2_T1.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"H", "grad", "grasp", "feasible", "reason", "mean_radius", "joint_velocity_integral",
                          "min_singular_value", "robot", "samples"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["grad"].size(), 6u);
  EXPECT_EQ(j["grasp"].size(), 7u);
  EXPECT_EQ(j["robot"]["base_pose"].size(), 7u);
  EXPECT_EQ(j["robot"]["tcp_in_flange"].size(), 7u);
  ASSERT_EQ(j["samples"].size(), 100u);
  for (const char* key : {"s", "q", "object_pose", "gripper_pose", "h"})
    EXPECT_TRUE(j["samples"][0].contains(key)) << key;
  EXPECT_EQ(j["samples"][0]["q"].size(), 6u);
  EXPECT_TRUE(j.contains("near_singularity"));
  expectAllFinite(j);
}

TEST(Cli, EvalTextSaysWhetherThePathNearsASingularity) {
  const CliRun clear = tovsim("eval " + scenario("exp2_T1.yaml"));
  ASSERT_EQ(clear.exit_code, 0) << clear.err;
  EXPECT_NE(clear.out.find("H = "), std::string::npos) << clear.out;
  EXPECT_NE(clear.out.find("clear of singularities"), std::string::npos) << clear.out;
  // On T2 a grasp tilted 27 deg about the object's y axis is feasible but skirts the wrist
  // singularity.
  const CliRun near =
      tovsim("eval " + scenario("execute_T2.yaml") + " --grasp \"0 0 0 0.2334453638559 0 0.9723699203977 0\"");
  ASSERT_EQ(near.exit_code, 0) << near.err;
  EXPECT_NE(near.out.find("NEARS A SINGULARITY"), std::string::npos) << near.out;
}

TEST(Cli, IntuitiveGraspOnT2IsReportedInfeasibleWithItsReason) {
  // The box at docs/design.md's default place (execute_T2.yaml), the intuitive grasp.
  const CliRun r = tovsim("eval " + scenario("execute_T2.yaml") + " --grasp \"0 0 0 0 0 1 0\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_EQ(j["reason"], "joint_limit");
  EXPECT_TRUE(j["H"].is_null());
  EXPECT_FALSE(j["near_singularity"].get<bool>());
  EXPECT_NE(j["reason_detail"].get<std::string>().find("q5"), std::string::npos);
  expectAllFinite(j);
}

TEST(Cli, UnreachableGraspIsAValidAnswer) {
  const CliRun r = tovsim("eval " + scenario("exp2_T1.yaml") + " --grasp \"0 0 1.5 0 0 1 0\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_NE(j["reason"].get<std::string>(), "ok");
  EXPECT_TRUE(j["H"].is_null());
  expectAllFinite(j);
}

void expectOneLineError(const CliRun& r) {
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "exactly one line: " << r.err;
  EXPECT_EQ(r.err.rfind("tovsim: error: ", 0), 0u) << r.err;
}

TEST(Cli, MalformedInputIsOneLineAndExitTwo) {
  expectOneLineError(tovsim("eval /no/such/file.yaml"));
  expectOneLineError(tovsim("eval " + scenario("exp2_T1.yaml") + " --grasp \"0 0 0 1 0 0\""));
  expectOneLineError(tovsim("eval " + scenario("exp2_T1.yaml") + " --grasp \"0 0 0 2 0 0 0\""));
  expectOneLineError(tovsim("eval " + scenario("exp2_T1.yaml") + " --grasp \"0 0 zero 1 0 0 0\""));
  expectOneLineError(tovsim("eval"));
  expectOneLineError(tovsim("frobnicate"));
  expectOneLineError(tovsim("eval " + scenario("exp2_T1.yaml") + " --no-such-flag"));
}

/// A scenario in the temporary folder that is the shipped scenario `name` (its base) with `extra`
/// added. Returns its path.
std::string scenarioCopy(const std::string& name, const std::string& copy, const std::string& extra) {
  const std::string file = (std::filesystem::temp_directory_path() / copy).string();
  std::ofstream(file) << "base: " << scenario(name) << "\n" << extra;
  return file;
}

TEST(Cli, BadScenarioNamesFileLineColumn) {
  const std::string file = scenarioCopy("execute_T1.yaml", "tov_cli_bad.yaml", "colour: red\n");
  const CliRun r = tovsim("eval " + file);
  expectOneLineError(r);
  EXPECT_NE(r.err.find(file + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown key 'colour'"), std::string::npos) << r.err;
}

TEST(Cli, HelpListsTheSubcommands) {
  const CliRun r = tovsim("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("eval"), std::string::npos);
  EXPECT_NE(r.out.find("reproduce"), std::string::npos);
}

/// Every .csv file under `dir`, relative path -> bytes.
/// Every regular file below `dir` by its relative path, as bytes; timing.json (this run's wall
/// clock) and the figures' PDFs (matplotlib stamps their creation date) left out.
std::map<std::string, std::string> resultFiles(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "timing.json" || e.path().extension() == ".pdf") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    files[std::filesystem::relative(e.path(), dir).string()] = s.str();
  }
  return files;
}

/// The trial records of reproduce's pool written so far below `dir`: every batch's jobs/ but
/// that of experiment 1, which runs before the pool.
int poolRecords(const std::filesystem::path& dir) {
  int n = 0;
  std::error_code ec;
  for (std::filesystem::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::filesystem::path& p = it->path();
    n += p.extension() == ".json" && p.parent_path().filename() == "jobs" &&
         p.parent_path().parent_path() != dir / "exp1";
  }
  return n;
}

/// What a quick reproduce run wrote into `out`: the summary's parts, the figures, the report's
/// sections and the scene identification.
void expectReproduceResults(const std::string& out) {
  std::ifstream in(out + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* p : {"T1", "T2", "T3"}) {
    EXPECT_TRUE(j["intuitive"].contains(p)) << p;
    EXPECT_TRUE(j["execution"][p]["arrived"].get<bool>()) << p;
    for (const char* key : {"H_reduction_pct", "jointvel_reduction_pct"}) {
      EXPECT_TRUE(j["exp2"][p].contains(key)) << p << " " << key;
      EXPECT_TRUE(j["study"][p].contains(key)) << p << " " << key;
      EXPECT_TRUE(j["panda_study"][p].contains(key)) << p << " " << key;
    }
    EXPECT_EQ(j["panda_study"][p]["conditions"]["guided"]["trials"], 3);
    EXPECT_EQ(j["exp2"][p]["conditions"]["guided"]["trials"], 2);
    EXPECT_EQ(j["study"][p]["conditions"]["unguided"]["trials"], 3);
    for (const char* sub : {"cues", "cues_passive"})
      for (const char* c : {"unguided", "guided_raw", "guided_admissible", "guided_effort"})
        EXPECT_EQ(j[sub][p]["conditions"][c]["trials"], 2) << sub << " " << p << " " << c;
  }
  EXPECT_LT(j["exp1"]["H_end"].get<double>(), j["exp1"]["H_start"].get<double>());
  expectAllFinite(j);
  for (const char* f :
       {"fig2_planar_line", "fig3_planar_arc", "fig4_exp1", "fig5_exp2", "fig6_grasps", "ablation_gradient", "cues"})
    for (const char* ext : {".png", ".pdf"})
      EXPECT_TRUE(std::filesystem::exists(out + "/figures/" + f + ext)) << f << ext;
  std::ifstream report_in(out + "/report.md");
  std::stringstream report;
  report << report_in.rdbuf();
  EXPECT_NE(report.str().find("| path | H reduction % | mean joint speed reduction % | paper's numbers"),
            std::string::npos);
  EXPECT_NE(report.str().find("figures/fig5_exp2.png"), std::string::npos);
  EXPECT_NE(report.str().find("| path | robot | H unguided | H guided | H reduction % |"), std::string::npos);
  EXPECT_NE(report.str().find("| path | condition | passive follower: admissible end |"), std::string::npos);
  // The scene identification: both sweeps, the criterion's ranking, the maps and the section.
  for (const char* sub : {"coarse", "zoom"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/sweep/" + sub + "/identify.csv")) << sub;
    EXPECT_TRUE(std::filesystem::exists(out + "/sweep/" + sub + "/figures/sweep_T2m90.png")) << sub;
  }
  EXPECT_NE(report.str().find("## Identifying the paper's scene"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/figures/fig6_paper.png"));
  for (const char* p : {"T1", "T2", "T3"}) EXPECT_GT(j["optimum"][p]["reduction_H_pct"].get<double>(), 0.0) << p;
}

/// summary.json carries the paper's numbers (section VI-B), and renders/plot_figures.py takes them
/// from there: other numbers in their place come out in the report drawn again.
void expectThePapersNumbersFromTheSummary(const std::string& out) {
  nlohmann::json j = nlohmann::json::parse(tov::test::fileText(out + "/summary.json"));
  const nlohmann::json paper = {
      {"T1", {{"H_reduction_pct", 40}, {"jointvel_reduction_pct", 25}, {"trials", 6}}},
      {"T2", {{"H_reduction_pct", 87}, {"jointvel_reduction_pct", 63}, {"trials", 6}}},
      {"T3", {{"H_reduction_pct", 0}, {"jointvel_reduction_pct", 0}, {"trials", 6}, {"note", "about 0"}}}};
  for (const char* p : {"T1", "T2", "T3"}) EXPECT_EQ(j["exp2"][p]["paper"], paper[p]) << p;
  const std::string report = tov::test::fileText(out + "/report.md");
  for (const char* shown :
       {"| 40 / 25 |", "| 87 / 63 |", "| about 0 |", "| about 0 / about 0 |", "(the paper's six)", "(paper 40 / 25)",
        "(paper 87 / 63)", "(paper about 0)", "the paper's people 87 %", "came from six trials"})
    EXPECT_NE(report.find(shown), std::string::npos) << shown;

  j["exp2"]["T1"]["paper"] = {{"H_reduction_pct", 41}, {"jointvel_reduction_pct", 26}, {"trials", 5}};
  j["exp2"]["T2"]["paper"]["H_reduction_pct"] = 88;
  j["exp2"]["T3"]["paper"]["note"] = "nil";
  j["exp2"]["T3"]["paper"]["trials"] = 4;
  std::ofstream(out + "/summary.json") << j.dump(2) << "\n";
  const std::string cmd = "/usr/bin/python3 " + std::string(TOV_SOURCE_DIR) + "/renders/plot_figures.py " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string again = tov::test::fileText(out + "/report.md");
  for (const char* shown : {"| 41 / 26 |", "| 88 / 63 |", "| nil |", "| nil / nil |", "(the paper's five)",
                            "(paper 41 / 26)", "(paper nil)", "the paper's people 88 %", "came from four trials"})
    EXPECT_NE(again.find(shown), std::string::npos) << shown;
  for (const char* gone : {"| 40 / 25 |", "87 / 63", "about 0", "paper's six"})
    EXPECT_EQ(again.find(gone), std::string::npos) << gone;
}

TEST(Cli, ReproduceWritesEveryResultAndAKilledRunResumesToTheSameBytes) {
  // Small sizes keep the test quick; the default run is 6 and 100 trials per path and condition.
  // Per process: another checkout's tests may run this test at the same time.
  const auto base = std::filesystem::temp_directory_path() / ("tov_cli_reproduce_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  const std::string sizes =
      "reproduce --no-video --trials 2 --study-trials 3 --cue-trials 2 --sweep-points 3 --threads 2 --out ";
  const CliRun whole = tovsim(sizes + (base / "a").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  // The same run killed by SIGKILL in the middle of its pool of trials, as a crash would end it,
  // then run again: it resumes the finished trials and ends with the same bytes.
  const std::filesystem::path cut = base / "b";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = std::string("exec ") + TOVSIM_EXE + " " + sizes + cut.string() + " >/dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int k = 0; k < 12000 && poolRecords(cut) < 6; ++k) ::usleep(10000);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  const int kept = poolRecords(cut);
  ASSERT_GE(kept, 6);
  EXPECT_FALSE(std::filesystem::exists(cut / "summary.json"));
  const CliRun resumed = tovsim(sizes + cut.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  std::smatch said;
  ASSERT_TRUE(std::regex_search(resumed.err, said, std::regex("reproduce: (\\d+) of (\\d+) trials resumed")))
      << resumed.err;
  EXPECT_GE(std::stoi(said[1]), kept) << resumed.err;  // a record may land between the count and the kill
  EXPECT_LT(std::stoi(said[1]), std::stoi(said[2])) << resumed.err;
  const auto a = resultFiles(base / "a"), b = resultFiles(cut);
  EXPECT_GT(a.size(), 100u);
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_EQ(bytes, b.at(name)) << name;
  }
  for (const auto& [name, bytes] : b) EXPECT_TRUE(a.count(name)) << "only in the resumed run: " << name;

  const std::string out = (base / "a").string();
  expectReproduceResults(out);
  expectThePapersNumbersFromTheSummary(out);
  // collect: one row per trial run, counted from the batches' summaries (trials x conditions): the
  // pool's and experiment 1's, which runs outside the pool.
  long expected = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    if (e.path().filename() == "batch.json") {
      const auto summary = nlohmann::json::parse(tov::test::fileText(e.path().parent_path() / "summary.json"));
      expected += summary["trials"].get<long>() * static_cast<long>(summary["conditions"].size());
    }
  EXPECT_GE(expected, std::stol(said[2]));
  const std::string table = (base / "trials.csv").string();
  const CliRun collected = tovsim("collect " + out + " --out " + table);
  ASSERT_EQ(collected.exit_code, 0) << collected.err;
  EXPECT_NE(collected.err.find("collected " + std::to_string(expected) + " trials"), std::string::npos)
      << collected.err;
  const std::string rows = tov::test::fileText(table);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), expected + 1);
  std::filesystem::remove_all(base);
}

}  // namespace

namespace {

TEST(Cli, ReproduceWhoseFiguresFailSaysSoOnceAndKeepsTheResults) {
  // An installed layout (bin/tovsim, share/tovsim/...) whose figure script fails at once: the
  // run still completes its experiments, ends non-zero with one line naming the script, and keeps
  // every result; no figure process is left behind.
  namespace fs = std::filesystem;
  const fs::path prefix = fs::temp_directory_path() / ("tov_cli_figures_fail_" + std::to_string(::getpid()));
  fs::remove_all(prefix);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "tovsim" / "renders");
  fs::copy_file(TOVSIM_EXE, prefix / "bin" / "tovsim");
  for (const char* data : {"scenarios", "models"})
    fs::copy(fs::path(TOV_SOURCE_DIR) / data, prefix / "share" / "tovsim" / data, fs::copy_options::recursive);
  std::ofstream(prefix / "share" / "tovsim" / "renders" / "plot_figures.py")
      << "import sys\nprint('plot: broken on purpose', file=sys.stderr)\nsys.exit(1)\n";
  const std::string out = (prefix / "out").string();
  const CliRun r =
      tovsim("reproduce --no-video --trials 1 --study-trials 1 --cue-trials 1 --sweep-points 2 --out " + out,
             (prefix / "bin" / "tovsim").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("tovsim: error: figures: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("plot_figures.py"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("failed (results are in " + out + ")"), std::string::npos) << r.err;
  for (const char* kept : {"summary.json", "tov_intuitive.csv", "study/T1/trials.csv", "panda_study/T3/trials.csv"})
    EXPECT_TRUE(fs::exists(fs::path(out) / kept)) << kept;
  EXPECT_FALSE(fs::exists(fs::path(out) / ".scene_summary.json"));
  // "[/]": the pattern does not match the shell that runs pgrep.
  EXPECT_NE(std::system(("pgrep -f '[/]" + (prefix / "share").string().substr(1) + "' >/dev/null").c_str()), 0)
      << "a figure process outlived the run";
  fs::remove_all(prefix);
}

TEST(CliRun, ExecutionWritesTrialsSummaryAndTrace) {
  const std::string out = (std::filesystem::temp_directory_path() / "tov_cli_run").string();
  std::filesystem::remove_all(out);
  const CliRun r = tovsim("run " + scenario("execute_T1.yaml") + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream trials(out + "/trials.csv");
  std::string header, row;
  std::getline(trials, header);
  std::getline(trials, row);
  EXPECT_NE(header.find("mean_joint_speed_rad_s"), std::string::npos) << header;
  EXPECT_NE(header.find("max_slip_position_m"), std::string::npos) << header;
  EXPECT_EQ(row.rfind("0,0,1,1,\"ok\"", 0), 0u) << row;
  std::ifstream in(out + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["trials"].size(), 1u);
  EXPECT_TRUE(j["trials"][0]["arrived"].get<bool>());
  expectAllFinite(j);
  EXPECT_TRUE(std::filesystem::file_size(out + "/trace_0.csv") > 1000);
}

TEST(CliRun, InfeasibleGraspIsRefusedWithTheReason) {
  const std::string out = (std::filesystem::temp_directory_path() / "tov_cli_run_refused").string();
  const CliRun r = tovsim("run " + scenario("execute_T2.yaml") + " --grasp \"0 0 0 0 0 1 0\" --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["trials"][0]["refused"].get<bool>());
  EXPECT_NE(j["trials"][0]["reason"].get<std::string>().find("joint_limit"), std::string::npos);
}

TEST(CliRun, ScenarioWithoutExecutionIsAnError) {
  expectOneLineError(tovsim("run " + scenario("fig2_planar_line.yaml") + " --out /tmp/tov_cli_run_bad"));
}

}  // namespace

namespace tov {
namespace {

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliRun, HapticTrialsGiveByteIdenticalCsvsWithOneAndTwoThreads) {
  const auto base = std::filesystem::temp_directory_path() / "tov_cli_haptic_threads";
  std::filesystem::remove_all(base);
  for (const char* threads : {"1", "2"}) {
    const CliRun r = tovsim("run " + scenario("exp2_T1.yaml") + " --trials 1 --seed 5 --threads " + threads +
                            " --out " + (base / threads).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(base / "1")) {
    if (entry.path().extension() != ".csv") continue;
    const auto other = base / "2" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(other)) << other;
    EXPECT_EQ(fileBytes(entry.path()), fileBytes(other)) << entry.path().filename();
    ++compared;
  }
  // trials.csv, and per condition (guided, unguided) a haptic trace and an execution trace.
  EXPECT_EQ(compared, 5);
  const nlohmann::json summary = nlohmann::json::parse(fileBytes(base / "1" / "summary.json"));
  EXPECT_EQ(summary["conditions"]["guided"]["trials"], 1);
  EXPECT_EQ(summary["conditions"]["unguided"]["trials"], 1);
}

TEST(CliRun, ExecutionTwiceWritesTheSameFilesWithTheWallTimesInTiming) {
  // Per process: another checkout's tests may run this test at the same time.
  const auto base = std::filesystem::temp_directory_path() / ("tov_cli_run_twice_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  for (const char* run : {"a", "b"}) {
    const CliRun r = tovsim("run " + scenario("execute_T1.yaml") + " --trials 2 --out " + (base / run).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* f : {"trials.csv", "summary.json", "trace_0.csv", "trace_1.csv"})
    EXPECT_EQ(fileBytes(base / "a" / f), fileBytes(base / "b" / f)) << f;
  const nlohmann::json summary = nlohmann::json::parse(fileBytes(base / "a" / "summary.json"));
  ASSERT_EQ(summary["trials"].size(), 2u);
  for (const nlohmann::json& t : summary["trials"]) EXPECT_FALSE(t.contains("wall_time")) << t.dump();
  const nlohmann::json timing = nlohmann::json::parse(fileBytes(base / "a" / "timing.json"));
  EXPECT_GT(timing["wall_s"].get<double>(), 0.0);
  ASSERT_EQ(timing["trial_wall_s"].size(), 2u);
  for (const nlohmann::json& w : timing["trial_wall_s"]) {
    EXPECT_GT(w.get<double>(), 0.0);
    EXPECT_LE(w.get<double>(), timing["wall_s"].get<double>());
  }
  std::filesystem::remove_all(base);
}

TEST(CliSweep, OneAndTwoThreadsGiveTheSameCsv) {
  const auto base = std::filesystem::temp_directory_path() / ("tov_cli_sweep_threads_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  for (const char* threads : {"1", "2"}) {
    const CliRun r = tovsim("sweep " + scenario("exp2_T2.yaml") + " --both-signs T2 --x 0.5:0.7:3 --y -0.3:-0.1:2" +
                            " --threads " + threads + " --out " + (base / threads).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string one = fileBytes(base / "1" / "sweep.csv");
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 13);  // the header and 6 placements x 2 paths
  EXPECT_EQ(one, fileBytes(base / "2" / "sweep.csv"));
  std::filesystem::remove_all(base);
}

// The main job's pool with its videos on two workers, as a user runs it, at small sizes: run by
// the ThreadSanitizer build (the tsan test preset), where any report fails tovsim.
TEST(CliThreads, ReproduceWithVideosOnTwoThreads) {
  const auto base = std::filesystem::temp_directory_path() / ("tov_cli_reproduce_videos_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  const CliRun r =
      tovsim("reproduce --trials 1 --study-trials 1 --cue-trials 1 --sweep-points 2 --video-fps 4 --threads 2 --out " +
             base.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* path : {"T1", "T2", "T3"})
    for (const char* condition : {"unguided", "guided"}) {
      const auto video = base / "videos" / path / ("trial_0_" + std::string(condition) + ".mp4");
      EXPECT_GT(std::filesystem::exists(video) ? std::filesystem::file_size(video) : 0u, 10000u) << video;
    }
  EXPECT_EQ(nlohmann::json::parse(fileBytes(base / "summary.json"))["settings"]["video_fps"], 4.0);
  std::filesystem::remove_all(base);
}

/// Runs `tovsim run` and fails the test on a non-zero exit.
void runOk(const std::string& args) {
  const CliRun r = tovsim("run " + args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

TEST(CliBatch, ShardedAndMergedEqualsUnsharded) {
  const auto base = std::filesystem::temp_directory_path() / "tov_cli_shards";
  std::filesystem::remove_all(base);
  const std::string common = scenario("exp2_T3.yaml") + " --trials 3 --seed 4 --threads 2";
  runOk(common + " --out " + (base / "all").string());
  for (int k = 0; k < 2; ++k)
    runOk(common + " --shard " + std::to_string(k) + "/2 --out " + (base / ("shard" + std::to_string(k))).string());
  const CliRun m = tovsim("merge " + (base / "merged").string() + " " + (base / "shard0").string() + " " +
                          (base / "shard1").string());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  for (const char* f : {"trials.csv", "summary.json", "batch.json", "trace_2_guided.csv"})
    EXPECT_EQ(fileBytes(base / "all" / f), fileBytes(base / "merged" / f)) << f;
  // A shard alone, or twice, does not merge.
  expectOneLineError(tovsim("merge " + (base / "bad").string() + " " + (base / "shard0").string()));
  expectOneLineError(
      tovsim("merge " + (base / "bad").string() + " " + (base / "shard0").string() + " " + (base / "shard0").string()));
  expectOneLineError(tovsim("run " + common + " --shard 2/2 --out " + (base / "x").string()));
}

TEST(CliBatch, AnInterruptedBatchResumesWithoutRedoingFinishedTrials) {
  const auto base = std::filesystem::temp_directory_path() / "tov_cli_resume";
  std::filesystem::remove_all(base);
  const std::string common = scenario("exp2_T3.yaml") + " --trials 3 --seed 2 --threads 1";
  runOk(common + " --out " + (base / "whole").string());
  // Killed (SIGKILL, no chance to tidy up) part-way through: as soon as its first record is on
  // disk (polled every 10 ms, for 30 s at most), whatever the machine's speed.
  const std::string cut = (base / "cut").string();
  std::system(("sh -c '" + std::string(TOVSIM_EXE) + " run " + common + " --out " + cut +
               " > /dev/null 2>&1 & pid=$!; n=0; until ls " + cut +
               "/jobs/*.json > /dev/null 2>&1 || [ $n -ge 3000 ];"
               " do sleep 0.01; n=$((n + 1)); done; kill -9 $pid; wait $pid' > /dev/null 2>&1")
                  .c_str());
  int finished = 0;
  if (std::filesystem::exists(base / "cut" / "jobs"))
    for (const auto& e : std::filesystem::directory_iterator(base / "cut" / "jobs"))
      finished += e.path().extension() == ".json";
  ASSERT_GT(finished, 0) << "nothing finished in 30 s";
  ASSERT_LT(finished, 6) << "everything finished before the kill";
  EXPECT_FALSE(std::filesystem::exists(base / "cut" / "trials.csv"));
  const CliRun r = tovsim("run " + common + " --out " + cut);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming: " + std::to_string(finished) + " of 6"), std::string::npos) << r.err;
  EXPECT_EQ(fileBytes(base / "whole" / "trials.csv"), fileBytes(base / "cut" / "trials.csv"));
  EXPECT_EQ(fileBytes(base / "whole" / "summary.json"), fileBytes(base / "cut" / "summary.json"));
  // A different batch into the same folder is refused, not mixed in.
  expectOneLineError(tovsim("run " + scenario("exp2_T3.yaml") + " --trials 3 --seed 3 --out " + cut));
}

TEST(CliSet, OverridesReachTheTrialsAreRecordedAndGuardTheBatch) {
  const auto base = std::filesystem::temp_directory_path() / "tov_cli_set";
  std::filesystem::remove_all(base);
  // A bad key and a bad value: one line each, naming the option and the key.
  const CliRun key = tovsim("eval " + scenario("exp2_T1.yaml") + " --set tov.sampels=3");
  expectOneLineError(key);
  EXPECT_NE(key.err.find("--set tov.sampels=3: unknown key 'tov.sampels'"), std::string::npos) << key.err;
  const CliRun value = tovsim("run " + scenario("exp2_T1.yaml") + " --set haptic.human.yield.rate_rotation=-1");
  expectOneLineError(value);
  EXPECT_NE(value.err.find("'yield.rate_rotation' = -1 is out of range"), std::string::npos) << value.err;
  // eval under an override gives what a scenario file stating the key gives.
  const std::string stated = scenarioCopy("exp2_T1.yaml", "tov_cli_set_stated.yaml", "tov:\n  samples: 41\n");
  const CliRun from_file = tovsim("eval " + stated + " --json");
  const CliRun from_set = tovsim("eval " + scenario("exp2_T1.yaml") + " --set tov.samples=41 --json");
  ASSERT_EQ(from_set.exit_code, 0) << from_set.err;
  EXPECT_EQ(from_file.out, from_set.out);
  EXPECT_NE(from_set.out, tovsim("eval " + scenario("exp2_T1.yaml") + " --json").out);
  // A batch records its overrides; a resume under other overrides is refused.
  const std::string common =
      scenario("exp2_T3.yaml") + " --trials 1 --threads 1 --no-traces --out " + (base / "b").string();
  runOk(common + " --set haptic.human.yield.rate_translation=0.03");
  const std::string batch = fileBytes(base / "b" / "batch.json");
  EXPECT_NE(batch.find("haptic.human.yield.rate_translation=0.03"), std::string::npos) << batch;
  runOk(common + " --set haptic.human.yield.rate_translation=0.03");  // the same batch: it resumes
  expectOneLineError(tovsim("run " + common + " --set haptic.human.yield.rate_translation=0.04"));
  expectOneLineError(tovsim("run " + common));
}

/// Every file below `dir` but timing.json (wall times), by path relative to it, with its bytes.
std::map<std::string, std::string> filesBelow(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "timing.json")
      files[std::filesystem::relative(e.path(), dir).string()] = fileBytes(e.path());
  return files;
}

TEST(CliSweep, AKeySweepInterruptedAndResumedWritesTheSameBytes) {
  // 2 keys x 3 values: nine batches and their index; killed (SIGKILL) once the fourth point has a
  // finished trial, then run again.
  const auto base = std::filesystem::temp_directory_path() / "tov_cli_key_sweep";
  std::filesystem::remove_all(base);
  const std::string common = scenario("exp2_T3.yaml") + " --trials 2 --seed 3 --threads 1" +
                             " --sweep haptic.cue_gains.rotation=0.01,0.02,0.04" +
                             " --sweep haptic.human.yield.rate_translation=0.01,0.02,0.03";
  runOk(common + " --out " + (base / "whole").string());
  const std::string cut = (base / "cut").string();
  const std::string fourth = cut + "/haptic.cue_gains.rotation=0.02,haptic.human.yield.rate_translation=0.01";
  std::system(("sh -c '" + std::string(TOVSIM_EXE) + " run " + common + " --out " + cut +
               " > /dev/null 2>&1 & pid=$!; n=0; until ls \"" + fourth +
               "\"/jobs/*.json > /dev/null 2>&1 || [ $n -ge 3000 ];"
               " do sleep 0.01; n=$((n + 1)); done; kill -9 $pid; wait $pid' > /dev/null 2>&1")
                  .c_str());
  ASSERT_TRUE(std::filesystem::exists(fourth + "/jobs")) << "the fourth point did not start in 30 s";
  EXPECT_FALSE(
      std::filesystem::exists(cut + "/haptic.cue_gains.rotation=0.04,haptic.human.yield.rate_translation=0.03"))
      << "everything finished before the kill";
  const CliRun r = tovsim("run " + common + " --out " + cut);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + cut + "/index.csv (9 points)"), std::string::npos) << r.err;
  const auto whole = filesBelow(base / "whole"), resumed = filesBelow(cut);
  EXPECT_GT(whole.size(),
            1u + 9u * 7u);  // the index; per point batch.json, trials.csv, summary.json, 4 records, traces
  ASSERT_EQ(whole.size(), resumed.size());
  for (const auto& [path, bytes] : whole) {
    ASSERT_TRUE(resumed.count(path)) << path;
    EXPECT_EQ(bytes, resumed.at(path)) << path;
  }
  // collect: 9 points x 2 trials x 2 conditions, each row with its point's values in the key columns.
  const std::string table = (base / "trials.csv").string(), traces = (base / "traces.csv").string();
  ASSERT_EQ(tovsim("collect " + (base / "whole").string() + " --out " + table + " --traces " + traces).exit_code, 0);
  long trace_rows = 0;  // the rows of every trace file, against the long table's
  for (const auto& e : std::filesystem::recursive_directory_iterator(base / "whole"))
    if (e.path().filename().string().rfind("trace_", 0) == 0) {
      const std::string text = fileBytes(e.path());
      trace_rows += std::count(text.begin(), text.end(), '\n') - 1;
    }
  const std::string long_table = fileBytes(traces);
  EXPECT_GT(trace_rows, 36 * 10);
  EXPECT_EQ(std::count(long_table.begin(), long_table.end(), '\n'), trace_rows + 1);
  EXPECT_EQ(long_table.rfind("folder,scenario,robot,path,seed,overrides,haptic.cue_gains.rotation,"
                             "haptic.human.yield.rate_translation,trial,condition,t_s,",
                             0),
            0u);
  std::istringstream rows(fileBytes(table));
  std::string header, row;
  std::getline(rows, header);
  EXPECT_EQ(header.rfind("folder,scenario,robot,path,seed,overrides,haptic.cue_gains.rotation,"
                         "haptic.human.yield.rate_translation,trial,condition,",
                         0),
            0u)
      << header;
  int n = 0;
  while (std::getline(rows, row)) {
    ++n;
    const std::smatch m = [&] {
      std::smatch s;
      std::regex_search(row, s,
                        std::regex("rotation=([0-9.]+),haptic.human.yield.rate_translation=([0-9.]+)\",\"exp2_T3\","
                                   "\"viper_s850\",\"T3\",\"3\",\"[^\"]*\",\"([0-9.]+)\",\"([0-9.]+)\","));
      return s;
    }();
    ASSERT_EQ(m.size(), 5u) << row;
    EXPECT_EQ(m[1], m[3]) << row;
    EXPECT_EQ(m[2], m[4]) << row;
  }
  EXPECT_EQ(n, 36);
  std::filesystem::remove_all(base);
}

TEST(CliBatch, AnInfeasibleTrialIsMarkedFailedAndTheBatchFinishes) {
  // T2 with the box where docs/design.md puts it (x = 0.60): the unguided person's top-down grasp
  // takes q5 past its limit, so the robot cannot execute it.
  const std::string file = scenarioCopy("exp2_handpicked_T2.yaml", "tov_cli_t2_far.yaml",
                                        "object:\n  pose: [0.60, -0.10, 0.025, 1, 0, 0, 0]\n"
                                        "haptic:\n  conditions: [unguided]\n");
  const auto out = std::filesystem::temp_directory_path() / "tov_cli_failed";
  std::filesystem::remove_all(out);
  runOk(file + " --trials 2 --out " + out.string());
  const std::string csv = fileBytes(out / "trials.csv");
  EXPECT_NE(csv.find(",unguided,failed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("joint_limit"), std::string::npos) << csv;
  const nlohmann::json s = nlohmann::json::parse(fileBytes(out / "summary.json"));
  EXPECT_EQ(s["conditions"]["unguided"]["trials"], 2);
  EXPECT_GE(s["conditions"]["unguided"]["failed"].get<int>(), 1);
  EXPECT_EQ(s["conditions"]["unguided"]["errors"], 0);
}

TEST(CliSearch, OptimizeJsonIsAdmissibleAndBelowTheStart) {
  const CliRun r = tovsim("optimize " + scenario("exp2_T1.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  expectAllFinite(j);
  EXPECT_TRUE(j["optimum"]["admissible"].get<bool>());
  EXPECT_LT(j["optimum"]["H"].get<double>(), j["start"]["H"].get<double>());
  EXPECT_GT(j["reduction_H_pct"].get<double>(), 0.0);
  // The local descent alone ends no lower than the search with the spread of starts.
  const CliRun l = tovsim("optimize " + scenario("exp2_T1.yaml") + " --local --json");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const nlohmann::json jl = nlohmann::json::parse(l.out);
  EXPECT_EQ(jl["starts"], 1);
  EXPECT_TRUE(jl["optimum"]["admissible"].get<bool>());
  EXPECT_GE(jl["optimum"]["H"].get<double>(), j["optimum"]["H"].get<double>() - 1e-9);
}

TEST(CliSearch, SweepCsvHasNoNanAndBadInputIsOneLine) {
  const auto out = std::filesystem::temp_directory_path() / ("tov_cli_sweep_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  // A corner of the reach, where some placements are out of reach: empty cells, never nan.
  const CliRun r = tovsim("sweep " + scenario("exp2_T2.yaml") +
                          " --both-signs T2 --x 0.70:0.85:2 --y -0.30:0.20:2 "
                          "--threads 2 --out " +
                          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 8/8"), std::string::npos) << r.err;
  const std::string csv = fileBytes(out / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(csv.find(bad), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"T2-90\""), std::string::npos);
  EXPECT_NE(csv.find("\"T2+90\""), std::string::npos);
  const std::string s = scenario("exp2_T1.yaml");
  const std::string o = " --out " + out.string();
  for (const std::string& args :
       {"sweep " + s + " --x 0.3:0.5" + o, "sweep " + s + " --y 0.5:0.3:3" + o, "sweep " + s + " --x 0.3:0.5:0" + o,
        "sweep " + s + " --yaw abc" + o, "sweep " + s + " --both-signs T2" + o, "sweep " + s + " --threads -1" + o,
        "sweep " + s + " --no-such-flag" + o, "sweep " + s + " --optimum some" + o,
        "sweep " + s + " --optimum all --no-optimum" + o, "sweep /no/such.yaml" + o,
        "optimize " + s + " --grasp \"0 0 0 2 0 0 0\"", "optimize " + s + " --bad",
        std::string("optimize /no/such.yaml")})
    expectOneLineError(tovsim(args));
}

}  // namespace
}  // namespace tov
