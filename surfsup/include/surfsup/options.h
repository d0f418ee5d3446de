#pragma once
// Render options, written "option NAME VALUE" in a data file. The grammar never changes when an
// option is added: each option is one row of the table returned by optionSpecs(), which says its
// type, its allowed values and its default, and the reader validates every value against it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace surfsup {

struct OptionSpec {
  enum class Type { Bool, Choice, Integer, Real };
  std::string name;
  Type type = Type::Bool;
  std::vector<std::string> choices;  // Choice: the allowed words
  double min = 0.0;                  // Integer, Real: inclusive range
  double max = 0.0;
  bool minExclusive = false;  // Real: the minimum itself is not allowed (c > 0)
  std::string defaultValue;   // as it would be written
  std::string help;           // one sentence for docs and --help
};

// Every option the format knows, in documentation order.
const std::vector<OptionSpec>& optionSpecs();
const OptionSpec* findOption(std::string_view name);

// Checks a written value against its option; returns an error message ("expected on or off"),
// or nothing when the value is valid.
std::optional<std::string> checkOptionValue(const OptionSpec& spec, std::string_view value);

}  // namespace surfsup
