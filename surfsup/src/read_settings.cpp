// The statements that set the scene once: camera, image, box, ambient, and the render options.
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "read_context.h"
#include "surfsup/options.h"

namespace surfsup {

namespace {

// A statement that may appear once: reports a second one and returns false.
bool once(StatementArgs& args, const SourceLocation& first, const std::string& what) {
  if (!first.known()) return true;
  args.error(args.start(), "'" + what + "' is given twice " + firstDefined(first));
  return false;
}

std::optional<int> side(StatementArgs& args, const std::string& what, int most = MAX_IMAGE_SIDE) {
  const auto v = args.integer(what);
  if (!v) return std::nullopt;
  if (*v < 1 || *v > most) {
    args.error(*args.last(), what + " must be from 1 to " + std::to_string(most) + ", found " +
                                 args.last()->text);
    return std::nullopt;
  }
  return int(*v);
}

}  // namespace

void readCamera(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  if (!once(args, ctx.table.camera.where, "camera")) return;
  Camera cam;
  cam.given = true;
  cam.where = args.start();
  const auto vec = [&args](glm::dvec3& target, const char* key) {
    return [&args, &target, key] {
      const auto v = args.vec3(std::string("'") + key + "'");
      if (v) target = *v;
      return v.has_value();
    };
  };
  const auto given = args.params(
      {
          {"eye", vec(cam.eye, "eye"), false, ""},
          {"look", vec(cam.lookAt, "look"), false, ""},
          {"up", vec(cam.up, "up"), false, ""},
          {"fov",
           [&] {
             const auto v = args.real("'fov'");
             if (!v) return false;
             if (!(*v > 0.0 && *v < 180.0)) {
               args.error(*args.last(),
                          "'fov' (the vertical full angle in degrees) must be "
                          "between 0 and 180, found " +
                              args.last()->text);
               return false;
             }
             cam.fovDegrees = *v;
             return true;
           },
           false, ""},
          {"near",
           [&] {
             const auto v = args.real("'near'");
             if (!v || !args.atLeast(*v, 0.0, true, "'near'")) return false;
             cam.nearPlane = *v;
             return true;
           },
           false, ""},
      },
      "camera");
  for (const char* key : {"eye", "look", "up", "fov"}) {
    if (given.count(key) == 0) args.error(cam.where, std::string("camera needs '") + key + "'");
  }
  if (args.failed()) return;
  const glm::dvec3 view = cam.lookAt - cam.eye;
  if (!(glm::length(view) > 0.0)) {
    args.error(*given.at("look"), "the camera's 'look' point must differ from its 'eye'");
    return;
  }
  const glm::dvec3 side = glm::cross(view, cam.up);
  if (!(glm::length(side) > 1e-12 * glm::length(view) * glm::length(cam.up))) {
    args.error(*given.at("up"),
               "the camera's 'up' must not be zero or parallel to the view "
               "direction (look - eye)");
    return;
  }
  ctx.table.camera = cam;
}

void readImage(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  if (!once(args, ctx.table.imageWhere, "image")) return;
  const auto w = side(args, "the image width");
  const auto h = w ? side(args, "the image height") : std::nullopt;
  if (!h) return;
  args.expectEnd("the image height");
  if (args.failed()) return;
  ctx.table.width = *w;
  ctx.table.height = *h;
  ctx.table.imageWhere = args.start();
}

void readBox(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  if (!once(args, ctx.table.boxWhere, "box")) return;
  const auto n = side(args, "the buffer box side", MAX_BOX_SIDE);
  if (!n) return;
  args.expectEnd("the buffer box side");
  if (args.failed()) return;
  ctx.table.boxSize = *n;
  ctx.table.boxWhere = args.start();
}

void readAmbient(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  if (!once(args, ctx.table.ambientWhere, "ambient")) return;
  const auto c = args.colour("'ambient'");
  if (!c) return;
  args.expectEnd("the ambient colour");
  if (args.failed()) return;
  ctx.table.ambient = *c;
  ctx.table.ambientWhere = args.start();
}

void readOption(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  const Token* nameToken = args.peek();
  const auto name = args.word("the option's name");
  if (!name) return;
  const OptionSpec* spec = findOption(*name);
  if (spec == nullptr) {
    std::string known;
    for (const OptionSpec& s : optionSpecs()) known += (known.empty() ? "" : ", ") + s.name;
    args.error(*nameToken, "unknown option '" + *name + "'; known options: " + known);
    return;
  }
  const OptionValue* first = ctx.table.findOption(*name);
  if (first != nullptr) {
    args.error(*nameToken, "option '" + *name + "' is given twice " + firstDefined(first->where));
    return;
  }
  const Token* value = args.peek();
  if (value == nullptr) {
    args.word("option '" + *name + "'");  // reports the missing value
    return;
  }
  if (value->kind == Token::Kind::String) {
    args.error(*value, "the value of option '" + *name + "' is a word or a number, not a string");
    return;
  }
  const std::optional<std::string> problem = checkOptionValue(*spec, value->text);
  if (problem) {
    args.error(*value,
               "invalid value '" + value->text + "' for option '" + *name + "': " + *problem);
    return;
  }
  StatementArgs rest(file, line, d, 3);
  rest.expectEnd("the value of option '" + *name + "'");
  if (rest.failed()) return;
  ctx.table.options.push_back({*name, value->text, args.start()});
}

}  // namespace surfsup
