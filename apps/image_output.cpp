#include "apps/image_output.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <system_error>
#include <vector>

#include "apps/command.h"

namespace specula::cli {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::filesystem::path folder_of(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

// Writes `pixels` (channels x width x height of `type`) to a temporary name beside `path`,
// then renames it over `path`.
void write_atomically(const std::filesystem::path& path, int width, int height, int channels,
                      OIIO::TypeDesc type, const void* pixels, OIIO::stride_t pixel_stride) {
  const std::filesystem::path tmp =
      folder_of(path) / ("." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                         path.extension().string());
  auto out = OIIO::ImageOutput::create(tmp.string());
  if (!out) throw Failure("cannot write '" + path.string() + "': " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, type);
  if (type == OIIO::TypeDesc::UINT8) spec.attribute("oiio:ColorSpace", "sRGB");
  else spec.attribute("oiio:ColorSpace", "Linear");
  bool ok = out->open(tmp.string(), spec);
  ok = ok && out->write_image(type, pixels, pixel_stride);
  ok = out->close() && ok;
  if (!ok) {
    const std::string why = out->geterror();
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Failure("cannot write '" + path.string() + "': " + (why.empty() ? "I/O error" : why));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Failure("cannot write '" + path.string() + "': " + ec.message());
  }
}

}  // namespace

ImageFormat image_format_for(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return ImageFormat::png_srgb8;
  if (ext == ".exr") return ImageFormat::exr_linear_float;
  throw Failure("output file '" + path.string() +
                "': unsupported extension (use .png for 8-bit sRGB or .exr for linear float)");
}

void write_png_srgb8(const std::filesystem::path& path, int width, int height, const uint8_t* rgba) {
  // Three of the four channels: a pixel stride of 4 bytes skips alpha.
  write_atomically(path, width, height, 3, OIIO::TypeDesc::UINT8, rgba, 4);
}

void write_exr_linear(const std::filesystem::path& path, int width, int height, const float* rgba) {
  write_atomically(path, width, height, 3, OIIO::TypeDesc::FLOAT, rgba, 4 * sizeof(float));
}

}  // namespace specula::cli
