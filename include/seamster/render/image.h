// An 8-bit sRGB picture, row by row from the top: what the renderer produces and writePng() stores.
#pragma once

#include <cstdint>
#include <vector>

namespace seamster {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<Rgb8> pixels;  ///< width·height pixels, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgb8 fill = {}) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}

  const Rgb8& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  Rgb8& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  bool operator==(const Image&) const = default;
};

}  // namespace seamster
