// Writing rendered images with OpenImageIO: PNG (8-bit sRGB) or EXR (32-bit float, linear),
// chosen by the file's extension. The image is encoded in memory and written with
// write_file_atomically (apps/atomic_file.h), so an error never leaves a partial file and never
// touches an existing one.
#pragma once

#include <cstdint>
#include <filesystem>

namespace specula::cli {

enum class ImageFormat { png_srgb8, exr_linear_float };

// The format for `path`'s extension (.png, .exr, case-insensitive); throws Failure naming the
// file otherwise.
ImageFormat image_format_for(const std::filesystem::path& path);

// `rgba` is width x height pixels, 4 channels, rows top to bottom, tightly packed; alpha is not
// written. Throws Failure on any I/O error (the destination is then untouched).
void write_png_srgb8(const std::filesystem::path& path, int width, int height, const uint8_t* rgba);
void write_exr_linear(const std::filesystem::path& path, int width, int height, const float* rgba);

}  // namespace specula::cli
