// libFuzzer target: any bytes through the relations reader must end in relations or an IoError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "slam_core/eval/RelationsMetric.h"
#include "slam_core/io/AtomicFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    slamsim::core::parseRelations(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const slamsim::core::IoError&) {
  }
  return 0;
}
