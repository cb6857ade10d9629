#include "renders/offscreen_context.hpp"

#include <cstdlib>
#include <mutex>

#include <GL/osmesa.h>
#include <dlfcn.h>

#include "renders/render_error.hpp"

namespace tov {
namespace {

/// llvmpipe (Mesa 22.3, Debian 12) rasterizes on threads of its own, shared by every context,
/// and their fences race with the rendering thread: lp_fence_signal unlocks a fence's mutex that
/// the rendering thread may already have destroyed and freed, having read the fence's count
/// without that mutex (lp_fence_signalled); the rasterizer holds no reference to the fence it
/// signals, so nothing orders its unlock before the free. ThreadSanitizer reports it in every run
/// that renders; tests/osmesa_fence_race.cpp shows it with OSMesa alone. With LP_NUM_THREADS=0
/// llvmpipe has no rasterizer threads: each context rasterizes on the thread that renders, and
/// the race is gone. Mesa reads the variable once, when the first context creates its screen, so
/// it is set when this library is loaded, before main and before any thread exists (setenv is not
/// safe against a concurrent getenv). A value the user set is kept.
[[maybe_unused]] const bool kNoRasterizerThreads = [] {
  return ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0) == 0;
}();

/// Serialises context creation and destruction: MuJoCo's glad loader fills a global table.
std::mutex& glMutex() {
  static std::mutex m;
  return m;
}

/// True if the global symbol scope has eglGetProcAddress, which MuJoCo's loader prefers to
/// OSMesaGetProcAddress (it would then fail to load GL and exit the process).
bool eglInGlobalScope() {
  void* self = ::dlopen(nullptr, RTLD_LAZY);
  if (self == nullptr) return false;
  const bool found = ::dlsym(self, "eglGetProcAddress") != nullptr;
  ::dlclose(self);
  return found;
}

/// glGetString of the current OSMesa context, through OSMesa's own loader (not whichever
/// libGL the linker bound `glGetString` to). Empty if unavailable.
std::string glString(GLenum name) {
  using GetString = const GLubyte* (*)(GLenum);
  auto fn = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
  const GLubyte* s = fn != nullptr ? fn(name) : nullptr;
  return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

OffscreenContext::OffscreenContext(const mjModel* model, int width, int height, int fontscale)
    : width_(width), height_(height) {
  if (model == nullptr) throw RenderError("OffscreenContext: null model");
  if (width <= 0 || height <= 0) {
    throw RenderError("OffscreenContext: frame size " + sizeText(width, height) + " must be positive");
  }
  const int offw = model->vis.global.offwidth;
  const int offh = model->vis.global.offheight;
  if (width > offw || height > offh) {
    throw RenderError("OffscreenContext: requested frame " + sizeText(width, height) +
                      " is larger than the model's off-screen buffer " + sizeText(offw, offh) +
                      "; raise <visual><global offwidth=\"" + std::to_string(width) + "\" offheight=\"" +
                      std::to_string(height) + "\"/> in the MJCF");
  }
  if (eglInGlobalScope()) {
    throw RenderError(
        "OffscreenContext: libEGL is loaded in this process; MuJoCo 2.2's GL loader would pick "
        "eglGetProcAddress over OSMesa and fail. Do not link libEGL next to tov_render");
  }

  std::lock_guard<std::mutex> lock(glMutex());
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (ctx == nullptr) throw RenderError("OffscreenContext: OSMesaCreateContextExt failed");
  osmesa_ = ctx;
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  mjr_defaultContext(&con_);
  bool made = false;
  try {
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw RenderError("OffscreenContext: OSMesaMakeCurrent failed for " + sizeText(width, height));
    }
    gl_renderer_ = glString(GL_RENDERER);
    gl_version_ = glString(GL_VERSION);
    if (gl_version_.empty()) throw RenderError("OffscreenContext: no GL version from OSMesa");

    mjr_makeContext(model, &con_, fontscale);  // on failure MuJoCo reports with mju_error
    made = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    if (con_.currentBuffer != mjFB_OFFSCREEN) {
      throw RenderError("OffscreenContext: MuJoCo has no off-screen framebuffer (GL " + gl_version_ + ", " +
                        gl_renderer_ + ")");
    }
    if (con_.offWidth < width || con_.offHeight < height) {
      throw RenderError("OffscreenContext: MuJoCo's off-screen buffer is " + sizeText(con_.offWidth, con_.offHeight) +
                        ", smaller than the frame " + sizeText(width, height));
    }
  } catch (...) {
    if (made) mjr_freeContext(&con_);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    osmesa_ = nullptr;
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  if (osmesa_ == nullptr) return;
  std::lock_guard<std::mutex> lock(glMutex());
  // mjr_freeContext deletes the GL objects of the current context: make it ours first.
  if (bind()) mjr_freeContext(&con_);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(osmesa_));
}

bool OffscreenContext::bind() noexcept {
  auto ctx = static_cast<OSMesaContext>(osmesa_);
  if (OSMesaGetCurrentContext() == ctx) return true;
  return OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) != GL_FALSE;
}

void OffscreenContext::makeCurrent() {
  if (!bind()) throw RenderError("OffscreenContext: OSMesaMakeCurrent failed");
}

}  // namespace tov
