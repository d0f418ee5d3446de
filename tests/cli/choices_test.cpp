// Enumerated options (cli/choices.h): CLI11 turns each word of a table into its enumerator, refuses
// any other word naming the words allowed, and the help lists the same words.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cli/choices.h>
#include <tempus/box_writer.h>
#include <tempus/renderer.h>

namespace {

enum class Mode { Off, Summary, All };
constexpr std::array<std::string_view, 3> MODE_NAMES{"", "summary", "all"};

// Parses `words` after the program's name into `mode`; the error CLI11 raised, or empty.
std::string parse(const std::vector<std::string>& words, Mode& mode) {
  CLI::App app{"test"};
  app.add_option("--mode", mode, "The mode")->transform(cli::choice(MODE_NAMES));
  std::vector<const char*> argv{"test"};
  for (const std::string& w : words) argv.push_back(w.c_str());
  try {
    app.parse(int(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return {};
}

TEST(Choices, SpelledListsTheNamedWordsInOrder) {
  EXPECT_EQ(cli::spelled(MODE_NAMES), "summary or all");
  EXPECT_EQ(cli::spelled(tempus::BOX_ORDER_NAMES),
            "rows, bottom-up, serpentine, columns or centre-out");
  EXPECT_EQ(cli::spelled(std::array<std::string_view, 1>{"one"}), "one");
}

TEST(Choices, EachWordGivesItsEnumerator) {
  Mode mode = Mode::Off;
  EXPECT_EQ(parse({"--mode", "all"}, mode), "");
  EXPECT_EQ(mode, Mode::All);
  EXPECT_EQ(parse({"--mode=summary"}, mode), "");
  EXPECT_EQ(mode, Mode::Summary);
  mode = Mode::Summary;
  EXPECT_EQ(parse({}, mode), "");
  EXPECT_EQ(mode, Mode::Summary) << "not given: the variable keeps its default";
}

TEST(Choices, AnotherWordIsRefusedNamingTheWords) {
  Mode mode = Mode::Off;
  EXPECT_EQ(parse({"--mode", "some"}, mode), "--mode: expected summary or all, not 'some'");
  // The enumerator without a word cannot be chosen, by its number or by nothing (CLI11 itself
  // refuses an empty value).
  EXPECT_EQ(parse({"--mode", "0"}, mode), "--mode: expected summary or all, not '0'");
  EXPECT_NE(parse({"--mode="}, mode).find("--mode"), std::string::npos);
  EXPECT_EQ(mode, Mode::Off);
}

TEST(Choices, HelpListsTheWords) {
  CLI::App app{"test"};
  tempus::ColourMapKind lut = tempus::ColourMapKind::Identity;
  app.add_option("--lut", lut, "Colour maps")->transform(cli::choice(tempus::COLOUR_MAP_NAMES));
  EXPECT_NE(app.help().find("identity, gamma or invert"), std::string::npos) << app.help();
}

// The renderer's tables are the ones the command lines parse with: every word reaches its
// enumerator, and the names written back (trace headers, metadata) are the same words.
TEST(Choices, TempusTablesRoundTrip) {
  for (std::size_t i = 0; i < tempus::BOX_ORDER_NAMES.size(); ++i) {
    tempus::BoxOrder order{};
    ASSERT_TRUE(tempus::parseBoxOrder(std::string(tempus::BOX_ORDER_NAMES[i]), order));
    EXPECT_EQ(std::size_t(order), i);
  }
  for (std::size_t i = 0; i < tempus::DEVICE_LAYOUT_NAMES.size(); ++i) {
    tempus::DeviceLayout layout{};
    ASSERT_TRUE(tempus::parseDeviceLayout(std::string(tempus::DEVICE_LAYOUT_NAMES[i]), layout));
    EXPECT_EQ(tempus::deviceLayoutName(layout), tempus::DEVICE_LAYOUT_NAMES[i]);
  }
  tempus::ColourMapKind lut{};
  EXPECT_TRUE(tempus::parseColourMapKind("invert", lut));
  EXPECT_EQ(lut, tempus::ColourMapKind::Invert);
  EXPECT_FALSE(tempus::parseColourMapKind("sepia", lut));
}

}  // namespace
