// The option table and its validation, the symbol table's option accessors, and the HSV to RGB
// conversion of the paper's colours.
#include <array>
#include <string_view>

#include <gtest/gtest.h>

#include <stdexcept>

#include "surf_test_util.h"
#include "surfsup/colour.h"
#include "surfsup/options.h"

namespace surfsup {
namespace {

TEST(Options, TableRowsAndDefaults) {
  const auto& specs = optionSpecs();
  ASSERT_EQ(specs.size(), 11u);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"shadows", "on"},
      {"c", "1"},
      {"fusion", "max"},
      {"volumes", "paper"},
      {"open-casters", "refuse"},
      {"light-shading", "centroid"},
      {"transparent-shadows", "opaque"},
      {"terminator", "faces"},
      {"zoom", "1"},
      {"zoom-x", "256"},
      {"zoom-y", "256"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(specs[i].name, expected[i].first);
    EXPECT_EQ(specs[i].defaultValue, expected[i].second);
    EXPECT_FALSE(specs[i].help.empty());
  }
  EXPECT_EQ(findOption("fusion")->choices, (std::vector<std::string>{"max", "union"}));
  EXPECT_EQ(findOption("zoom")->choices, (std::vector<std::string>{"1", "2", "4", "8"}));
  EXPECT_EQ(findOption("terminator")->choices, (std::vector<std::string>{"faces", "smooth"}));
  EXPECT_EQ(findOption("nothing"), nullptr);
}

TEST(Options, ValuesAreCheckedAgainstTheirRow) {
  EXPECT_FALSE(checkOptionValue(*findOption("shadows"), "off"));
  EXPECT_EQ(checkOptionValue(*findOption("shadows"), "yes"), "expected on or off");
  EXPECT_EQ(checkOptionValue(*findOption("volumes"), "exact"), "expected paper or counting");
  EXPECT_FALSE(checkOptionValue(*findOption("c"), "0.5"));
  EXPECT_FALSE(checkOptionValue(*findOption("c"), "+2e1"));
  EXPECT_EQ(checkOptionValue(*findOption("c"), "0"), "expected a number > 0");
  EXPECT_EQ(checkOptionValue(*findOption("c"), "-1"), "expected a number > 0");
  EXPECT_EQ(checkOptionValue(*findOption("c"), "nan"), "expected a finite real number");
  EXPECT_EQ(checkOptionValue(*findOption("c"), "1e999"), "expected a finite real number");
  EXPECT_EQ(checkOptionValue(*findOption("c"), "two"), "expected a finite real number");
}

TEST(Options, IntegerAndChoiceRowsOfThreeOrMore) {
  OptionSpec spec;
  spec.type = OptionSpec::Type::Integer;
  spec.min = 1;
  spec.max = 8;
  EXPECT_FALSE(checkOptionValue(spec, "8"));
  EXPECT_EQ(checkOptionValue(spec, "9"), "expected an integer from 1 to 8");
  EXPECT_EQ(checkOptionValue(spec, "2.5"), "expected an integer");
  OptionSpec choice;
  choice.type = OptionSpec::Type::Choice;
  choice.choices = {"random", "lattice", "stratified"};
  EXPECT_EQ(checkOptionValue(choice, "x"), "expected random, lattice or stratified");
}

TEST(Options, AccessorsGiveWrittenValuesOrDefaults) {
  const test::Loaded l = test::loadText("option c 2.5\noption shadows off\noption fusion union\n");
  ASSERT_TRUE(l.ok) << l.errors();
  EXPECT_EQ(l.table.option("c"), "2.5");
  EXPECT_DOUBLE_EQ(l.table.optionReal("c"), 2.5);
  EXPECT_FALSE(l.table.optionBool("shadows"));
  EXPECT_EQ(l.table.option("fusion"), "union");
  EXPECT_EQ(l.table.option("volumes"), "paper");
  SymbolTable empty;
  EXPECT_TRUE(empty.optionBool("shadows"));
  EXPECT_DOUBLE_EQ(empty.optionReal("c"), 1.0);
  EXPECT_THROW(empty.option("no-such-option"), std::invalid_argument);
}

// An enumeration of the caller's own, as tempus keeps its own for each option.
enum class Combine { Max, Union };
constexpr std::array<std::string_view, 2> COMBINE_NAMES{"max", "union"};

TEST(Options, ChoiceGivesTheCallersEnumerator) {
  const test::Loaded l = test::loadText("option fusion union\n");
  ASSERT_TRUE(l.ok) << l.errors();
  EXPECT_EQ(l.table.choice<Combine>("fusion", COMBINE_NAMES), Combine::Union);
  EXPECT_EQ(SymbolTable{}.choice<Combine>("fusion", COMBINE_NAMES), Combine::Max);  // the default
}

TEST(Options, ChoiceRefusesNamesThatAreNotTheOptionsChoices) {
  const SymbolTable t;
  // Misspelt, in another order, one missing, one extra: each a programming error, found at once.
  EXPECT_THROW(t.choice<Combine>("fusion", std::array<std::string_view, 2>{"max", "unoin"}),
               std::invalid_argument);
  EXPECT_THROW(t.choice<Combine>("fusion", std::array<std::string_view, 2>{"union", "max"}),
               std::invalid_argument);
  EXPECT_THROW(t.choice<Combine>("fusion", std::array<std::string_view, 1>{"max"}),
               std::invalid_argument);
  EXPECT_THROW(t.choice<Combine>("fusion", std::array<std::string_view, 3>{"max", "union", "min"}),
               std::invalid_argument);
  // Not a choice, or no option at all.
  EXPECT_THROW(t.choice<Combine>("shadows", std::array<std::string_view, 2>{"on", "off"}),
               std::invalid_argument);
  EXPECT_THROW(t.choice<Combine>("no-such-option", COMBINE_NAMES), std::invalid_argument);
}

void expectRgb(const Rgb& got, double r, double g, double b) {
  EXPECT_NEAR(got.x, r, 1e-12);
  EXPECT_NEAR(got.y, g, 1e-12);
  EXPECT_NEAR(got.z, b, 1e-12);
}

TEST(Colour, HsvPrimariesAndSecondaries) {
  expectRgb(hsvToRgb(0, 1, 1), 1, 0, 0);
  expectRgb(hsvToRgb(60, 1, 1), 1, 1, 0);
  expectRgb(hsvToRgb(120, 1, 1), 0, 1, 0);
  expectRgb(hsvToRgb(180, 1, 1), 0, 1, 1);
  expectRgb(hsvToRgb(240, 1, 1), 0, 0, 1);
  expectRgb(hsvToRgb(300, 1, 1), 1, 0, 1);
}

TEST(Colour, HsvBetweenSectorsAndScaled) {
  expectRgb(hsvToRgb(30, 1, 1), 1, 0.5, 0);
  expectRgb(hsvToRgb(210, 0.5, 0.8), 0.4, 0.6, 0.8);
  expectRgb(hsvToRgb(300, 1, 0.5), 0.5, 0, 0.5);
}

TEST(Colour, HsvGreyWrapAndBrightLights) {
  expectRgb(hsvToRgb(123, 0, 0.25), 0.25, 0.25, 0.25);
  expectRgb(hsvToRgb(360, 1, 1), 1, 0, 0);
  expectRgb(hsvToRgb(-120, 1, 1), 0, 0, 1);
  expectRgb(hsvToRgb(720 + 120, 1, 1), 0, 1, 0);
  expectRgb(hsvToRgb(0, 0, 3), 3, 3, 3);  // V > 1: a light brighter than 1
}

TEST(Colour, FormsKeepWhatWasWritten) {
  const Colour h = Colour::fromHsv(240, 1, 0.5);
  EXPECT_EQ(h.form, Colour::Form::HSV);
  EXPECT_EQ(h.given, glm::dvec3(240, 1, 0.5));
  expectRgb(h.rgb(), 0, 0, 0.5);
  const Colour r = Colour::fromRgb({0.1, 0.2, 0.3});
  EXPECT_EQ(r.form, Colour::Form::RGB);
  expectRgb(r.rgb(), 0.1, 0.2, 0.3);
}

}  // namespace
}  // namespace surfsup
