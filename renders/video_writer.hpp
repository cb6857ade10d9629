// MP4 video from RGB frames, by piping raw RGB24 to an ffmpeg process (H.264, yuv420p).
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "core/atomic_file.hpp"

namespace tov {

struct RgbImage;

/// Writes width x height RGB24 frames at a fixed `fps` to an H.264 MP4 through
/// `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -pix_fmt yuv420p`.
///
/// ffmpeg writes a temporary beside `path`; close() waits for it, checks its exit status and
/// renames the file into place, so `path` only ever holds a complete video. Destroying the writer
/// without close() (e.g. while an exception unwinds) ends ffmpeg and discards the temporary.
/// ffmpeg's own errors go to stderr. Not copyable; one writer per thread.
class VideoWriter {
 public:
  /// Starts ffmpeg (`ffmpeg` is looked up on PATH unless it contains a '/'). width and height
  /// must be even (yuv420p), fps positive. Throws RenderError if ffmpeg is not found, the
  /// arguments are invalid, or the process cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps, const std::string& ffmpeg = "ffmpeg");
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame (its size must be the writer's). Throws RenderError if ffmpeg stopped
  /// reading (it exited: see its message on stderr); the writer is then closed.
  void write(const RgbImage& frame);
  /// Appends one frame of width * height * 3 bytes, rows top first.
  void write(const unsigned char* rgb);

  /// Finishes the video: closes ffmpeg's input, waits for it, and renames the file into place.
  /// Throws RenderError if ffmpeg failed (exit status) or wrote nothing, and again on later
  /// calls after a failure; after a success further calls do nothing.
  void close();

  int frameCount() const { return frames_; }
  const std::string& path() const { return out_.target(); }

 private:
  /// Closes the pipe and waits for ffmpeg; its wait status, or -1.
  int finishProcess();

  AtomicOutput out_;
  std::FILE* pipe_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  int frames_ = 0;
  enum class State { kOpen, kClosed, kFailed } state_ = State::kOpen;
};

}  // namespace tov
