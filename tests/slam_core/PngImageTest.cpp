// The PNG encoder checked against the format itself, not only against its own decoder: the
// chunk layout, every CRC and the inflated, unfiltered IDAT stream are rebuilt here with zlib.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::core {
namespace {

constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
constexpr int kColourTypeGray = 0;
constexpr int kColourTypeRgb = 2;

struct Chunk {
  std::string type;
  std::string data;
  std::uint32_t stored_crc = 0;
};

std::uint32_t bigEndian32(const std::string& bytes, size_t at) {
  return (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at + 3]));
}

// The CRC of a chunk covers its type and data, not its length (PNG spec, 5.3).
std::uint32_t chunkCrc(const Chunk& chunk) {
  const std::string covered = chunk.type + chunk.data;
  return static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(covered.data()), static_cast<uInt>(covered.size())));
}

// Splits a PNG file into its chunks; fails the test on a bad signature or a chunk running past
// the end of the file.
std::vector<Chunk> readChunks(const std::string& png) {
  std::vector<Chunk> chunks;
  EXPECT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string(kSignature, 8));
  size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = bigEndian32(png, at);
    if (at + 12 + length > png.size()) {
      ADD_FAILURE() << "chunk at byte " << at << " runs past the end of the file";
      break;
    }
    Chunk chunk;
    chunk.type = png.substr(at + 4, 4);
    chunk.data = png.substr(at + 8, length);
    chunk.stored_crc = bigEndian32(png, at + 8 + length);
    chunks.push_back(chunk);
    at += 12 + length;
  }
  EXPECT_EQ(at, png.size()) << "bytes after the last chunk";
  return chunks;
}

struct Header {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int bit_depth = 0;
  int colour_type = 0;
  int compression = -1;
  int filter = -1;
  int interlace = -1;
};

Header parseHeader(const Chunk& ihdr) {
  EXPECT_EQ(ihdr.type, "IHDR");
  EXPECT_EQ(ihdr.data.size(), 13u);
  Header h;
  if (ihdr.data.size() != 13) return h;
  h.width = bigEndian32(ihdr.data, 0);
  h.height = bigEndian32(ihdr.data, 4);
  h.bit_depth = static_cast<std::uint8_t>(ihdr.data[8]);
  h.colour_type = static_cast<std::uint8_t>(ihdr.data[9]);
  h.compression = static_cast<std::uint8_t>(ihdr.data[10]);
  h.filter = static_cast<std::uint8_t>(ihdr.data[11]);
  h.interlace = static_cast<std::uint8_t>(ihdr.data[12]);
  return h;
}

int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// Reverses the per-row filters (PNG spec, 9.2): the inflated IDAT stream is one filter-type
// byte then `row_bytes` filtered bytes per row. Fails the test on an unknown filter type.
std::vector<std::uint8_t> unfilter(const std::vector<std::uint8_t>& stream, size_t rows,
                                   size_t row_bytes, size_t pixel_bytes) {
  std::vector<std::uint8_t> raw(rows * row_bytes);
  for (size_t r = 0; r < rows; ++r) {
    const std::uint8_t filter = stream[r * (row_bytes + 1)];
    if (filter > 4) {
      ADD_FAILURE() << "row " << r << " has filter type " << int{filter};
      return raw;
    }
    const std::uint8_t* in = &stream[r * (row_bytes + 1) + 1];
    std::uint8_t* out = &raw[r * row_bytes];
    const std::uint8_t* above = r > 0 ? &raw[(r - 1) * row_bytes] : nullptr;
    for (size_t i = 0; i < row_bytes; ++i) {
      const int a = i >= pixel_bytes ? out[i - pixel_bytes] : 0;             // left
      const int b = above ? above[i] : 0;                                    // up
      const int c = above && i >= pixel_bytes ? above[i - pixel_bytes] : 0;  // up-left
      const int predictor = filter == 1   ? a
                            : filter == 2 ? b
                            : filter == 3 ? (a + b) / 2
                            : filter == 4 ? paeth(a, b, c)
                                          : 0;
      out[i] = static_cast<std::uint8_t>(in[i] + predictor);
    }
  }
  return raw;
}

