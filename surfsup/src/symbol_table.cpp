#include "surfsup/symbol_table.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>

#include "number_parse.h"
#include "surfsup/options.h"

namespace surfsup {

const ObjectDef* SymbolTable::findObject(const std::string& name) const {
  const auto it = objects.find(name);
  return it == objects.end() ? nullptr : &it->second;
}

const Instance* SymbolTable::findInstance(const std::string& name) const {
  const auto it = std::find_if(instances.begin(), instances.end(),
                               [&](const Instance& i) { return i.name == name; });
  return it == instances.end() ? nullptr : &*it;
}

const Light* SymbolTable::findLight(const std::string& name) const {
  const auto it =
      std::find_if(lights.begin(), lights.end(), [&](const Light& l) { return l.name == name; });
  return it == lights.end() ? nullptr : &*it;
}

const OptionValue* SymbolTable::findOption(const std::string& name) const {
  const auto it = std::find_if(options.begin(), options.end(),
                               [&](const OptionValue& o) { return o.name == name; });
  return it == options.end() ? nullptr : &*it;
}

std::string SymbolTable::option(const std::string& name) const {
  const OptionSpec* spec = surfsup::findOption(name);
  if (spec == nullptr) throw std::invalid_argument("unknown option '" + name + "'");
  const OptionValue* given = findOption(name);
  return given != nullptr ? given->value : spec->defaultValue;
}

bool SymbolTable::optionBool(const std::string& name) const { return option(name) == "on"; }

double SymbolTable::optionReal(const std::string& name) const {
  return parseReal(option(name)).value;
}

long long SymbolTable::optionInteger(const std::string& name) const {
  return parseInteger(option(name)).value;
}

std::size_t SymbolTable::choiceIndex(const std::string& name,
                                     std::span<const std::string_view> names) const {
  const OptionSpec* spec = surfsup::findOption(name);
  if (spec == nullptr || spec->type != OptionSpec::Type::Choice) {
    throw std::invalid_argument("'" + name + "' is not a choice option");
  }
  const bool same =
      std::equal(names.begin(), names.end(), spec->choices.begin(), spec->choices.end());
  if (!same) {
    std::string given;
    for (std::string_view n : names) given += (given.empty() ? "" : ", ") + std::string(n);
    throw std::invalid_argument("the names " + given + " are not the choices of option '" + name +
                                "'");
  }
  const std::string value = option(name);
  return std::size_t(std::find(names.begin(), names.end(), value) - names.begin());
}

namespace {

// Field-by-field comparison that records the first difference as a path ("instance 'a'.matrix").
class Comparer {
 public:
  explicit Comparer(std::string* why) : m_why(why) {}
  bool same() const { return m_same; }

  template <typename T>
  void field(const std::string& path, const T& a, const T& b) {
    if (m_same && !(a == b)) differ(path);
  }
  void differ(const std::string& path) {
    if (m_same && m_why != nullptr) *m_why = path + " differs";
    m_same = false;
  }

  void polyhedron(const std::string& path, const Polyhedron& a, const Polyhedron& b) {
    field(path + ".vertices", a.vertices, b.vertices);
    field(path + ".normals", a.normals, b.normals);
    if (a.faces.size() != b.faces.size()) differ(path + ".faces");
    for (std::size_t i = 0; m_same && i < a.faces.size(); ++i) {
      field(path + ".faces[" + std::to_string(i) + "]", a.faces[i].vertices, b.faces[i].vertices);
      field(path + ".faces[" + std::to_string(i) + "].normals", a.faces[i].normals,
            b.faces[i].normals);
    }
  }
  void validation(const std::string& path, const Validation& a, const Validation& b) {
    field(path + ".validation",
          std::vector<bool>{a.finite, a.nonDegenerate, a.planar, a.closed, a.outward, a.convex},
          std::vector<bool>{b.finite, b.nonDegenerate, b.planar, b.closed, b.outward, b.convex});
    field(path + ".validation.messages", a.messages, b.messages);
  }
  void colour(const std::string& path, const Colour& a, const Colour& b) {
    field(path + ".form", a.form, b.form);
    field(path, a.given, b.given);
  }
  void material(const std::string& path, const Material& a, const Material& b) {
    field(path + ".name", a.name, b.name);
    colour(path + ".colour", a.colour, b.colour);
    field(path + ".ka", a.ka, b.ka);
    field(path + ".kd", a.kd, b.kd);
    field(path + ".specular", a.specular, b.specular);
    field(path + ".glossiness", a.glossiness, b.glossiness);
    field(path + ".transmittance", a.transmittance, b.transmittance);
  }
  void transform(const std::string& path, const std::vector<TransformStep>& a,
                 const std::vector<TransformStep>& b) {
    if (a.size() != b.size()) differ(path);
    for (std::size_t i = 0; m_same && i < a.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      field(p + ".kind", a[i].kind, b[i].kind);
      field(p + ".v", a[i].v, b[i].v);
      field(p + ".axis", a[i].axis, b[i].axis);
      field(p + ".degrees", a[i].degrees, b[i].degrees);
    }
  }

