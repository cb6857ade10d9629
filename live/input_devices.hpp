// The input devices of a live session without a real master: keyboard, mouse and SpaceMouse push
// the simulated master handle (the device model of eq. 17) with a hand wrench, and the cue pushes it
// too, so that a person sees the cue move the gripper (docs/design.md section 4). The keyboard and
// mouse are read by the window (live/live_window.hpp), which writes an InputState; the SpaceMouse
// through libspnav from spacenavd.
//
// Frames: the wrench is in the master frame m (parallel to the world: x away from the robot base,
// z up). Units: N, N m, N s/m.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "live/live_device.hpp"

namespace tov {

/// Movement keys held (bit mask): translation along +-x, +-y, +-z of frame m, yaw about +-z.
enum InputKey : std::uint32_t {
  kKeyXPlus = 1u << 0,
  kKeyXMinus = 1u << 1,
  kKeyYPlus = 1u << 2,
  kKeyYMinus = 1u << 3,
  kKeyZPlus = 1u << 4,
  kKeyZMinus = 1u << 5,
  kKeyYawPlus = 1u << 6,
  kKeyYawMinus = 1u << 7,
};

/// What the window has read from the keyboard and mouse, shared with the loop's thread.
struct InputState {
  std::atomic<std::uint32_t> keys{0};  ///< InputKey bits held now
  std::atomic<std::uint32_t> held{0};  ///< LiveButton bits held now (the clutch: Space)
  /// The mouse drag's force (N, frame m), set by the window from the drag and the camera.
  std::atomic<float> drag_fx{0.0f}, drag_fy{0.0f}, drag_fz{0.0f};
};

/// The person's hand on the simulated handle: a commanded wrench plus viscous resistance (as the
/// passive follower's: 4 N s/m and 0.02 N m s/rad), so that the handle stops when the input does.
struct HandInput {
  double key_force = 1.0;    ///< N per held key (steady handle speed 1 / (8 + 4) = 0.083 m/s)
  double key_torque = 0.02;  ///< N m per held yaw key
  double damping_translation = 4.0;
  double damping_rotation = 0.02;
  double max_force = 4.0;  ///< N, the mouse's and SpaceMouse's limit
  double max_torque = 0.04;
};

/// Keys (held): see InputKey. Buttons come from the window's keys (LiveView::takeButtons).
class KeyboardDevice final : public LiveDevice {
 public:
  KeyboardDevice(const InputState& input, const HandInput& hand = {}) : input_(input), hand_(hand) {}
  Vec6 handWrench(const OperatorInput& in) override;
  std::uint32_t buttons() const override { return input_.held.load(); }
  std::string describe() const override { return "keyboard"; }
  std::string name() const override { return "keyboard"; }

 private:
  const InputState& input_;
  HandInput hand_;
};

/// Left drag: a force along the view's horizontal plane; right drag: up and down.
class MouseDevice final : public LiveDevice {
 public:
  MouseDevice(const InputState& input, const HandInput& hand = {}) : input_(input), hand_(hand) {}
  Vec6 handWrench(const OperatorInput& in) override;
  std::uint32_t buttons() const override { return input_.held.load(); }
  std::string describe() const override { return "mouse"; }
  std::string name() const override { return "mouse"; }

 private:
  const InputState& input_;
  HandInput hand_;
};

/// A 3Dconnexion SpaceMouse through spacenavd (libspnav): its six axes (about +-350 counts at full
/// deflection) give the hand wrench, button 0 closes and button 1 executes. Throws
/// std::runtime_error with one line if spacenavd cannot be reached (or tovsim was built without
/// libspnav).
class SpaceMouseDevice final : public LiveDevice {
 public:
  explicit SpaceMouseDevice(const HandInput& hand = {});
  ~SpaceMouseDevice() override;
  void poll() override;
  Vec6 handWrench(const OperatorInput& in) override;
  std::uint32_t buttons() const override { return buttons_; }
  std::string describe() const override;
  std::string name() const override { return "spacemouse"; }

 private:
  HandInput hand_;
  Vec6 axes_ = Vec6::Zero();  // the last motion event, in [-1, 1]
  std::uint32_t buttons_ = 0;
  long events_ = 0;
};

/// The input a hand gives with these bits held and this drag force (N, frame m), with the handle
/// moving at `twist`.
Vec6 handFromInput(const HandInput& hand, std::uint32_t keys, const Vec3& drag, const Vec6& twist);

}  // namespace tov
