#include "number_parse.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace surfsup {

namespace {

// Drops one leading '+'; a second sign is malformed.
bool stripPlus(std::string_view& text) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (text.empty() || text.front() == '+' || text.front() == '-') return false;
  }
  return !text.empty();
}

// Only digits, one '.', signs, and an exponent: keeps from_chars from reading "nan" or "inf".
bool decimalCharacters(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
           c == 'e' || c == 'E';
  });
}

// Whether a digit before the exponent is not 0: such a number read as 0 has underflowed.
bool nonZeroMantissa(std::string_view text) {
  for (char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c >= '1' && c <= '9') return true;
  }
  return false;
}

}  // namespace

ParsedReal parseReal(std::string_view text) {
  ParsedReal out;
  if (!stripPlus(text) || !decimalCharacters(text)) {
    out.error = NumberError::Malformed;
    return out;
  }
  // std::strtod, not std::from_chars: both round correctly, but the browser page's C++ library
  // has no floating-point from_chars, and this way the programs and the page parse with one
  // code path. The characters were checked above (no spaces, hex, inf or nan), and the C locale's
  // decimal point is the only one the programs use.
  const std::string copy(text);
  char* end = nullptr;
  out.value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || end == copy.c_str()) {
    out.error = NumberError::Malformed;
  } else if (std::isinf(out.value) || (out.value == 0.0 && nonZeroMantissa(text))) {
    out.error = NumberError::OutOfRange;  // overflow, or a nonzero number below the subnormals
    out.value = 0.0;
  } else if (!std::isfinite(out.value)) {
    out.error = NumberError::NotFinite;
  }
  return out;
}

ParsedInteger parseInteger(std::string_view text) {
  ParsedInteger out;
  if (!stripPlus(text)) {
    out.error = NumberError::Malformed;
    return out;
  }
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out.value);
  if (r.ec == std::errc::result_out_of_range) {
    out.error = NumberError::OutOfRange;
  } else if (r.ec != std::errc() || r.ptr != end) {
    out.error = NumberError::Malformed;
  }
  return out;
}

bool isNonFiniteWord(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  std::string lower(text);
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

}  // namespace surfsup
