// RGB frames: reading MuJoCo's off-screen buffer, and PNG files (libpng's simplified API).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tov {

class OffscreenContext;

/// An 8-bit RGB image: `pixels` holds width * height * 3 bytes, rows from the top of the
/// picture down, each row left to right, R G B per pixel (the order of PNG files and screens).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  /// Sets the size; reallocates only if the new size needs more bytes than held.
  void resize(int w, int h);
  /// The 3 bytes of pixel (x from the left, y from the top). No bounds check.
  const std::uint8_t* at(int x, int y) const { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  std::size_t byteSize() const { return static_cast<std::size_t>(width) * height * 3; }
  /// Reverses the row order in place (OpenGL reads rows bottom-up).
  void flipVertical();
};

/// Reads the context's current frame (mjr_readPixels over its viewport, after mjr_render) into
/// `image`, top row first. Allocates only when `image` is smaller than the frame.
void readFrame(const OffscreenContext& ctx, RgbImage* image);

/// Writes `image` as an 8-bit RGB PNG, atomically (temporary file, then rename), creating the
/// parent folders. Throws RenderError with libpng's message on failure.
void writePng(const std::string& path, const RgbImage& image);

/// Reads a PNG (any libpng-supported colour type and depth) converted to 8-bit RGB.
/// Throws RenderError with libpng's message on failure.
RgbImage readPng(const std::string& path);

}  // namespace tov
