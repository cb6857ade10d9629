#include "live/udp_bridge.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace tov {

UdpBridge::UdpBridge(int port, double watchdog, bool lockstep) : watchdog_(watchdog), lockstep_(lockstep) {
  if (port < 0 || port > 65535) throw std::invalid_argument("udp:" + std::to_string(port) + ": port not in 0..65535");
  if (!(watchdog > 0.0)) throw std::invalid_argument("watchdog must be positive (s)");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("udp: cannot open a socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("udp:" + std::to_string(port) + ": cannot bind 127.0.0.1:" + std::to_string(port) + " (" +
                             std::strerror(e) + ")");
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

UdpBridge::~UdpBridge() {
  // However the session ends (done, quit, an error), the device is told to render nothing.
  if (have_peer_) send(0.0, Vec6::Zero(), kFlagClosed);
  if (fd_ >= 0) ::close(fd_);
}

bool UdpBridge::silent() const {
  if (!started_) return false;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_valid_).count() > watchdog_;
}

void UdpBridge::poll() {
  if (!lockstep_) {
    while (receive(0)) {
    }
    return;
  }
  if (owed_) return;
  // Lockstep: the one answer to the last WrenchPacket (or, before any, the device's first word).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(watchdog_);
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0.0) return;
    if (receive(std::max(1, static_cast<int>(std::ceil(left * 1e3))))) {
      owed_ = true;
      return;
    }
  }
}

bool UdpBridge::receive(int timeout_ms) {
  // Waits once at most: invalid datagrams that follow do not wait again (the caller's deadline holds).
  if (timeout_ms > 0) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
  }
  for (;;) {
    unsigned char buf[512];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    // MSG_TRUNC: the datagram's real length, so that a long one is refused, not read in part.
    const ssize_t n =
        ::recvfrom(fd_, buf, sizeof buf, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) return false;  // EAGAIN: nothing more (or an error: the watchdog covers it)
    ++stats_.received;
    const std::size_t size = static_cast<std::size_t>(n) > sizeof buf ? sizeof buf + 1 : static_cast<std::size_t>(n);
    MasterPacket p;
    WorkloadPacket w;
    const bool is_workload = packetType(buf, size) == kWorkloadPacketType;
    const PacketError e = is_workload ? decodeWorkloadPacket(buf, size, w) : decodeMasterPacket(buf, size, p);
    switch (e) {
      case PacketError::kNone:
        break;
      case PacketError::kSize:
        ++stats_.dropped_size;
        continue;
      case PacketError::kMagic:
      case PacketError::kVersion:
      case PacketError::kType:
        ++stats_.dropped_header;
        continue;
      case PacketError::kNonFinite:
      case PacketError::kQuaternion:
      case PacketError::kRange:
        ++stats_.dropped_invalid;
        continue;
    }
    const std::uint32_t sequence = is_workload ? w.sequence : p.sequence;
    if (started_ && !sequenceAfter(sequence, last_sequence_)) {
      ++stats_.dropped_order;
      continue;
    }
    ++stats_.accepted;
    last_sequence_ = sequence;
    last_valid_ = std::chrono::steady_clock::now();
    peer_ = from;
    have_peer_ = true;
    if (is_workload) {
      ++stats_.workload;
      workload_ = w;
      has_workload_ = true;
    } else {
      last_ = p;
    }
    started_ = true;
    return true;
  }
}

bool UdpBridge::takeWorkload(std::uint32_t trial, Workload& w) {
  if (!has_workload_ || workload_.trial != trial) return false;
  has_workload_ = false;
  for (int i = 0; i < kTlxScales; ++i) w.ratings[static_cast<std::size_t>(i)] = workload_.ratings[i];
  return true;
}

void UdpBridge::exchange(double t, const Cue& cue, MasterDeviceState& master) {
  poll();
  const bool silent_now = silent();
  if (silent_now && !tripped_) {
    ++stats_.watchdog_trips;
    stats_.last_trip_time_s = t;
    stats_.last_trip_gap_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_valid_).count();
    if (stats_.first_trip_time_s < 0.0) {
      stats_.first_trip_time_s = stats_.last_trip_time_s;
      stats_.first_trip_gap_s = stats_.last_trip_gap_s;
    }
  }
  tripped_ = silent_now;
  master.silent = silent_now;
  master.T_mh = Pose::Identity();
  master.T_mh.linear() = last_.orientation.toRotationMatrix();
  master.T_mh.translation() = last_.position;
  if (silent_now) {
    ++stats_.watchdog_ticks;
    master.twist.setZero();  // hold the slave where it is
    send(t, Vec6::Zero(), kFlagWatchdog);
    return;
  }
  master.twist = last_.twist;
  std::uint32_t flags = cue.wrench.isZero(0.0) ? 0u : kFlagCueActive;
  if (last_.buttons & kButtonClutch) flags |= kFlagClutched;
  send(t, cue.wrench, flags);
}

void UdpBridge::sendIdle(double t, std::uint32_t flags) {
  poll();
  send(t, Vec6::Zero(), flags | (silent() ? kFlagWatchdog : 0u));
}

void UdpBridge::send(double t, const Vec6& wrench, std::uint32_t flags) {
  // Lockstep: while an answer is owed the client only waits, or says hello again after a long
  // silence (an execution run between two packets); those hellos are not answers: drop them.
  if (lockstep_ && owed_) {
    unsigned char buf[512];
    while (::recv(fd_, buf, sizeof buf, MSG_DONTWAIT) >= 0) ++stats_.dropped_stale;
  }
  owed_ = false;
  if (!have_peer_) return;
  WrenchPacket w;
  w.sequence = ++out_sequence_;
  w.echo_sequence = last_sequence_;
  w.timestamp = t;
  w.echo_timestamp = last_.timestamp;
  w.wrench = wrench;
  w.flags = flags;
  w.trial = trial_;
  unsigned char buf[kWrenchPacketSize];
  encodeWrenchPacket(w, buf);
  const ssize_t n =
      ::sendto(fd_, buf, sizeof buf, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  if (n == static_cast<ssize_t>(sizeof buf))
    ++stats_.sent;
  else
    ++stats_.send_errors;
}

}  // namespace tov
