#pragma once
/// @file
/// Numbers as text, the one place that decides how rbso prints them: results files, reports,
/// pictures and parameter echoes all go through these, in the classic locale.

#include <string>

namespace rbso {

/// The shortest text that reads back as the same double ("0.1", "8000", "1e+300"); inf, -inf
/// and nan as such.
std::string shortestText(double v);

/// Fixed notation with `decimals` digits after the point ("0.50"); never "-0.00".
std::string fixedText(double v, int decimals);

/// fixedText without trailing zeros or a trailing point ("0.5", "3"); never "-0".
std::string trimmedFixedText(double v, int decimals);

}  // namespace rbso
