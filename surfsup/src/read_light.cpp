// Models: the "light" statement, the paper's three kinds of light source.
// Sources: the paper, "Light Source Model": "Distributed light sources are defined by
// intensity, geometric shape and location"; "the shape of a light source is modeled as a
// polyhedral surface"; "A point source has an intensity value and an (x,y,z) location"; "A
// source at infinity is represented by an intensity value and a single direction"; and
// "Shadow Computation By Superposition" for the size of the point-source set, which the user
// gives, and for random or lattice generation of the points.
// Not emulated: the generation of the point sources itself belongs to TEMPUS; SurfsUp records
// the count, the sampling and the seed.
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "read_context.h"

namespace surfsup {

namespace {

const char* kindName(LightKind kind) {
  switch (kind) {
    case LightKind::Point: return "point";
    case LightKind::Infinite: return "infinite";
    case LightKind::Distributed: return "distributed";
  }
  return "?";
}

// The light's name and kind, its first two words, into `light`; false when either is missing or
// not one (the error reported).
bool readNameAndKind(ReadContext& ctx, StatementArgs& args, Light& light) {
  const auto name = args.name("the light");
  if (!name) return false;
  const Token& nameToken = *args.last();
  const auto existing = ctx.lightWhere.find(*name);
  if (existing != ctx.lightWhere.end()) {
    args.error(nameToken, "duplicate light name '" + *name + "' " + firstDefined(existing->second));
  }
  const Token* kindToken = args.peek();
  const auto kindWord = args.word("the kind of light '" + *name + "'");
  if (!kindWord) return false;
  light.name = *name;
  light.where = args.start();
  if (*kindWord == "point") {
    light.kind = LightKind::Point;
  } else if (*kindWord == "infinite") {
    light.kind = LightKind::Infinite;
  } else if (*kindWord == "distributed") {
    light.kind = LightKind::Distributed;
  } else {
    args.error(*kindToken, "unknown kind of light '" + *kindWord +
                               "'; expected point, infinite or distributed");
    return false;
  }
  ctx.lightWhere.emplace(*name, light.where);
  return true;
}

// A distributed light's shape, the object named after its kind, and the token that names it.
struct LightShape {
  const ObjectDef* object = nullptr;
  const Token* token = nullptr;
};

// Reads the shape's name; false when it is missing (the error reported). An object not defined
// before is reported here, one that failed was reported where it is defined.
bool readShapeName(ReadContext& ctx, StatementArgs& args, Light& light, LightShape& shape) {
  const auto name = args.name("the shape (an object) of light '" + light.name + "'");
  if (!name) return false;
  shape.token = args.last();
  light.shapeObject = *name;
  shape.object = ctx.table.findObject(*name);
  const bool objectFailed = ctx.failedObjects.count(*name) != 0;
  if (shape.object == nullptr && !objectFailed) {
    args.error(*shape.token,
               "undefined object '" + *name + "' (an object must be defined before it is used)");
  }
  return true;
}

// The parameter table: each keyword's reader, and the kinds of light it is unused for.
std::vector<StatementArgs::Param> lightParams(StatementArgs& args, Light& light) {
  const std::string unused = std::string("for a ") + kindName(light.kind) + " light";
  const bool point = light.kind == LightKind::Point;
  const bool infinite = light.kind == LightKind::Infinite;
  const bool distributed = light.kind == LightKind::Distributed;
  std::vector<StatementArgs::Param> params = transformParams(args, light.transform);
  if (!distributed) {
    for (StatementArgs::Param& p : params) p.unused = unused;
  }
  params.push_back({"position",
                    [&] {
                      const auto v = args.vec3("'position'");
                      if (v) light.position = *v;
                      return v.has_value();
                    },
                    false, point ? "" : unused});
  params.push_back({"direction",
                    [&] {
                      const auto v = args.vec3("'direction'");
                      if (!v) return false;
                      const double length = glm::length(*v);
                      if (!(length > 0.0) || !std::isfinite(length)) {
                        args.error(*args.last(), "'direction' must have a finite, nonzero length");
                        return false;
                      }
                      light.direction = *v / length;
                      return true;
                    },
                    false, infinite ? "" : unused});
  params.push_back({"intensity",
                    [&] {
                      const auto c = args.colour("'intensity'");
                      if (c) light.intensity = *c;
                      return c.has_value();
                    },
                    false, ""});
  params.push_back({"points",
                    [&] {
                      const auto n = args.integer("'points'");
                      if (!n) return false;
                      if (*n < 1 || *n > MAX_POINTS_PER_LIGHT) {
                        args.error(*args.last(), "'points' must be from 1 to " +
                                                     std::to_string(MAX_POINTS_PER_LIGHT) +
                                                     ", found " + args.last()->text);
                        return false;
                      }
                      light.points = int(*n);
                      return true;
                    },
                    false, distributed ? "" : unused});
  params.push_back({"sampling",
                    [&] {
                      const Token* t = args.peek();
                      const auto w = args.word("'sampling'");
                      if (!w) return false;
                      if (*w == "random") {
                        light.sampling = Sampling::Random;
                      } else if (*w == "lattice") {
                        light.sampling = Sampling::Lattice;
                      } else if (*w == "stratified") {
                        // FIDELITY: an addition; the paper names random and lattice points.
                        light.sampling = Sampling::Stratified;
                      } else {
                        args.error(*t,
                                   "expected random, lattice or stratified for 'sampling', "
                                   "found '" +
                                       *w + "'");
                        return false;
                      }
                      return true;
                    },
                    false, distributed ? "" : unused});
  params.push_back({"seed",
                    [&] {
                      const auto s = args.integer("'seed'");
                      if (!s) return false;
                      if (*s < 0) {
                        args.error(*args.last(), "'seed' must be >= 0, found " + args.last()->text);
                        return false;
                      }
                      light.seed = std::uint64_t(*s);
                      return true;
                    },
                    false, distributed ? "" : unused});
  params.push_back({"drawn",
                    [&] {
                      const auto v = args.onOff("'drawn'");
                      if (v) light.drawn = *v;
                      return v.has_value();
                    },
                    false, distributed ? "" : unused});
  params.push_back({"casts",
                    [&] {
                      const auto v = args.onOff("'casts'");
                      if (v) light.castsShadows = *v;
                      return v.has_value();
                    },
                    false, distributed ? "" : unused});
  return params;
}

// What the parameters given must hold together: each kind's required ones, and no seed for a
// lattice.
void checkGiven(StatementArgs& args, const Light& light,
                const std::map<std::string, const Token*>& given) {
  const auto require = [&](const char* key) {
    if (given.count(key) == 0) {
      args.error(light.where, std::string("light '") + light.name + "' needs '" + key + "' (a " +
                                  kindName(light.kind) + " light)");
    }
  };
  if (light.kind == LightKind::Point) require("position");
  if (light.kind == LightKind::Infinite) require("direction");
  require("intensity");
  if (light.kind == LightKind::Distributed) require("points");
  const auto seed = given.find("seed");
  if (seed != given.end() && light.sampling == Sampling::Lattice) {
    args.error(*seed->second,
               "parameter 'seed' is unused with 'sampling lattice' (a lattice "
               "has no randomness)");
  }
}

// A distributed light's shape placed by its transform, which must be renderable and have an area;
// false when it is not (the error reported).
bool placeShape(StatementArgs& args, Light& light, const LightShape& shape, Diagnostics& d) {
  if (shape.object == nullptr) return false;
  light.shape = shape.object->local.transformed(composeTransform(light.transform));
  light.shapeValidation = validateAs(light.shape, "light '" + light.name + "'");
  if (!requireRenderable(light.shapeValidation, light.where, {}, d)) return false;
  if (!(light.shape.area() > 0.0)) {
    args.error(*shape.token, "light '" + light.name + "': its shape '" + light.shapeObject +
                                 "' has no area, so it cannot emit light");
    return false;
  }
  return true;
}

}  // namespace

void readLight(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  Light light;
  if (!readNameAndKind(ctx, args, light)) return;
  const bool distributed = light.kind == LightKind::Distributed;
  LightShape shape;
  if (distributed && !readShapeName(ctx, args, light, shape)) return;
  const auto given = args.params(lightParams(args, light), "light '" + light.name + "'");
  checkGiven(args, light, given);
  if (args.failed()) return;
  if (distributed && !placeShape(args, light, shape, d)) return;
  ctx.table.lights.push_back(std::move(light));
}

}  // namespace surfsup
