// Binary PCD v0.7 as PCL reads it: every header field, the record layout it declares, and the
// point values bit for bit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/PcdFile.h"

namespace slamsim::core {
namespace {

constexpr size_t kRecordBytes = 4 + 4 + 4 + 4 + 2;  // x y z time ring

struct ParsedPcd {
  std::map<std::string, std::string> fields;  // keyword -> rest of its line
  std::vector<std::string> keyword_order;
  size_t data_offset = 0;  // first byte after "DATA binary\n"
};

// Reads the header as PCL does: '#' lines are comments, every other line is a keyword and its
// values, and the line starting with DATA ends the header.
ParsedPcd parseHeader(const std::string& bytes) {
  ParsedPcd parsed;
  size_t at = 0;
  while (at < bytes.size()) {
    const size_t end = bytes.find('\n', at);
    if (end == std::string::npos) break;
    const std::string line = bytes.substr(at, end - at);
    at = end + 1;
    if (line.empty() || line[0] == '#') continue;
    const size_t space = line.find(' ');
    const std::string keyword = line.substr(0, space);
    parsed.fields[keyword] = space == std::string::npos ? "" : line.substr(space + 1);
    parsed.keyword_order.push_back(keyword);
    if (keyword == "DATA") {
      parsed.data_offset = at;
      break;
    }
  }
  return parsed;
}

std::uint32_t floatBits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  return bits;
}

std::uint32_t littleEndian32(const std::string& bytes, size_t at) {
  return static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at])) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at + 1])) << 8) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at + 2])) << 16) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at + 3])) << 24);
}

PointCloud twoPointCloud() {
  PointCloud cloud;
  cloud.time = 12.5;
  cloud.points.push_back({1.0f, -2.0f, 0.5f, 0.25f, 0x0102});
  cloud.points.push_back({-0.125f, 3.75f, -1.5f, 0.0999f, 15});
  return cloud;
}

TEST(PcdFileTest, HeaderDeclaresEveryFieldInPclOrder) {
  const ParsedPcd pcd = parseHeader(encodePcd(twoPointCloud()));
  const std::vector<std::string> expected_order = {"VERSION", "FIELDS", "SIZE",   "TYPE",
                                                   "COUNT",   "WIDTH",  "HEIGHT", "VIEWPOINT",
                                                   "POINTS",  "DATA"};
  EXPECT_EQ(pcd.keyword_order, expected_order);
  EXPECT_EQ(pcd.fields.at("VERSION"), "0.7");
  EXPECT_EQ(pcd.fields.at("FIELDS"), "x y z time ring");
  EXPECT_EQ(pcd.fields.at("SIZE"), "4 4 4 4 2");
  EXPECT_EQ(pcd.fields.at("TYPE"), "F F F F U");
  EXPECT_EQ(pcd.fields.at("COUNT"), "1 1 1 1 1");
  EXPECT_EQ(pcd.fields.at("WIDTH"), "2");
  EXPECT_EQ(pcd.fields.at("HEIGHT"), "1");
  EXPECT_EQ(pcd.fields.at("VIEWPOINT"), "0 0 0 1 0 0 0");  // identity: points in the sensor frame
  EXPECT_EQ(pcd.fields.at("POINTS"), "2");
  EXPECT_EQ(pcd.fields.at("DATA"), "binary");
}

