#pragma once
// Views for teaching: false-colour pictures of what the modified depth buffer holds, written the
// Grinnell way, as colour-map indices with a palette (index_coder.h).
//
//   objects                    the object pointer of every cell: the tiled depth buffer
//   darkness[:LIGHT]           the darkness level dl (of one light, or summed over every light)
//   regions[:LIGHT]            lit (dl = 0), penumbra (0 < dl < n), umbra (dl = n); without a
//                              light: lit by all, umbra of all, penumbra otherwise
//   flags:OBJECT[:LIGHT[:POINT]]  the Sf and Sb point source levels one shadow volume sets
//
// Models: the paper's records as a picture: "Each cell in the two-dimensional array represents a
// visible point that is described by a record" ("A Modified Depth-Buffer"); the darkness level
// and the umbra and penumbra of "Mathematical Model Of The Penumbra Effect"; the point source
// levels of one volume, set by the test of step (4).
// Sources: the paper as above; docs/reference/gmr27-sources.md, "Lookup table" (the colour maps).
// Not emulated: the 1984 system had no such views (FIDELITY: beyond 1984, for teaching).
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tempus/box_writer.h"
#include "tempus/frame_geometry.h"
#include "tempus/index_coder.h"
#include "tempus/scene.h"

namespace tempus {

enum class ViewKind { Objects, Darkness, Regions, Flags };

// Each view's word and the fields that may follow it, indexed by ViewKind: the parser, its error
// and the help of --view all read this one table.
struct ViewForm {
  const char* name;
  const char* fields;
};
inline constexpr std::array<ViewForm, 4> VIEW_FORMS{{{"objects", ""},
                                                     {"darkness", "[:LIGHT]"},
                                                     {"regions", "[:LIGHT]"},
                                                     {"flags", ":OBJECT[:LIGHT[:POINT]]"}}};
// The forms as a list: "objects, darkness[:LIGHT], regions[:LIGHT] or
// flags:OBJECT[:LIGHT[:POINT]]".
std::string viewForms();

struct ViewSpec {
  ViewKind kind = ViewKind::Objects;
  std::string object;  // flags: the caster, by name or scene index
  std::string
      light;  // a light by name or number; empty: every light (darkness, regions), light 0 (flags)
  std::string point;  // flags: the point source's number; empty: 0
};

// The parts of "a:b:c" between colons ("a", "b", "c"; an empty text gives one empty part).
std::vector<std::string> splitColons(const std::string& text);

// "darkness:lamp" and so on; false with `error` naming what was expected.
bool parseViewSpec(const std::string& text, ViewSpec& out, std::string& error);

// A light or an object of the scene by name or by number (scene order from 0); nothing with
// `error` ("no light 'x': the lights are 'a', 'b'").
std::optional<int> findLight(const Scene& scene, const std::string& text, std::string& error);
std::optional<int> findObject(const Scene& scene, const std::string& text, std::string& error);
// The caster's position in geometry.casters, or nothing with `error` when the object casts no
// shadow (or shadows are off).
std::optional<std::size_t> findCaster(const Scene& scene, const FrameGeometry& geometry, int object,
                                      std::string& error);

// The view's coder for maps of `mapSize` entries (256 or 4096), or nothing with `error`. The
// scene and geometry must outlive it.
std::unique_ptr<IndexCoder> makeViewCoder(const ViewSpec& spec, const Scene& scene,
                                          const FrameGeometry& geometry, std::size_t mapSize,
                                          std::string& error);

// The view's coder for `writer`'s device (a map of 256 entries on the default unit, 4096 on the
// Maryland one), put into writer.indexCoder, and the writer checked again for the scene's image
// (boxWriterRefusal), as tempus render --view and the browser page make it. Nothing with `error`
// ("--view: ..." or the writer's refusal), and writer.indexCoder then null.
std::unique_ptr<IndexCoder> attachViewCoder(const ViewSpec& spec, const Scene& scene,
                                            const FrameGeometry& geometry, BoxWriterOptions& writer,
                                            std::string& error);

// The indices the views use, for the legends (docs/teaching.md) and the tests.
namespace view_index {
inline constexpr unsigned LIT = 0, PENUMBRA = 1, UMBRA = 2;                  // regions
inline constexpr unsigned NO_FLAGS = 0, SF_ONLY = 1, SB_ONLY = 2, BOTH = 3,  // flags
    CASTER_DARK = 4, CASTER_LIT = 5;
// regions, flags and darkness: the background (nothing tiled) is the map's last entry; objects:
// the background is 0 and object k is k + 1.
}  // namespace view_index

}  // namespace tempus
