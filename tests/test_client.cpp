// The reference device client (clients/): the simulated handle's wall, passivity and 3-DoF torque;
// the scripted participant's reach, clutch strokes, buttons and ratings; the lockstep protocol loop
// against a fake server socket (hellos, one reply per packet, workload replies, no allocation).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <thread>

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "clients/scripted_participant.hpp"
#include "clients/simulated_device.hpp"
#include "clients/udp_client.hpp"

namespace tov::client {
namespace {

constexpr double kDt = 1e-3;

TEST(SimulatedDevice, StopsAtItsWallWithNoVelocityIntoIt) {
  SimulatedDeviceParams p;
  p.workspace_half_extent = Vec3(0.05, 0.1, 0.1);
  SimulatedDevice dev(p);
  dev.setHand(Vec3(0.5, 0.02, 0.0), Vec3::Zero());  // far beyond the +x wall
  HandleState s;
  bool reached = false;
  for (int k = 0; k < 3000; ++k) {
    dev.advance(kDt);
    dev.read(s);
    EXPECT_LE(s.position.x(), 0.05);
    if (s.position.x() == 0.05) {
      reached = true;
      EXPECT_LE(s.twist.x(), 0.0) << "velocity into the wall at step " << k;
    }
  }
  EXPECT_TRUE(reached);
  EXPECT_EQ(s.position.x(), 0.05);
  EXPECT_EQ(s.twist.x(), 0.0);
  EXPECT_NEAR(s.position.y(), 0.02, 1e-6);  // free along the wall
}

TEST(SimulatedDevice, KineticEnergyNeverGrowsWithoutAHand) {
  SimulatedDeviceParams p;
  p.workspace_half_extent = Vec3(0.02, 0.03, 0.04);  // small: the walls are hit too
  SimulatedDevice dev(p);
  dev.setHandConnected(false);
  Vec6 twist;
  twist << 0.3, -0.2, 0.5, 2.0, -1.0, 3.0;
  dev.reset(Vec3(0.01, 0.0, -0.01), Quat::Identity(), twist);
  dev.writeWrench(Vec6::Zero());
  double energy = dev.kineticEnergy();
  ASSERT_GT(energy, 0.0);
  for (int k = 0; k < 5000; ++k) {
    dev.advance(kDt);
    const double e = dev.kineticEnergy();
    ASSERT_LE(e, energy * (1.0 + 1e-12)) << "step " << k;
    energy = e;
  }
  EXPECT_LT(energy, 1e-3 * 0.5 * (0.5 * 0.38 + 1e-3 * 14.0));
}

TEST(SimulatedDevice, AThreeDofDeviceIgnoresTorque) {
  Vec6 wrench;
  wrench << 0.0, 0.0, 0.0, 0.05, -0.02, 0.03;
  SimulatedDeviceParams p;
  p.torque_channels = 0;
  SimulatedDevice three(p);
  p.torque_channels = 3;
  SimulatedDevice six(p);
  EXPECT_EQ(three.description().torque_channels, 0);
  HandleState a, b;
  for (int k = 0; k < 500; ++k) {
    three.writeWrench(wrench);
    six.writeWrench(wrench);
    three.advance(kDt);
    six.advance(kDt);
  }
  three.read(a);
  six.read(b);
  EXPECT_EQ(a.twist.tail<3>(), Vec3::Zero());
  EXPECT_NEAR(a.orientation.angularDistance(Quat::Identity()), 0.0, 1e-15);
  EXPECT_GT(b.orientation.angularDistance(Quat::Identity()), 1e-3);  // the 6-DoF one turns
}

TEST(ScriptedParticipant, MinimumJerkReachEndsAtTheDisplacement) {
  ScriptOptions o;
  o.reach = Vec3(0.05, -0.01, -0.08);
  o.reach_time = 1.5;
  const ScriptedParticipant s(o);
  const Vec3 p0(0.01, 0.02, -0.03);
  EXPECT_EQ(s.approachAt(0.0, p0).position, p0);
  const HandCommand end = s.approachAt(o.reach_time, p0);
  EXPECT_NEAR((end.position - (p0 + o.reach)).norm(), 0.0, 1e-12);
  EXPECT_EQ(end.velocity, Vec3::Zero());
  EXPECT_NEAR((s.approachAt(0.5 * o.reach_time, p0).position - (p0 + 0.5 * o.reach)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.closeTime(), o.reach_time + 0.5);
  EXPECT_EQ(s.approachAt(s.closeTime() - 1e-6, p0).buttons, 0u);
  EXPECT_EQ(s.approachAt(s.closeTime(), p0).buttons, static_cast<std::uint32_t>(kButtonClose));
}

TEST(ScriptedParticipant, ClutchReachStrokesSumToTheDisplacementWithinTheStrokeOfTheCentre) {
  ScriptOptions o;
  o.script = Script::kClutchReach;
  o.reach = Vec3(0.25, 0.1, -0.05);
  o.stroke = 0.06;
  o.centre = Vec3(0.0, 0.01, 0.0);
  const ScriptedParticipant s(o);
  const double length = o.reach.norm();
  const Vec3 u = o.reach / length;
  EXPECT_EQ(s.strokes(), static_cast<int>(std::ceil(length / o.stroke)));
  const Vec3 p0(0.03, -0.02, 0.01);  // the handle need not be centred
  HandCommand prev = s.approachAt(0.0, p0);
  EXPECT_TRUE(prev.buttons & kButtonClutch) << "the move to the first stroke's start is clutched";
  Vec3 unclutched = Vec3::Zero();
  bool stroking = false;
  const double end = s.motionEnd() + 1.0;
  for (long k = 1; k * 1e-4 <= end; ++k) {
    const HandCommand c = s.approachAt(k * 1e-4, p0);
    if (!(c.buttons & kButtonClutch)) {
      unclutched += c.position - prev.position;  // the hand moves the slave
      stroking = true;
    }
    if (stroking) {
      const Vec3 r = c.position - o.centre;
      EXPECT_LE(r.norm(), 0.5 * o.stroke + 1e-9) << "t " << k * 1e-4;
      EXPECT_NEAR((r - r.dot(u) * u).norm(), 0.0, 1e-9);
    }
    prev = c;
  }
  EXPECT_NEAR((unclutched - o.reach).norm(), 0.0, 1e-9);
  EXPECT_EQ(prev.buttons, static_cast<std::uint32_t>(kButtonClose));  // closes after the motion
  EXPECT_GE(s.closeTime(), s.motionEnd());
}

TEST(ScriptedParticipant, RatingsAreMarksOfTheScaleAndFollowTheFormula) {
  for (std::uint32_t k = 0; k < 50; ++k) {
    double r[kTlxScales];
    ScriptedParticipant::ratings(k, r);
    for (int i = 0; i < kTlxScales; ++i) {
      EXPECT_GE(r[i], 0.0);
      EXPECT_LE(r[i], 100.0);
      EXPECT_EQ(std::fmod(r[i], 5.0), 0.0);
      EXPECT_EQ(r[i], 5.0 * ((3 * k + 7 * i + 2) % 21));
    }
  }
}

TEST(ScriptedParticipant, PausePressesAndReleasesCloseAndTheClosedPhaseExecutes) {
  ScriptOptions o;
  ScriptedParticipant s(o);
  const Vec3 handle(0.02, 0.0, 0.01);
  for (int k = 0; k < 700; ++k) {
    const double t = k * kDt;
    s.update(Phase::kPaused, 0, t, handle);
    EXPECT_EQ(s.command().position, o.centre) << "the hand re-centres the handle in the pause";
    const bool held = t >= o.pause_press && t < o.pause_release;
    EXPECT_EQ(s.command().buttons, held ? static_cast<std::uint32_t>(kButtonClose) : 0u) << t;
  }
  s.update(Phase::kApproach, 0, 0.0, handle);
  EXPECT_EQ(s.command().position, handle) << "the reach starts from the handle";
  EXPECT_EQ(s.trialsBegun(), 1);
  s.update(Phase::kApproach, 0, 1.0, handle);
  EXPECT_NEAR((s.command().position - (handle + 0.5 * o.reach)).norm(), 0.0, 1e-12);
  for (int k = 0; k < 100; ++k) {
    const double t = 3.0 + k * kDt;
    s.update(Phase::kClosed, 0, t, handle);
    EXPECT_EQ(s.command().buttons, k >= 50 ? static_cast<std::uint32_t>(kButtonExecute) : 0u) << k;
  }
  s.update(Phase::kApproach, 1, 0.0, Vec3(0.0, 0.03, 0.0));
  EXPECT_EQ(s.trialsBegun(), 2);
  EXPECT_EQ(s.command().position, Vec3(0.0, 0.03, 0.0));
}

// A stand-in for `tovsim live --lockstep`: a socket on 127.0.0.1 that answers the client's address.
class FakeServer {
 public:
  FakeServer() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~FakeServer() { ::close(fd_); }
  int port() const { return port_; }

  /// The next datagram's size (0: none within `timeout` s); its sender becomes the peer.
  std::size_t receive(unsigned char* buf, std::size_t size, double timeout) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout * 1e3)) <= 0) return 0;
    socklen_t len = sizeof peer_;
    const ssize_t n = ::recvfrom(fd_, buf, size, 0, reinterpret_cast<sockaddr*>(&peer_), &len);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  void send(const WrenchPacket& w) {
    unsigned char buf[kWrenchPacketSize];
    encodeWrenchPacket(w, buf);
    ::sendto(fd_, buf, sizeof buf, 0, reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  sockaddr_in peer_{};
};

WrenchPacket wrench(std::uint32_t seq, double t, std::uint32_t flags, std::uint32_t trial) {
  WrenchPacket w;
  w.sequence = seq;
  w.timestamp = t;
  w.flags = flags;
  w.trial = trial;
  return w;
}

// Runs a client on its own thread; joins it (stopping it if it has not ended within 5 s).
class ClientThread {
 public:
  ClientThread(UdpClient& c)
      : thread_([this, &c] {
          c.run(&stop_);
          done_ = true;
        }) {}
  ~ClientThread() {
    stop_ = true;
    thread_.join();
  }
  bool waitDone(double timeout) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (!done_ && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return done_;
  }

 private:
  std::atomic<bool> stop_{false}, done_{false};
  std::thread thread_;
};

TEST(UdpClient, LockstepHelloThenOneReplyPerPacketAWorkloadReplyAndNoAllocation) {
  FakeServer server;
  ClientOptions co;
  co.port = server.port();
  co.lockstep = true;
  co.reconnect = 0.15;
  co.exit_after_silence = 0.4;
  SimulatedDevice dev;
  ScriptedParticipant script{ScriptOptions{}};
  ScriptedHand hand(script, dev);
  UdpClient client(co, dev, &hand);
  ClientThread th(client);
  unsigned char buf[512];
  MasterPacket m;

  // Hellos before the first WrenchPacket, one per 20 ms.
  ASSERT_EQ(server.receive(buf, sizeof buf, 1.0), kMasterPacketSize);
  const auto first = std::chrono::steady_clock::now();
  ASSERT_EQ(decodeMasterPacket(buf, kMasterPacketSize, m), PacketError::kNone);
  EXPECT_EQ(m.sequence, 1u);
  ASSERT_EQ(server.receive(buf, sizeof buf, 1.0), kMasterPacketSize);
  const double gap = std::chrono::duration<double>(std::chrono::steady_clock::now() - first).count();
  EXPECT_GT(gap, 0.010);
  ASSERT_EQ(decodeMasterPacket(buf, kMasterPacketSize, m), PacketError::kNone);
  EXPECT_EQ(m.sequence, 2u);
  EXPECT_EQ(m.timestamp, 0.0);

  // The first reply: a hello may cross the first WrenchPacket (timestamp 0); the reply has advanced.
  server.send(wrench(1, 0.0, 0, 0));
  long hellos_crossing = 0;
  for (;;) {
    ASSERT_EQ(server.receive(buf, sizeof buf, 1.0), kMasterPacketSize);
    ASSERT_EQ(decodeMasterPacket(buf, kMasterPacketSize, m), PacketError::kNone);
    if (m.timestamp > 0.0) break;
    ASSERT_LE(++hellos_crossing, 1);
  }
  std::uint32_t seq = m.sequence;

  // One reply per packet, in step; none of it allocates.
  constexpr int kPackets = 300;
  std::uint32_t got_seq[kPackets];
  double got_t[kPackets];
  std::size_t got_size[kPackets];
  const long allocations = tov::test::heapAllocations();
  for (int k = 0; k < kPackets; ++k) {
    server.send(wrench(k + 2, (k + 1) * kDt, 0, 0));
    got_size[k] = server.receive(buf, sizeof buf, 1.0);
    got_seq[k] = 0;
    got_t[k] = -1.0;
    if (got_size[k] == kMasterPacketSize && decodeMasterPacket(buf, kMasterPacketSize, m) == PacketError::kNone) {
      got_seq[k] = m.sequence;
      got_t[k] = m.timestamp;
    }
  }
  EXPECT_EQ(tov::test::heapAllocations() - allocations, 0) << "the per-packet path allocated";
  for (int k = 0; k < kPackets; ++k) {
    ASSERT_EQ(got_size[k], kMasterPacketSize) << k;
    EXPECT_EQ(got_seq[k], seq + 1 + k);
    EXPECT_NEAR(got_t[k], (k + 2) * kDt, 1e-9);
  }
  seq += kPackets;
  EXPECT_EQ(server.receive(buf, sizeof buf, 0.03), 0u) << "a second reply to one packet";

  // A burst: each packet is answered once.
  for (int k = 0; k < 5; ++k) server.send(wrench(kPackets + 2 + k, 0.5 + k * kDt, 0, 0));
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(server.receive(buf, sizeof buf, 1.0), kMasterPacketSize);
    ASSERT_EQ(decodeMasterPacket(buf, kMasterPacketSize, m), PacketError::kNone);
    EXPECT_EQ(m.sequence, ++seq);
  }
  EXPECT_EQ(server.receive(buf, sizeof buf, 0.03), 0u);

  // Flagged workload: the ratings of that trial, numbered in the same sequence.
  server.send(wrench(kPackets + 7, 0.0, kFlagWorkload, 3));
  ASSERT_EQ(server.receive(buf, sizeof buf, 1.0), kWorkloadPacketSize);
  WorkloadPacket r;
  ASSERT_EQ(decodeWorkloadPacket(buf, kWorkloadPacketSize, r), PacketError::kNone);
  EXPECT_EQ(r.sequence, ++seq);
  EXPECT_EQ(r.trial, 3u);
  double expected[kTlxScales];
  ScriptedParticipant::ratings(3, expected);
  for (int i = 0; i < kTlxScales; ++i) EXPECT_EQ(r.ratings[i], expected[i]);

  // Silence: hellos again after the reconnect time, then the client ends on its own.
  ASSERT_EQ(server.receive(buf, sizeof buf, 1.0), kMasterPacketSize);
  ASSERT_EQ(decodeMasterPacket(buf, kMasterPacketSize, m), PacketError::kNone);
  EXPECT_EQ(m.sequence, ++seq);
  EXPECT_TRUE(th.waitDone(2.0)) << "the client did not exit after the silence";
  const ClientStats& s = client.stats();
  EXPECT_EQ(s.received, 1 + kPackets + 5 + 1);
  EXPECT_EQ(s.workload_sent, 1);
  EXPECT_EQ(s.sent, s.received + s.hellos);
  EXPECT_EQ(s.trials, 1);
  EXPECT_EQ(s.reconnects, 1);
}

TEST(UdpClient, ScriptedClutchReachMovesTheSlaveByTheDisplacementInsideTheWorkspace) {
  FakeServer server;
  ClientOptions co;
  co.port = server.port();
  co.lockstep = true;
  co.exit_after_silence = 0.3;
  SimulatedDeviceParams dp;
  dp.workspace_half_extent = Vec3(0.05, 0.05, 0.05);
  SimulatedDevice dev(dp);
  ScriptOptions so;
  so.script = Script::kClutchReach;
  so.reach = Vec3(0.3, 0.0, -0.1);
  so.pause_press = 0.05;
  so.pause_release = 0.10;
  so.stroke = 0.08;
  ScriptedParticipant script(so);
  ScriptedHand hand(script, dev);
  UdpClient client(co, dev, &hand);
  ClientThread th(client);
  unsigned char buf[512];
  MasterPacket m;
  ASSERT_EQ(server.receive(buf, sizeof buf, 1.0), kMasterPacketSize);  // a hello

  // The pause: close pressed and released; then the approach, the slave following the twist
  // while the clutch is released; then closed: execute.
  std::uint32_t seq = 0, buttons_seen = 0;
  Vec3 slave = Vec3::Zero();
  const int approach = static_cast<int>(std::ceil(script.closeTime() / kDt)) + 100;
  for (int k = 0; k < 150 + approach + 100; ++k) {
    const bool paused = k < 150, closed = k >= 150 + approach;
    const double t = paused ? k * kDt : closed ? (k - 150 - approach) * kDt : (k - 150) * kDt;
    server.send(wrench(++seq, t, paused ? kFlagPaused : closed ? kFlagClosed : 0u, 0));
    std::size_t n;
    do {
      n = server.receive(buf, sizeof buf, 1.0);
      ASSERT_EQ(n, kMasterPacketSize);
      ASSERT_EQ(decodeMasterPacket(buf, kMasterPacketSize, m), PacketError::kNone);
    } while (k == 0 && m.timestamp == 0.0);  // a hello crossing the first packet
    buttons_seen |= m.buttons;
    if (!paused && !closed && !(m.buttons & kButtonClutch)) slave += kDt * m.twist.head<3>();
    if (paused) {
      EXPECT_EQ(m.buttons, t >= 0.05 && t < 0.10 ? static_cast<std::uint32_t>(kButtonClose) : 0u) << t;
    }
    if (closed && t >= 0.05) {
      EXPECT_EQ(m.buttons, static_cast<std::uint32_t>(kButtonExecute)) << t;
    }
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(m.position[i]), 0.05);
  }
  EXPECT_NEAR((slave - so.reach).norm(), 0.0, 3e-3) << "slave moved " << slave.transpose();
  std::printf("clutch-reach: slave moved %.6f %.6f %.6f m for %.3f %.3f %.3f\n", slave.x(), slave.y(), slave.z(),
              so.reach.x(), so.reach.y(), so.reach.z());
  EXPECT_TRUE(buttons_seen & kButtonClutch);
  EXPECT_TRUE(th.waitDone(2.0));
  EXPECT_LE(client.stats().max_abs_position.maxCoeff(), 0.05);
  EXPECT_EQ(client.stats().trials, 1);
}

}  // namespace
}  // namespace tov::client
