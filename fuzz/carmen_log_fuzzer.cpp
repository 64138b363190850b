// libFuzzer target: any bytes through the CARMEN reader must end in a log or an IoError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/CarmenLogReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    slamsim::core::parseCarmenLog(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const slamsim::core::IoError&) {
  }
  return 0;
}
