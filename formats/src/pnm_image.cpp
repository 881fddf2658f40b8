#include "pnm_image.hpp"

#include "rbso/formats/file_io.hpp"

#include "rbso/core/error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace rbso::detail {
namespace {

using E = MapFormatError;

// Larger than any field a sane image has; keeps the arithmetic below far from overflow.
constexpr std::int64_t kFieldLimit = 1'000'000'000;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// A cursor over the bytes that counts lines; '#' comments run to the end of their line.
struct Cursor {
  std::string_view bytes;
  std::size_t pos = 0;
  int line = 1;

  void skipSpaceAndComments() {
    while (pos < bytes.size()) {
      const char c = bytes[pos];
      if (c == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      } else if (isSpace(c)) {
        if (c == '\n') ++line;
        ++pos;
      } else {
        break;
      }
    }
  }

  // A decimal number; std::nullopt-like -1 when there is none here.
  std::int64_t number() {
    if (pos >= bytes.size() || !isDigit(bytes[pos])) return -1;
    std::int64_t v = 0;
    while (pos < bytes.size() && isDigit(bytes[pos])) {
      if (v <= kFieldLimit) v = v * 10 + (bytes[pos] - '0');
      ++pos;
    }
    return v;
  }
};

std::string shown(std::string_view bytes, std::size_t pos) {
  if (pos >= bytes.size()) return "the end of the file";
  const unsigned char c = static_cast<unsigned char>(bytes[pos]);
  if (c >= 0x20 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", c);
  return std::string("byte ") + hex;
}

}  // namespace

PnmHeader readPnmHeader(std::string_view bytes, const std::string& file, const std::string& magics,
                        const std::string& what) {
  PnmHeader h;
  if (bytes.size() < 2 || bytes[0] != 'P' || magics.find(bytes[1]) == std::string::npos) {
    std::string got;
    for (std::size_t i = 0; i < std::min<std::size_t>(2, bytes.size()); ++i) {
      const unsigned char c = static_cast<unsigned char>(bytes[i]);
      if (c >= 0x20 && c < 0x7f) {
        got += static_cast<char>(c);
      } else {
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02x", c);
        got += hex;
      }
    }
    std::string expected;
    for (char m : magics) expected += (expected.empty() ? "P" : " or P") + std::string(1, m);
    throw E({file, 1}, "header",
            "wrong magic number '" + got + "' (expected " + expected + ": " + what + ")");
  }
  h.magic = bytes[1];
  h.channels = (h.magic == '3' || h.magic == '6') ? 3 : 1;
  Cursor cur{bytes, 2, 1};
  if (cur.pos < bytes.size() && !isSpace(bytes[cur.pos]) && bytes[cur.pos] != '#') {
    throw E({file, 1}, "header",
            "the magic number must be followed by white space, found " + shown(bytes, cur.pos));
  }
  auto field = [&](const char* name, std::int64_t lo, std::int64_t hi) {
    cur.skipSpaceAndComments();
    const int line = cur.line;
    const std::size_t at = cur.pos;
    const std::int64_t v = cur.number();
    if (v < 0)
      throw E({file, line}, "header",
              std::string("expected the ") + name + " (a decimal number), found " + shown(bytes, at));
    if (cur.pos < bytes.size() && !isSpace(bytes[cur.pos]) && bytes[cur.pos] != '#') {
      throw E({file, line}, "header",
              std::string("the ") + name + " is followed by " + shown(bytes, cur.pos) + ", not white space");
    }
    if (v < lo || v > hi) {
      throw E({file, line}, "header",
              std::string("the ") + name + " " +
                  (v > kFieldLimit ? std::string("is absurdly large") : std::to_string(v)) + " is outside " +
                  std::to_string(lo) + ".." + std::to_string(hi));
    }
    return std::make_pair(static_cast<int>(v), line);
  };
  const auto [w, wLine] = field("width", 1, kFieldLimit);
  const auto [hgt, hLine] = field("height", 1, kFieldLimit);
  h.width = w;
  h.height = hgt;
  if (static_cast<std::int64_t>(w) * hgt > GridMap::kMaxCells) {
    throw E({file, hLine}, "header",
            std::to_string(w) + " x " + std::to_string(hgt) + " pixels exceed the limit of " +
                std::to_string(GridMap::kMaxCells) + " cells");
  }
  const auto [maxval, mLine] = field("maxval", 1, 65535);
  h.maxval = maxval;
  // Exactly one white-space byte separates the header from the pixels.
  if (cur.pos >= bytes.size()) {
    throw E({file, mLine}, "image", "truncated: the file ends after its header, before any pixel");
  }
  if (bytes[cur.pos] == '\n') ++cur.line;
  ++cur.pos;
  h.dataStart = cur.pos;
  h.dataLine = cur.line;

  const std::uint64_t samples = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(hgt) * h.channels;
  const std::uint64_t available = bytes.size() - h.dataStart;
  const bool binary = h.magic == '5' || h.magic == '6';
  const std::uint64_t needed = binary ? samples * (maxval > 255 ? 2 : 1) : 2 * samples - 1;  // plain: "d d d"
  if (available < needed) {
    const std::string size = std::to_string(w) + " x " + std::to_string(hgt);
    if (binary) {
      throw E({file, 0}, "image",
              "truncated: " + size + " pixels need " + std::to_string(needed) +
                  " bytes of pixel data, the file has " + std::to_string(available));
    }
    throw E({file, 0}, "image",
            "truncated: " + size + " pixels need " + std::to_string(samples) + " samples, the file has " +
                std::to_string(available) + " bytes after its header");
  }
  return h;
}

std::vector<CellState> decodePnm(std::string_view bytes, const PnmHeader& h, const std::string& file,
                                 const std::function<CellState(const std::uint16_t*)>& classify) {
  const std::size_t pixels = static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.height);
  std::vector<CellState> cells(pixels);
  std::uint16_t px[3] = {0, 0, 0};
  auto tooLarge = [&](std::size_t i, int line, std::int64_t v) {
    throw E({file, line}, "image",
            "pixel (" + std::to_string(i % h.width) + ", " + std::to_string(i / h.width) + ") has value " +
                (v > kFieldLimit ? std::string("(absurd)") : std::to_string(v)) + " above maxval " +
                std::to_string(h.maxval));
  };
  if (h.magic == '5' || h.magic == '6') {
    const bool wide = h.maxval > 255;
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + h.dataStart);
    for (std::size_t i = 0; i < pixels; ++i) {
      for (int c = 0; c < h.channels; ++c) {
        const std::uint16_t v = wide ? static_cast<std::uint16_t>((p[0] << 8) | p[1]) : p[0];
        p += wide ? 2 : 1;
        if (v > h.maxval) tooLarge(i, 0, v);
        px[c] = v;
      }
      cells[i] = classify(px);
    }
    return cells;
  }
  Cursor cur{bytes, h.dataStart, h.dataLine};
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < h.channels; ++c) {
      cur.skipSpaceAndComments();
      const std::size_t at = cur.pos;
      const std::int64_t v = cur.number();
      if (v < 0) {
        if (at >= bytes.size()) {
          throw E({file, 0}, "image",
                  "truncated: the file ends after " + std::to_string(i) + " of " + std::to_string(pixels) +
                      " pixels");
        }
        throw E({file, cur.line}, "image", "expected a sample (a decimal number), found " + shown(bytes, at));
      }
      if (v > h.maxval) tooLarge(i, cur.line, v);
      px[c] = static_cast<std::uint16_t>(v);
    }
    cells[i] = classify(px);
  }
  return cells;
}

std::string readBinaryFile(const std::string& path, const std::string& key) {
  std::string why;
  std::string bytes = readRegularFile(path, kMaxImageFileBytes, why);
  if (!why.empty()) throw E({path, 0}, key, why);
  if (bytes.empty()) throw E({path, 0}, key, "the file is empty");
  return bytes;
}

}  // namespace rbso::detail
