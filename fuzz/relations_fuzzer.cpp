// libFuzzer target: any bytes through the relations reader must end in relations or an IoError,
// and relations that parse must match against a log's stamps without a crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "slam_core/eval/RelationMatch.h"
#include "slam_core/eval/RelationsMetric.h"
#include "slam_core/io/AtomicFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<slamsim::core::Relation> relations;
  try {
    relations = slamsim::core::parseRelations(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const slamsim::core::IoError&) {
    return 0;
  }
  // Stamps out of order (as Intel's) and one repeated, which the lookup must both survive.
  const std::vector<double> stamps = {100.0, 100.1, 100.05, 100.2, 100.2, 100.3};
  const slamsim::core::RelationMatch match =
      slamsim::core::matchRelations(relations, stamps, 0.001);
  const std::vector<slamsim::core::Pose2> poses(stamps.size());
  slamsim::core::evaluateRelations(poses, match.matched);
  return 0;
}
