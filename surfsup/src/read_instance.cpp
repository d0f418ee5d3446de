// The "instance" statement: an object placed in the world with transforms applied in the order
// written and a material. Validation runs again on the world-space surface, which TEMPUS uses.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "read_context.h"

namespace surfsup {

namespace {

// The parameter table: the transforms, then the material (`materialFailed` when it names one that
// failed, reported where it is defined), whether it casts shadows and whether it is drawn.
std::vector<StatementArgs::Param> instanceParams(ReadContext& ctx, StatementArgs& args,
                                                 Instance& inst, bool& materialFailed) {
  std::vector<StatementArgs::Param> params = transformParams(args, inst.transform);
  params.push_back({"material",
                    [&] {
                      const auto m = args.name("'material'");
                      if (!m) return false;
                      const auto it = ctx.table.materials.find(*m);
                      if (it != ctx.table.materials.end()) {
                        inst.material = it->second;
                      } else if (ctx.failedMaterials.count(*m) != 0) {
                        materialFailed = true;
                      } else {
                        args.error(*args.last(),
                                   "undefined material '" + *m +
                                       "' (a material must be defined before it is used)");
                      }
                      return true;
                    },
                    false, ""});
  params.push_back({"casts",
                    [&] {
                      const auto v = args.onOff("'casts'");
                      if (v) {
                        inst.castsShadows = *v;
                        inst.castsGiven = true;
                      }
                      return v.has_value();
                    },
                    false, ""});
  params.push_back({"drawn",
                    [&] {
                      const auto v = args.onOff("'drawn'");
                      if (v) inst.drawn = *v;
                      return v.has_value();
                    },
                    false, ""});
  return params;
}

}  // namespace

void readInstance(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  const auto name = args.name("the instance");
  if (!name) return;
  const Token& nameToken = *args.last();
  const auto existing = ctx.instanceWhere.find(*name);
  if (existing != ctx.instanceWhere.end()) {
    args.error(nameToken,
               "duplicate instance name '" + *name + "' " + firstDefined(existing->second));
  }
  const auto objectName = args.name("the object of instance '" + *name + "'");
  if (!objectName) return;
  const Token& objectToken = *args.last();
  const ObjectDef* object = ctx.table.findObject(*objectName);
  if (object == nullptr && ctx.failedObjects.count(*objectName) == 0) {
    args.error(objectToken, "undefined object '" + *objectName +
                                "' (an object must be defined before it is used)");
  }

  Instance inst;
  inst.name = *name;
  inst.object = *objectName;
  inst.where = args.start();
  bool materialFailed = false;
  args.params(instanceParams(ctx, args, inst, materialFailed), "instance '" + *name + "'");
  ctx.instanceWhere.emplace(*name, inst.where);
  if (args.failed() || materialFailed || object == nullptr) return;

  inst.matrix = composeTransform(inst.transform);
  inst.world = object->local.transformed(inst.matrix);
  inst.validation = validateAs(inst.world, "instance '" + inst.name + "'");
  if (!inst.castsGiven) inst.castsShadows = inst.validation.closed;
  if (!requireRenderable(inst.validation, inst.where, {}, d)) return;
  ctx.table.instances.push_back(std::move(inst));
}

}  // namespace surfsup
