#include "live/live_window.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "renders/camera.hpp"
#include "renders/image.hpp"
#include "renders/offscreen_context.hpp"
#include "renders/overlays.hpp"
#include "sim/mujoco_model.hpp"

// GLFW and X11 last: Xlib defines macros (None, Success, Status, ...) that clash with Eigen.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
// GLFW's X11 accessors (glfw3native.h would also need the Xrandr headers for nothing else).
extern "C" Display* glfwGetX11Display(void);
extern "C" Window glfwGetX11Window(GLFWwindow* window);

namespace tov {

namespace {

std::string g_glfw_error;  // the last GLFW error (GLFW reports through a callback)
void onGlfwError(int, const char* text) { g_glfw_error = text ? text : "?"; }

constexpr double kArrowMPerN = 0.04;  ///< cue arrow length (m) per N (as the trial videos)

/// "[##########----------]": a rating's bar, one mark per 5.
std::string ratingBar(double rating) {
  const int filled = static_cast<int>(std::lround(rating / 5.0));
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(20 - filled), '-') + "]";
}

/// The HUD of the trial, or the screen between trials over the scene.
void drawHud(const LiveHud& hud, const Workload& form, int form_scale, const mjrRect& viewport, const mjrContext* con) {
  char text[1024], values[1024];
  switch (hud.screen) {
    case LiveScreen::kTrial:
      std::snprintf(values, sizeof values, "%s\n%.2f s\n%s\n%.2f N\n%s\n%s%s\n%ld / %ld", hud.condition, hud.t,
                    hud.feasible ? (std::to_string(hud.H).substr(0, 6)).c_str() : "-", hud.force,
                    hud.admissible ? "yes" : "NO", hud.phase, hud.clutched ? " (clutch)" : "", hud.missed, hud.ticks);
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "condition\ntime\nH\n|f|\nadmissible\nphase\nmissed / ticks",
                  values, con);
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport,
                  "arrows, PgUp/PgDn: move   Z/X: yaw   mouse: drag   Space: clutch\n"
                  "C close   E execute   R reset   Q quit",
                  nullptr, con);
      return;
    case LiveScreen::kPause:
      std::snprintf(values, sizeof values, "%d of %d\n%s\n\nPress Enter (or close on the handle) to begin",
                    hud.trial + 1, hud.trials, hud.next);
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "Trial\nNext\n\n", values, con);
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, "Enter: begin   Q: end the session", nullptr, con);
      return;
    case LiveScreen::kWorkload: {
      std::snprintf(text, sizeof text, "Workload of trial %d of %d (NASA-TLX)\n\n", hud.trial + 1, hud.trials);
      std::string names = text, marks = "\n\n";
      for (int i = 0; i < kTlxScales; ++i) {
        names += std::string(i == form_scale ? "> " : "  ") + kTlxScaleNames[i] + "\n";
        marks += ratingBar(form.ratings[static_cast<std::size_t>(i)]) + " " +
                 std::to_string(static_cast<int>(std::lround(form.ratings[static_cast<std::size_t>(i)]))) + "\n";
      }
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, names.c_str(), marks.c_str(), con);
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport,
                  "Up/Down: scale   Left/Right: -5/+5 (0 very low, 100 very high; performance: 0 perfect, 100 "
                  "failure)\nEnter: record the six ratings",
                  nullptr, con);
      return;
    }
    case LiveScreen::kDone:
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "The session is over", nullptr, con);
      return;
  }
}
constexpr double kDragNPerPixel = 0.02;  ///< mouse drag force (N) per pixel

}  // namespace

struct LiveWindow::Impl {
  const mjModel* model = nullptr;
  int width = 0, height = 0;
  GLFWwindow* window = nullptr;
  Display* display = nullptr;
  ::Window xwindow = 0;
  GC gc = nullptr;
  XImage* ximage = nullptr;
  std::unique_ptr<OffscreenContext> context;
  mjvScene scene{};
  mjvOption option{};
  mjvCamera camera{};
  MjDataPtr view_data;
  RgbImage frame;
  InputState* input = nullptr;
  std::atomic<std::uint32_t> buttons{0};
  // Published by the loop.
  std::mutex mutex;
  std::vector<double> qpos;
  LiveHud hud;
  // The NASA-TLX form (under the mutex): its ratings, the scale chosen, and whether Enter gave them.
  Workload form;
  int form_scale = 0;
  bool form_given = false;
  bool have_state = false;
  // The mouse drag.
  bool left = false, right = false;
  double press_x = 0.0, press_y = 0.0;
  Vec3 view_right = Vec3::UnitY(), view_forward = -Vec3::UnitX();  // horizontal, from the camera

