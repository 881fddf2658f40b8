// libFuzzer target: the ROS map_server YAML reader (the image is fuzzed by fuzz_ros_pgm).
#include "rbso/core/error.hpp"
#include "rbso/formats/grid_formats.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rbso::RosMapYaml m =
        rbso::parseRosMapYaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz/map.yaml");
    if (!(m.resolution > 0.0) || !std::isfinite(m.resolution) || !(m.freeThresh < m.occupiedThresh) ||
        m.freeThresh < 0.0 || m.occupiedThresh > 1.0 || m.image.empty()) {
      std::abort();  // accepted a value the reader promises to refuse
    }
  } catch (const rbso::MapFormatError&) {
  }
  return 0;
}
