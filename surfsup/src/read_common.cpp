// Pieces the statement readers share: paths of included and imported files, transforms, and the
// refusal of surfaces that no shadow mode can render.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "read_context.h"

namespace surfsup {

std::string resolvePath(const std::string& including, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(including).parent_path() / p).lexically_normal().string();
}

std::string firstDefined(const SourceLocation& where) {
  return "(first defined at " + where.str() + ")";
}

std::vector<StatementArgs::Param> transformParams(StatementArgs& args,
                                                  std::vector<TransformStep>& steps) {
  using Param = StatementArgs::Param;
  const auto translate = [&args, &steps] {
    TransformStep s;
    s.kind = TransformStep::Kind::Translate;
    s.where = args.at(*args.last());
    const auto v = args.vec3("'translate'");
    if (!v) return false;
    s.v = *v;
    steps.push_back(s);
    return true;
  };
  const auto rotate = [&args, &steps] {
    TransformStep s;
    s.kind = TransformStep::Kind::Rotate;
    s.where = args.at(*args.last());
    const Token* axis = args.peek();
    const auto word = args.word("the axis of 'rotate'");
    if (!word) return false;
    if (*word != "x" && *word != "y" && *word != "z") {
      args.error(*axis, "expected x, y or z for the axis of 'rotate', found '" + *word + "'");
      return false;
    }
    s.axis = word->front();
    const auto degrees = args.real("the angle of 'rotate'");
    if (!degrees) return false;
    s.degrees = *degrees;
    steps.push_back(s);
    return true;
  };
  const auto scale = [&args, &steps] {
    TransformStep s;
    s.kind = TransformStep::Kind::Scale;
    s.where = args.at(*args.last());
    const auto first = args.real("'scale'");
    if (!first) return false;
    s.v = glm::dvec3(*first);
    if (*first == 0.0) {
      args.error(*args.last(), "a scale factor must not be zero");
      return false;
    }
    // "scale S" or "scale SX SY SZ": three factors when a second number follows.
    const Token* more = args.peek();
    if (more != nullptr && more->kind == Token::Kind::Number) {
      for (int i = 1; i < 3; ++i) {
        const auto f = args.real("'scale' (1 or 3 factors)");
        if (!f) return false;
        if (*f == 0.0) {
          args.error(*args.last(), "a scale factor must not be zero");
          return false;
        }
        s.v[i] = *f;
      }
    }
    steps.push_back(s);
    return true;
  };
  return {Param{"translate", translate, true, ""}, Param{"rotate", rotate, true, ""},
          Param{"scale", scale, true, ""}};
}

bool requireRenderable(const Validation& v, const SourceLocation& where,
                       const std::vector<SourceLocation>& faceWhere, Diagnostics& d) {
  if (v.renderable()) return true;
  int reported = 0;
  for (const ValidationIssue& issue : v.issues) {
    const bool fatal = issue.check == Check::Finite || issue.check == Check::NonDegenerate ||
                       issue.check == Check::Planar || (issue.check == Check::Outward && v.closed);
    if (!fatal) continue;
    const bool atFace = issue.face >= 0 && std::size_t(issue.face) < faceWhere.size();
    d.error(atFace ? faceWhere[std::size_t(issue.face)] : where, issue.message);
    ++reported;
  }
  if (reported == 0) d.error(where, "the surface cannot be rendered");
  return false;
}

}  // namespace surfsup
