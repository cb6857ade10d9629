// tovsim-client: the reference device client of `tovsim live --device udp:PORT`
// (docs/live_protocol.md): a simulated handle driven by a scripted participant, or a CHAI3D device
// where the build has it (docs/chai3d_devices.md).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "clients/scripted_participant.hpp"
#include "clients/simulated_device.hpp"
#include "clients/udp_client.hpp"
#ifdef TOV_HAVE_CHAI3D
#include "clients/chai3d_device.hpp"
#endif

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop.store(true); }

tov::Vec3 vec3(const std::vector<double>& v) { return tov::Vec3(v[0], v[1], v[2]); }

int run(int argc, char** argv) {
  CLI::App app{"tovsim-client: a master device client of `tovsim live --device udp:PORT` (docs/live_protocol.md)"};
  tov::client::ClientOptions co;
  std::string backend = "sim", script = "reach";
  std::vector<double> reach = {0.05, 0.0, -0.08}, workspace = {0.1, 0.1, 0.1};
  tov::client::ScriptOptions so;
  int torque_channels = 3, device_index = 0;
  double reconnect_ms = 500.0;
  app.add_option("--port", co.port, "the server's UDP port on 127.0.0.1")->required();
  app.add_flag("--lockstep", co.lockstep,
               "one reply per WrenchPacket, the device stepped by 1/rate (tovsim live --lockstep)");
  app.add_option("--backend", backend, "the device: sim (a simulated handle and a scripted participant) or chai3d")
      ->check(CLI::IsMember({"sim", "chai3d"}))
      ->capture_default_str();
  app.add_option("--script", script, "sim: what the participant does in each approach")
      ->check(CLI::IsMember({"reach", "clutch-reach"}))
      ->capture_default_str();
  app.add_option("--reach", reach, "sim: the reach's displacement DX DY DZ (m, frame m)")
      ->expected(3)
      ->capture_default_str();
  app.add_option("--reach-time", so.reach_time, "sim: s for the reach (clutch-reach: all its strokes)")
      ->capture_default_str();
  app.add_option("--close-at", so.close_at,
                 "sim: s of trial time from which close is held (default: 0.5 s after the motion ends)");
  app.add_option("--stroke", so.stroke, "sim, clutch-reach: the longest stroke (m)")->capture_default_str();
  app.add_option("--workspace", workspace, "sim: the workspace's half extents HX HY HZ (m) about its centre")
      ->expected(3)
      ->capture_default_str();
  app.add_option("--torque-channels", torque_channels, "sim: 3 renders torque, 0 ignores it (a 3-DoF device)")
      ->check(CLI::IsMember({0, 3}))
      ->capture_default_str();
  app.add_option("--rate", co.rate, "Hz: free-running send rate; lockstep: the device's step is 1/rate")
      ->capture_default_str();
  app.add_option("--exit-after-silence", co.exit_after_silence,
                 "s without a WrenchPacket, once connected, after which the client exits 0")
      ->capture_default_str();
  app.add_option("--reconnect-ms", reconnect_ms, "ms without a WrenchPacket before hellos again (lockstep)")
      ->capture_default_str();
  app.add_option("--device-index", device_index, "chai3d: which of CHAI3D's devices (0: the first)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tovsim-client: error: " << e.what() << " (see tovsim-client --help)\n";
    return 1;
  }
  co.reconnect = reconnect_ms * 1e-3;

  std::unique_ptr<tov::client::HapticDevice> device;
  std::unique_ptr<tov::client::ScriptedParticipant> participant;
  std::unique_ptr<tov::client::ScriptedHand> hand;
  if (backend == "sim") {
    tov::client::SimulatedDeviceParams dp;
    dp.workspace_half_extent = vec3(workspace);
    dp.torque_channels = torque_channels;
    auto sim = std::make_unique<tov::client::SimulatedDevice>(dp);
    so.script = script == "reach" ? tov::client::Script::kReach : tov::client::Script::kClutchReach;
    so.reach = vec3(reach);
    so.centre = dp.workspace_centre;
    if (so.script == tov::client::Script::kClutchReach && so.reach.norm() > 0.0) {
      // The strokes run from -stroke/2 to +stroke/2 along d about the centre: they must fit.
      const tov::Vec3 half = 0.5 * so.stroke * (so.reach / so.reach.norm()).cwiseAbs();
      if ((half.array() > dp.workspace_half_extent.array()).any())
        throw std::invalid_argument(
            "--stroke: half a stroke along --reach leaves the --workspace (strokes run from -stroke/2 to +stroke/2 "
            "about its centre)");
    }
    participant = std::make_unique<tov::client::ScriptedParticipant>(so);
    hand = std::make_unique<tov::client::ScriptedHand>(*participant, *sim);
    device = std::move(sim);
  } else {
#ifdef TOV_HAVE_CHAI3D
    device = tov::client::makeChai3dDevice(device_index, tov::Mat3::Identity());
#else
    std::cerr << "tovsim-client: error: --backend chai3d: this build has no CHAI3D (configure with -DTOV_CHAI3D=ON "
                 "-DCHAI3D_DIR=...; docs/chai3d_devices.md)\n";
    return 1;
#endif
  }
  tov::client::UdpClient client(co, *device, hand.get());  // checks the options, opens the socket
  const tov::client::DeviceDescription d = device->description();
  std::printf(
      "client: device %s, force channels %d, torque channels %d, workspace +-%.3f +-%.3f +-%.3f m, %s to "
      "127.0.0.1:%d\n",
      d.name.c_str(), d.force_channels, d.torque_channels, d.workspace_half_extent.x(), d.workspace_half_extent.y(),
      d.workspace_half_extent.z(), co.lockstep ? "lockstep" : "free-running", co.port);
  std::fflush(stdout);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  client.run(&g_stop);
  const tov::client::ClientStats& s = client.stats();
  std::printf("client: sent %ld, received %ld, workload %ld, trials %ld\n", s.sent, s.received, s.workload_sent,
              s.trials);
  std::printf("client: handle max |x| %.6f m, |y| %.6f m, |z| %.6f m\n", s.max_abs_position.x(), s.max_abs_position.y(),
              s.max_abs_position.z());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "tovsim-client: error: " << e.what() << "\n";
    return 1;
  }
}
