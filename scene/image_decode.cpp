// PNG and JPEG decoding (contract in image_decode.h). Both libraries report errors through
// longjmp; every object with a destructor lives in the caller of the function that calls setjmp,
// so nothing is skipped by the jump.
#include "scene/image_decode.h"

#include <png.h>
// jpeglib.h needs FILE and size_t declared first.
#include <cstdio>
#include <jpeglib.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>
#include <string>

namespace specula {
namespace {

bool is_png(std::span<const unsigned char> b) {
  return b.size() >= 8 && png_sig_cmp(b.data(), 0, 8) == 0;
}
bool is_jpeg(std::span<const unsigned char> b) {
  return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

void check_side(int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
}

// ---- PNG ----------------------------------------------------------------------------------------

struct PngReader {
  std::span<const unsigned char> bytes;
  size_t at = 0;
  char message[200] = "";
};

void png_read_bytes(png_structp png, png_bytep out, png_size_t count) {
  auto* r = static_cast<PngReader*>(png_get_io_ptr(png));
  if (count > r->bytes.size() - r->at) png_error(png, "the PNG data is truncated");
  std::memcpy(out, r->bytes.data() + r->at, count);
  r->at += count;
}

void png_fail(png_structp png, png_const_charp message) {
  auto* r = static_cast<PngReader*>(png_get_error_ptr(png));
  std::snprintf(r->message, sizeof r->message, "%s", message);
  png_longjmp(png, 1);
}
void png_ignore_warning(png_structp, png_const_charp) {}

// Reads the PNG into `out` (header only when `header_only`); returns false with r.message set on
// a libpng error.
bool png_read(PngReader& r, DecodedImage& out, std::vector<png_bytep>& rows, bool header_only) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r, png_fail, png_ignore_warning);
  if (!png) {
    std::snprintf(r.message, sizeof r.message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (!r.message[0]) std::snprintf(r.message, sizeof r.message, "out of memory");
    return false;
  }
  png_set_read_fn(png, &r, png_read_bytes);
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_read_info(png, info);
  out.width = int(png_get_image_width(png, info));
  out.height = int(png_get_image_height(png, info));
  if (!header_only) {
    png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // native little-endian uint16
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    out.channels = png_get_channels(png, info);
    out.bits = png_get_bit_depth(png, info) == 16 ? 16 : 8;
    const size_t row_bytes = png_get_rowbytes(png, info);
    const size_t bytes_per_sample = out.bits / 8;
    out.samples.assign(size_t(out.width) * out.height * out.channels, 0);
    rows.resize(size_t(out.height));
    if (row_bytes != size_t(out.width) * out.channels * bytes_per_sample)
      png_error(png, "unexpected PNG row size");
    if (out.bits == 16) {
      for (int y = 0; y < out.height; ++y)
        rows[size_t(y)] = reinterpret_cast<png_bytep>(out.samples.data() + size_t(y) * out.width * out.channels);
      png_read_image(png, rows.data());
    } else {
      // 8-bit rows are read into the upper half of each row's uint16 storage, then widened.
      for (int y = 0; y < out.height; ++y)
        rows[size_t(y)] = reinterpret_cast<png_bytep>(out.samples.data() + size_t(y) * out.width * out.channels);
      png_read_image(png, rows.data());
    }
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// 8-bit samples packed at the start of each row's uint16 storage, widened in place from the end.
void widen_8bit_rows(DecodedImage& img) {
  const size_t row = size_t(img.width) * img.channels;
  for (int y = 0; y < img.height; ++y) {
    uint16_t* dst = img.samples.data() + size_t(y) * row;
    const auto* src = reinterpret_cast<const unsigned char*>(dst);
    for (size_t i = row; i-- > 0;) dst[i] = src[i];
  }
}

// ---- JPEG ---------------------------------------------------------------------------------------

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

void jpeg_fail(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}
void jpeg_ignore_message(j_common_ptr, int) {}

bool jpeg_read(std::span<const unsigned char> bytes, DecodedImage& out, std::vector<unsigned char>& row,
               bool header_only, JpegError& error) {
  jpeg_decompress_struct cinfo;
  cinfo.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = jpeg_fail;
  error.manager.emit_message = jpeg_ignore_message;
  if (setjmp(error.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  out.width = int(cinfo.image_width);
  out.height = int(cinfo.image_height);
  if (!header_only) {
    if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK) {
      std::snprintf(error.message, sizeof error.message, "CMYK JPEG images are not supported");
      jpeg_destroy_decompress(&cinfo);
      return false;
    }
    cinfo.out_color_space = cinfo.jpeg_color_space == JCS_GRAYSCALE ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_start_decompress(&cinfo);
    out.channels = cinfo.output_components;
    out.bits = 8;
    const size_t stride = size_t(out.width) * out.channels;
    out.samples.assign(stride * out.height, 0);
    row.resize(stride);
    while (cinfo.output_scanline < cinfo.output_height) {
      JSAMPROW rows[1] = {row.data()};
      const size_t y = cinfo.output_scanline;
      jpeg_read_scanlines(&cinfo, rows, 1);
      for (size_t i = 0; i < stride; ++i) out.samples[y * stride + i] = row[i];
    }
    jpeg_finish_decompress(&cinfo);
  }
  jpeg_destroy_decompress(&cinfo);
  return true;
}

DecodedImage decode(std::span<const unsigned char> bytes, bool header_only) {
  DecodedImage out;
  if (is_png(bytes)) {
    PngReader reader{bytes};
    std::vector<png_bytep> rows;
    if (!png_read(reader, out, rows, header_only))
      throw std::runtime_error(std::string("cannot decode the PNG: ") + reader.message);
    if (!header_only && out.bits == 8) widen_8bit_rows(out);
  } else if (is_jpeg(bytes)) {
    JpegError error;
    std::vector<unsigned char> row;
    if (!jpeg_read(bytes, out, row, header_only, error))
      throw std::runtime_error(std::string("cannot decode the JPEG: ") + error.message);
  } else {
    throw std::runtime_error("is neither PNG nor JPEG");
  }
  check_side(out.width, out.height);
  return out;
}

}  // namespace

ImageHeader read_image_header(std::span<const unsigned char> bytes) {
  const DecodedImage h = decode(bytes, true);
  return {h.width, h.height};
}

DecodedImage decode_image_bytes(std::span<const unsigned char> bytes) { return decode(bytes, false); }

}  // namespace specula
