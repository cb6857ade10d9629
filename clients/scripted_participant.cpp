#include "clients/scripted_participant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/timing_law.hpp"

namespace tov::client {

namespace {
constexpr double kShortestMove = 0.2;  // s: a remainder stroke of a few mm still moves gently
}  // namespace

Phase phaseOf(std::uint32_t flags) {
  if (flags & kFlagWorkload) return Phase::kWorkload;
  if (flags & kFlagPaused) return Phase::kPaused;
  if (flags & kFlagClosed) return Phase::kClosed;
  return Phase::kApproach;
}

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::kApproach:
      return "approach";
    case Phase::kClosed:
      return "closed";
    case Phase::kPaused:
      return "paused";
    case Phase::kWorkload:
      return "workload";
  }
  return "?";
}

ScriptedParticipant::ScriptedParticipant(const ScriptOptions& o) : o_(o) {
  if (!(o.reach_time > 0.0)) throw std::invalid_argument("--reach-time must be positive (s)");
  if (!(o.execute_delay >= 0.0)) throw std::invalid_argument("the execute delay must not be negative (s)");
  if (!o.reach.allFinite()) throw std::invalid_argument("--reach must be finite (m)");
  length_ = o.reach.norm();
  if (o.script == Script::kClutchReach) {
    if (!(o.stroke > 0.0)) throw std::invalid_argument("--stroke must be positive (m)");
    if (!(length_ > 0.0)) throw std::invalid_argument("clutch-reach needs a non-zero --reach");
    u_ = o.reach / length_;
    // The smallest n with n strokes >= |d| (a hair of tolerance, so that 0.12 / 0.06 is 2, not 3).
    strokes_ = std::max(1, static_cast<int>(std::ceil(length_ / o.stroke - 1e-9)));
    stroke_time_ = std::max(kShortestMove, o.reach_time * std::min(o.stroke, length_) / length_);
  }
}

double ScriptedParticipant::motionEnd() const {
  if (o_.script == Script::kReach) return o_.reach_time;
  double end = stroke_time_ + o_.settle;  // the clutched move to the first stroke's start
  for (int k = 0; k < strokes_; ++k) {
    const double len = std::min(o_.stroke, length_ - k * o_.stroke);
    const double T = std::max(kShortestMove, stroke_time_ * len / std::min(o_.stroke, length_));
    end += (k + 1 < strokes_ ? 2.0 : 1.0) * (T + o_.settle);
  }
  return end;
}

double ScriptedParticipant::closeTime() const {
  const double at = o_.close_at >= 0.0 ? o_.close_at : motionEnd() + 0.5;
  return o_.script == Script::kClutchReach ? std::max(at, motionEnd()) : at;
}

HandCommand ScriptedParticipant::approachAt(double t, const Vec3& p0) const {
  HandCommand c;
  const std::uint32_t close = t >= closeTime() ? static_cast<std::uint32_t>(kButtonClose) : 0u;
  if (o_.script == Script::kReach) {
    const TimingSample s = minimumJerk(t, o_.reach_time);
    c.position = p0 + s.s * o_.reach;
    c.velocity = s.s_dot * o_.reach;
    c.buttons = close;
    return c;
  }
  // Walk the moves in order; the first one not yet over (with its rest) gives the command.
  const Vec3 a = o_.centre - 0.5 * o_.stroke * u_;
  double start = 0.0;
  const auto during = [&](const Vec3& from, const Vec3& to, double T, bool clutched) {
    if (t >= start + T + o_.settle) {
      start += T + o_.settle;
      return false;
    }
    const TimingSample s = minimumJerk(t - start, T);
    c.position = from + s.s * (to - from);
    c.velocity = s.s_dot * (to - from);
    c.buttons = clutched ? static_cast<std::uint32_t>(kButtonClutch) : 0u;
    return true;
  };
  if (during(p0, a, stroke_time_, true)) return c;
  for (int k = 0; k < strokes_; ++k) {
    const double len = std::min(o_.stroke, length_ - k * o_.stroke);
    const double T = std::max(kShortestMove, stroke_time_ * len / std::min(o_.stroke, length_));
    const Vec3 b = a + len * u_;
    if (during(a, b, T, false)) return c;
    if (k + 1 < strokes_ && during(b, a, T, true)) return c;
  }
  c.position = a + (length_ - (strokes_ - 1) * o_.stroke) * u_;  // at rest at the last stroke's end
  c.buttons = close;
  return c;
}

void ScriptedParticipant::update(Phase phase, std::uint32_t trial, double t, const Vec3& handle_position) {
  if (!have_phase_) command_.position = handle_position;  // hold the handle where it is found
  const bool entered = !have_phase_ || phase != phase_;
  const bool new_approach = phase == Phase::kApproach && (entered || trial != trial_ || t < last_t_);
  if (phase == Phase::kClosed && entered) closed_since_ = t;
  have_phase_ = true;
  phase_ = phase;
  trial_ = trial;
  last_t_ = t;
  switch (phase) {
    case Phase::kApproach:
      if (new_approach) {
        p0_ = handle_position;
        ++trials_begun_;
      }
      command_ = approachAt(t, p0_);
      return;
    case Phase::kClosed:
      command_.velocity.setZero();
      // A nanosecond of slack: 3.05 - 3.0 is a hair under 0.05 in binary.
      command_.buttons = t - closed_since_ >= o_.execute_delay - 1e-9 ? static_cast<std::uint32_t>(kButtonExecute) : 0u;
      return;
    case Phase::kPaused:
      command_.position = o_.centre;
      command_.velocity.setZero();
      command_.buttons = t >= o_.pause_press && t < o_.pause_release ? static_cast<std::uint32_t>(kButtonClose) : 0u;
      return;
    case Phase::kWorkload:
      command_.velocity.setZero();
      command_.buttons = 0;
      return;
  }
}

void ScriptedParticipant::ratings(std::uint32_t trial, double out[kTlxScales]) {
  for (int i = 0; i < kTlxScales; ++i) {
    const std::uint64_t mark = (3ull * trial + 7ull * static_cast<std::uint64_t>(i) + 2ull) % 21ull;  // no wrap
    out[i] = 5.0 * static_cast<double>(mark);
  }
}

void ScriptedHand::onWrench(const WrenchPacket& w, const HandleState& handle) {
  const Phase phase = phaseOf(w.flags);
  // At each pause the simulated person sets the handle down at rest at the workspace's centre, so
  // that every trial starts from the same state whatever came before it (and a restarted client
  // gives the same trials as one that ran on).
  Vec3 position = handle.position;
  if (phase == Phase::kPaused && (!have_phase_ || phase != phase_)) {
    position = device_.params().workspace_centre;
    device_.reset(position, Quat::Identity(), Vec6::Zero());
  }
  have_phase_ = true;
  phase_ = phase;
  script_.update(phase, w.trial, w.timestamp, position);
  const HandCommand& c = script_.command();
  device_.setHand(c.position, c.velocity);
  device_.setButtons(c.buttons);
}

bool ScriptedHand::rate(std::uint32_t trial, double ratings[kTlxScales]) {
  ScriptedParticipant::ratings(trial, ratings);
  return true;
}

}  // namespace tov::client
