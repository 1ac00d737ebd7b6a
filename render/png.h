#pragma once
// PNG files of Images (libpng), 8-bit RGB.

#include <string>

#include "render/image.h"

namespace xquad {

/// Writes `img` to `path`; throws std::runtime_error when it cannot.
void WritePng(const std::string& path, const Image& img);

/// Reads an 8-bit RGB (or RGBA, alpha dropped) PNG; throws std::runtime_error when it cannot.
Image ReadPng(const std::string& path);

}  // namespace xquad
