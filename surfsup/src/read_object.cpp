// The "object" statement: a named polyhedral surface made by a primitive, an explicit mesh
// block, or an imported OBJ file. Loading refuses only surfaces no shadow mode can render.
#include "read_object.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <utility>

#include "surfsup/obj_import.h"
#include "surfsup/primitives.h"

namespace surfsup {

namespace {

const char* const SHAPES =
    "box, rectangle, polygon, ngon, prism, cylinder, pyramid, sphere, obj, mesh";

std::optional<double> positive(StatementArgs& args, const std::string& what) {
  const auto v = args.real(what);
  if (!v || !args.atLeast(*v, 0.0, true, what)) return std::nullopt;
  return v;
}

std::optional<int> count(StatementArgs& args, const std::string& what, long long lo, long long hi) {
  const auto v = args.integer(what);
  if (!v) return std::nullopt;
  if (*v < lo || *v > hi) {
    args.error(*args.last(), what + " must be from " + std::to_string(lo) + " to " +
                                 std::to_string(hi) + ", found " + args.last()->text);
    return std::nullopt;
  }
  return int(*v);
}

// "n r h" of a prism, cylinder or pyramid.
std::optional<Polyhedron> roundSolid(StatementArgs& args, const std::string& shape) {
  const auto n = count(args, "the number of sides of '" + shape + "'", 3, MAX_PRIMITIVE_FACES);
  if (!n) return std::nullopt;
  const auto r = positive(args, "the radius of '" + shape + "'");
  if (!r) return std::nullopt;
  const auto h = positive(args, "the height of '" + shape + "'");
  if (!h) return std::nullopt;
  args.expectEnd("the height of '" + shape + "'");
  if (shape == "prism") return primitives::prism(*n, *r, *h);
  if (shape == "cylinder") return primitives::cylinder(*n, *r, *h);
  return primitives::pyramid(*n, *r, *h);
}

std::optional<Polyhedron> importFile(ReadContext& ctx, const std::string& file,
                                     StatementArgs& args) {
  const auto name = args.string("the OBJ file");
  if (!name) return std::nullopt;
  const Token& token = *args.last();
  args.expectEnd("the OBJ file");
  if (args.failed()) return std::nullopt;
  const std::string path = resolvePath(file, *name);
  std::string error;
  const std::optional<std::string> text = ctx.reader(path, error);
  if (!text) {
    args.error(token, "cannot read OBJ file '" + path + "': " + error);
    return std::nullopt;
  }
  if (text->size() > MAX_FILE_BYTES) {
    args.error(token, "OBJ file '" + path + "' is larger than the limit of " +
                          std::to_string(MAX_FILE_BYTES) + " bytes");
    return std::nullopt;
  }
  std::vector<std::string>& files = ctx.table.files;
  if (std::find(files.begin(), files.end(), path) == files.end()) files.push_back(path);
  std::optional<Polyhedron> p = importObj(*text, error);
  if (!p) args.error(token, "cannot import OBJ file '" + path + "': " + error);
  return p;
}

// "box X Y Z".
std::optional<Polyhedron> readBox(StatementArgs& args) {
  const auto x = positive(args, "the x size of 'box'");
  const auto y = x ? positive(args, "the y size of 'box'") : std::nullopt;
  const auto z = y ? positive(args, "the z size of 'box'") : std::nullopt;
  if (!z) return std::nullopt;
  args.expectEnd("the size of 'box'");
  return primitives::box(*x, *y, *z);
}

// "rectangle W H".
std::optional<Polyhedron> readRectangle(StatementArgs& args) {
  const auto w = positive(args, "the width of 'rectangle'");
  const auto h = w ? positive(args, "the height of 'rectangle'") : std::nullopt;
  if (!h) return std::nullopt;
  args.expectEnd("the height of 'rectangle'");
  return primitives::rectangle(*w, *h);
}

// "polygon X Y Z X Y Z X Y Z ...", at least three points.
std::optional<Polyhedron> readPolygon(StatementArgs& args, const Token& shapeToken) {
  std::vector<Vec3> points;
  bool ok = true;
  while (ok && !args.done()) {
    const auto v = args.vec3("a point of 'polygon' (X Y Z)");
    if (v) points.push_back(*v);
    ok = v.has_value();
  }
  if (!ok) return std::nullopt;
  if (points.size() < 3) {
    args.error(shapeToken, "'polygon' needs at least 3 points (9 numbers), found " +
                               std::to_string(points.size()));
    return std::nullopt;
  }
  return primitives::polygon(points);
}

// "ngon N R".
std::optional<Polyhedron> readNgon(StatementArgs& args) {
  const auto n = count(args, "the number of sides of 'ngon'", 3, MAX_PRIMITIVE_FACES);
  const auto r = n ? positive(args, "the radius of 'ngon'") : std::nullopt;
  if (!r) return std::nullopt;
  args.expectEnd("the radius of 'ngon'");
  return primitives::ngon(*n, *r);
}

// "sphere RINGS SEGMENTS R", within the faces a primitive may have.
std::optional<Polyhedron> readSphere(StatementArgs& args) {
  const auto rings = count(args, "the rings of 'sphere'", 2, MAX_PRIMITIVE_FACES);
  const auto segments =
      rings ? count(args, "the segments of 'sphere'", 3, MAX_PRIMITIVE_FACES) : std::nullopt;
  if (!segments) return std::nullopt;
  if ((long long)*rings * *segments > MAX_PRIMITIVE_FACES) {
    args.error(*args.last(), "'sphere' has too many faces: rings x segments must be at most " +
                                 std::to_string(MAX_PRIMITIVE_FACES));
    return std::nullopt;
  }
  const auto r = positive(args, "the radius of 'sphere'");
  if (!r) return std::nullopt;
  args.expectEnd("the radius of 'sphere'");
  return primitives::sphere(*rings, *segments, *r);
}

// The object's shape after its name: a primitive and its sizes, an OBJ file or a mesh. Nothing
// when it has an error (reported).
std::optional<Polyhedron> readShape(ReadContext& ctx, const std::string& file, const Statement& s,
                                    StatementArgs& args, const std::string& shape,
                                    const Token& shapeToken, const std::string& name,
                                    std::vector<SourceLocation>& faceWhere) {
  if (shape == "box") return readBox(args);
  if (shape == "rectangle") return readRectangle(args);
  if (shape == "polygon") return readPolygon(args, shapeToken);
  if (shape == "ngon") return readNgon(args);
  if (shape == "prism" || shape == "cylinder" || shape == "pyramid") return roundSolid(args, shape);
  if (shape == "sphere") return readSphere(args);
  if (shape == "obj") return importFile(ctx, file, args);
  if (shape == "mesh") return readMesh(file, s, args, faceWhere);
  args.error(shapeToken,
             "unknown shape '" + shape + "' for object '" + name + "'; expected one of: " + SHAPES);
  return std::nullopt;
}

}  // namespace

void readObject(ReadContext& ctx, const std::string& file, const Statement& s, Diagnostics& d) {
  StatementArgs args(file, *s.line, d);
  const auto name = args.name("the object");
  if (!name) return;
  const Token& nameToken = *args.last();
  const auto existing = ctx.table.objects.find(*name);
  const auto failed = ctx.failedObjects.find(*name);
  const bool duplicate = existing != ctx.table.objects.end() || failed != ctx.failedObjects.end();
  if (duplicate) {
    args.error(nameToken,
               "duplicate object name '" + *name + "' " +
                   firstDefined(existing != ctx.table.objects.end() ? existing->second.where
                                                                    : failed->second));
  }
  const Token* shapeToken = args.peek();
  const auto shape = args.word("the shape of object '" + *name + "'");
  std::vector<SourceLocation> faceWhere;
  std::optional<Polyhedron> p =
      shape ? readShape(ctx, file, s, args, *shape, *shapeToken, *name, faceWhere) : std::nullopt;
  if (p && !args.failed() && p->faces.size() > std::size_t(MAX_OBJECT_FACES)) {
    args.error(
        *shapeToken,
        "object '" + *name + "' has " + std::to_string(p->faces.size()) + " faces, more than the " +
            std::to_string(MAX_OBJECT_FACES) +
            " an object may have: its shadow volume's cost grows with the square of its faces");
    p.reset();
  }
  if (duplicate) return;
  if (!p || args.failed()) {
    ctx.failedObjects.emplace(*name, args.start());
    return;
  }
  ObjectDef def;
  def.name = *name;
  for (std::size_t i = 2; i < s.line->tokens.size(); ++i) {
    def.source += (i > 2 ? " " : "") + s.line->tokens[i].text;
  }
  def.local = std::move(*p);
  def.validation = validate(def.local, def.name);
  def.where = args.start();
  if (!requireRenderable(def.validation, def.where, faceWhere, d)) {
    ctx.failedObjects.emplace(*name, def.where);
    return;
  }
  ctx.table.objects.emplace(def.name, std::move(def));
}

}  // namespace surfsup
