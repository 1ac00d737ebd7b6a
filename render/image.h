#pragma once
// An RGB image, rows top-down (row 0 is the top of the picture), 3 bytes per pixel.

#include <cstdint>
#include <vector>

namespace xquad {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  ///< width * height * 3 bytes, top row first

  const uint8_t* Pixel(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

}  // namespace xquad
