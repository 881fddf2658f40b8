// libFuzzer target: the MovingAI .scen reader.
#include "rbso/core/error.hpp"
#include "rbso/formats/grid_formats.hpp"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    for (const rbso::MovingAiScenEntry& e :
         rbso::parseMovingAiScen({reinterpret_cast<const char*>(data), size}, "fuzz.scen")) {
      if (e.startX < 0 || e.startX >= e.mapWidth || e.startY < 0 || e.startY >= e.mapHeight || e.goalX < 0 ||
          e.goalX >= e.mapWidth || e.goalY < 0 || e.goalY >= e.mapHeight || e.map.empty() ||
          !std::isfinite(e.optimalLength) || e.optimalLength < 0.0 || e.line < 2) {
        std::abort();  // accepted an entry the reader promises to refuse
      }
    }
  } catch (const rbso::MapFormatError&) {
  }
  return 0;
}