  void object(const std::string& path, const ObjectDef& a, const ObjectDef& b) {
    field(path + ".name", a.name, b.name);
    field(path + ".source", a.source, b.source);
    polyhedron(path, a.local, b.local);
    validation(path, a.validation, b.validation);
  }
  void instance(const Instance& x, const Instance& y) {
    const std::string p = "instance '" + x.name + "'";
    field(p + ".name", x.name, y.name);
    field(p + ".object", x.object, y.object);
    transform(p + ".transform", x.transform, y.transform);
    field(p + ".matrix", x.matrix, y.matrix);
    polyhedron(p + ".world", x.world, y.world);
    validation(p, x.validation, y.validation);
    material(p + ".material", x.material, y.material);
    field(p + ".castsShadows", x.castsShadows, y.castsShadows);
    field(p + ".castsGiven", x.castsGiven, y.castsGiven);
    field(p + ".drawn", x.drawn, y.drawn);
  }
  void light(const Light& x, const Light& y) {
    const std::string p = "light '" + x.name + "'";
    field(p + ".name", x.name, y.name);
    field(p + ".kind", x.kind, y.kind);
    colour(p + ".intensity", x.intensity, y.intensity);
    field(p + ".position", x.position, y.position);
    field(p + ".direction", x.direction, y.direction);
    field(p + ".shapeObject", x.shapeObject, y.shapeObject);
    transform(p + ".transform", x.transform, y.transform);
    polyhedron(p + ".shape", x.shape, y.shape);
    validation(p + ".shape", x.shapeValidation, y.shapeValidation);
    field(p + ".points", x.points, y.points);
    field(p + ".sampling", x.sampling, y.sampling);
    field(p + ".seed", x.seed, y.seed);
    field(p + ".drawn", x.drawn, y.drawn);
    field(p + ".castsShadows", x.castsShadows, y.castsShadows);
  }
  // The camera, the image and box sizes and the ambient light.
  void view(const SymbolTable& a, const SymbolTable& b) {
    field("camera.given", a.camera.given, b.camera.given);
    field("camera.eye", a.camera.eye, b.camera.eye);
    field("camera.lookAt", a.camera.lookAt, b.camera.lookAt);
    field("camera.up", a.camera.up, b.camera.up);
    field("camera.fovDegrees", a.camera.fovDegrees, b.camera.fovDegrees);
    field("camera.nearPlane", a.camera.nearPlane, b.camera.nearPlane);
    field("image.width", a.width, b.width);
    field("image.height", a.height, b.height);
    field("box", a.boxSize, b.boxSize);
    colour("ambient", a.ambient, b.ambient);
  }
  void options(const std::vector<OptionValue>& a, const std::vector<OptionValue>& b) {
    if (a.size() != b.size()) differ("options");
    for (std::size_t i = 0; m_same && i < a.size(); ++i) {
      field("option " + a[i].name, a[i].name, b[i].name);
      field("option " + a[i].name + " value", a[i].value, b[i].value);
    }
  }

 private:
  std::string* m_why;
  bool m_same = true;
};

}  // namespace

bool equivalent(const SymbolTable& a, const SymbolTable& b, std::string* why) {
  Comparer c(why);
  c.field("files", a.files, b.files);
  if (a.objects.size() != b.objects.size()) c.differ("objects");
  for (auto ia = a.objects.begin(), ib = b.objects.begin(); c.same() && ia != a.objects.end();
       ++ia, ++ib) {
    c.object("object '" + ia->first + "'", ia->second, ib->second);
  }
  if (a.materials.size() != b.materials.size()) c.differ("materials");
  for (auto ia = a.materials.begin(), ib = b.materials.begin(); c.same() && ia != a.materials.end();
       ++ia, ++ib) {
    c.material("material '" + ia->first + "'", ia->second, ib->second);
  }
  if (a.instances.size() != b.instances.size()) c.differ("instances");
  for (std::size_t i = 0; c.same() && i < a.instances.size(); ++i) {
    c.instance(a.instances[i], b.instances[i]);
  }
  if (a.lights.size() != b.lights.size()) c.differ("lights");
  for (std::size_t i = 0; c.same() && i < a.lights.size(); ++i) c.light(a.lights[i], b.lights[i]);
  c.view(a, b);
  c.options(a.options, b.options);
  return c.same();
}

}  // namespace surfsup
