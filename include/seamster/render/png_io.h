// PNG files in and out (8-bit RGB, through libpng, which stays inside png_io.cpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "seamster/render/image.h"

namespace seamster {

/// Writes `image` as an 8-bit RGB PNG, atomically (a temporary file renamed into place), so a failed
/// write never leaves half a picture behind. Returns false with a message in `error` when the image is
/// empty or the file cannot be written.
bool writePng(const Image& image, const std::filesystem::path& path, std::string& error);

/// Reads an 8-bit RGB or RGBA PNG (alpha dropped, palette and grey expanded). Returns nullopt with a
/// message in `error` when the file is missing or not a readable PNG.
std::optional<Image> readPng(const std::filesystem::path& path, std::string& error);

}  // namespace seamster
