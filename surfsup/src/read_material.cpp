// The "material" statement: the terms of the paper's shading formula for a surface,
// keyword-value pairs in any order, each at most once.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "read_context.h"

namespace surfsup {

void readMaterial(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  const auto name = args.name("the material");
  if (!name) return;
  const Token& nameToken = *args.last();
  const auto existing = ctx.table.materials.find(*name);
  const auto failed = ctx.failedMaterials.find(*name);
  const bool duplicate =
      existing != ctx.table.materials.end() || failed != ctx.failedMaterials.end();
  if (duplicate) {
    args.error(nameToken,
               "duplicate material name '" + *name + "' " +
                   firstDefined(existing != ctx.table.materials.end() ? existing->second.where
                                                                      : failed->second));
  }
  Material m;
  m.name = *name;
  m.where = args.start();
  const auto coefficient = [&args](double& target, const std::string& key, double max) {
    return [&args, &target, key, max] {
      const auto v = args.real("'" + key + "'");
      if (!v || !args.atLeast(*v, 0.0, false, "'" + key + "'")) return false;
      if (*v > max) {
        args.error(*args.last(), "'" + key + "' must be from 0 to 1, found " + args.last()->text);
        return false;
      }
      target = *v;
      return true;
    };
  };
  const double any = std::numeric_limits<double>::max();
  args.params(
      {
          {"colour",
           [&] {
             const auto c = args.colour("'colour'");
             if (c) m.colour = *c;
             return c.has_value();
           },
           false, ""},
          {"ka", coefficient(m.ka, "ka", any), false, ""},
          {"kd", coefficient(m.kd, "kd", any), false, ""},
          {"specular", coefficient(m.specular, "specular", any), false, ""},
          {"glossiness", coefficient(m.glossiness, "glossiness", any), false, ""},
          {"transmittance", coefficient(m.transmittance, "transmittance", 1.0), false, ""},
      },
      "material '" + *name + "'");
  if (duplicate) return;
  if (args.failed()) {
    ctx.failedMaterials.emplace(*name, m.where);
    return;
  }
  ctx.table.materials.emplace(*name, std::move(m));
}

}  // namespace surfsup
