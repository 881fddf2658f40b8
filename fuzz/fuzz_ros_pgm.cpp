// libFuzzer target: a ROS map's PGM image (P5 / P2, 8 / 16 bit). The first byte picks the mode,
// negate and unknown handling, so that every classification path is reached.
#include "fuzz_checks.hpp"

#include "rbso/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  rbso::RosMapYaml meta;
  meta.file = "fuzz.yaml";
  meta.image = "fuzz.pgm";
  meta.resolution = (data[0] & 0x40) ? 0.05 : 1.0;
  meta.origin = (data[0] & 0x40) ? rbso::Vec2(-10.0, -10.0) : rbso::Vec2(0.0, 0.0);
  meta.mode = static_cast<rbso::RosMapMode>((data[0] & 3) % 3);
  meta.negate = (data[0] & 4) != 0;
  meta.unknownFree = (data[0] & 8) != 0;
  try {
    rbso::fuzz::checkGrid(
        rbso::parseRosMapImage(meta, {reinterpret_cast<const char*>(data) + 1, size - 1}, "fuzz.pgm"));
  } catch (const rbso::MapFormatError&) {
  }
  return 0;
}
