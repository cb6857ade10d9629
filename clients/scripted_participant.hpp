// A deterministic stand-in for a person at the master: from what the server's WrenchPackets say
// (the phase, the trial, its time) it moves the hand target, holds the buttons and gives the
// workload ratings. Frame m, m, s (clients/haptic_device.hpp).
//
// Scripts of the approach (t: the trial's loop time, 0 at its start; p0: the handle's position then):
//   reach         the hand target moves p0 -> p0 + d along a minimum-jerk profile over `reach_time`.
//   clutch-reach  the same displacement d in strokes of at most `stroke` along u = d / |d|, centred on
//                 the workspace centre c: the hand first moves (clutch held, so the slave stays) to
//                 A = c - u stroke/2; then each stroke moves A -> A + u len (clutch released) and, but
//                 after the last, returns to A with the clutch held. The strokes' lengths sum to |d|.
//                 Every move is minimum-jerk and followed by a rest of `settle` s, so that the handle
//                 has caught up with the hand before the clutch changes.
// Then close is held from the close time; in the closed phase execute is pressed once `execute_delay`
// s of closed time have passed (the WrenchPackets' timestamps). Between trials (paused) close is
// pressed at 0.05 s of pause time and released at 0.10 s, which begins the next trial.
#pragma once

#include <cstdint>

#include "clients/haptic_device.hpp"
#include "clients/simulated_device.hpp"

namespace tov::client {

/// The session's phase as a WrenchPacket's flags give it.
enum class Phase {
  kApproach,  ///< no phase flag: the approach of trial `trial` runs
  kClosed,    ///< kFlagClosed: the approach has ended, waiting for execute
  kPaused,    ///< kFlagPaused: between trials
  kWorkload,  ///< kFlagWorkload: the ratings of trial `trial` are wanted
};
Phase phaseOf(std::uint32_t flags);
const char* phaseName(Phase p);

enum class Script { kReach, kClutchReach };

struct ScriptOptions {
  Script script = Script::kReach;
  Vec3 reach = Vec3(0.05, 0.0, -0.08);  ///< m, d: the displacement of the reach, frame m
  double reach_time = 2.0;              ///< s: the reach (clutch-reach: all strokes together)
  /// s of trial time from which close is held; negative: 0.5 s after the motion ends. A clutch-reach
  /// never closes before its motion ends.
  double close_at = -1.0;
  double execute_delay = 0.05;  ///< s of closed time before execute is pressed
  double stroke = 0.06;         ///< m, clutch-reach: the longest stroke
  Vec3 centre = Vec3::Zero();   ///< m, clutch-reach: the workspace centre, frame m
  double settle = 0.15;         ///< s, clutch-reach: the rest after each move
  /// The pause: the hand brings the handle back to the workspace's centre (as a person re-centres
  /// between trials), then presses close at pause_press and releases it at pause_release (s of
  /// pause time).
  double pause_press = 0.5;
  double pause_release = 0.55;
};

/// What the hand does at one instant.
struct HandCommand {
  Vec3 position = Vec3::Zero();  ///< m, the hand target, frame m
  Vec3 velocity = Vec3::Zero();  ///< m/s
  std::uint32_t buttons = 0;     ///< LiveButton bits
};

class ScriptedParticipant {
 public:
  /// Throws std::invalid_argument on a non-positive reach time or stroke, or a negative delay.
  explicit ScriptedParticipant(const ScriptOptions& o);

  /// One WrenchPacket's view: its phase, trial and timestamp, and the handle's position last read.
  /// A new approach (entered from another phase, a new trial index, or its time running backwards
  /// after a reset) restarts the script from `handle_position`. Allocates nothing.
  void update(Phase phase, std::uint32_t trial, double t, const Vec3& handle_position);
  const HandCommand& command() const { return command_; }

  /// The approach's command at trial time `t` for a trial that began with the handle at `p0`.
  HandCommand approachAt(double t, const Vec3& p0) const;
  /// s of trial time at which the hand has reached p0 + d (clutch-reach: after the last rest).
  double motionEnd() const;
  /// s of trial time from which close is held.
  double closeTime() const;
  /// The clutch-reach's strokes (1 for a reach).
  int strokes() const { return strokes_; }
  /// Approaches begun.
  long trialsBegun() const { return trials_begun_; }
  const ScriptOptions& options() const { return o_; }

  /// The deterministic ratings of trial k: rating_i = 5 ((3k + 7i + 2) mod 21), 0..100.
  static void ratings(std::uint32_t trial, double out[kTlxScales]);

 private:
  ScriptOptions o_;
  double length_ = 0.0;     // m, |d|
  Vec3 u_ = Vec3::UnitX();  // d / |d|
  int strokes_ = 1;
  double stroke_time_ = 0.0;  // s, a full stroke's (and each clutched move's) duration
  HandCommand command_;
  Vec3 p0_ = Vec3::Zero();
  bool have_phase_ = false;
  Phase phase_ = Phase::kPaused;
  std::uint32_t trial_ = 0;
  double last_t_ = 0.0;
  double closed_since_ = 0.0;  // s, the timestamp of the first closed packet
  long trials_begun_ = 0;
};

/// A ScriptedParticipant's hand on a SimulatedDevice: sets the device's hand target and buttons
/// from the script each packet, and rates from the script.
class ScriptedHand final : public Participant {
 public:
  ScriptedHand(ScriptedParticipant& script, SimulatedDevice& device) : script_(script), device_(device) {}
  void onWrench(const WrenchPacket& w, const HandleState& handle) override;
  bool rate(std::uint32_t trial, double ratings[kTlxScales]) override;

 private:
  ScriptedParticipant& script_;
  SimulatedDevice& device_;
  Phase phase_ = Phase::kApproach;
  bool have_phase_ = false;
};

}  // namespace tov::client
