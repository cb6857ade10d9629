// The client side of the live bridge (docs/live_protocol.md): the loop that exchanges packets with
// `tovsim live --device udp:PORT` on 127.0.0.1 for a HapticDevice and whoever is at it.
//
// Free-running (a real device): a MasterPacket every 1 / rate s on the client's own steady clock;
// the latest WrenchPacket's wrench is rendered (zero once the server has been silent for the
// reconnect time).
// Lockstep (deterministic, for tests and simulated devices; `--lockstep` on both sides): until the
// first WrenchPacket, the current MasterPacket every 20 ms (a hello, so that a server that starts
// later or restarts is found); then, for each WrenchPacket, the device advances by 1 / rate s, the
// wrench is applied, the device is read and exactly one datagram goes back. After the reconnect
// time without a WrenchPacket it is back to hellos.
// Either way the reply to a packet flagged kFlagWorkload is a WorkloadPacket of its trial (when the
// participant rates here), else a MasterPacket; one sequence counter numbers both. Once connected,
// `exit_after_silence` s without a WrenchPacket end the run (the server has ended the session).
// The per-packet path allocates nothing.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#include <netinet/in.h>

#include "clients/haptic_device.hpp"
#include "live/live_protocol.hpp"

namespace tov::client {

struct ClientOptions {
  int port = 0;                     ///< the server's UDP port on 127.0.0.1 (1..65535)
  bool lockstep = false;            ///< one reply per WrenchPacket (else free-running)
  double rate = 1000.0;             ///< Hz: free-running send rate; lockstep: the device's dt = 1 / rate
  double exit_after_silence = 3.0;  ///< s without a WrenchPacket, once connected, that end the run
  double reconnect = 0.5;           ///< s without a WrenchPacket before hellos again (lockstep)
  double hello_period = 0.02;       ///< s between hellos (lockstep)
};

/// What the client has done, for its final lines.
struct ClientStats {
  long sent = 0;                         ///< datagrams sent (MasterPackets, hellos among them, and WorkloadPackets)
  long received = 0;                     ///< valid WrenchPackets
  long workload_sent = 0;                ///< WorkloadPackets among `sent`
  long hellos = 0;                       ///< MasterPackets sent while not connected (lockstep)
  long trials = 0;                       ///< trial indices seen in the approach (each new one counts)
  long dropped = 0;                      ///< datagrams that were not a valid WrenchPacket from the server
  long send_errors = 0;                  ///< transient send failures (buffer full, nobody listening)
  long reconnects = 0;                   ///< times the server fell silent for the reconnect time
  Vec3 max_abs_position = Vec3::Zero();  ///< m, the largest |p_mh| per axis read from the device
};

class UdpClient {
 public:
  /// Opens a UDP socket on 127.0.0.1 (any local port) towards 127.0.0.1:`o.port`. Throws
  /// std::invalid_argument on a bad option and std::runtime_error (one line) on a socket error.
  /// `participant` may be null (a person at a real device: buttons from the device, no ratings).
  UdpClient(const ClientOptions& o, HapticDevice& device, Participant* participant);
  ~UdpClient();
  UdpClient(const UdpClient&) = delete;
  UdpClient& operator=(const UdpClient&) = delete;

  /// Runs the loop until the server has been silent for `exit_after_silence` s after a connection,
  /// or until `*stop` becomes true. Throws std::runtime_error on a socket error.
  void run(const std::atomic<bool>* stop = nullptr);

  const ClientStats& stats() const { return stats_; }
  /// The client's own UDP port.
  int localPort() const { return local_port_; }

 private:
  using Clock = std::chrono::steady_clock;

  void runLockstep(const std::atomic<bool>* stop);
  void runFree(const std::atomic<bool>* stop);
  /// Reads one datagram if one waits: true with `w` set if it is a valid WrenchPacket.
  bool receive(WrenchPacket& w, bool& any);
  /// Counts the packet (and its trial), tells the participant.
  void accept(const WrenchPacket& w);
  void readDevice();
  /// A WorkloadPacket if `w` asks for the ratings and the participant gives them, else a MasterPacket.
  void reply(const WrenchPacket& w);
  void sendMaster();
  void send(const unsigned char* data, std::size_t n);

  ClientOptions o_;
  HapticDevice& device_;
  Participant* participant_;
  int fd_ = -1;
  int local_port_ = 0;
  sockaddr_in server_{};
  HandleState handle_;
  std::uint32_t sequence_ = 0;
  double time_ = 0.0;  // s, the MasterPackets' timestamp
  bool seen_trial_ = false;
  std::uint32_t last_trial_ = 0;
  ClientStats stats_;
};

}  // namespace tov::client
