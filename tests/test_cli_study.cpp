// A participant's study at the master, run as a lab would (docs/study_protocol.md): `tovsim live
// --participant --schedule` driven by the C++ reference client's simulated device and scripted
// participant (clients/), in lockstep so that every run sees the same input at the same tick. A
// session killed in the middle resumes to the same files as one that was not; the clutch makes a
// 25 cm reach on a 16 cm device; a 3-DoF device drops the cue's torque and says so; the window's
// pause and NASA-TLX screens under Xvfb.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli_live_support.hpp"
#include "test_files.hpp"

namespace {

using namespace tov::test::live;

const std::string kClient = TOVSIM_CLIENT_EXE;
const std::string kSchedule = src("tests/data/study/balanced_2x2.yaml");

/// The scripted participant of the study: the exp2 reach (the handle 16.4 cm down, 1.5x at the
/// slave: the object's top), on a Virtuose-sized simulated workspace.
std::string participantClient(int p) {
  return kClient + " --port " + std::to_string(p) +
         " --lockstep --backend sim --script reach --reach 0 0 -0.1636 --reach-time 2.5 --workspace 0.225 0.225 0.225"
         " --exit-after-silence 5";
}

std::string studyServer(int p, const fs::path& out) {
  return kExe + " live --schedule " + kSchedule + " --participant P01 --device udp:" + std::to_string(p) +
         " --lockstep --headless --duration 600 --record " + out.string();
}

/// A file's text with the wall-clock fields blanked: started_at / ended_at in JSON and as CSV
/// columns (trials.csv ends with started_at, ended_at, version).
std::string withoutWallClock(const fs::path& f) {
  std::string t = tov::test::fileText(f);
  t = std::regex_replace(t, std::regex(R"re("(started_at|ended_at)": *"[^"]*")re"), "\"$1\":\"-\"");
  if (f.filename() == "trials.csv")
    t = std::regex_replace(t, std::regex(R"re(,[0-9T:.\-]+Z,[0-9T:.\-]+Z,([^,\n]*)\n)re"), ",-,-,$1\n");
  return t;
}

/// Every file below `dir` but the sittings' log (sessions/: when each sitting ran, by nature one
/// per sitting), relative paths.
std::set<std::string> studyFiles(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel.rfind("sessions/", 0) != 0) files.insert(rel);
  }
  return files;
}

