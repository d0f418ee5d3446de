// Models: import of Wavefront OBJ polyhedra into a SurfsUp surface.
// Sources: none in the paper; SurfsUp read "data files", and OBJ is the common polyhedron
// format today. Parsing is Debian's tinyobjloader (double precision), without triangulation.
// FIDELITY: OBJ import is an addition; the format postdates the 1984 system.
// Not emulated: materials (.mtl), texture coordinates, groups, lines and points are ignored;
// a scene gives each instance its material.
#include "surfsup/obj_import.h"

#if SURFSUP_OBJ_IMPORT

#include <climits>
#include <cmath>
#include <cstddef>
#include <map>
#include <string_view>
#include <utility>
#include <vector>

#include <tiny_obj_loader.h>

#include "number_parse.h"

namespace surfsup {

namespace {

std::string firstLine(const std::string& text) {
  std::string s = text.substr(0, text.find('\n'));
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

struct ObjToken {
  std::string_view text;
  std::size_t column;  // 1-based
};

std::vector<ObjToken> splitObjLine(std::string_view line) {
  std::vector<ObjToken> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
           line[i] != '#')
      ++i;
    tokens.push_back({line.substr(start, i - start), start + 1});
  }
  return tokens;
}

std::string at(std::size_t line, std::size_t column) {
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
}

// What tinyobjloader reads without a word: "nan" or "1e999" as a coordinate, an index too large
// for an int. Every number of the lines it reads as geometry (v, vt, vn, f, l, p) must be a
// finite real, every index a whole number that fits an int (whether it names a vertex the file
// has is checked after parsing); the first one that is not is the error.
bool checkObjNumbers(std::string_view text, std::string& error) {
  std::size_t lineStart = 0;
  std::vector<std::string_view> lines;
  while (lineStart <= text.size()) {
    const std::size_t end = text.find('\n', lineStart);
    lines.push_back(text.substr(
        lineStart, end == std::string_view::npos ? std::string_view::npos : end - lineStart));
    if (end == std::string_view::npos) break;
    lineStart = end + 1;
  }
  const char* const kinds[3] = {"vertices", "texture coordinates", "normals"};  // v/vt/vn
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::vector<ObjToken> t = splitObjLine(lines[n]);
    if (t.empty()) continue;
    const std::string_view key = t[0].text;
    if (key == "v" || key == "vt" || key == "vn") {
      for (std::size_t k = 1; k < t.size(); ++k) {
        const ParsedReal r = parseReal(t[k].text);
        if (r.error == NumberError::None) continue;
        error =
            at(n + 1, t[k].column) + "'" + std::string(t[k].text) + "' is not " +
            (r.error == NumberError::Malformed && !isNonFiniteWord(t[k].text) ? "a number"
                                                                              : "a finite number");
        return false;
      }
    } else if (key == "f" || key == "l" || key == "p") {
      for (std::size_t k = 1; k < t.size(); ++k) {
        std::string_view rest = t[k].text;
        for (int part = 0; part < 3 && !rest.empty(); ++part) {
          const std::size_t slash = rest.find('/');
          const std::string_view index = rest.substr(0, slash);
          rest = slash == std::string_view::npos ? std::string_view{} : rest.substr(slash + 1);
          if (index.empty() && part > 0) continue;  // "1//2": no texture coordinate
          const ParsedInteger i = parseInteger(index);
          if (i.error == NumberError::Malformed) {
            error =
                at(n + 1, t[k].column) + "index '" + std::string(index) + "' is not a whole number";
            return false;
          }
          if (i.error != NumberError::None || i.value > INT_MAX || i.value < -INT_MAX) {
            error = at(n + 1, t[k].column) + "index '" + std::string(index) +
                    "' is out of range (at most " + std::to_string(INT_MAX) + " " + kinds[part] +
                    ")";
            return false;
          }
        }
      }
    }
  }
  return true;
}

// A face's corner: its vertex and normal indices as the file has them (normal -1: none).
struct Corner {
  int vertex;
  int normal;
};