// What a PNG file says, checked chunk by chunk: header fields, CRCs, IEND last, and the pixel
// bytes (rows top to bottom, 16-bit samples big-endian) rebuilt from the compressed stream.
struct Inspected {
  Header header;
  std::vector<std::string> chunk_types;
  std::vector<std::uint8_t> pixel_bytes;
};

Inspected inspect(const std::string& png, size_t channels, size_t bytes_per_sample) {
  Inspected result;
  const std::vector<Chunk> chunks = readChunks(png);
  if (chunks.empty()) return result;
  std::string idat;
  for (const Chunk& chunk : chunks) {
    result.chunk_types.push_back(chunk.type);
    EXPECT_EQ(chunk.stored_crc, chunkCrc(chunk)) << "CRC of chunk " << chunk.type;
    if (chunk.type == "IDAT") idat += chunk.data;
  }
  EXPECT_EQ(result.chunk_types.back(), "IEND");
  EXPECT_TRUE(chunks.back().data.empty());
  result.header = parseHeader(chunks.front());
  const size_t pixel_bytes = channels * bytes_per_sample;
  const size_t row_bytes = result.header.width * pixel_bytes;
  std::vector<std::uint8_t> stream(result.header.height * (row_bytes + 1));
  uLongf inflated = static_cast<uLongf>(stream.size());
  const int status =
      uncompress(stream.data(), &inflated, reinterpret_cast<const Bytef*>(idat.data()),
                 static_cast<uLong>(idat.size()));
  EXPECT_EQ(status, Z_OK) << "IDAT does not inflate to " << stream.size() << " bytes";
  EXPECT_EQ(inflated, stream.size());
  if (status != Z_OK || inflated != stream.size()) return result;
  result.pixel_bytes = unfilter(stream, result.header.height, row_bytes, pixel_bytes);
  return result;
}

// Rows of four kinds (noise, a copy of the row above, a gradient, the row above plus a little
// noise), so the encoder's adaptive filter choice changes from row to row (None, Sub, Up and
// Average with libpng 1.6) and the unfiltering above is exercised for each.
std::vector<std::uint8_t> mixedRows(int width, int height, int channels) {
  const size_t row_bytes = static_cast<size_t>(width) * channels;
  std::vector<std::uint8_t> bytes(row_bytes * height);
  std::uint32_t state = 12345u;
  for (int r = 0; r < height; ++r) {
    for (size_t i = 0; i < row_bytes; ++i) {
      state = state * 1664525u + 1013904223u;  // a fixed LCG: the same image on every platform
      const size_t at = r * row_bytes + i;
      const std::uint8_t above = r > 0 ? bytes[at - row_bytes] : 0;
      switch (r % 4) {
        case 0:
          bytes[at] = static_cast<std::uint8_t>(state >> 24);
          break;
        case 1:
          bytes[at] = above;
          break;
        case 2:
          bytes[at] = static_cast<std::uint8_t>(i * 5 + r * 7);
          break;
        default:
          bytes[at] = static_cast<std::uint8_t>(above + ((state >> 30) & 1));
          break;
      }
    }
  }
  return bytes;
}

TEST(PngImageTest, Rgb8FileHasAValidHeaderCrcsAndThePixelsRowsTopToBottom) {
  const int width = 3, height = 2;
  const std::vector<std::uint8_t> rgb = {
      255, 0,  0,  0,  255, 0,  0,  0,  255,  // top row: red, green, blue
      10,  20, 30, 40, 50,  60, 70, 80, 90,   // bottom row
  };
  const Inspected png = inspect(encodePngRgb8(width, height, rgb), 3, 1);
  EXPECT_EQ(png.header.width, 3u);
  EXPECT_EQ(png.header.height, 2u);
  EXPECT_EQ(png.header.bit_depth, 8);
  EXPECT_EQ(png.header.colour_type, kColourTypeRgb);
  EXPECT_EQ(png.header.compression, 0);
  EXPECT_EQ(png.header.filter, 0);
  EXPECT_EQ(png.header.interlace, 0);
  EXPECT_EQ(png.pixel_bytes, rgb);
}

