// libFuzzer target: the MovingAI .map reader.
#include "fuzz_checks.hpp"

#include "rbso/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rbso::fuzz::checkGrid(rbso::parseMovingAiMap({reinterpret_cast<const char*>(data), size}, "fuzz.map"));
  } catch (const rbso::MapFormatError&) {  // refused with a located message: fine
  }
  return 0;
}
