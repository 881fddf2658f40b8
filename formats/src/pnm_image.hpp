#pragma once
// Private: the Netpbm grey and colour images (PGM P2 / P5, PPM P3 / P6) that ROS and OMPL maps use,
// decoded straight into cell states (no intermediate pixel buffer), with located errors.

#include "rbso/formats/grid_map.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace rbso::detail {

/// What a Netpbm header says.
struct PnmHeader {
  char magic = '5';  ///< '2', '3', '5' or '6'
  int width = 0;
  int height = 0;
  int maxval = 0;             ///< 1..65535
  int channels = 1;           ///< 1 (PGM) or 3 (PPM)
  std::size_t dataStart = 0;  ///< offset of the first byte of pixel data
  int dataLine = 1;           ///< line the pixel data starts on
};

/// Reads and checks the header. `magics` lists the accepted magic digits ("52" for PGM, "63" for
/// PPM) and `what` names the format for messages ("a PGM image (P5 or P2)").
/// @throws MapFormatError for a wrong magic number, a missing or non-numeric field, a zero size, more
/// than GridMap::kMaxCells pixels, maxval outside 1..65535, or too few bytes for the pixels claimed.
PnmHeader readPnmHeader(std::string_view bytes, const std::string& file, const std::string& magics,
                        const std::string& what);

/// Decodes every pixel (row 0 first) through `classify`, which receives the pixel's `channels`
/// samples (each <= maxval).
/// @throws MapFormatError for a sample above maxval or (plain formats) a bad or missing sample.
std::vector<CellState> decodePnm(std::string_view bytes, const PnmHeader& header, const std::string& file,
                                 const std::function<CellState(const std::uint16_t*)>& classify);

/// Reads a whole file as bytes. `key` names what referred to it.
/// @throws MapFormatError at line 0 when the file is missing, a directory, unreadable, empty or
/// larger than 2 GiB.
std::string readBinaryFile(const std::string& path, const std::string& key);

}  // namespace rbso::detail