  void onKey(int key, int action) {
    static constexpr struct {
      int key;
      std::uint32_t bit;
    } kMoves[] = {{GLFW_KEY_UP, kKeyXMinus},   {GLFW_KEY_DOWN, kKeyXPlus},    {GLFW_KEY_LEFT, kKeyYMinus},
                  {GLFW_KEY_RIGHT, kKeyYPlus}, {GLFW_KEY_PAGE_UP, kKeyZPlus}, {GLFW_KEY_PAGE_DOWN, kKeyZMinus},
                  {GLFW_KEY_Z, kKeyYawPlus},   {GLFW_KEY_X, kKeyYawMinus}};
    for (const auto& m : kMoves)
      if (m.key == key) {
        if (action == GLFW_PRESS) input->keys.fetch_or(m.bit);
        if (action == GLFW_RELEASE) input->keys.fetch_and(~m.bit);
      }
    if (key == GLFW_KEY_SPACE && action == GLFW_PRESS) input->held.fetch_or(kButtonClutch);
    if (key == GLFW_KEY_SPACE && action == GLFW_RELEASE) input->held.fetch_and(~kButtonClutch);
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    LiveScreen screen;
    {
      std::lock_guard<std::mutex> lock(mutex);
      screen = hud.screen;
      if (screen == LiveScreen::kWorkload) {
        if (key == GLFW_KEY_UP) form_scale = (form_scale + kTlxScales - 1) % kTlxScales;
        if (key == GLFW_KEY_DOWN) form_scale = (form_scale + 1) % kTlxScales;
        double& r = form.ratings[static_cast<std::size_t>(form_scale)];
        if (key == GLFW_KEY_LEFT) r = std::max(0.0, r - 5.0);
        if (key == GLFW_KEY_RIGHT) r = std::min(100.0, r + 5.0);
        if (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) form_given = true;
      }
    }
    if (action != GLFW_PRESS) return;
    if (screen == LiveScreen::kPause && (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER))
      buttons.fetch_or(kButtonClose);
    if (key == GLFW_KEY_C) buttons.fetch_or(kButtonClose);
    if (key == GLFW_KEY_E) buttons.fetch_or(kButtonExecute);
    if (key == GLFW_KEY_R) buttons.fetch_or(kButtonReset);
    if (key == GLFW_KEY_Q || key == GLFW_KEY_ESCAPE) buttons.fetch_or(kButtonQuit);
  }

  void onMouseButton(int button, int action) {
    double x, y;
    glfwGetCursorPos(window, &x, &y);
    const bool down = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) left = down;
    if (button == GLFW_MOUSE_BUTTON_RIGHT) right = down;
    press_x = x;
    press_y = y;
    if (!left && !right) {
      input->drag_fx = input->drag_fy = input->drag_fz = 0.0f;
    }
  }

  void onCursor(double x, double y) {
    const double dx = x - press_x, dy = y - press_y;  // pixels, x right, y down
    Vec3 f = Vec3::Zero();
    if (left) f = kDragNPerPixel * (dx * view_right - dy * view_forward);
    if (right) f = kDragNPerPixel * -dy * Vec3::UnitZ();
    input->drag_fx = static_cast<float>(f.x());
    input->drag_fy = static_cast<float>(f.y());
    input->drag_fz = static_cast<float>(f.z());
  }
};

LiveWindow::LiveWindow(const mjModel* model, int width, int height) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.model = model;
  w.width = width;
  w.height = height;
  w.input = &input_;
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit())
    throw std::runtime_error("live: no display for the window (" + g_glfw_error +
                             "); set DISPLAY, run under xvfb-run, or use --headless --device udp:PORT");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // frames come from OSMesa, not a GL context here
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  w.window = glfwCreateWindow(width, height, "tovsim live", nullptr, nullptr);
  if (!w.window) {
    glfwTerminate();
    throw std::runtime_error("live: cannot open the window (" + g_glfw_error + ")");
  }
  glfwSetWindowUserPointer(w.window, &w);
  glfwSetKeyCallback(w.window, [](GLFWwindow* win, int key, int, int action, int) {
    static_cast<Impl*>(glfwGetWindowUserPointer(win))->onKey(key, action);
  });
  glfwSetMouseButtonCallback(w.window, [](GLFWwindow* win, int button, int action, int) {
    static_cast<Impl*>(glfwGetWindowUserPointer(win))->onMouseButton(button, action);
  });
  glfwSetCursorPosCallback(w.window, [](GLFWwindow* win, double x, double y) {
    static_cast<Impl*>(glfwGetWindowUserPointer(win))->onCursor(x, y);
  });

  w.display = glfwGetX11Display();
  w.xwindow = glfwGetX11Window(w.window);
  const int screen = DefaultScreen(w.display);
  const int depth = DefaultDepth(w.display, screen);
  if (depth != 24 && depth != 32) {
    glfwDestroyWindow(w.window);
    glfwTerminate();
    throw std::runtime_error("live: the display's depth is " + std::to_string(depth) + " bits; need 24 or 32");
  }
  char* pixels = static_cast<char*>(std::calloc(static_cast<std::size_t>(width) * height, 4));
  w.ximage = XCreateImage(w.display, DefaultVisual(w.display, screen), static_cast<unsigned>(depth), ZPixmap, 0, pixels,
                          static_cast<unsigned>(width), static_cast<unsigned>(height), 32, 0);
  w.gc = XCreateGC(w.display, w.xwindow, 0, nullptr);

  w.context = std::make_unique<OffscreenContext>(model, width, height, mjFONTSCALE_150);
  mjv_defaultScene(&w.scene);
  mjv_makeScene(model, &w.scene, 2000);
  mjv_defaultOption(&w.option);
  mjv_defaultCamera(&w.camera);
  applyCamera(model, CameraPreset::named("grasp"), &w.camera);
  w.view_data = makeData(model);
  w.qpos.assign(static_cast<std::size_t>(model->nq), 0.0);
  mju_copy(w.qpos.data(), model->qpos0, model->nq);
}

