// A person's input device in a live session (`tovsim live --device`): either a real master whose
// handle state the loop reads (a MasterSource: the UDP bridge), or an input that pushes the
// simulated master handle with a hand wrench (an Operator: keyboard, mouse, SpaceMouse). Either
// way it also gives the session's buttons (LiveButton bits, each a trial's button: buttonBit).
#pragma once

#include <cstdint>
#include <string>

#include "live/live_protocol.hpp"
#include "live/udp_bridge.hpp"
#include "operators/master_source.hpp"
#include "operators/operator.hpp"
#include "sim/trial_button.hpp"

namespace tov {

/// The LiveButton bit (the wire's value) of a trial's button.
constexpr std::uint32_t buttonBit(TrialButton button) {
  switch (button) {
    case TrialButton::kClose:
      return kButtonClose;
    case TrialButton::kExecute:
      return kButtonExecute;
    case TrialButton::kReset:
      return kButtonReset;
    case TrialButton::kQuit:
      return kButtonQuit;
  }
  return 0;
}

class LiveDevice : public Operator {
 public:
  /// The real master, or null for an input that drives the simulated handle through handWrench.
  virtual MasterSource* masterSource() { return nullptr; }
  /// Reads the input (called before each tick and while waiting). Allocates nothing.
  virtual void poll() {}
  /// Whether the device has spoken yet (a UDP master: its first valid packet). The trial's clock
  /// starts then.
  virtual bool ready() const { return true; }
  /// The buttons held now (LiveButton bits).
  virtual std::uint32_t buttons() const = 0;
  /// While no haptic tick runs (waiting to start, gripper closed, between trials): tells the device,
  /// at time `t` (s; the loop's, or the pause's), that the wrench is zero, with LiveFlag `flags`.
  virtual void idle(double /*t*/, std::uint32_t /*flags*/) {}
  /// The schedule index the device is told of (the trial running, rated or next).
  virtual void setTrial(int /*trial*/) {}
  /// The NASA-TLX ratings of trial `trial`, if the device has sent them since the last call.
  virtual bool takeWorkload(int /*trial*/, Workload& /*w*/) { return false; }
  /// A line for the session's report.
  virtual std::string describe() const = 0;
  /// Its short name, e.g. "udp:47000" (the port bound) or "keyboard".
  virtual std::string name() const = 0;

  Vec6 handWrench(const OperatorInput&) override { return Vec6::Zero(); }
  OperatorState state() const override { return {-1, Pose::Identity(), false}; }
};

/// A real master over UDP (live/udp_bridge.hpp).
class UdpDevice final : public LiveDevice {
 public:
  UdpDevice(int port, double watchdog, bool lockstep = false) : bridge_(port, watchdog, lockstep) {}
  MasterSource* masterSource() override { return &bridge_; }
  void poll() override { bridge_.poll(); }
  bool ready() const override { return bridge_.started(); }
  std::uint32_t buttons() const override { return bridge_.buttons(); }
  void idle(double t, std::uint32_t flags) override { bridge_.sendIdle(t, flags); }
  void setTrial(int trial) override { bridge_.setTrial(static_cast<std::uint32_t>(trial)); }
  bool takeWorkload(int trial, Workload& w) override {
    return bridge_.takeWorkload(static_cast<std::uint32_t>(trial), w);
  }
  std::string describe() const override;
  std::string name() const override { return "udp:" + std::to_string(bridge_.port()); }
  const UdpBridge& bridge() const { return bridge_; }

 private:
  UdpBridge bridge_;
};

}  // namespace tov
