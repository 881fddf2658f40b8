#pragma once
/// @file
/// Numbers as text, the one place that decides how rbso prints them: results files, reports,
/// pictures and parameter echoes all go through these, in the classic locale. And text validity:
/// every string rbso reads is checked as UTF-8 where it is read, so no writer fails late.

#include <string>
#include <string_view>

namespace rbso {

/// The shortest text that reads back as the same double ("0.1", "8000", "1e+300"); inf, -inf
/// and nan as such.
std::string shortestText(double v);

/// Fixed notation with `decimals` digits after the point ("0.50"); never "-0.00".
std::string fixedText(double v, int decimals);

/// fixedText without trailing zeros or a trailing point ("0.5", "3"); never "-0".
std::string trimmedFixedText(double v, int decimals);

/// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF).
bool isValidUtf8(std::string_view text);

/// `text` with every byte that is not part of well-formed UTF-8 replaced by U+FFFD: for names
/// rbso derives from file names, which the file system does not require to be UTF-8.
std::string toValidUtf8(std::string_view text);

}  // namespace rbso