// The 2 paths x 2 conditions x 2 repetitions schedule plus a practice trial of each condition (10
// trials), run once straight through, and once killed (SIGKILL, server and client) after its fifth
// trial and run again into the same folder: the folders are the same files, byte for byte but for
// the wall-clock fields, and collect reads them.
TEST(StudyCli, AKilledSessionResumesToTheSameFilesAsAnUninterruptedOne) {
  const fs::path straight = testDir() / "straight", killed = testDir() / "killed";
  fs::remove_all(straight);
  fs::remove_all(killed);
  const Proc a = shell(studyServer(port(7), straight) + " > " + (testDir() / "a.out").string() + " & pid=$!; " +
                       participantClient(port(7)) + "; wait $pid");
  ASSERT_EQ(a.exit_code, 0) << a.out << a.err;
  const std::string a_live = tov::test::fileText(testDir() / "a.out");
  std::printf("%s%s", a.out.c_str(), a_live.c_str());
  EXPECT_NE(a_live.find("10 of 10 scheduled trials done"), std::string::npos) << a_live;

  // The first sitting, killed once trial 4 is done (its record written last), whatever it is doing.
  const Proc b1 =
      shell(studyServer(port(8), killed) + " > /dev/null 2>&1 & pid=$!; " + participantClient(port(8)) +
            " > /dev/null & cpid=$!; for i in $(seq 600); do [ -f " + (killed / "P01/trials/4.json").string() +
            " ] && break; sleep 0.01; done; kill -9 $pid $cpid; wait; ls " + (killed / "P01/trials").string());
  std::printf("killed after trials: %s", b1.out.c_str());
  ASSERT_TRUE(fs::exists(killed / "P01/trials/4.json"));
  ASSERT_FALSE(fs::exists(killed / "P01/trials/9.json"));
  const Proc b2 = shell(studyServer(port(8), killed) + " > " + (testDir() / "b.out").string() + " & pid=$!; " +
                        participantClient(port(8)) + "; wait $pid");
  ASSERT_EQ(b2.exit_code, 0) << b2.err;
  const std::string b_live = tov::test::fileText(testDir() / "b.out");
  std::printf("%s", b_live.c_str());
  EXPECT_NE(b_live.find("of 10 scheduled trials done"), std::string::npos) << b_live;

  const std::set<std::string> files = studyFiles(straight / "P01");
  EXPECT_EQ(files, studyFiles(killed / "P01"));
  EXPECT_GE(files.size(), 10u * 4);  // per trial: trace, execution, record, study record, ratings
  int compared = 0;
  for (const std::string& f : files) {
    EXPECT_EQ(withoutWallClock(straight / "P01" / f), withoutWallClock(killed / "P01" / f)) << f;
    ++compared;
  }
  std::printf("compared %d files: identical but for the wall-clock fields\n", compared);
  EXPECT_TRUE(fs::exists(killed / "P01/sessions/0.json"));
  EXPECT_TRUE(fs::exists(killed / "P01/sessions/1.json")) << "the second sitting has its own log";

  // The records: every trial once, the practice first, the ratings of the scripted participant.
  const auto rows = readCsv(killed / "P01/trials.csv");
  ASSERT_EQ(rows.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    const auto& r = rows[static_cast<std::size_t>(k)];
    EXPECT_EQ(r.at("trial"), std::to_string(k));
    EXPECT_EQ(r.at("participant"), "P01");
    EXPECT_EQ(r.at("practice"), k < 2 ? "1" : "0");
    EXPECT_EQ(num(r, "tlx_mental"), 5.0 * ((3 * k + 2) % 21)) << k;
    EXPECT_EQ(num(r, "tlx_frustration"), 5.0 * ((3 * k + 35 + 2) % 21)) << k;
    EXPECT_EQ(r.at("status"), "ok") << k << " " << r.at("reason");
  }
  const std::string summary = tov::test::fileText(killed / "P01/summary.json");
  EXPECT_NE(summary.find("\"raw_tlx\""), std::string::npos);

  const Proc c = shell(kExe + " collect " + killed.string() + " --out " + (testDir() / "collected.csv").string());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto collected = readCsv(testDir() / "collected.csv");
  ASSERT_EQ(collected.size(), 10u);
  EXPECT_EQ(collected[0].at("participant"), "P01");
  EXPECT_EQ(collected[0].at("robot"), "viper_s850");
  std::set<std::string> paths;
  for (const auto& r : collected) paths.insert(r.at("path"));
  EXPECT_EQ(paths, (std::set<std::string>{"T1", "T3"}));

  // Two participants' folders merge into one study folder; the same participant twice does not.
  const Proc m = shell(kExe + " merge " + (testDir() / "merged").string() + " " + (straight / "P01").string());
  EXPECT_EQ(m.exit_code, 0) << m.err;
  EXPECT_TRUE(fs::exists(testDir() / "merged/P01/trials.csv"));
  const Proc twice = shell(kExe + " merge " + (testDir() / "merged2").string() + " " + (straight / "P01").string() +
                           " " + (killed / "P01").string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("participant P01 is in"), std::string::npos) << twice.err;
}