// Every face of every shape, checked against the file's vertex and normal counts; `allNormals`
// when every corner has a normal. False (with `error`) at the first face that is cut short or
// names a vertex or normal the file does not have.
bool collectFaces(const tinyobj::ObjReader& reader, std::vector<std::vector<Corner>>& faces,
                  bool& allNormals, std::string& error) {
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const long long vertexCount = (long long)(attrib.vertices.size() / 3);
  const long long normalCount = (long long)(attrib.normals.size() / 3);
  allNormals = true;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const unsigned char n : shape.mesh.num_face_vertices) {
      std::vector<Corner> face;
      for (std::size_t k = 0; k < n; ++k) {
        if (offset + k >= shape.mesh.indices.size()) {
          error = "face " + std::to_string(faces.size()) + " is cut short";
          return false;
        }
        const tinyobj::index_t& idx = shape.mesh.indices[offset + k];
        if (idx.vertex_index < 0 || idx.vertex_index >= vertexCount) {
          error = "face " + std::to_string(faces.size()) + " refers to vertex " +
                  std::to_string(idx.vertex_index + 1) + ", but the file has " +
                  std::to_string(vertexCount) + " vertices";
          return false;
        }
        if (idx.normal_index >= normalCount) {
          error = "face " + std::to_string(faces.size()) + " refers to normal " +
                  std::to_string(idx.normal_index + 1) + ", but the file has " +
                  std::to_string(normalCount) + " normals";
          return false;
        }
        if (idx.normal_index < 0) allNormals = false;
        face.push_back({idx.vertex_index, idx.normal_index});
      }
      offset += n;
      faces.push_back(std::move(face));
    }
  }
  return true;
}

// The polyhedron of the faces, keeping only the vertices and normals they use, in the file's
// order (the normals only when every corner has one). Nothing (with `error`) when a normal used
// has no direction.
std::optional<Polyhedron> keepUsed(const tinyobj::attrib_t& attrib,
                                   const std::vector<std::vector<Corner>>& faces, bool allNormals,
                                   std::string& error) {
  Polyhedron p;
  std::map<int, int> vertexMap;
  std::map<int, int> normalMap;
  for (const auto& face : faces) {
    for (const Corner& c : face) {
      vertexMap.emplace(c.vertex, 0);
      if (allNormals) normalMap.emplace(c.normal, 0);
    }
  }
  for (auto& [index, mapped] : vertexMap) {
    mapped = int(p.vertices.size());
    const std::size_t i = std::size_t(index) * 3;
    p.vertices.push_back({attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]});
  }
  for (auto& [index, mapped] : normalMap) {
    mapped = int(p.normals.size());
    const std::size_t i = std::size_t(index) * 3;
    const Vec3 n{attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]};
    const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(length > 0.0) || !std::isfinite(length)) {
      error = "normal " + std::to_string(index + 1) + " has no direction (zero or not finite)";
      return std::nullopt;
    }
    p.normals.push_back(n / length);
  }
  for (const auto& face : faces) {
    Face f;
    for (const Corner& c : face) {
      f.vertices.push_back(vertexMap[c.vertex]);
      if (allNormals) f.normals.push_back(normalMap[c.normal]);
    }
    p.faces.push_back(std::move(f));
  }
  return p;
}

}  // namespace

std::optional<Polyhedron> importObj(const std::string& text, std::string& error) {
  if (!checkObjNumbers(text, error)) return std::nullopt;
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // faces are kept as written
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config)) {
    error = reader.Error().empty() ? "the OBJ text could not be parsed" : firstLine(reader.Error());
    return std::nullopt;
  }
  std::vector<std::vector<Corner>> faces;
  bool allNormals = true;
  if (!collectFaces(reader, faces, allNormals, error)) return std::nullopt;
  if (faces.empty()) {
    error = "the file has no faces";
    return std::nullopt;
  }
  return keepUsed(reader.GetAttrib(), faces, allNormals, error);
}

}  // namespace surfsup

#else

namespace surfsup {

// A build configured without tinyobjloader (TEMPUS_OBJ_IMPORT=OFF, as the browser page is): an
// OBJ object is an error that says why, never a silent empty shape.
std::optional<Polyhedron> importObj(const std::string& /*text*/, std::string& error) {
  error =
      "OBJ import is not in this build (configured with TEMPUS_OBJ_IMPORT=OFF, as the "
      "browser page is); the programs import OBJ files";
  return std::nullopt;
}

}  // namespace surfsup

#endif
