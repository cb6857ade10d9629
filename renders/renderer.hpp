// The rendering facade: one model, one off-screen context, one scene, one frame buffer.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>

#include <mujoco/mujoco.h>

#include "core/se3.hpp"
#include "renders/camera.hpp"
#include "renders/image.hpp"
#include "renders/offscreen_context.hpp"

namespace tov {

/// A non-owning reference to a callable `void(mjvScene*)` that adds overlay geoms (see
/// overlays.hpp) after mjv_updateScene. Unlike std::function it never allocates; the callable
/// must outlive the call it is passed to (a lambda written in the call is fine).
class OverlayFn {
 public:
  OverlayFn() = default;
  template <class F,
            class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, OverlayFn> && std::is_invocable_v<F&, mjvScene*>>>
  OverlayFn(F&& f)  // NOLINT(google-explicit-constructor): passed inline as a lambda
      : object_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* object, mjvScene* scn) { (*static_cast<std::remove_reference_t<F>*>(object))(scn); }) {
    static_assert(!std::is_function_v<std::remove_reference_t<F>>, "wrap a plain function in a lambda");
  }
  explicit operator bool() const { return call_ != nullptr; }
  void operator()(mjvScene* scn) const { call_(object_, scn); }

 private:
  void* object_ = nullptr;
  void (*call_)(void*, mjvScene*) = nullptr;
};

/// Renders a model's state off-screen into an RGB image: owns the OffscreenContext, the
/// mjvScene (maxgeom geoms: the model's plus room for overlays), the mjvOption (MuJoCo's
/// defaults; change them through options()) and the mjvCamera.
///
/// One renderer per thread (its GL context is current on the thread that uses it). The model
/// must outlive the renderer. render() allocates nothing once the first frame is done.
class Renderer {
 public:
  static constexpr int kDefaultMaxGeom = 10000;

  /// A width x height renderer for `model`. Throws RenderError (see OffscreenContext) if the
  /// frame does not fit the model's <visual><global offwidth offheight>.
  Renderer(const mjModel* model, int width, int height, int maxgeom = kDefaultMaxGeom);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `data`'s state (mj_forward or mj_kinematics must have run) from `camera`, with the
  /// overlay geoms that `overlay` adds, and returns the frame (valid until the next render).
  /// MuJoCo's mjv_updateScene takes a non-const mjData and uses its stack as scratch; the state
  /// is not changed, but do not render one mjData from two threads at once.
  /// Throws RenderError for an unknown named camera.
  const RgbImage& render(const mjData* data, const CameraPreset& camera, OverlayFn overlay = {});

  /// The last rendered frame.
  const RgbImage& image() const { return image_; }
  /// Writes the last rendered frame as a PNG, atomically. Throws RenderError.
  void writePng(const std::string& path) const;

  /// Pixel (x right, y down, from the top-left) of world point `p` in the last rendered frame;
  /// nullopt if behind the camera or nothing was rendered yet.
  std::optional<std::array<double, 2>> project(const Vec3& p) const;

  int width() const { return context_.width(); }
  int height() const { return context_.height(); }
  mjvOption& options() { return option_; }
  const mjvScene& scene() const { return scene_; }
  const mjvCamera& camera() const { return camera_; }
  OffscreenContext& context() { return context_; }
  const OffscreenContext& context() const { return context_; }

 private:
  const mjModel* model_;
  OffscreenContext context_;
  mjvScene scene_{};
  mjvOption option_{};
  mjvCamera camera_{};
  RgbImage image_;
  bool rendered_ = false;
};

}  // namespace tov