// A Touch-sized device (scenarios/devices/touch.yaml: 70 x 160 x 120 mm, force only) at unit
// scale: the scripted participant reaches 25 cm along y in strokes of 15 cm, indexing with the
// clutch between them. The slave's TCP moves the 25 cm (within 1 cm: the guided cue, up to 0.8 N,
// pushes the handle off the hand's 300 N/m grip by a few mm per stroke), the handle never leaves
// the device's workspace; the recorded cue has no torque, and the session says how much it dropped.
TEST(StudyCli, TheClutchMakesA25cmReachOnA16cmDeviceThatRendersNoTorque) {
  const fs::path out = testDir() / "clutch";
  fs::remove_all(out);
  const int p = port(9);
  const Proc r =
      shell(kExe + " live " + src("scenarios/exp2_T1.yaml") +
            " --set haptic.device=" + src("scenarios/devices/touch.yaml") + " --set haptic.coupling.translation=1" +
            " --device udp:" + std::to_string(p) + " --lockstep --headless --duration 120 --record " + out.string() +
            " > " + (testDir() / "clutch.out").string() + " & pid=$!; " + kClient + " --port " + std::to_string(p) +
            " --lockstep --backend sim --script clutch-reach --reach 0 0.25 0 --stroke 0.15 --reach-time 4"
            " --workspace 0.035 0.08 0.06 --torque-channels 0 --exit-after-silence 5; wait $pid");
  const std::string live = tov::test::fileText(testDir() / "clutch.out");
  std::printf("%s%s", r.out.c_str(), live.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto trace = readCsv(out / "trace_0_guided.csv");
  ASSERT_GT(trace.size(), 100u);
  const double moved = num(trace.back(), "tcp_y_m") - num(trace.front(), "tcp_y_m");
  double master_y = 0.0, torque = 0.0, force = 0.0;
  for (const auto& row : trace) {
    master_y = std::max(master_y, std::abs(num(row, "master_y_m")));
    for (const char* c : {"cue_rx_Nm", "cue_ry_Nm", "cue_rz_Nm"}) torque = std::max(torque, std::abs(num(row, c)));
    for (const char* c : {"cue_x_N", "cue_y_N", "cue_z_N"}) force = std::max(force, std::abs(num(row, c)));
  }
  std::printf(
      "clutch: TCP moved %.4f m along y; handle within +-%.4f m along y; cue |f| up to %.3f N, |tau| %.3g N m\n", moved,
      master_y, force, torque);
  EXPECT_NEAR(moved, 0.25, 0.01);
  EXPECT_LE(master_y, 0.08 + 1e-9);
  EXPECT_GT(force, 0.0) << "the force is rendered";
  EXPECT_EQ(torque, 0.0) << "a 3-DoF device renders no torque";
  const auto trial = readCsv(out / "trials.csv");
  ASSERT_EQ(trial.size(), 1u);
  EXPECT_GT(num(trial[0], "clutch_ticks"), 500);
  EXPECT_GT(num(trial[0], "dropped_torque_ticks"), 0);
  EXPECT_GT(num(trial[0], "dropped_torque_peak_Nm"), 0.0);
  EXPECT_NE(live.find("the device renders no torque: the cue's torque was dropped at"), std::string::npos) << live;
}

// The window under Xvfb (where xvfb-run, xdotool and ImageMagick's import are installed), driven
// by its keys as a participant would: the pause screen, Enter begins the trial, C closes, R ends
// it scored, the NASA-TLX form (Right x2: mental 60; Down, Left x4: physical 30; Down x2, Right:
// performance 55), Enter records it; the next pause, Enter, C closes trial 1 and Q there ends the
// session: trial 1 is recorded, without a form (its ratings are asked first next time). Screenshots of the pause
// and of the form are left in the test folder (docs/study_pause.png and docs/study_tlx.png are
// these).
TEST(StudyCli, TheWindowsPauseAndWorkloadScreensTakeTheKeyboard) {
  if (shell("command -v xvfb-run && command -v xdotool && command -v import").exit_code != 0)
    GTEST_SKIP() << "xvfb-run, xdotool or import not installed";
  const fs::path out = testDir() / "window", shots = testDir() / "shots";
  fs::remove_all(out);
  fs::create_directories(shots);
  const fs::path script = testDir() / "window.sh";
  {
    std::ofstream f(script);
    f << kExe << " live --schedule " << src("tests/data/study/two_trials.yaml")
      << " --participant W1 --device keyboard --duration 60 --record " << out.string() << " & pid=$!\n"
      << "for i in $(seq 100); do w=$(xdotool search --name 'tovsim live' | head -1); [ -n \"$w\" ] && break; "
         "sleep 0.1; done\n"
      << "k() { xdotool key --window $w \"$@\"; sleep 0.15; }\n"
      << "sleep 1.5; import -window root " << (shots / "pause.png").string() << "\n"
      << "k Return; sleep 1.0; k c; sleep 0.5; k r; sleep 1.0\n"
      << "k Right; k Right; k Down; k Left; k Left; k Left; k Left; k Down; k Down; k Right; sleep 0.5\n"
      << "import -window root " << (shots / "tlx.png").string() << "\n"
      << "k Return; sleep 1.0; k Return; sleep 1.0; k c; sleep 0.5; k q; wait $pid\n";
  }
  const Proc r = shell("xvfb-run -a -s \"-screen 0 1280x800x24\" bash " + script.string());
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 of 2 scheduled trials done"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "W1/trials/1.json"));
  EXPECT_FALSE(fs::exists(out / "W1/workload/1.json")) << "quit in the closed phase skips the form";
  const std::string w = tov::test::fileText(out / "W1/workload/0.json");
  for (const char* kv : {"\"mental\": 60.0", "\"physical\": 30.0", "\"temporal\": 50.0", "\"performance\": 55.0",
                         "\"effort\": 50.0", "\"frustration\": 50.0"})
    EXPECT_NE(w.find(kv), std::string::npos) << kv << " in " << w;
  EXPECT_GT(fs::file_size(shots / "pause.png"), 10000u);
  EXPECT_GT(fs::file_size(shots / "tlx.png"), 10000u);
  std::printf("screenshots: %s, %s\n", (shots / "pause.png").c_str(), (shots / "tlx.png").c_str());
}

// Q in the pause ends the session at once, also before a UDP device has said a word (not the
// silent-device error a device that never speaks gets).
TEST(StudyCli, QuitInThePauseEndsTheSessionBeforeTheDeviceSpeaks) {
  if (shell("command -v xvfb-run && command -v xdotool").exit_code != 0)
    GTEST_SKIP() << "xvfb-run or xdotool not installed";
  const fs::path script = testDir() / "pause_quit.sh";
  {
    std::ofstream f(script);
    f << kExe << " live --schedule " << src("tests/data/study/two_trials.yaml")
      << " --participant W2 --device udp:" << port(5) << " --duration 30 --record "
      << (testDir() / "pause_quit").string() << " & pid=$!\n"
      << "for i in $(seq 100); do w=$(xdotool search --name 'tovsim live' | head -1); [ -n \"$w\" ] && break; "
         "sleep 0.1; done\n"
      << "sleep 1.0; xdotool key --window $w q; wait $pid\n";
  }
  const Proc r = shell("xvfb-run -a -s \"-screen 0 1280x800x24\" bash " + script.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("0 trials recorded"), std::string::npos) << r.out << r.err;
}

// Bad schedules and folders: one line and exit 2, never a crash.
TEST(StudyCli, BadSchedulesAndFoldersGiveOneLine) {
  const fs::path bad = testDir() / "bad.yaml";
  const auto one = [](const Proc& r, const std::string& text) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  const auto write = [&](const std::string& text) { std::ofstream(bad) << text; };
  const std::string live = kExe + " live --headless --device udp:0 --participant P02 --schedule " + bad.string();
  write("balanced:\n  scenarios: [" + src("scenarios/exp2_T1.yaml") +
        "]\n  conditions: [guided, sideways]\n  repetitions: 1\n");
  one(shell(live), "bad.yaml:3:");
  write("trials:\n  - {scenario: nowhere.yaml, condition: guided}\n");
  one(shell(live), "no scenario file");
  write("trials:\n  - {scenario: " + src("scenarios/exp2_T1.yaml") + ", condition: guided, repeats: 2}\n");
  one(shell(live), "unknown key 'repeats'");
  write("balanced:\n  scenarios: [" + src("scenarios/exp2_T1.yaml") + "]\n  conditions: [guided]\n  repetitions: 0\n");
  one(shell(live), "must be at least 1");
  one(shell(kExe + " live --headless --device udp:0 --schedule " + kSchedule), "--schedule needs --participant");
  one(shell(kExe + " live --headless --device udp:0 --participant '../x' --schedule " + kSchedule), "--participant");
  one(shell(kExe + " live " + src("scenarios/exp2_T1.yaml") + " --headless --device spacemouse --lockstep"),
      "--lockstep needs --device udp:PORT");

  // A participant's device that never speaks: one line and exit 1, not a session that ends quietly.
  const Proc silent = shell(kExe + " live --headless --device udp:" + std::to_string(port(6)) +
                            " --participant P04 --duration 0.3 --schedule " + kSchedule);
  EXPECT_EQ(silent.exit_code, 1) << silent.err;
  EXPECT_NE(silent.err.find("no valid packet"), std::string::npos) << silent.err;
  EXPECT_EQ(std::count(silent.err.begin(), silent.err.end(), '\n'), 1) << silent.err;
  one(shell(kExe + " live --headless --device spacemouse --participant P05 --schedule " + kSchedule),
      "nothing can give the NASA-TLX");

  // A folder that holds another study (another schedule) is refused, not overwritten.
  const fs::path out = testDir() / "other";
  fs::remove_all(out);
  fs::create_directories(out / "P03");
  std::ofstream(out / "P03/study.json") << "{\"participant\": \"P03\", \"schedule\": []}\n";
  one(shell(kExe + " live --headless --device udp:0 --duration 0.2 --participant P03 --schedule " + kSchedule +
            " --record " + out.string()),
      "holds another study");
}

}  // namespace
