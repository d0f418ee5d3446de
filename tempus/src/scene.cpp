// Builds the tempus scene from the SurfsUp symbol table (docs/architecture.md, "One render, end to
// end", steps 1 and 2), checking everything a render needs before any pixel is made.
#include "tempus/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include <fpmath/fpmath.h>
#include <glm/geometric.hpp>

#include "tempus/face_pieces.h"
#include "tempus/point_set.h"

namespace tempus {

using surfsup::Diagnostics;
using surfsup::LightKind;
using surfsup::SourceLocation;

namespace {

SceneMaterial materialOf(const surfsup::Material& m) {
  SceneMaterial s;
  s.colour = m.colour.rgb();
  s.ka = m.ka;
  s.kd = m.kd;
  s.specular = m.specular;
  s.glossiness = m.glossiness;
  s.transmittance = m.transmittance;
  return s;
}

std::vector<Plane> planesOf(const surfsup::Polyhedron& p) {
  std::vector<Plane> planes;
  for (std::size_t f = 0; f < p.faceCount(); ++f) {
    const auto [n, d] = p.facePlane(f);
    planes.push_back({n, d});
  }
  return planes;
}

// The winding number of a closed surface around a point, by the signed solid angles of its fan
// triangles (van Oosterom and Strackee): 1 inside, 0 outside.
double windingNumber(const surfsup::Polyhedron& p, const Vec3& x) {
  double total = 0.0;
  for (const surfsup::Face& f : p.faces) {
    const Vec3 a = p.vertices[std::size_t(f.vertices[0])] - x;
    for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      const Vec3 b = p.vertices[std::size_t(f.vertices[i])] - x;
      const Vec3 c = p.vertices[std::size_t(f.vertices[i + 1])] - x;
      const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
      const double num = glm::dot(a, glm::cross(b, c));
      const double den =
          la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
      total += 2.0 * fpmath::atan2(num, den);
    }
  }
  return total / (4.0 * std::numbers::pi);
}

// Whether x is inside or on the closed object (within a distance relative to its size).
bool insideOrOn(const SceneObject& o, const Vec3& x) {
  const double tol = 1e-9 * std::max(1.0, o.mesh.bounds().diagonal());
  if (o.convex) {
    for (const Plane& pl : o.planes) {
      if (pl.distance(x) > tol) return false;
    }
    return true;
  }
  return windingNumber(o.mesh, x) > 0.5;
}

// Closes an open surface by pasting a back face onto every face: each face and its reversed copy
// form a closed part of zero thickness whose edges pair with each other, so every part is a flat
// convex caster (its faces split into convex pieces first). The mesh drawn is every front face and
// every back copy, closed, so each side is tiled by the copy that faces the eye.
void pasteBackFaces(SceneObject& o) {
  surfsup::Polyhedron doubled;
  doubled.vertices = o.mesh.vertices;
  doubled.normals = o.mesh.normals;
  const std::size_t normalCount = o.mesh.normals.size();
  for (const Vec3& n : o.mesh.normals) doubled.normals.push_back(-n);
  std::vector<surfsup::Face> backs;
  o.parts.clear();
  for (std::size_t f = 0; f < o.mesh.faceCount(); ++f) {
    const Vec3 n = o.planes[f].normal;
    for (const auto& piece : convexPieces(o.mesh, f, n)) {
      surfsup::Face front{piece, {}};
      const surfsup::Face& original = o.mesh.faces[f];
      if (!original.normals.empty()) {
        for (int v : piece) {
          for (std::size_t k = 0; k < original.vertices.size(); ++k) {
            if (original.vertices[k] == v) front.normals.push_back(original.normals[k]);
          }
        }
      }
      surfsup::Face back = front;
      std::reverse(back.vertices.begin(), back.vertices.end());
      std::reverse(back.normals.begin(), back.normals.end());
      for (int& k : back.normals) k += int(normalCount);
      doubled.faces.push_back(front);
      backs.push_back(back);
      CasterPart part;
      part.mesh.vertices = o.mesh.vertices;
      part.mesh.faces = {front, back};
      part.planes = planesOf(part.mesh);
      o.parts.push_back(std::move(part));
    }
  }
  for (auto& b : backs) doubled.faces.push_back(std::move(b));
  o.mesh = std::move(doubled);
  o.planes = planesOf(o.mesh);
  o.closed = true;
  o.convex = o.parts.size() == 1;
}

std::string vecStr(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
  return buf;
}

// The phases of buildScene, in its order. Each reports what it finds wrong to `diagnostics` and
// leaves the rest of the scene to the next phase; buildScene returns nothing when any reported.

// The image and box sizes.
void readSizes(const surfsup::SymbolTable& table, const SceneOverrides& overrides,
               const SourceLocation& fileStart, Scene& scene, Diagnostics& diagnostics) {
  scene.width = overrides.width.value_or(table.width);
  scene.height = overrides.height.value_or(table.height);
  const SourceLocation imageAt = table.imageWhere.known() ? table.imageWhere : fileStart;
  if (scene.width < 1 || scene.height < 1 || scene.width > MAX_RENDER_SIDE ||
      scene.height > MAX_RENDER_SIDE) {
    diagnostics.error(
        imageAt, "image size " + std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                     " is out of range: each side must be 1 to " + std::to_string(MAX_RENDER_SIDE));
  }
  scene.boxSize = overrides.boxSize.value_or(table.boxSize);
  const SourceLocation boxAt = table.boxWhere.known() ? table.boxWhere : fileStart;
  if (scene.boxSize < 1 || scene.boxSize > MAX_BOX_SIDE) {
    diagnostics.error(boxAt, "box size " + std::to_string(scene.boxSize) +
                                 " is out of range: expected 1 to " + std::to_string(MAX_BOX_SIDE));
  }
  // A box larger than the image is the whole image.
  scene.boxSize = std::clamp(scene.boxSize, 1, std::max(1, std::max(scene.width, scene.height)));
}

// Where an option was written, or the start of the main file for a default.
SourceLocation optionAt(const surfsup::SymbolTable& table, const std::string& name,
                        const SourceLocation& fileStart) {
  const auto* o = table.findOption(name);
  return o ? o->where : fileStart;
}

// The ambient intensity and the render options, and the combinations of options that cannot go
// together.
void readOptions(const surfsup::SymbolTable& table, const SceneOverrides& overrides,
                 const SourceLocation& fileStart, Scene& scene, Diagnostics& diagnostics) {
  scene.ambient = table.ambient.rgb();
  scene.shadows = overrides.shadows.value_or(table.optionBool("shadows"));
  scene.c = table.optionReal("c");
  if (!(scene.c > 0.0))
    diagnostics.error(optionAt(table, "c", fileStart), "option c must be greater than 0");
  scene.fusion = table.choice<Fusion>("fusion", FUSION_NAMES);
  scene.volumes = table.choice<VolumeMode>("volumes", VOLUME_NAMES);
  scene.shadePerPoint =
      table.choice<LightShading>("light-shading", LIGHT_SHADING_NAMES) == LightShading::Points;
  scene.attenuateTransparent =
      table.choice<TransparentShadows>("transparent-shadows", TRANSPARENT_SHADOWS_NAMES) ==
      TransparentShadows::Attenuate;
  scene.smoothTerminator =
      table.choice<Terminator>("terminator", TERMINATOR_NAMES) == Terminator::Smooth;
  if (scene.smoothTerminator && scene.volumes == VolumeMode::Counting) {
    diagnostics.error(
        optionAt(table, "terminator", fileStart),
        "option terminator smooth decides a caster's own cells by their normals, which "
        "'option volumes counting' decides by counting: give only one of them");
  }
  for (const char* name : {"light-shading", "transparent-shadows"}) {
    const bool asked =
        std::string(name) == "light-shading" ? scene.shadePerPoint : scene.attenuateTransparent;
    if (asked && scene.fusion != Fusion::Union) {
      diagnostics.error(
          optionAt(table, name, fileStart),
          std::string("option ") + name + " " + table.option(name) +
              " needs the set of blocked point sources of every cell: add 'option fusion union'");
    }
  }
}

// The scene object of one instance, or nothing when it cannot be rendered; `pasteOpen`: whether
// an open caster is closed by pasting back faces (`option open-casters paste`).
std::optional<SceneObject> objectOf(const surfsup::Instance& inst, const Scene& scene,
                                    bool pasteOpen, Diagnostics& diagnostics) {
  if (!inst.validation.renderable()) {
    diagnostics.error(inst.where,
                      "object '" + inst.name + "' cannot be rendered: " +
                          (inst.validation.messages.empty() ? std::string("invalid surface")
                                                            : inst.validation.messages[0]));
    return std::nullopt;
  }
  SceneObject o;
  o.name = inst.name;
  o.where = inst.where;
  o.mesh = inst.world;
  o.planes = planesOf(o.mesh);
  // FIDELITY: "Only one description record is used for each polygon. Color, transmittance,
  // glossiness, and reflectance attributes of a polygon can be accessed through the object
  // pointer": here the instance's one material serves every polygon of it.
  o.material = materialOf(inst.material);
  o.closed = inst.validation.closed && inst.validation.outward;
  o.convex = inst.validation.convex;
  o.drawn = inst.drawn;
  o.transparent = o.material.transmittance > 0.0;
  o.casts = inst.castsShadows;
  o.castsGiven = inst.castsGiven;
  if (o.casts && scene.shadows && !inst.validation.closed) {
    if (pasteOpen) {
      // FIDELITY: the paper's own remedy for open casters ("pasting back faces onto objects"),
      // offered as `option open-casters paste`.
      pasteBackFaces(o);
    } else {
      diagnostics.error(
          inst.where, "object '" + inst.name +
                          "' is not closed: the paper's shadow volumes need convex closed casters");
      diagnostics.note(inst.where, "'option open-casters paste' closes it by pasting back faces");
    }
  }
  return o;
}

// The objects of the instances, each a caster the paper's volumes can take.
void readObjects(const surfsup::SymbolTable& table, Scene& scene, Diagnostics& diagnostics) {
  const bool pasteOpen =
      table.choice<OpenCasters>("open-casters", OPEN_CASTERS_NAMES) == OpenCasters::Paste;
  for (const surfsup::Instance& inst : table.instances) {
    std::optional<SceneObject> o = objectOf(inst, scene, pasteOpen, diagnostics);
    if (!o) continue;
    if (o->casts && scene.shadows && o->closed && !o->convex &&
        scene.volumes == VolumeMode::Paper) {
      diagnostics.error(
          inst.where, "object '" + inst.name +
                          "' is not convex: the paper's shadow volumes need convex closed casters");
      diagnostics.note(inst.where, "'option volumes counting' renders shadows of any closed mesh");
    }
    scene.objects.push_back(std::move(*o));
  }
}

// The drawn or casting shape of distributed light `li`, an object of the scene.
SceneObject lightShapeOf(const surfsup::Light& l, std::size_t li, const SceneLight& s) {
  SceneObject o;
  o.name = l.name;
  o.where = l.where;
  o.mesh = l.shape;
  o.planes = planesOf(o.mesh);
  o.closed = l.shapeValidation.closed && l.shapeValidation.outward;
  o.convex = l.shapeValidation.convex;
  o.drawn = l.drawn;
  o.casts = l.castsShadows && o.closed;
  o.lightIndex = int(li);
  // FIDELITY: the paper never draws a light's shape; a drawn shape shows the light's
  // intensity, unshaded.
  o.emission = s.intensity;
  return o;
}

// A distributed light's point sources and position; false when it has none.
bool readDistributed(const surfsup::Light& l, const SceneOverrides& overrides, SceneLight& s,
                     Diagnostics& diagnostics) {
  if (l.points < 1 || l.points > MAX_POINTS_PER_LIGHT) {
    diagnostics.error(l.where, "light '" + l.name + "' has " + std::to_string(l.points) +
                                   " point sources: expected 1 to " +
                                   std::to_string(MAX_POINTS_PER_LIGHT));
    return false;
  }
  std::string error;
  auto points = makePointSet(l.shape, l.points, l.sampling, overrides.seed.value_or(l.seed), error);
  if (!points) {
    diagnostics.error(l.where, "light '" + l.name + "': " + error);
    return false;
  }
  s.points = std::move(*points);
  // d is measured to the shape's area-weighted centroid (docs/renderer.md, "Shading").
  Vec3 sum(0.0);
  double area = 0.0;
  for (std::size_t f = 0; f < l.shape.faceCount(); ++f) {
    sum += l.shape.faceArea(f) * l.shape.faceCentroid(f);
    area += l.shape.faceArea(f);
  }
  // FIDELITY: "d is the distance from the point to the light source" and "L is the vector
  // to the light source" name no point of a distributed source; the area-weighted centroid
  // is this project's reading (option light-shading points uses each point source).
  s.position = sum / area;
  return true;
}

// One light and its point-source set, made once here; nothing when it has none.
std::optional<SceneLight> lightOf(const surfsup::Light& l, const SceneOverrides& overrides,
                                  Diagnostics& diagnostics) {
  SceneLight s;
  s.name = l.name;
  s.where = l.where;
  s.kind = l.kind;
  s.intensity = l.intensity.rgb();
  switch (l.kind) {
    case LightKind::Point:
      s.position = l.position;
      s.points = {l.position};
      return s;
    case LightKind::Infinite: {
      const double len = glm::length(l.direction);
      if (!(len > 0.0)) {
        diagnostics.error(l.where,
                          "light '" + l.name + "' has no direction: expected a non-zero vector");
        return std::nullopt;
      }
      s.direction = l.direction / len;
      s.points = {Vec3(0.0)};
      return s;
    }
    case LightKind::Distributed:
      if (!readDistributed(l, overrides, s, diagnostics)) return std::nullopt;
      return s;
  }
  return s;
}

// The lights, and the shapes of the distributed ones that are drawn or cast.
void readLights(const surfsup::SymbolTable& table, const SceneOverrides& overrides, Scene& scene,
                Diagnostics& diagnostics) {
  for (std::size_t li = 0; li < table.lights.size(); ++li) {
    const surfsup::Light& l = table.lights[li];
    std::optional<SceneLight> s = lightOf(l, overrides, diagnostics);
    if (!s) continue;
    if (l.kind == LightKind::Distributed && (l.drawn || l.castsShadows)) {
      scene.objects.push_back(lightShapeOf(l, li, *s));
    }
    scene.lights.push_back(std::move(*s));
  }
}

// The camera, which must see something: the eye inside no closed opaque object.
void readCamera(const surfsup::SymbolTable& table, const SourceLocation& fileStart, Scene& scene,
                Diagnostics& diagnostics) {
  const surfsup::Camera& cam = table.camera;
  const SourceLocation camAt = cam.where.known() ? cam.where : fileStart;
  if (!cam.given) {
    diagnostics.error(fileStart, "the scene has no camera: expected a 'camera' statement");
    return;
  }
  // The default near plane: a small fraction of the scene's size.
  const double nearPlane =
      cam.nearPlane != 0.0 ? cam.nearPlane : 1e-3 * std::max(scene.bounds.diagonal(), 1e-6);
  std::string error;
  auto camera = Camera::make(cam.eye, cam.lookAt, cam.up, cam.fovDegrees, nearPlane, scene.width,
                             scene.height, error);
  if (!camera) {
    diagnostics.error(camAt, "degenerate camera: " + error);
  } else {
    scene.camera = *camera;
  }
  for (const SceneObject& o : scene.objects) {
    if (o.closed && o.drawn && !o.transparent && insideOrOn(o, cam.eye)) {
      diagnostics.error(camAt, "the eye " + vecStr(cam.eye) +
                                   " is inside the closed opaque object '" + o.name +
                                   "': nothing could be seen");
    }
  }
}

// A point source inside or on a caster leaves the paper's silhouette undefined.
void checkPointSources(const Scene& scene, Diagnostics& diagnostics) {
  if (!scene.shadows) return;
  for (std::size_t li = 0; li < scene.lights.size(); ++li) {
    const SceneLight& l = scene.lights[li];
    if (l.atInfinity()) continue;
    for (const SceneObject& o : scene.objects) {
      if (!o.casts || !o.closed || o.lightIndex == int(li)) continue;
      for (std::size_t k = 0; k < l.points.size(); ++k) {
        if (insideOrOn(o, l.points[k])) {
          diagnostics.error(l.where, "light '" + l.name + "': point source " + std::to_string(k) +
                                         " " + vecStr(l.points[k]) + " is inside or on caster '" +
                                         o.name + "'");
          break;
        }
      }
    }
  }
}

}  // namespace

std::optional<Scene> buildScene(const surfsup::SymbolTable& table, const SceneOverrides& overrides,
                                Diagnostics& diagnostics) {
  const int errorsBefore = diagnostics.errorCount();
  Scene scene;
  scene.files = table.files;
  const SourceLocation fileStart{table.files.empty() ? std::string("scene") : table.files[0], 1, 1};
  readSizes(table, overrides, fileStart, scene, diagnostics);
  readOptions(table, overrides, fileStart, scene, diagnostics);
  readObjects(table, scene, diagnostics);
  readLights(table, overrides, scene, diagnostics);
  for (const SceneObject& o : scene.objects) scene.bounds.extend(o.mesh.bounds());
  readCamera(table, fileStart, scene, diagnostics);
  checkPointSources(scene, diagnostics);
  if (diagnostics.errorCount() > errorsBefore) return std::nullopt;
  return scene;
}

}  // namespace tempus
