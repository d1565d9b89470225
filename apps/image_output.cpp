#include "apps/image_output.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <span>
#include <string>
#include <vector>

#include "apps/atomic_file.h"
#include "apps/command.h"

namespace specula::cli {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Encodes `pixels` (channels x width x height of `type`) in memory, in the format of `path`'s
// extension, and writes the bytes atomically (apps/atomic_file.h).
void write_atomically(const std::filesystem::path& path, int width, int height, int channels,
                      OIIO::TypeDesc type, const void* pixels, OIIO::stride_t pixel_stride) {
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw Failure("cannot write '" + path.string() + "': " + OIIO::geterror());
  if (!out->supports("ioproxy") || !out->set_ioproxy(&memory))
    throw Failure("cannot write '" + path.string() + "': its format cannot be encoded in memory");
  OIIO::ImageSpec spec(width, height, channels, type);
  if (type == OIIO::TypeDesc::UINT8) spec.attribute("oiio:ColorSpace", "sRGB");
  else spec.attribute("oiio:ColorSpace", "Linear");
  bool ok = out->open(path.string(), spec);
  ok = ok && out->write_image(type, pixels, pixel_stride);
  ok = out->close() && ok;
  if (!ok) {
    const std::string why = out->geterror();
    throw Failure("cannot write '" + path.string() + "': " + (why.empty() ? "encoding failed" : why));
  }
  write_file_atomically(path, std::as_bytes(std::span(encoded.data(), encoded.size())));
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
