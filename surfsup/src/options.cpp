// The render options a data file may set with "option NAME VALUE". Adding an option is adding a
// row here: the reader, the printer, `surfsup check` and the format documentation's table all
// read this table.
#include "surfsup/options.h"

#include <cstddef>
#include <limits>
#include <utility>

#include "number_parse.h"
#include "text_format.h"

namespace surfsup {

namespace {

OptionSpec choice(std::string name, std::vector<std::string> choices, std::string help) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionSpec::Type::Choice;
  s.defaultValue = choices.front();
  s.choices = std::move(choices);
  s.help = std::move(help);
  return s;
}

OptionSpec onOff(std::string name, std::string defaultValue, std::string help) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionSpec::Type::Bool;
  s.choices = {"on", "off"};
  s.defaultValue = std::move(defaultValue);
  s.help = std::move(help);
  return s;
}

OptionSpec real(std::string name, double min, bool minExclusive, double max,
                std::string defaultValue, std::string help) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionSpec::Type::Real;
  s.min = min;
  s.minExclusive = minExclusive;
  s.max = max;
  s.defaultValue = std::move(defaultValue);
  s.help = std::move(help);
  return s;
}

OptionSpec integer(std::string name, double min, double max, std::string defaultValue,
                   std::string help) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionSpec::Type::Integer;
  s.min = min;
  s.max = max;
  s.defaultValue = std::move(defaultValue);
  s.help = std::move(help);
  return s;
}

// FIDELITY: every value but a row's default goes beyond the paper (union fusion, counting
// volumes, per-point light shading, attenuated transparent shadows, the smooth terminator);
// "paste" is the paper's own suggestion in its "Conclusions", not something the 1984 system is
// said to have done. Two defaults are this project's readings where the paper is silent (shading
// a distributed light from its centroid, a caster's own cells by their faces). The zoom rows are
// not beyond it: its Figures 9 and 14 are "zoomed in" views, which the GMR-27's zoom/pan card
// makes from the picture in the frame buffer; the paper does not say how they were made.
std::vector<OptionSpec> makeSpecs() {
  const double huge = std::numeric_limits<double>::max();
  // The first value of each choice is its default: the paper's behaviour, or its reading.
  return {
      onOff("shadows", "on",
            "Render shadows (the paper: \"shadow rendering can be toggled on and off\")."),
      real("c", 0.0, true, huge, "1",
           "The constant c of the shading formula's attenuation 1/(c + d); must be > 0."),
      choice("fusion", {"max", "union"},
             "How the shadows of several objects combine: the paper's darkness level = max over "
             "objects, or the exact union of blocked point sources."),
      choice("volumes", {"paper", "counting"},
             "Shadow-volume test: the paper's Sf/Sb flags for convex closed casters, or signed "
             "counting for any closed caster."),
      choice("open-casters", {"refuse", "paste"},
             "An open surface asked to cast: refuse it, or paste back faces onto it (the "
             "paper's suggestion)."),
      choice("light-shading", {"centroid", "points"},
             "Shade a distributed light from its area-weighted centroid (this project's reading: "
             "the paper names no point) or from each point source."),
      choice("transparent-shadows", {"opaque", "attenuate"},
             "Shadows of transparent objects: as opaque casters (the paper), or attenuated by "
             "their transmittance."),
      choice("terminator", {"faces", "smooth"},
             "A caster's own cells: in shadow where their face is turned from the point source "
             "(this project's reading: the paper is silent), or, on faces with vertex normals, "
             "where their interpolated normal is."),
      choice("zoom", {"1", "2", "4", "8"},
             "The GMR-27 zoom/pan card's factor, set by the host after the frame: 1 (no zoom), "
             "2, 4 or 8 (pixels shown as 2 x 2, 4 x 4 or 8 x 8 blocks)."),
      integer("zoom-x", 0, 511, "256",
              "The image column shown at the centre of the zoomed view (with zoom 2, 4 or 8)."),
      integer("zoom-y", 0, 511, "256",
              "The image row, counted from the top, shown at the centre of the zoomed view (with "
              "zoom 2, 4 or 8)."),
  };
}

std::string joinChoices(const std::vector<std::string>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    out += choices[i];
  }
  return out;
}

}  // namespace

const std::vector<OptionSpec>& optionSpecs() {
  static const std::vector<OptionSpec> specs = makeSpecs();
  return specs;
}

const OptionSpec* findOption(std::string_view name) {
  for (const OptionSpec& s : optionSpecs()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::optional<std::string> checkOptionValue(const OptionSpec& spec, std::string_view value) {
  switch (spec.type) {
    case OptionSpec::Type::Bool:
    case OptionSpec::Type::Choice:
      for (const std::string& c : spec.choices) {
        if (c == value) return std::nullopt;
      }
      return "expected " + joinChoices(spec.choices);
    case OptionSpec::Type::Integer: {
      const ParsedInteger v = parseInteger(value);
      if (v.error != NumberError::None) return std::string("expected an integer");
      if (double(v.value) < spec.min || double(v.value) > spec.max) {
        return "expected an integer from " + formatReal(spec.min, 17) + " to " +
               formatReal(spec.max, 17);
      }
      return std::nullopt;
    }
    case OptionSpec::Type::Real: {
      const ParsedReal v = parseReal(value);
      if (v.error != NumberError::None) return std::string("expected a finite real number");
      const bool bounded = spec.max < std::numeric_limits<double>::max();
      const std::string range = std::string(spec.minExclusive ? "> " : ">= ") +
                                formatReal(spec.min, 17) +
                                (bounded ? " and <= " + formatReal(spec.max, 17) : "");
      if (spec.minExclusive ? !(v.value > spec.min) : !(v.value >= spec.min)) {
        return "expected a number " + range;
      }
      if (v.value > spec.max) return "expected a number " + range;
      return std::nullopt;
    }
  }
  return "unknown option type";
}

}  // namespace surfsup