TEST(PcdFileTest, DataIsPackedLittleEndianRecordsOfTheDeclaredSizes) {
  const std::string bytes = encodePcd(twoPointCloud());
  const ParsedPcd pcd = parseHeader(bytes);
  // The record size PCL derives from SIZE x COUNT must be what follows the header, no padding.
  size_t declared = 0;
  std::istringstream sizes(pcd.fields.at("SIZE"));
  for (size_t s; sizes >> s;) declared += s;
  ASSERT_EQ(declared, kRecordBytes);
  ASSERT_EQ(bytes.size(), pcd.data_offset + 2 * kRecordBytes);

  const size_t first = pcd.data_offset;
  EXPECT_EQ(littleEndian32(bytes, first + 0), 0x3F800000u);       // x = 1.0
  EXPECT_EQ(littleEndian32(bytes, first + 4), 0xC0000000u);       // y = -2.0
  EXPECT_EQ(littleEndian32(bytes, first + 8), 0x3F000000u);       // z = 0.5
  EXPECT_EQ(littleEndian32(bytes, first + 12), 0x3E800000u);      // time = 0.25
  EXPECT_EQ(static_cast<std::uint8_t>(bytes[first + 16]), 0x02);  // ring 0x0102, low byte first
  EXPECT_EQ(static_cast<std::uint8_t>(bytes[first + 17]), 0x01);
  const size_t second = first + kRecordBytes;
  EXPECT_EQ(littleEndian32(bytes, second + 0), floatBits(-0.125f));
  EXPECT_EQ(littleEndian32(bytes, second + 12), floatBits(0.0999f));
  EXPECT_EQ(static_cast<std::uint8_t>(bytes[second + 16]), 15);
  EXPECT_EQ(static_cast<std::uint8_t>(bytes[second + 17]), 0);
}

TEST(PcdFileTest, PointValuesRoundTripBitForBit) {
  PointCloud cloud;
  const float tiny = std::numeric_limits<float>::denorm_min();
  const float huge = std::numeric_limits<float>::max();
  cloud.points.push_back({tiny, -huge, -0.0f, 0.1f, 0});
  cloud.points.push_back({1.0f / 3.0f, 123456.789f, -7.0e-8f, 0.0624999f, 65535});
  for (int i = 0; i < 100; ++i) {
    const float f = static_cast<float>(i);
    cloud.points.push_back(
        {f * 0.01f, -f * 0.02f, f * 0.003f, f * 1e-3f, static_cast<std::uint16_t>(i % 16)});
  }
  const PointCloud back = decodePcd(encodePcd(cloud));
  ASSERT_EQ(back.points.size(), cloud.points.size());
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    const PointCloud::Point& in = cloud.points[i];
    const PointCloud::Point& out = back.points[i];
    EXPECT_EQ(floatBits(out.x), floatBits(in.x));
    EXPECT_EQ(floatBits(out.y), floatBits(in.y));
    EXPECT_EQ(floatBits(out.z), floatBits(in.z));
    EXPECT_EQ(floatBits(out.time), floatBits(in.time));
    EXPECT_EQ(out.ring, in.ring);
  }
}

TEST(PcdFileTest, EmptyCloudIsAValidFileWithZeroPoints) {
  const std::string bytes = encodePcd(PointCloud{});
  const ParsedPcd pcd = parseHeader(bytes);
  EXPECT_EQ(pcd.fields.at("WIDTH"), "0");
  EXPECT_EQ(pcd.fields.at("HEIGHT"), "1");
  EXPECT_EQ(pcd.fields.at("POINTS"), "0");
  EXPECT_EQ(pcd.fields.at("DATA"), "binary");
  EXPECT_EQ(pcd.data_offset, bytes.size());  // nothing after the header
  EXPECT_TRUE(decodePcd(bytes).points.empty());
}

TEST(PcdFileTest, DecoderRejectsTruncatedOrForeignFilesWithIoError) {
  const std::string bytes = encodePcd(twoPointCloud());
  EXPECT_THROW(decodePcd(bytes.substr(0, bytes.size() - 1)), IoError);
  EXPECT_THROW(decodePcd("ply\nformat binary_little_endian 1.0\nend_header\n"), IoError);
  EXPECT_THROW(decodePcd(""), IoError);
}

TEST(PcdFileTest, DecoderRejectsAMalformedPointCountWithIoError) {
  const std::string header =
      "VERSION 0.7\nFIELDS x y z time ring\nSIZE 4 4 4 4 2\nTYPE F F F F U\n"
      "COUNT 1 1 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n";
  const std::string record(kRecordBytes, '\0');
  EXPECT_THROW(decodePcd(header + "POINTS many\nDATA binary\n" + record), IoError);
  // A negative count, or one whose byte size wraps around to 2, must not pass the size check
  // and turn into a huge allocation.
  EXPECT_THROW(decodePcd(header + "POINTS -1\nDATA binary\n" + record), IoError);
  EXPECT_THROW(decodePcd(header + "POINTS 1024819115206086201\nDATA binary\n" + record), IoError);
}

}  // namespace
}  // namespace slamsim::core
