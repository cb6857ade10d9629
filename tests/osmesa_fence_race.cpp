// A minimal reproducer of a data race inside Mesa's llvmpipe (Debian 12: Mesa 22.3.6), with OSMesa
// and GL alone: no MuJoCo, no tovsim code. Each thread has its own OSMesa context and draws a
// triangle into its own buffer, flushing after each draw, so that llvmpipe's rasterizer threads
// signal a fence per flush. Built with ThreadSanitizer (the tsan preset), it reports
// pthread_mutex_destroy / pthread_cond_destroy in libOSMesa (lp_fence_destroy) racing with the
// rasterizer's pthread_mutex_lock / pthread_cond_broadcast (lp_fence_signal) on one 112-byte
// heap block (a struct lp_fence): the fence is freed with no happens-before to the signalling
// thread's unlock. With one thread the report comes too: it needs no second context.
//   osmesa_fence_race [THREADS] [FRAMES] [SIZE]      (defaults 2, 300, 64)
// Exit 0 when every frame was drawn; the race shows only in a sanitizer's report.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

namespace {

std::mutex create_mutex;  // contexts are made and destroyed one at a time, as tovsim does

bool drawFrames(int id, int frames, int size) {
  std::vector<unsigned char> buffer(static_cast<size_t>(size) * size * 4);
  OSMesaContext ctx = nullptr;
  {
    std::lock_guard<std::mutex> lock(create_mutex);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx == nullptr || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, size, size)) return false;
  }
  for (int f = 0; f < frames; ++f) {
    for (int scene = 0; scene < 4; ++scene) {  // several scenes in flight before the wait
      glClearColor(0.1f * static_cast<float>(id), 0.2f, 0.3f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glBegin(GL_TRIANGLES);
      glColor3f(1.0f, 0.0f, 0.0f);
      glVertex2f(-1.0f, -1.0f);
      glVertex2f(1.0f, -1.0f);
      glVertex2f(0.0f, 1.0f);
      glEnd();
      glFlush();
    }
    glFinish();
  }
  std::lock_guard<std::mutex> lock(create_mutex);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 300;
  const int size = argc > 3 ? std::atoi(argv[3]) : 64;
  if (threads < 1 || frames < 1 || size < 1) {
    std::fprintf(stderr, "usage: osmesa_fence_race [THREADS >= 1] [FRAMES >= 1] [SIZE >= 1]\n");
    return 2;
  }
  std::vector<char> ok(static_cast<size_t>(threads), 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back([&, t] { ok[t] = drawFrames(t, frames, size); });
  for (std::thread& t : pool) t.join();
  for (char k : ok)
    if (!k) {
      std::fprintf(stderr, "osmesa_fence_race: no OSMesa context\n");
      return 1;
    }
  std::printf("osmesa_fence_race: %d threads x %d frames drawn\n", threads, frames);
  return 0;
}
