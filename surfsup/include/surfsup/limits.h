#pragma once
// Every bound on a scene, in one place for the reader (`surfsup check`) and the renderer
// (`tempus render`): a scene the one accepts the other accepts. Each is an error naming where,
// never a crash or an endless run. The table in docs/surfsup-format.md ("Limits") lists them.
#include <cstddef>

namespace surfsup {

// A .surf or OBJ file's bytes.
inline constexpr std::size_t MAX_FILE_BYTES = 16u * 1024u * 1024u;
// Files being read at once (the main scene and the includes open above the one being read).
inline constexpr int MAX_INCLUDE_DEPTH = 32;
// Files read for one scene, each include counted (a file included twice is read twice).
inline constexpr int MAX_FILES_READ = 1024;
// Point sources of one distributed light: a cell's object and darkness levels count them in
// 16 bits.
inline constexpr int MAX_POINTS_PER_LIGHT = 65535;
// Each side of the picture.
inline constexpr int MAX_IMAGE_SIDE = 16384;
// The side of a buffer box.
inline constexpr int MAX_BOX_SIDE = 1024;
// The sides of an n-gon, prism, cylinder or pyramid, and rings x segments of a sphere.
inline constexpr int MAX_PRIMITIVE_FACES = 65536;
// The faces of one object, whatever its shape (a primitive, a mesh, an OBJ file). A caster's
// shadow volume is clipped once per lit face, each clip costing the faces clipped so far: the
// time grows with the square of the faces (docs/performance.md, "Many faces").
inline constexpr int MAX_OBJECT_FACES = 16384;
// After this many errors in one file the rest of it is not read (one line says so).
inline constexpr int MAX_ERRORS_PER_FILE = 100;

}  // namespace surfsup
