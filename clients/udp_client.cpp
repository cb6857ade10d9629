#include "clients/udp_client.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "clients/scripted_participant.hpp"

namespace tov::client {

namespace {

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

UdpClient::UdpClient(const ClientOptions& o, HapticDevice& device, Participant* participant)
    : o_(o), device_(device), participant_(participant) {
  if (o.port < 1 || o.port > 65535)
    throw std::invalid_argument("--port " + std::to_string(o.port) + ": not in 1..65535");
  if (!(o.rate > 0.0) || !std::isfinite(o.rate)) throw std::invalid_argument("--rate must be positive (Hz)");
  if (!(o.exit_after_silence > 0.0)) throw std::invalid_argument("--exit-after-silence must be positive (s)");
  if (!(o.reconnect > 0.0)) throw std::invalid_argument("--reconnect-ms must be positive");
  if (!(o.hello_period > 0.0)) throw std::invalid_argument("the hello period must be positive (s)");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = 0;
  local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error(std::string("cannot bind a UDP socket on 127.0.0.1: ") + std::strerror(e));
  }
  socklen_t len = sizeof local;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len);
  local_port_ = ntohs(local.sin_port);
  server_.sin_family = AF_INET;
  server_.sin_port = htons(static_cast<std::uint16_t>(o.port));
  server_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  readDevice();
}

UdpClient::~UdpClient() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpClient::run(const std::atomic<bool>* stop) {
  if (o_.lockstep)
    runLockstep(stop);
  else
    runFree(stop);
  device_.writeWrench(Vec6::Zero());  // leave the device limp
}

void UdpClient::readDevice() {
  device_.read(handle_);
  stats_.max_abs_position = stats_.max_abs_position.cwiseMax(handle_.position.cwiseAbs());
}

bool UdpClient::receive(WrenchPacket& w, bool& any) {
  unsigned char buf[512];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  // MSG_TRUNC: the datagram's real length, so that a long one is refused, not read in part.
  const ssize_t n =
      ::recvfrom(fd_, buf, sizeof buf, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) {
    any = false;
    // Nothing waits, or an ICMP "port unreachable" from a server not (yet) there: both mean no packet.
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR || errno == ECONNREFUSED) return false;
    throw std::runtime_error(std::string("receive failed: ") + std::strerror(errno));
  }
  any = true;
  const std::size_t size = static_cast<std::size_t>(n) > sizeof buf ? sizeof buf + 1 : static_cast<std::size_t>(n);
  const bool from_server = from.sin_port == server_.sin_port && from.sin_addr.s_addr == server_.sin_addr.s_addr;
  if (!from_server || decodeWrenchPacket(buf, size, w) != PacketError::kNone || !w.wrench.allFinite()) {
    ++stats_.dropped;
    return false;
  }
  return true;
}

void UdpClient::accept(const WrenchPacket& w) {
  ++stats_.received;
  if (phaseOf(w.flags) == Phase::kApproach && (!seen_trial_ || w.trial != last_trial_)) {
    ++stats_.trials;
    seen_trial_ = true;
    last_trial_ = w.trial;
  }
  if (participant_ != nullptr) participant_->onWrench(w, handle_);
}

void UdpClient::send(const unsigned char* data, std::size_t n) {
  const ssize_t r = ::sendto(fd_, data, n, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&server_), sizeof server_);
  if (r == static_cast<ssize_t>(n)) {
    ++stats_.sent;
    return;
  }
  // A full buffer or nobody listening (yet) is transient; anything else is the socket's end.
  if (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != ENOBUFS && errno != ECONNREFUSED && errno != EINTR)
    throw std::runtime_error(std::string("send to 127.0.0.1:") + std::to_string(o_.port) +
                             " failed: " + std::strerror(errno));
  ++stats_.send_errors;
}

void UdpClient::sendMaster() {
  MasterPacket p;
  p.sequence = ++sequence_;
  p.buttons = handle_.buttons;
  p.timestamp = time_;
  p.position = handle_.position;
  p.orientation = handle_.orientation;
  p.twist = handle_.twist;
  unsigned char buf[kMasterPacketSize];
  encodeMasterPacket(p, buf);
  send(buf, sizeof buf);
}

void UdpClient::reply(const WrenchPacket& w) {
  WorkloadPacket r;
  if ((w.flags & kFlagWorkload) && participant_ != nullptr && participant_->rate(w.trial, r.ratings)) {
    r.sequence = ++sequence_;
    r.trial = w.trial;
    unsigned char buf[kWorkloadPacketSize];
    encodeWorkloadPacket(r, buf);
    const long before = stats_.sent;
    send(buf, sizeof buf);
    stats_.workload_sent += stats_.sent - before;
    return;
  }
  sendMaster();
}

void UdpClient::runLockstep(const std::atomic<bool>* stop) {
  const double dt = 1.0 / o_.rate;
  Clock::time_point last_rx = Clock::now(), next_hello = last_rx;
  bool connected = false, ever = false;
  WrenchPacket w;
  while (stop == nullptr || !stop->load(std::memory_order_relaxed)) {
    Clock::time_point now = Clock::now();
    // Wait for a packet, at most until the next thing to do on the clock (and 50 ms, for `stop`).
    double wait = connected ? o_.reconnect - seconds(now - last_rx) : seconds(next_hello - now);
    if (ever) wait = std::min(wait, o_.exit_after_silence - seconds(now - last_rx));
    wait = std::clamp(wait, 0.0, 0.05);
    pollfd pfd{fd_, POLLIN, 0};
    ::poll(&pfd, 1, static_cast<int>(std::ceil(wait * 1e3)));
    bool any = true;
    while (any) {
      if (!receive(w, any)) continue;
      connected = ever = true;
      last_rx = Clock::now();
      accept(w);
      device_.advance(dt);
      device_.writeWrench(w.wrench);
      time_ += dt;
      readDevice();
      reply(w);
    }
    now = Clock::now();
    const double silence = seconds(now - last_rx);
    if (ever && silence >= o_.exit_after_silence) return;
    if (connected && silence >= o_.reconnect) {
      connected = false;
      ++stats_.reconnects;
      device_.writeWrench(Vec6::Zero());
      next_hello = now;
    }
    if (!connected && now >= next_hello) {
      readDevice();
      sendMaster();
      ++stats_.hellos;
      next_hello += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.hello_period));
      if (next_hello < now) next_hello = now;  // after a stall, no burst of hellos
    }
  }
}

void UdpClient::runFree(const std::atomic<bool>* stop) {
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o_.rate));
  const Clock::time_point start = Clock::now();
  Clock::time_point next = start, last_rx = start;
  bool connected = false, ever = false;
  WrenchPacket w, latest;
  while (stop == nullptr || !stop->load(std::memory_order_relaxed)) {
    next += period;
    std::this_thread::sleep_until(next);
    bool got = false, any = true;
    while (any)
      if (receive(w, any)) {
        latest = w;
        got = true;
      }
    const Clock::time_point now = Clock::now();
    if (got) {
      connected = ever = true;
      last_rx = now;
      accept(latest);
    }
    const double silence = seconds(now - last_rx);
    if (ever && silence >= o_.exit_after_silence) return;
    if (connected && silence >= o_.reconnect) {
      connected = false;
      ++stats_.reconnects;
    }
    device_.advance(seconds(period));
    device_.writeWrench(connected ? latest.wrench : Vec6::Zero());
    time_ = seconds(now - start);
    readDevice();
    if (connected)
      reply(latest);
    else
      sendMaster();
  }
}

}  // namespace tov::client