LiveWindow::~LiveWindow() {
  Impl& w = *impl_;
  mjv_freeScene(&w.scene);
  w.context.reset();
  if (w.ximage) XDestroyImage(w.ximage);  // frees the pixels too
  if (w.gc) XFreeGC(w.display, w.gc);
  if (w.window) glfwDestroyWindow(w.window);
  glfwTerminate();
}

void LiveWindow::publish(const mjData* d, const LiveHud& hud) {
  Impl& w = *impl_;
  std::lock_guard<std::mutex> lock(w.mutex);
  if (d) mju_copy(w.qpos.data(), d->qpos, w.model->nq);  // between trials the arm stays as last seen
  // A new form for each trial rated: every scale at the middle of its range.
  if (hud.screen == LiveScreen::kWorkload && (w.hud.screen != LiveScreen::kWorkload || w.hud.trial != hud.trial)) {
    w.form.ratings.fill(50.0);
    w.form_scale = 0;
    w.form_given = false;
  }
  w.hud = hud;
  w.have_state = true;
}

std::uint32_t LiveWindow::takeButtons() { return impl_->buttons.exchange(0); }

bool LiveWindow::takeWorkload(Workload& out) {
  Impl& w = *impl_;
  std::lock_guard<std::mutex> lock(w.mutex);
  if (!w.form_given || w.hud.screen != LiveScreen::kWorkload) return false;
  out = w.form;
  w.form_given = false;
  return true;
}

bool LiveWindow::frame() {
  Impl& w = *impl_;
  glfwPollEvents();
  if (glfwWindowShouldClose(w.window)) return false;
  LiveHud hud;
  mjData* d = w.view_data.get();
  {
    std::lock_guard<std::mutex> lock(w.mutex);
    mju_copy(d->qpos, w.qpos.data(), w.model->nq);
    hud = w.hud;
  }
  mj_forward(w.model, d);

  w.context->makeCurrent();
  mjv_updateScene(w.model, d, &w.option, nullptr, &w.camera, mjCAT_ALL, &w.scene);
  if (hud.screen == LiveScreen::kTrial && hud.cue_force.norm() > 0.0)
    addArrow(&w.scene, hud.tcp, hud.cue_force, kArrowMPerN, 0.008, kOverlayOrange);
  // The view's horizontal axes, for the mouse drag.
  const mjvGLCamera& c = w.scene.camera[0];
  Vec3 fwd(c.forward[0], c.forward[1], 0.0), up(c.up[0], c.up[1], c.up[2]);
  if (fwd.norm() > 1e-6) {
    w.view_forward = fwd.normalized();
    w.view_right = w.view_forward.cross(Vec3::UnitZ());
  }
  (void)up;
  const mjrRect viewport = w.context->viewport();
  mjr_render(viewport, &w.scene, w.context->mjr());

  Workload form;
  int form_scale = 0;
  {
    std::lock_guard<std::mutex> lock(w.mutex);
    form = w.form;
    form_scale = w.form_scale;
  }
  drawHud(hud, form, form_scale, viewport, w.context->mjr());

  w.frame.resize(w.width, w.height);
  mjr_readPixels(w.frame.pixels.data(), nullptr, viewport, w.context->mjr());
  // RGB rows bottom-up -> the X image's BGRX rows top-down.
  auto* out = reinterpret_cast<unsigned char*>(w.ximage->data);
  for (int y = 0; y < w.height; ++y) {
    const unsigned char* src = w.frame.pixels.data() + static_cast<std::size_t>(w.height - 1 - y) * w.width * 3;
    unsigned char* dst = out + static_cast<std::size_t>(y) * w.ximage->bytes_per_line;
    for (int x = 0; x < w.width; ++x) {
      dst[4 * x + 0] = src[3 * x + 2];
      dst[4 * x + 1] = src[3 * x + 1];
      dst[4 * x + 2] = src[3 * x + 0];
      dst[4 * x + 3] = 0;
    }
  }
  XPutImage(w.display, w.xwindow, w.gc, w.ximage, 0, 0, 0, 0, static_cast<unsigned>(w.width),
            static_cast<unsigned>(w.height));
  XFlush(w.display);
  return true;
}

void LiveWindow::writePng(const std::string& path) const {
  RgbImage top = impl_->frame;
  top.flipVertical();
  tov::writePng(path, top);
}

}  // namespace tov
