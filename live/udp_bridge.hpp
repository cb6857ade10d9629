// The UDP bridge to a real 6-DoF master on the loopback (docs/live_protocol.md): reads the
// handle's state from MasterPackets and the participant's ratings from WorkloadPackets, sends the
// cue back as WrenchPackets, one per haptic tick, and runs the watchdog. Bad, short and
// out-of-order datagrams are dropped and counted.
//
// Lockstep (a simulated or scripted device, for tests and replays): the bridge takes exactly one
// client datagram per WrenchPacket it sends, waiting for it (at most the watchdog time), so that
// the loop sees the same input at the same tick on every run, whatever the machine's load.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include <netinet/in.h>

#include "core/workload.hpp"
#include "live/live_protocol.hpp"
#include "operators/master_source.hpp"

namespace tov {

/// What the bridge has seen, for the session's report.
struct BridgeStats {
  long received = 0;         ///< datagrams read
  long accepted = 0;         ///< valid and in order
  long workload = 0;         ///< of them WorkloadPackets
  long dropped_size = 0;     ///< wrong length (short, long, truncated)
  long dropped_header = 0;   ///< bad magic, version or type
  long dropped_invalid = 0;  ///< non-finite value or non-unit quaternion
  long dropped_order = 0;    ///< sequence not after the last accepted one (late or repeated)
  long dropped_stale = 0;    ///< lockstep: datagrams that came while an answer was owed (hellos)
  long sent = 0;             ///< WrenchPackets sent
  long send_errors = 0;
  long watchdog_trips = 0;          ///< times the watchdog went off
  long watchdog_ticks = 0;          ///< exchanges with the watchdog off
  double first_trip_gap_s = 0.0;    ///< s since the last valid packet when it first went off
  double first_trip_time_s = -1.0;  ///< loop time (s) of the first trip (-1: never)
  double last_trip_gap_s = 0.0;     ///< the same for the latest trip
  double last_trip_time_s = -1.0;
  long dropped() const { return dropped_size + dropped_header + dropped_invalid + dropped_order; }
};

class UdpBridge final : public MasterSource {
 public:
  static constexpr double kDefaultWatchdog = 0.05;  ///< s: 50 haptic ticks at 1 kHz

  /// Binds UDP 127.0.0.1:`port` (0: any free port; see port()). With no valid packet for more than
  /// `watchdog` seconds the outgoing wrench is zero and the handle is held (twist zero). Throws
  /// std::runtime_error with one line (e.g. the port in use).
  explicit UdpBridge(int port, double watchdog = kDefaultWatchdog, bool lockstep = false);
  ~UdpBridge() override;
  UdpBridge(const UdpBridge&) = delete;
  UdpBridge& operator=(const UdpBridge&) = delete;

  /// Reads every waiting datagram; the last valid MasterPacket is the device's state. In lockstep,
  /// unless the last datagram taken is still to be answered, waits for the next one (at most the
  /// watchdog time) and takes only it. Allocates nothing.
  void poll();
  /// MasterSource: polls, then sets `master` from the last valid packet (its pose and twist; the
  /// twist zero when the watchdog is off) and sends `cue` (zero when the watchdog is off).
  void exchange(double t, const Cue& cue, MasterDeviceState& master) override;
  /// Sends a zero wrench flagged `flags` (e.g. kFlagClosed while the gripper is closed).
  void sendIdle(double t, std::uint32_t flags);
  /// The schedule index the WrenchPackets carry from now on (the trial running, rated or next).
  void setTrial(std::uint32_t trial) { trial_ = trial; }
  /// The ratings of trial `trial`, if a WorkloadPacket for it has come since the last call.
  bool takeWorkload(std::uint32_t trial, Workload& w);

  /// A valid packet has arrived since construction.
  bool started() const { return started_; }
  /// No valid packet for more than the watchdog time (as of the last poll); false before the first.
  bool silent() const;
  /// The buttons of the last valid packet (zero while silent).
  std::uint32_t buttons() const { return silent() ? 0u : last_.buttons; }
  const MasterPacket& last() const { return last_; }
  const BridgeStats& stats() const { return stats_; }
  int port() const { return port_; }
  double watchdog() const { return watchdog_; }
  bool lockstep() const { return lockstep_; }

 private:
  void send(double t, const Vec6& wrench, std::uint32_t flags);
  /// Reads waiting datagrams until a valid one (waiting up to `timeout_ms` for the first; 0: not at
  /// all); true if a valid one was taken.
  bool receive(int timeout_ms);

  int fd_ = -1;
  int port_ = 0;
  double watchdog_;
  bool lockstep_ = false;
  bool owed_ = false;  // lockstep: a datagram was taken and not yet answered
  bool started_ = false, tripped_ = false, have_peer_ = false;
  std::uint32_t trial_ = 0;
  bool has_workload_ = false;
  WorkloadPacket workload_;
  sockaddr_in peer_{};
  MasterPacket last_;
  std::uint32_t last_sequence_ = 0;  // of the last valid datagram of either kind
  std::chrono::steady_clock::time_point last_valid_{};
  std::uint32_t out_sequence_ = 0;
  BridgeStats stats_;
};

}  // namespace tov
