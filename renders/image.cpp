#include "renders/image.hpp"

#include <algorithm>

#include <png.h>

#include "core/atomic_file.hpp"
#include "renders/offscreen_context.hpp"
#include "renders/render_error.hpp"

namespace tov {

void RgbImage::resize(int w, int h) {
  if (w < 0 || h < 0) throw RenderError("RgbImage: negative size");
  width = w;
  height = h;
  pixels.resize(byteSize());  // keeps capacity when shrinking: no reallocation per frame
}

void RgbImage::flipVertical() {
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(pixels.begin() + top * row, pixels.begin() + (top + 1) * row, pixels.begin() + bottom * row);
  }
}

void readFrame(const OffscreenContext& ctx, RgbImage* image) {
  image->resize(ctx.width(), ctx.height());
  mjr_readPixels(image->pixels.data(), nullptr, ctx.viewport(), ctx.mjr());
  image->flipVertical();
}

void writePng(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() < image.byteSize()) {
    throw RenderError(path + ": cannot write an empty or inconsistent image as PNG");
  }
  AtomicOutput out(path);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const png_int_32 stride = image.width * 3;
  if (!png_image_write_to_file(&png, out.tempPath().c_str(), 0, image.pixels.data(), stride, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RenderError(path + ": PNG write failed: " + message);
  }
  out.commit();
}

RgbImage readPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RenderError(path + ": cannot read PNG: " + message);
  }
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RenderError(path + ": cannot decode PNG: " + message);
  }
  return image;
}

}  // namespace tov
