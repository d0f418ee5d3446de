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

}  // namespace

void readLight(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  const auto name = args.name("the light");
  if (!name) return;
  const Token& nameToken = *args.last();
  const auto existing = ctx.lightWhere.find(*name);
  if (existing != ctx.lightWhere.end()) {
    args.error(nameToken, "duplicate light name '" + *name + "' " + firstDefined(existing->second));
  }
  const Token* kindToken = args.peek();
  const auto kindWord = args.word("the kind of light '" + *name + "'");
  if (!kindWord) return;
  Light light;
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
    return;
  }
  ctx.lightWhere.emplace(*name, light.where);

  const ObjectDef* object = nullptr;
  const Token* objectToken = nullptr;
  bool objectFailed = false;
  if (light.kind == LightKind::Distributed) {
    const auto shape = args.name("the shape (an object) of light '" + *name + "'");
    if (!shape) return;
    objectToken = args.last();
    light.shapeObject = *shape;
    object = ctx.table.findObject(*shape);
    objectFailed = ctx.failedObjects.count(*shape) != 0;
    if (object == nullptr && !objectFailed) {
      args.error(*objectToken, "undefined object '" + *shape +
                                   "' (an object must be defined before it is used)");
    }
  }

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
                        args.error(*t, "expected random, lattice or stratified for 'sampling', "
                                       "found '" + *w + "'");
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
  const auto given = args.params(params, "light '" + *name + "'");

  const auto require = [&](const char* key) {
    if (given.count(key) == 0) {
      args.error(light.where, std::string("light '") + *name + "' needs '" + key + "' (a " +
                                  kindName(light.kind) + " light)");
    }
  };
  if (point) require("position");
  if (infinite) require("direction");
  require("intensity");
  if (distributed) require("points");
  const auto seed = given.find("seed");
  if (seed != given.end() && light.sampling == Sampling::Lattice) {
    args.error(*seed->second, "parameter 'seed' is unused with 'sampling lattice' (a lattice "
                              "has no randomness)");
  }
  if (args.failed()) return;
  if (distributed) {
    if (object == nullptr) return;
    light.shape = object->local.transformed(composeTransform(light.transform));
    light.shapeValidation = validateAs(light.shape, "light '" + light.name + "'");
    if (!requireRenderable(light.shapeValidation, light.where, {}, d)) return;
    if (!(light.shape.area() > 0.0)) {
      args.error(*objectToken, "light '" + light.name + "': its shape '" + light.shapeObject +
                                   "' has no area, so it cannot emit light");
      return;
    }
  }
  ctx.table.lights.push_back(std::move(light));
}

}  // namespace surfsup
