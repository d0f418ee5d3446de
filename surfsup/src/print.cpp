// The symbol table as `surfsup check` prints it: everything TEMPUS will be given, with the
// statistics and validation results a user needs to see why an object casts or does not.
#include "surfsup/print.h"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "surfsup/options.h"
#include "text_format.h"

namespace surfsup {

namespace {

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

class Printer {
 public:
  Printer(std::ostream& out, const PrintOptions& options) : m_out(out), m_options(options) {}

  std::string at(const SourceLocation& where) const {
    if (!m_options.locations || !where.known()) return "";
    return "  [" + where.file + ":" + std::to_string(where.line) + "]";
  }

  static std::string colour(const Colour& c) {
    const std::string given = c.form == Colour::Form::HSV ? "hsv " : "rgb ";
    return given + formatReal(c.given.x) + " " + formatReal(c.given.y) + " " +
           formatReal(c.given.z) +
           (c.form == Colour::Form::HSV ? " = rgb " + formatVec(c.rgb()) : "");
  }

  static std::string transform(const std::vector<TransformStep>& steps) {
    if (steps.empty()) return "identity";
    std::string out;
    for (const TransformStep& s : steps) {
      if (!out.empty()) out += ", then ";
      switch (s.kind) {
        case TransformStep::Kind::Translate: out += "translate " + formatVec(s.v); break;
        case TransformStep::Kind::Rotate:
          out += std::string("rotate ") + s.axis + " " + formatReal(s.degrees);
          break;
        case TransformStep::Kind::Scale: out += "scale " + formatVec(s.v); break;
      }
    }
    return out;
  }

  void surface(const Polyhedron& p, const Validation& v, const std::string& indent) {
    const Bounds b = p.bounds();
    m_out << indent << count(p.vertices.size(), "vertex", "vertices") << ", "
          << count(p.edges().size(), "edge", "edges") << ", "
          << count(p.faces.size(), "face", "faces") << ", Euler characteristic "
          << p.eulerCharacteristic() << (p.hasVertexNormals() ? ", vertex normals" : "") << "\n";
    // The volume of an open surface means nothing, so it is not printed.
    m_out << indent << "area " << formatReal(p.area()) << ", volume "
          << (v.closed ? formatReal(p.volume()) : std::string("none (open surface)"))
          << ", centroid " << formatVec(p.centroid()) << "\n";
    m_out << indent << "bounds " << formatVec(b.lo) << " to " << formatVec(b.hi) << "\n";
    m_out << indent << "checks:";
    for (Check c : {Check::Finite, Check::NonDegenerate, Check::Planar, Check::Closed,
                    Check::Outward, Check::Convex}) {
      // An open surface is no failure: it is what a floor or a plate is meant to be. Its edges
      // used by one face are what makes it open, so they are not listed as problems either.
      if (!v.closed && c == Check::Closed) {
        m_out << " open surface: receives shadows; casts none unless 'casts on';";
        continue;
      }
      if (!v.closed && c == Check::Outward) continue;
      m_out << " " << checkName(c) << (v.passed(c) ? " pass" : " FAIL") << ";";
    }
    m_out << " paper caster " << (v.paperCaster() ? "yes" : "no") << "\n";
    for (std::size_t i = 0; i < v.messages.size(); ++i) {
      const bool openEdge = i < v.issues.size() && (v.issues[i].check == Check::Closed ||
                                                    v.issues[i].check == Check::Outward);
      if (!v.closed && openEdge) continue;
      m_out << indent << "  " << v.messages[i] << "\n";
    }
  }

  void objects(const SymbolTable& t) {
    m_out << "objects (" << t.objects.size() << "):\n";
    for (const auto& [name, def] : t.objects) {
      m_out << "  object '" << name << "': " << def.source << at(def.where) << "\n";
      surface(def.local, def.validation, "    ");
    }
  }

  void materials(const SymbolTable& t) {
    m_out << "materials (" << t.materials.size() << "):\n";
    for (const auto& [name, m] : t.materials) {
      m_out << "  material '" << name << "': " << material(m) << at(m.where) << "\n";
    }
  }

