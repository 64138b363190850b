#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace slamsim::core {

// Lossless PNG encoding through libpng; rows top to bottom. The output carries no time chunk,
// so the same pixels always give the same bytes.
std::string encodePngRgb8(int width, int height, const std::vector<std::uint8_t>& rgb);
std::string encodePngGray16(int width, int height, const std::vector<std::uint16_t>& gray);
std::string encodePngGray8(int width, int height, const std::vector<std::uint8_t>& gray);
// Decodes an 8- or 16-bit grayscale or 8-bit RGB PNG (tests and tools). Throws IoError.
struct DecodedPng {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 0;
  std::vector<std::uint16_t> samples;  // row-major, channels interleaved
};
DecodedPng decodePng(const std::string& bytes);

}  // namespace slamsim::core
