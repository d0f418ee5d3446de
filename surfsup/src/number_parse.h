#pragma once
// Numbers as the data files write them: decimal reals ("1", "-0.5", "2.5e-3", "+4", ".5") and
// integers ("12", "-3"). Hexadecimal, "nan" and "inf" are not numbers of the format.
#include <string_view>

namespace surfsup {

enum class NumberError { None, Malformed, NotFinite, OutOfRange };

struct ParsedReal {
  double value = 0.0;
  NumberError error = NumberError::None;
};
struct ParsedInteger {
  long long value = 0;
  NumberError error = NumberError::None;
};

ParsedReal parseReal(std::string_view text);
ParsedInteger parseInteger(std::string_view text);

// Whether the text is one of the words a C library would read as NaN or infinity ("nan",
// "inf", "infinity", any case, with a sign), which the format refuses by name.
bool isNonFiniteWord(std::string_view text);

}  // namespace surfsup