  static std::string material(const Material& m) {
    return "colour " + colour(m.colour) + ", ka " + formatReal(m.ka) + ", kd " + formatReal(m.kd) +
           ", specular " + formatReal(m.specular) + ", glossiness " + formatReal(m.glossiness) +
           ", transmittance " + formatReal(m.transmittance);
  }

  void instances(const SymbolTable& t) {
    m_out << "instances (" << t.instances.size() << "):\n";
    for (const Instance& i : t.instances) {
      m_out << "  instance '" << i.name << "': object '" << i.object << "'" << at(i.where) << "\n";
      m_out << "    transform: " << transform(i.transform) << "\n";
      m_out << "    material: "
            << (i.material.name.empty() ? "default" : "'" + i.material.name + "'") << ", "
            << material(i.material) << "\n";
      m_out << "    casts shadows: " << (i.castsShadows ? "yes" : "no")
            << (i.castsGiven ? " (given)" : " (default: whether the surface is closed)")
            << "; drawn: " << (i.drawn ? "yes" : "no") << "\n";
      m_out << "    in the world:\n";
      surface(i.world, i.validation, "      ");
    }
  }

  void lights(const SymbolTable& t) {
    m_out << "lights (" << t.lights.size() << "):\n";
    for (std::size_t n = 0; n < t.lights.size(); ++n) {
      const Light& l = t.lights[n];
      m_out << "  light " << n << " '" << l.name << "': ";
      switch (l.kind) {
        case LightKind::Point: m_out << "point at " << formatVec(l.position); break;
        case LightKind::Infinite:
          m_out << "infinite, rays travel along " << formatVec(l.direction);
          break;
        case LightKind::Distributed:
          m_out << "distributed, shape object '" << l.shapeObject << "'";
          break;
      }
      m_out << at(l.where) << "\n";
      m_out << "    intensity " << colour(l.intensity) << "\n";
      if (l.kind != LightKind::Distributed) continue;
      m_out << "    transform: " << transform(l.transform) << "\n";
      m_out << "    " << l.points << " point sources, sampling "
            << SAMPLING_NAMES[std::size_t(l.sampling)];
      if (l.sampling != Sampling::Lattice) m_out << ", seed " << l.seed;
      m_out << "; drawn: " << (l.drawn ? "yes" : "no")
            << "; casts shadows: " << (l.castsShadows ? "yes" : "no") << "\n";
      m_out << "    shape in the world:\n";
      surface(l.shape, l.shapeValidation, "      ");
    }
  }

  void scene(const SymbolTable& t) {
    const Camera& c = t.camera;
    m_out << "camera: ";
    if (!c.given) m_out << "not given (default) ";
    m_out << "eye " << formatVec(c.eye) << ", look " << formatVec(c.lookAt) << ", up "
          << formatVec(c.up) << ", fov " << formatReal(c.fovDegrees) << ", near "
          << (c.nearPlane > 0.0 ? formatReal(c.nearPlane) : std::string("from the scene's size"))
          << at(c.where) << "\n";
    m_out << "image: " << t.width << " x " << t.height
          << (t.imageWhere.known() ? at(t.imageWhere) : std::string(" (default)")) << "\n";
    m_out << "box: " << t.boxSize
          << (t.boxWhere.known() ? at(t.boxWhere) : std::string(" (default)")) << "\n";
    m_out << "ambient: " << colour(t.ambient)
          << (t.ambientWhere.known() ? at(t.ambientWhere) : std::string(" (default)")) << "\n";
    m_out << "options:\n";
    for (const OptionSpec& spec : optionSpecs()) {
      const OptionValue* given = t.findOption(spec.name);
      m_out << "  " << spec.name << " " << t.option(spec.name)
            << (given != nullptr ? at(given->where) : std::string(" (default)")) << "\n";
    }
  }

 private:
  std::ostream& m_out;
  const PrintOptions& m_options;
};

}  // namespace

void printSymbolTable(const SymbolTable& table, std::ostream& out, const PrintOptions& options) {
  Printer p(out, options);
  out << "files:";
  for (const std::string& f : table.files) out << " " << f;
  out << "\n";
  p.objects(table);
  p.materials(table);
  p.instances(table);
  p.lights(table);
  p.scene(table);
}

void printSymbolTable(const SymbolTable& table, std::ostream& out) {
  printSymbolTable(table, out, PrintOptions{});
}

}  // namespace surfsup
