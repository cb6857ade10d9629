// The window of `tovsim live`: the scene from the `grasp` camera, the cue as an orange arrow at the
// TCP (its force part, world frame: the master frame is parallel to it), and a HUD (condition, time,
// H, |f|, whether the current grasp is admissible, the phase, missed deadlines).
//
// GLFW makes an X11 window with no GL context and reads the keyboard and mouse; the frames are
// rendered off-screen by MuJoCo through OSMesa (renders/offscreen_context.hpp, as every render of
// tovsim) and put into the window with XPutImage. So only one GL library (OSMesa) is ever loaded,
// and MuJoCo's GL loader cannot pick the wrong one. The window runs on the main thread (GLFW's
// rule), the session's 1 kHz loop on another: the loop publishes the joint state and the HUD
// (copies under a mutex) and the window renders the latest at about 30 frames a second.
//
// Keys: arrows +-x, +-y (frame m = world), Page Up / Page Down +-z, Z / X yaw; C close, E execute,
// R reset, Q or Escape quit; Space held: the clutch (the simulated handle re-centres, the slave
// holds). Mouse (--device mouse): left drag moves in the view's horizontal plane, right drag up and
// down. Between trials: the pause screen (Enter or C begins the next trial) and the NASA-TLX form
// (Up / Down choose a scale, Left / Right move its rating by 5, Enter records the six).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "live/input_devices.hpp"
#include "live/live_session.hpp"

namespace tov {

class LiveWindow final : public LiveView {
 public:
  /// Opens a width x height window for `model` (the frame must fit its off-screen buffer). Throws
  /// std::runtime_error with one line without a display (DISPLAY unset or unreachable).
  LiveWindow(const mjModel* model, int width = 1024, int height = 768);
  ~LiveWindow() override;
  LiveWindow(const LiveWindow&) = delete;
  LiveWindow& operator=(const LiveWindow&) = delete;

  void publish(const mjData* d, const LiveHud& hud) override;
  std::uint32_t takeButtons() override;
  bool takeWorkload(Workload& w) override;

  /// The keyboard and mouse as read by the window.
  const InputState& input() const { return input_; }

  /// Handles events and renders the latest published state; false once the window is closed.
  /// Main thread only.
  bool frame();
  /// Writes the last frame as a PNG (renders/image.hpp). Main thread only.
  void writePng(const std::string& path) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  InputState input_;
};

}  // namespace tov
