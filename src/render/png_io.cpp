// PNG through libpng's simplified API (png_image_*), which reports errors in a message instead of
// longjmp, so no C++ object ever lives across a jump.
#include "seamster/render/png_io.h"

#include <png.h>

#include <cstring>
#include <system_error>

#include "seamster/io/atomic_file.h"

namespace seamster {

static_assert(sizeof(Rgb8) == 3, "Image pixels must be packed RGB triples for libpng");

bool writePng(const Image& image, const std::filesystem::path& path, std::string& error) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    error = "cannot write an empty picture";
    return false;
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const void* pixels = image.pixels.data();
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, pixels, 0, nullptr)) {
    error = std::string("cannot encode the PNG: ") + png.message;
    return false;
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, pixels, 0, nullptr)) {
    error = std::string("cannot encode the PNG: ") + png.message;
    return false;
  }
  bytes.resize(size);
  AtomicWriteOptions options;
  options.keepBackup = false;
  error = writeFileAtomically(path, bytes, options);
  return error.empty();
}

std::optional<Image> readPng(const std::filesystem::path& path, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    error = "no such file";
    return std::nullopt;
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.string().c_str())) {
    error = std::string("not a readable PNG: ") + png.message;
    return std::nullopt;
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    error = std::string("not a readable PNG: ") + png.message;
    png_image_free(&png);
    return std::nullopt;
  }
  return image;
}

}  // namespace seamster