TEST(PngImageTest, Gray8FileIsColourTypeGrayDepth8) {
  const int width = 4, height = 3;
  const std::vector<std::uint8_t> gray = {0, 1, 2, 3, 254, 255, 128, 127, 9, 99, 199, 42};
  const Inspected png = inspect(encodePngGray8(width, height, gray), 1, 1);
  EXPECT_EQ(png.header.width, 4u);
  EXPECT_EQ(png.header.height, 3u);
  EXPECT_EQ(png.header.bit_depth, 8);
  EXPECT_EQ(png.header.colour_type, kColourTypeGray);
  EXPECT_EQ(png.pixel_bytes, gray);
}

TEST(PngImageTest, Gray16SamplesAreStoredBigEndian) {
  const int width = 2, height = 2;
  const std::vector<std::uint16_t> depth_mm = {0x0102, 0xFFFF, 0, 1500};
  const Inspected png = inspect(encodePngGray16(width, height, depth_mm), 1, 2);
  EXPECT_EQ(png.header.bit_depth, 16);
  EXPECT_EQ(png.header.colour_type, kColourTypeGray);
  const std::vector<std::uint8_t> expected = {0x01, 0x02, 0xFF, 0xFF, 0x00, 0x00, 0x05, 0xDC};
  EXPECT_EQ(png.pixel_bytes, expected);
}

TEST(PngImageTest, ImageOfMixedRowsSurvivesEachRowFilterTheEncoderPicks) {
  const int width = 37, height = 23;  // odd sizes: no row lines up with anything
  const std::vector<std::uint8_t> rgb = mixedRows(width, height, 3);
  const Inspected png = inspect(encodePngRgb8(width, height, rgb), 3, 1);
  EXPECT_EQ(png.header.width, 37u);
  EXPECT_EQ(png.header.height, 23u);
  EXPECT_EQ(png.pixel_bytes, rgb);
}

TEST(PngImageTest, OutputCarriesNoTimeChunkAndIsByteIdenticalForTheSamePixels) {
  const std::vector<std::uint8_t> gray = mixedRows(16, 16, 1);
  const std::string first = encodePngGray8(16, 16, gray);
  EXPECT_EQ(first, encodePngGray8(16, 16, gray));
  const Inspected png = inspect(first, 1, 1);
  for (const std::string& type : png.chunk_types) EXPECT_NE(type, "tIME");
  ASSERT_FALSE(png.chunk_types.empty());
  EXPECT_EQ(png.chunk_types.front(), "IHDR");
}

TEST(PngImageTest, DecoderReadsBackWhatEachEncoderWrote) {
  const std::vector<std::uint8_t> rgb = mixedRows(5, 4, 3);
  const DecodedPng colour = decodePng(encodePngRgb8(5, 4, rgb));
  EXPECT_EQ(colour.width, 5);
  EXPECT_EQ(colour.height, 4);
  EXPECT_EQ(colour.channels, 3);
  EXPECT_EQ(colour.bit_depth, 8);
  EXPECT_EQ(colour.samples, std::vector<std::uint16_t>(rgb.begin(), rgb.end()));

  const std::vector<std::uint16_t> depth = {0, 1, 255, 256, 65535, 4242};
  const DecodedPng gray16 = decodePng(encodePngGray16(3, 2, depth));
  EXPECT_EQ(gray16.channels, 1);
  EXPECT_EQ(gray16.bit_depth, 16);
  EXPECT_EQ(gray16.samples, depth);

  const std::vector<std::uint8_t> gray = {7, 8, 9};
  const DecodedPng gray8 = decodePng(encodePngGray8(1, 3, gray));
  EXPECT_EQ(gray8.width, 1);
  EXPECT_EQ(gray8.height, 3);
  EXPECT_EQ(gray8.bit_depth, 8);
  EXPECT_EQ(gray8.samples, std::vector<std::uint16_t>(gray.begin(), gray.end()));
}

TEST(PngImageTest, DecoderRejectsWhatIsNotACompletePng) {
  EXPECT_THROW(decodePng(""), IoError);
  EXPECT_THROW(decodePng("P5\n2 2\n255\nabcd"), IoError);
  const std::string png = encodePngRgb8(8, 8, mixedRows(8, 8, 3));
  EXPECT_THROW(decodePng(png.substr(0, png.size() / 2)), IoError);
}

}  // namespace
}  // namespace slamsim::core
