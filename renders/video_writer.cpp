#include "renders/video_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "renders/image.hpp"
#include "renders/render_error.hpp"

namespace tov {
namespace {

/// Blocks SIGPIPE on this thread while in scope, so that writing to an ffmpeg that has exited
/// fails with EPIPE instead of killing the process; a SIGPIPE raised meanwhile is consumed.
/// Leaves the process-wide disposition alone.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeGuard() {
    if (!was_pending_) {
      sigset_t pending;
      sigpending(&pending);
      if (sigismember(&pending, SIGPIPE) == 1) {
        const timespec zero{0, 0};
        while (sigtimedwait(&pipe_, nullptr, &zero) == -1 && errno == EINTR) {
        }
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  sigset_t pipe_;
  sigset_t old_;
  bool was_pending_ = false;
};

/// `s` quoted for /bin/sh.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

/// True if `program` can be executed: a path with '/', or found on PATH.
bool findExecutable(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    if (::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

std::string fpsText(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps, const std::string& ffmpeg)
    : out_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw RenderError(path + ": video frame size " + std::to_string(width) + "x" + std::to_string(height) +
                      " must be positive and even (yuv420p)");
  }
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw RenderError(path + ": video frame rate must be positive");
  }
  if (!findExecutable(ffmpeg)) {
    throw RenderError(path + ": cannot make a video: '" + ffmpeg + "' not found (install the Debian package ffmpeg)");
  }
  const std::string command = "exec " + shellQuote(ffmpeg) +
                              " -hide_banner -nostats -loglevel error -f rawvideo -pix_fmt rgb24 -s " +
                              std::to_string(width) + "x" + std::to_string(height) + " -r " + fpsText(fps) +
                              " -i - -an -c:v libx264 -pix_fmt yuv420p -f mp4 -y " + shellQuote(out_.tempPath());
  std::fflush(nullptr);  // the child must not inherit unflushed output of ours
  pipe_ = ::popen(command.c_str(), "we");
  if (pipe_ == nullptr) {
    throw RenderError(path + ": cannot start ffmpeg: " + std::strerror(errno));
  }
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) finishProcess();  // the temporary is then removed by out_
}

int VideoWriter::finishProcess() {
  SigpipeGuard guard;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  return status;
}

void VideoWriter::write(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_ || frame.pixels.size() < frame.byteSize()) {
    throw RenderError(path() + ": frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      ", the video is " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  write(frame.pixels.data());
}

void VideoWriter::write(const unsigned char* rgb) {
  if (state_ != State::kOpen) throw RenderError(path() + ": video writer is closed");
  const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 3;
  std::size_t written = 0;
  {
    SigpipeGuard guard;
    written = std::fwrite(rgb, 1, bytes, pipe_);
  }
  if (written != bytes) {
    const int status = finishProcess();
    state_ = State::kFailed;
    throw RenderError(path() + ": ffmpeg stopped reading frames after " + std::to_string(frames_) + " (exit status " +
                      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "; see its message above)");
  }
  ++frames_;
}

void VideoWriter::close() {
  if (state_ == State::kClosed) return;
  if (state_ == State::kFailed) throw RenderError(path() + ": the video failed earlier");
  state_ = State::kFailed;  // until the file is in place
  const int status = finishProcess();
  if (status == -1) throw RenderError(path() + ": cannot wait for ffmpeg");
  if (!WIFEXITED(status)) {
    throw RenderError(path() + ": ffmpeg was killed by signal " +
                      std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0));
  }
  if (WEXITSTATUS(status) == 127) throw RenderError(path() + ": ffmpeg could not be run");
  if (WEXITSTATUS(status) != 0) {
    throw RenderError(path() + ": ffmpeg failed with exit status " + std::to_string(WEXITSTATUS(status)) +
                      " (see its message above)");
  }
  std::error_code ec;
  if (frames_ == 0 || std::filesystem::file_size(out_.tempPath(), ec) == 0 || ec) {
    throw RenderError(path() + ": ffmpeg wrote no video (" + std::to_string(frames_) + " frames given)");
  }
  out_.commit();
  state_ = State::kClosed;
}

}  // namespace tov
