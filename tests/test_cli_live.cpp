// `tovsim live --headless --device udp:PORT` driven by scripts/live_client.py, as a user with a
// real master would run it (docs/live_protocol.md): the watchdog, the agreement of a replayed
// scripted reach with `tovsim run`, malformed datagrams, and the one-line errors.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_live_support.hpp"
#include "test_files.hpp"

namespace {

using namespace tov::test::live;

/// The scripted reach of live_scripted_T1.yaml run by `tovsim run`: the reference (its trace is
/// what the client replays).
const fs::path& reference() {
  static const fs::path dir = [] {
    const fs::path d = testDir() / "reference";
    fs::remove_all(d);
    const Proc r = shell(kExe + " run " + src("scenarios/live_scripted_T1.yaml") + " --threads 1 --out " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

// The client replays the reference reach and stops sending at 1.5 s, mid-approach (the slave moving
// at about 9 cm/s). Within the 50 ms watchdog plus 30 ms (a tick, the client's own 1 ms loop, and the
// stalls of up to 23 ms seen on this loaded 2-core machine) the wrench it receives is zero and stays
// so; the
// loop holds the master twist at zero from the trip on, and the slave stops: within 2 mm of where it
// was at the trip (its tracking lag), and moving less than 0.1 mm from 0.2 s after the trip on.
TEST(LiveCli, WatchdogZeroesTheForceAndHoldsTheSlave) {
  const fs::path out = testDir() / "watchdog";
  fs::remove_all(out);
  Proc live;
  const Proc client =
      liveWithClient(src("scenarios/live_scripted_T1.yaml") + " --headless --device udp:" + std::to_string(port(0)) +
                         " --duration 3 --record " + out.string(),
                     "--port " + std::to_string(port(0)) + " --stop-at 1.5 --listen-until 2.4 replay " +
                         (reference() / "trace_0_guided.csv").string(),
                     live);
  std::printf("%s%s", client.out.c_str(), live.out.c_str());
  ASSERT_EQ(client.exit_code, 0) << client.out << client.err << live.err;
  ASSERT_EQ(live.exit_code, 0) << live.err;
  const double client_ms = number(client.out, R"(\(([0-9.]+) ms after\), 0 non-zero)");
  EXPECT_GE(client_ms, 50.0);
  EXPECT_LE(client_ms, 80.0);
  // The trip of the stop is the last one (a stall of the machine can silence the client earlier: the
  // watchdog then trips too, rightly, and the loop goes on when packets come back).
  const bool several = live.out.find("last trip at") != std::string::npos;
  const std::string which = several ? "last" : "first";
  const double trip_t = number(live.out, which + R"( trip at t = ([0-9.]+) s)");
  const double trip_gap = number(live.out, which + R"( trip at t = [0-9.]+ s, ([0-9.]+) ms after)");
  EXPECT_GE(trip_t, 1.5);
  EXPECT_GE(trip_gap, 50.0);
  EXPECT_LE(trip_gap, 80.0);

  const auto rows = readCsv(out / "trace_0_guided.csv");
  ASSERT_GT(rows.size(), 2000u);
  std::vector<double> at_trip;
  double worst_after_settle = 0.0, worst_drift = 0.0;
  std::vector<double> settled;
  for (const auto& r : rows) {
    const double t = num(r, "t_s");
    if (t <= trip_t + 0.0015) continue;  // the row of the trip tick shows the twist before it
    for (const char* k : {"master_twist_x_m_s", "master_twist_y_m_s", "master_twist_z_m_s", "master_twist_rx_rad_s",
                          "master_twist_ry_rad_s", "master_twist_rz_rad_s"})
      ASSERT_EQ(num(r, k), 0.0) << k << " at t = " << t;
    const std::vector<double> p{num(r, "tcp_x_m"), num(r, "tcp_y_m"), num(r, "tcp_z_m")};
    if (at_trip.empty()) at_trip = p;
    worst_drift = std::max(worst_drift, std::hypot(p[0] - at_trip[0], p[1] - at_trip[1], p[2] - at_trip[2]));
    if (t >= trip_t + 0.2) {
      if (settled.empty()) settled = p;
      worst_after_settle =
          std::max(worst_after_settle, std::hypot(p[0] - settled[0], p[1] - settled[1], p[2] - settled[2]));
    }
  }
  ASSERT_FALSE(settled.empty());
  std::printf("slave after the trip: within %.3f mm of its trip position, %.4f mm of motion from 0.2 s on\n",
              worst_drift * 1e3, worst_after_settle * 1e3);
  EXPECT_LT(worst_drift, 2e-3);
  EXPECT_LT(worst_after_settle, 1e-4);
}

// The reference reach replayed over UDP (pose and twist of its every-tick trace, interpolated by the
// client on its own clock), closed at its end and executed 9.5 s after the start: about 10 s live.
// The record agrees with `tovsim run`'s. Tolerances: the client's and the loop's clocks are not
// locked (a sample can be used a tick early or late: about v dt = 0.1 mm each), and the close arrives
// within a few ticks of the reference's; so the grasp within 1 mm and 0.5 deg, the approach time
// within 20 ms, H, the joint-velocity integral, the predicted and measured effort and the execution's
// mean joint speed within 1 %, and the same status, admissibility, execution and arrival.
TEST(LiveCli, ReplayedScriptedReachAgreesWithRun) {
  const fs::path out = testDir() / "replay";
  fs::remove_all(out);
  Proc live;
  const Proc client =
      liveWithClient(src("scenarios/live_scripted_T1.yaml") + " --headless --device udp:" + std::to_string(port(1)) +
                         " --duration 20 --record " + out.string(),
                     "--port " + std::to_string(port(1)) + " --execute-at 9.5 --duration 10.5 replay " +
                         (reference() / "trace_0_guided.csv").string(),
                     live);
  std::printf("%s%s", client.out.c_str(), live.out.c_str());
  ASSERT_EQ(client.exit_code, 0) << client.err;
  ASSERT_EQ(live.exit_code, 0) << live.err;
  const auto a = readCsv(reference() / "trials.csv"), b = readCsv(out / "trials.csv");
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  for (const char* k : {"status", "operator_closed", "admissible", "admissibility", "feasible", "executed", "grasped",
                        "arrived", "condition"})
    EXPECT_EQ(a[0].at(k), b[0].at(k)) << k;
  EXPECT_EQ(b[0].at("status"), "ok");
  EXPECT_NEAR(num(a[0], "approach_time_s"), num(b[0], "approach_time_s"), 0.02);
  const double dp =
      std::hypot(num(a[0], "grasp_x_m") - num(b[0], "grasp_x_m"), num(a[0], "grasp_y_m") - num(b[0], "grasp_y_m"),
                 num(a[0], "grasp_z_m") - num(b[0], "grasp_z_m"));
  double dot = 0.0;
  for (const char* k : {"grasp_qw", "grasp_qx", "grasp_qy", "grasp_qz"}) dot += num(a[0], k) * num(b[0], k);
  const double angle_deg = 2.0 * std::acos(std::min(1.0, std::abs(dot))) * 180.0 / M_PI;
  std::printf("record agreement: grasp %.4f mm, %.4f deg; approach %.4f s vs %.4f s; H %.6f vs %.6f\n", dp * 1e3,
              angle_deg, num(a[0], "approach_time_s"), num(b[0], "approach_time_s"), num(a[0], "H"), num(b[0], "H"));
  EXPECT_LT(dp, 1e-3);
  EXPECT_LT(angle_deg, 0.5);
  for (const char* k :
       {"H", "joint_velocity_integral_rad", "effort_s", "effort_measured_s", "mean_joint_speed_rad_s"}) {
    const double x = num(a[0], k), y = num(b[0], k);
    EXPECT_NEAR(x, y, 0.01 * std::abs(x)) << k;
  }
  // The batch files are all there, as a batch of virtual operators leaves them.
  for (const char* f : {"trace_0_guided.csv", "execution_0_guided.csv", "jobs/0_guided.json", "trials/0.json",
                        "summary.json", "report.md", "study.json", "sessions/0.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

// 80 bad datagrams among the good ones (10 each of: short, long, bad magic, version, type, NaN,
// non-unit quaternion, out-of-order sequence): each is dropped and counted under its kind, the good
// packets are accepted, and the session goes on to its quit button.
TEST(LiveCli, MalformedPacketsAreDroppedAndCounted) {
  Proc live;
  const Proc client = liveWithClient(
      src("scenarios/live_scripted_T1.yaml") + " --headless --device udp:" + std::to_string(port(2)) + " --duration 5",
      "--port " + std::to_string(port(2)) + " --malformed 80 --quit-at 1.5 --duration 1.52 reach", live);
  std::printf("%s%s", client.out.c_str(), live.out.c_str());
  ASSERT_EQ(client.exit_code, 0) << client.err;
  ASSERT_EQ(live.exit_code, 0) << live.err;
  const double sent = number(client.out, R"(sent (\d+) packets)");
  EXPECT_EQ(number(client.out, R"((\d+) malformed)"), 80);
  EXPECT_NE(live.out.find("80 dropped (size 20, header 30, invalid 20, order 10)"), std::string::npos) << live.out;
  // The session ends at the first packet with quit (1.5 s); the client sends until 1.52 s.
  const double accepted = number(live.out, R"((\d+) accepted)");
  EXPECT_LE(accepted, sent);
  EXPECT_GE(accepted, sent - 40);
  EXPECT_NE(live.out.find("0 trials recorded"), std::string::npos);
}

// Bad input: one line on stderr and a non-zero exit, never a hang.
TEST(LiveCli, BadDevicesGiveOneLine) {
  const std::string sc = src("scenarios/live_scripted_T1.yaml");
  for (const std::string& args : {sc + " --headless --device udp:70000", sc + " --headless --device tablet",
                                  sc + " --headless --device keyboard", sc + " --headless --condition half"}) {
    const Proc r = shell(kExe + " live " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  // The port taken by another socket.
  const int p = port(3);
  const Proc busy = shell(
      "python3 -c \"import socket,time; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); "
      "s.bind(('127.0.0.1', " +
      std::to_string(p) + ")); time.sleep(3)\" & sleep 0.5; " + kExe + " live " + sc +
      " --headless --duration 5 --device udp:" + std::to_string(p));
  EXPECT_EQ(busy.exit_code, 1);
  EXPECT_NE(busy.err.find("cannot bind"), std::string::npos) << busy.err;
  EXPECT_EQ(std::count(busy.err.begin(), busy.err.end(), '\n'), 1) << busy.err;
  // No device ever speaks.
  const Proc silent =
      shell(kExe + " live " + sc + " --headless --quiet --duration 0.3 --device udp:" + std::to_string(port(4)));
  EXPECT_EQ(silent.exit_code, 1);
  EXPECT_NE(silent.err.find("no valid packet"), std::string::npos) << silent.err;
  EXPECT_EQ(std::count(silent.err.begin(), silent.err.end(), '\n'), 1) << silent.err;
}

// The window: without a display, one line and exit 1; under Xvfb (where xvfb-run is installed), a
// session with the window runs, records its trial and ends at the client's quit button.
TEST(LiveCli, WindowNeedsADisplayAndRunsUnderXvfb) {
  const std::string sc = src("scenarios/live_scripted_T1.yaml");
  const Proc none = shell("unset DISPLAY WAYLAND_DISPLAY; " + kExe + " live " + sc + " --device keyboard");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no display"), std::string::npos) << none.err;
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;

  if (shell("command -v xvfb-run").exit_code != 0) GTEST_SKIP() << "xvfb-run not installed";
  const int p = port(5);
  const Proc r = shell("xvfb-run -a -s \"-screen 0 1280x800x24\" bash -c \"" + kExe + " live " + sc + " --device udp:" +
                       std::to_string(p) + " --duration 10 & sleep 1; python3 " + src("scripts/live_client.py") +
                       " --port " + std::to_string(p) + " --close-at 1.0 --quit-at 1.5 --duration 1.6 reach; wait\"");
  std::printf("%s", r.out.c_str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 trials recorded"), std::string::npos) << r.out << r.err;
}

// The keyboard under Xvfb (where xvfb-run and xdotool are installed): Down held for 1 s pushes
// the simulated handle along +x (1 N against 12 N s/m of device and hand damping: 0.083 m/s, 0.125
// m/s at the slave), then C closes and Q quits. The recorded trace shows the TCP moved along +x by
// more than 2 cm, and less than 1 cm along y and z. (Nominally 12 cm: a loaded machine delivers the
// key late and misses ticks; 0.6 s held once gave 2.5 cm beside two parallel builds.)
TEST(LiveCli, KeyboardMovesTheSlaveUnderXvfb) {
  if (shell("command -v xvfb-run && command -v xdotool").exit_code != 0)
    GTEST_SKIP() << "xvfb-run or xdotool not installed";
  const fs::path out = testDir() / "keyboard";
  fs::remove_all(out);
  const fs::path script = testDir() / "keyboard.sh";
  {
    std::ofstream f(script);
    f << kExe << " live " << src("scenarios/exp2_T1.yaml") << " --device keyboard --condition unguided"
      << " --duration 15 --record " << out.string() << " & pid=$!\n"
      << "for i in $(seq 50); do w=$(xdotool search --name 'tovsim live' | head -1); [ -n \"$w\" ] && break; "
         "sleep 0.1; done\n"
      << "sleep 0.5; xdotool keydown --window $w Down; sleep 1.0; xdotool keyup --window $w Down; sleep 0.3\n"
      << "xdotool key --window $w c; sleep 0.3; xdotool key --window $w q; wait $pid\n";
  }
  const Proc r = shell("xvfb-run -a -s \"-screen 0 1280x800x24\" bash " + script.string());
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(out / "trace_0_unguided.csv");
  ASSERT_GT(rows.size(), 10u);
  const auto &a = rows.front(), &b = rows.back();
  std::printf("keyboard: TCP moved %.4f m along x, %.4f along y, %.4f along z\n", num(b, "tcp_x_m") - num(a, "tcp_x_m"),
              num(b, "tcp_y_m") - num(a, "tcp_y_m"), num(b, "tcp_z_m") - num(a, "tcp_z_m"));
  EXPECT_GT(num(b, "tcp_x_m") - num(a, "tcp_x_m"), 0.02);
  EXPECT_LT(std::abs(num(b, "tcp_y_m") - num(a, "tcp_y_m")), 0.01);
  EXPECT_LT(std::abs(num(b, "tcp_z_m") - num(a, "tcp_z_m")), 0.01);
}

// Reset abandons the approach (nothing recorded) and starts the trial again, on the device's next
// packet once the button is released; close then ends the new approach and quit records it unexecuted.
// Reset is held from 0.5 to 0.6 s and close pressed at 1.5 s: the recorded approach is the second
// one, about 0.9 s long (within 50 ms: the button's release and the close are each seen within a
// tick or two, plus the machine's stalls).
TEST(LiveCli, ResetStartsTheTrialAgain) {
  const fs::path out = testDir() / "reset";
  fs::remove_all(out);
  Proc live;
  const Proc client = liveWithClient(
      src("scenarios/live_scripted_T1.yaml") + " --headless --device udp:" + std::to_string(port(6)) +
          " --duration 10 --record " + out.string(),
      "--port " + std::to_string(port(6)) + " --reset-at 0.5 --close-at 1.5 --quit-at 2.0 --duration 2.2 reach", live);
  std::printf("%s%s", client.out.c_str(), live.out.c_str());
  ASSERT_EQ(live.exit_code, 0) << live.err;
  const auto rows = readCsv(out / "trials.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("operator_closed"), "1");
  EXPECT_EQ(rows[0].at("executed"), "0");
  EXPECT_NEAR(num(rows[0], "approach_time_s"), 0.9, 0.05);
}

// Without spacenavd, --device spacemouse is one line and exit 1 (with it, a short session ends).
TEST(LiveCli, SpaceMouseWithoutSpacenavdIsOneLine) {
  const Proc r = shell(kExe + " live " + src("scenarios/live_scripted_T1.yaml") +
                       " --headless --quiet --duration 0.3 --device spacemouse");
  if (r.exit_code == 0) GTEST_SKIP() << "spacenavd is running here";
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("spacenavd"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
