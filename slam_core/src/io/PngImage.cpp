#include "slam_core/io/PngImage.h"

#include <png.h>

#include <cstdio>
#include <cstring>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::core {
namespace {

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void noFlush(png_structp) {}

// libpng reports errors by longjmp; these keep its message for the IoError instead of printing
// it, so a failure is one message from the caller.
struct PngMessage {
  char text[200] = "unknown error";
};
void keepError(png_structp png, png_const_charp message) {
  auto* kept = static_cast<PngMessage*>(png_get_error_ptr(png));
  std::snprintf(kept->text, sizeof(kept->text), "%s", message);
  png_longjmp(png, 1);
}
void ignoreWarning(png_structp, png_const_charp) {}

std::string encode(int width, int height, int color_type, int bit_depth,
                   const std::uint8_t* rows_data, size_t row_bytes) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) throw IoError("PNG: cannot allocate the encoder");
  std::string out;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw IoError("PNG: encoding failed");
  }
  png_set_write_fn(png, &out, appendBytes, noFlush);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // fast; recording thousands of frames
  png_write_info(png, info);
  for (int r = 0; r < height; ++r) {
    png_write_row(png, const_cast<png_bytep>(rows_data + static_cast<size_t>(r) * row_bytes));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

struct ReadCursor {
  const std::string* bytes;
  size_t offset;
};

void readBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* cursor = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (cursor->offset + length > cursor->bytes->size()) png_error(png, "truncated");
  std::memcpy(data, cursor->bytes->data() + cursor->offset, length);
  cursor->offset += length;
}

}  // namespace

std::string encodePngRgb8(int width, int height, const std::vector<std::uint8_t>& rgb) {
  return encode(width, height, PNG_COLOR_TYPE_RGB, 8, rgb.data(), static_cast<size_t>(width) * 3);
}

std::string encodePngGray8(int width, int height, const std::vector<std::uint8_t>& gray) {
  return encode(width, height, PNG_COLOR_TYPE_GRAY, 8, gray.data(), static_cast<size_t>(width));
}

std::string encodePngGray16(int width, int height, const std::vector<std::uint16_t>& gray) {
  // PNG stores 16-bit samples big-endian.
  std::vector<std::uint8_t> bytes(gray.size() * 2);
  for (size_t i = 0; i < gray.size(); ++i) {
    bytes[2 * i] = static_cast<std::uint8_t>(gray[i] >> 8);
    bytes[2 * i + 1] = static_cast<std::uint8_t>(gray[i] & 0xFF);
  }
  return encode(width, height, PNG_COLOR_TYPE_GRAY, 16, bytes.data(),
                static_cast<size_t>(width) * 2);
}

DecodedPng decodePng(const std::string& bytes) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8)) {
    throw IoError("PNG: not a PNG file");
  }
  // Everything with a destructor exists before setjmp: the longjmp of an error returns there
  // and would skip the destructors of objects constructed after it.
  PngMessage message;
  DecodedPng out;
  std::vector<std::uint8_t> row;
  ReadCursor cursor{&bytes, 0};
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, keepError, ignoreWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw IoError("PNG: cannot allocate the decoder");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw IoError(std::string("PNG: ") + message.text);
  }
  png_set_read_fn(png, &cursor, readBytes);
  png_read_info(png, info);
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  out.bit_depth = png_get_bit_depth(png, info);
  out.channels = png_get_channels(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  row.resize(row_bytes);
  out.samples.reserve(static_cast<size_t>(out.width) * out.height * out.channels);
  for (int r = 0; r < out.height; ++r) {
    png_read_row(png, row.data(), nullptr);
    for (size_t i = 0; i < static_cast<size_t>(out.width) * out.channels; ++i) {
      out.samples.push_back(out.bit_depth == 16
                                ? static_cast<std::uint16_t>((row[2 * i] << 8) | row[2 * i + 1])
                                : row[i]);
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return out;
}

}  // namespace slamsim::core
