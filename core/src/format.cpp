#include "rbso/core/format.hpp"

#include <charconv>
#include <iomanip>
#include <locale>
#include <sstream>

namespace rbso {

std::string shortestText(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string fixedText(double v, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());  // a program's locale must not turn the point into a comma
  out << std::fixed << std::setprecision(decimals) << v;
  std::string s = out.str();
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string trimmedFixedText(double v, int decimals) {
  std::string s = fixedText(v, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

}  // namespace rbso
