// libFuzzer target: the OMPL PPM maze reader (P6 / P3).
#include "fuzz_checks.hpp"

#include "rbso/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rbso::fuzz::checkGrid(rbso::parseOmplPpm({reinterpret_cast<const char*>(data), size}, "fuzz.ppm"));
  } catch (const rbso::MapFormatError&) {
  }
  return 0;
}
