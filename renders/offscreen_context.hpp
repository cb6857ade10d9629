// An off-screen OpenGL context for MuJoCo: OSMesa (Mesa's software rasteriser, llvmpipe), no
// display, no window system, no GPU.
//
// Why OSMesa works with Debian's libmujoco 2.2.2: MuJoCo links no GL library; at mjr_makeContext
// its glad loader looks, in the process's global symbol scope, for eglGetProcAddress, then
// OSMesaGetProcAddress, then glXGetProcAddressARB (and else scans the loaded libraries for
// libGLX/libGL/libEGL/libOSMesa). Linking libOSMesa (and not libEGL) makes it pick
// OSMesaGetProcAddress, which hands out the entry points of the context made current here. If
// libEGL is in the global scope, glad would pick EGL's loader, fail, and MuJoCo would exit the
// process: the constructor checks this first and throws instead.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace tov {

/// RAII owner of an OSMesa context (RGBA, 24-bit depth, 8-bit stencil) and of MuJoCo's GPU
/// resources (mjrContext) for one model, rendering into MuJoCo's off-screen framebuffer
/// (mjFB_OFFSCREEN, multisampled as the model's <visual><quality offsamples> says).
///
/// The frame is width x height pixels and must fit MuJoCo's off-screen buffer, whose size is the
/// model's <visual><global offwidth offheight> (default 640 x 480). The context is current on
/// the constructing thread; use one context per thread and call makeCurrent() before rendering
/// if a thread owns several. Construction and destruction are serialised process-wide (MuJoCo's
/// GL loader has global state). Not copyable or movable (MuJoCo keeps GL names of this context).
class OffscreenContext {
 public:
  /// Creates the context and MuJoCo's resources. `fontscale` is an mjtFontScale.
  /// Throws RenderError if the frame is empty or larger than the model's off-screen buffer, if
  /// OSMesa fails, or if MuJoCo cannot get an off-screen framebuffer.
  OffscreenContext(const mjModel* model, int width, int height, int fontscale = mjFONTSCALE_100);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread (a no-op if it already is).
  void makeCurrent();

  /// Frame size in pixels.
  int width() const { return width_; }
  int height() const { return height_; }
  /// The frame's viewport in MuJoCo's off-screen buffer: (0, 0, width, height), origin bottom-left.
  mjrRect viewport() const { return mjrRect{0, 0, width_, height_}; }

  /// MuJoCo's rendering context (for mjr_render, mjr_readPixels, ...).
  mjrContext* mjr() { return &con_; }
  const mjrContext* mjr() const { return &con_; }

  /// GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& glRenderer() const { return gl_renderer_; }
  const std::string& glVersion() const { return gl_version_; }

 private:
  bool bind() noexcept;  // makes the context current; false on failure

  void* osmesa_ = nullptr;             // OSMesaContext (kept opaque: no GL headers here)
  std::vector<unsigned char> buffer_;  // OSMesa's window buffer, width x height x RGBA8
  mjrContext con_{};
  int width_ = 0;
  int height_ = 0;
  std::string gl_renderer_;
  std::string gl_version_;
};

}  // namespace tov
