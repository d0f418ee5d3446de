#pragma once
// Numbers on the programs' command lines, checked before CLI11 converts them. CLI11 reads an
// integer with strtoull/strtoll in base 0, so "-1" would wrap to 2^64-1, "010" would be 8 and a
// value past 2^64-1 would be the largest one; a real is read with no check that it is finite, so
// "nan" would pass CLI::Range. These validators take decimal only, with an overflow check, and
// hand CLI11 the value's canonical spelling (so each integer one is added with ->transform(),
// which runs before any ->check()).
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>  // CLI11's one documented header; iwyu names its parts

namespace cli {

// A whole number of type T in decimal ("-" only for a signed T), from `least` to `most`.
template <typename T>
CLI::Validator decimal(T least = std::numeric_limits<T>::lowest(),
                       T most = std::numeric_limits<T>::max()) {
  const std::string range = std::to_string(least) + " to " + std::to_string(most);
  return CLI::Validator(
      [least, most, range](std::string& text) -> std::string {
        const char* const end = text.data() + text.size();
        T value{};
        const bool digits = !text.empty() &&
                            text.find_first_not_of("-0123456789") == std::string::npos &&
                            text.find('-', 1) == std::string::npos;
        const std::from_chars_result read =
            digits ? std::from_chars(text.data(), end, value) : std::from_chars_result{};
        if (!digits || read.ec == std::errc::invalid_argument || read.ptr != end) {
          return "expected a whole number in decimal (" + range + "), not '" + text + "'";
        }
        if (read.ec == std::errc::result_out_of_range || value < least || value > most) {
          return "'" + text + "' is out of range: expected " + range;
        }
        text = std::to_string(value);
        return std::string();
      },
      range);
}

// A finite real from `least` to `most` ("nan", "inf" and "1e999" are refused).
inline CLI::Validator finite(double least, double most) {
  std::ostringstream spelled;
  spelled << least << " to " << most;
  const std::string range = spelled.str();
  return CLI::Validator(
      [least, most, range](std::string& text) -> std::string {
        const char* const end = text.data() + text.size();
        double value = 0.0;
        const std::from_chars_result read = std::from_chars(text.data(), end, value);
        if (text.empty() || read.ec == std::errc::invalid_argument || read.ptr != end) {
          return "expected a number (" + range + "), not '" + text + "'";
        }
        if (read.ec == std::errc::result_out_of_range || !std::isfinite(value) || value < least ||
            value > most) {
          return "'" + text + "' is out of range: expected a finite number from " + range;
        }
        return std::string();
      },
      range);
}

}  // namespace cli
