#pragma once
// Enumerated options on the programs' command lines. Each enumeration's words are one table, an
// array of names indexed by the enumerator (enumerator 0 is names[0], and so on; an empty name is
// an enumerator no word selects), and everything else comes from that table: CLI11 turns the word
// into the enumerator with choice() (added with ->transform(), so the option's variable is the
// enumeration itself), the help text lists the words with spelled(), and a word not in the table
// is refused with the same list ("expected rows, bottom-up or columns, not 'x'").
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>  // CLI11's one documented header; iwyu names its parts

namespace cli {

// "a, b or c": the table's words in its order, the empty ones left out.
template <std::size_t N>
std::string spelled(const std::array<std::string_view, N>& names) {
  std::string words[N];
  std::size_t count = 0;
  for (const std::string_view name : names) {
    if (!name.empty()) words[count++] = std::string(name);
  }
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    out += (i == 0 ? "" : i + 1 == count ? " or " : ", ") + words[i];
  }
  return out;
}

// A word of `names`, handed to CLI11 as its enumerator's number, which CLI11 converts into the
// enumeration. Any other word is refused, naming the words allowed.
template <std::size_t N>
CLI::Validator choice(const std::array<std::string_view, N>& names) {
  const std::string allowed = spelled(names);
  return CLI::Validator(
      [names, allowed](std::string& text) -> std::string {
        for (std::size_t i = 0; i < N; ++i) {
          if (!names[i].empty() && names[i] == text) {
            text = std::to_string(i);
            return std::string();
          }
        }
        return "expected " + allowed + ", not '" + text + "'";
      },
      allowed);
}

// The enumerator's word in `names` (the reverse of choice()).
template <typename E, std::size_t N>
std::string_view nameOf(E value, const std::array<std::string_view, N>& names) {
  return names[std::size_t(value)];
}

}  // namespace cli
