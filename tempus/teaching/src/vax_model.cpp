// The VAX-11/780 cost model (see vax_model.h; every number is explained in docs/vax-pace.md).
//
// Models: the 1984 program's loops as operation counts per unit of work, times per operation.
// Sources: the paper ("Pascal ... on a VAX 11/780 under VMS"); Emer and Clark (ISCA 1984) for the
// 200 ns cycle and the average instruction; docs/vax-pace.md for each row.
// Not emulated: timesharing, paging, the display's own time.
#include "tempus/teaching/vax_model.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace tempus {

namespace {

// The rows, by name, so the sums below read as the model does.
enum Row {
  VERTEX,
  FRAME_POLYGON,
  FACE_TEST,
  VOLUME_BUILT,
  VOLUME_FACE,
  VOLUME_EDGE,
  CELL_CLEARED,
  BOX_POLYGON,
  TILED_FRAGMENT,
  CASTER_CELL,
  CASTER_RECORD,
  POINT_SOURCE,
  VOLUME_CELL,
  SHADOW_FACE,
  SHADOW_FRAGMENT,
  RECORD_CREATED,
  SHADED_CELL,
  LIGHT_TERM,
  DISTANCE_TERM,
  SPECULAR_TERM,
  TRANSPARENT_CELL,
  COMMAND_WORD,
  ROW_COUNT
};

VaxWork work(double integer, double floating, double divide = 0, double root = 0, double power = 0,
             double call = 0, double allocate = 0, double word = 0) {
  return VaxWork{integer, floating, divide, root, power, call, allocate, word};
}

}  // namespace

double VaxWork::microseconds(const VaxOperationTimes& t) const {
  return integer * t.integer + floating * t.floating + divide * t.divide + root * t.root +
         power * t.power + call * t.call + allocate * t.allocate + word * t.word;
}

// UNVERIFIED: every count below is this re-creation's estimate of the compiled Pascal the paper's
// pseudo-code becomes (docs/vax-pace.md explains each); none is taken from the 1984 program.
const std::vector<VaxWorkRow>& vaxWorkTable() {
  static const std::vector<VaxWorkRow> rows = [] {
    std::vector<VaxWorkRow> r(ROW_COUNT);
    // The frame, once: a 3 x 4 transform and a perspective divide per vertex; edge equations and
    // the depth plane per polygon; a plane test per caster face and point source; per volume,
    // each face's plane (cross product, normalised) and each edge's end projected.
    r[VERTEX] = {"vertex transformed and projected", "drawn vertex", work(6, 22, 2)};
    r[FRAME_POLYGON] = {"polygon set up for tiling", "drawn polygon", work(20, 26, 1, 0, 0, 1)};
    r[FACE_TEST] = {"caster face lit or dark", "caster face and point source", work(3, 7)};
    r[VOLUME_BUILT] = {"shadow volume built", "volume", work(50, 0, 0, 0, 0, 1)};
    r[VOLUME_FACE] = {"shadow-volume face made", "volume face", work(20, 30, 3, 1)};
    r[VOLUME_EDGE] = {"shadow-volume edge projected", "volume face edge", work(6, 26, 2)};
    // Each box: clear the buffer (z, object pointer, Sf and Sb pointers of every cell).
    r[CELL_CLEARED] = {"cell cleared", "box cell", work(6, 0)};
    // Tiling: a polygon's scan set-up clipped to the box; per fragment an incremental depth, a
    // compare, the two-dimensional array index and the stores of z, object and normal.
    r[BOX_POLYGON] = {"polygon scanned in the box", "polygon covering the box",
                      work(30, 20, 0, 0, 0, 1)};
    r[TILED_FRAGMENT] = {"tiled fragment", "(polygon, pixel) depth test", work(8, 2)};
    // Steps (1) and (6) walk every cell and its Sf list once per caster.
    r[CASTER_CELL] = {"object levels reset and darkness updated", "caster and box cell",
                      work(6, 0)};
    r[CASTER_RECORD] = {"Sf record reset and maximised", "caster and Sf record", work(6, 0)};
    // Each point source: fetch its volume and test its bounds against the box.
    r[POINT_SOURCE] = {"point source considered", "caster and point source",
                       work(10, 0, 0, 0, 0, 1)};
    // A volume that reaches the box: step (2) resets every cell's point source level and step
    // (5) scans every cell for Sf and Sb with both levels 1 (the paper's "For all pixels").
    r[VOLUME_CELL] = {"cell reset and scanned for one volume",
                      "volume reaching the box and box cell", work(13, 0)};
    r[SHADOW_FACE] = {"shadow face scanned in the box", "shadow face covering the box",
                      work(30, 20, 0, 0, 0, 1)};
    // Step (4) per fragment: the face's depth, the compare, the index, the search of the cell's
    // list for light i and the level set.
    r[SHADOW_FRAGMENT] = {"shadow-face fragment", "(shadow face, pixel) test", work(8, 2)};
    r[RECORD_CREATED] = {"Sf or Sb record created", "record", work(6, 0, 0, 0, 0, 0, 1)};
    // Shading: P from the depth, the ambient term, three codes; per light L, N . L, I_att and the
    // diffuse term; d and the division by c + d for lights not at infinity; R, E and the power
    // for a specular material.
    r[SHADED_CELL] = {"cell shaded", "visible cell", work(16, 15, 1, 0, 0, 1)};
    r[LIGHT_TERM] = {"light term", "visible cell and light", work(6, 23)};
    r[DISTANCE_TERM] = {"distance to the light", "visible cell and light not at infinity",
                        work(0, 12, 2, 1)};
    r[SPECULAR_TERM] = {"specular term", "visible cell and light, W > 0", work(0, 24, 1, 1, 1)};
    r[TRANSPARENT_CELL] = {"transparent cell tiled and shaded", "transparent fragment in front",
                           work(30, 40, 0, 0, 0, 1)};
    // The host forms each word and the DR11-B carries it.
    r[COMMAND_WORD] = {"command word sent", "word", work(1, 0, 0, 0, 0, 0, 0, 1)};
    return r;
  }();
  return rows;
}

namespace {

double cost(Row row, double count, const VaxOperationTimes& t) {
  return count * vaxWorkTable()[std::size_t(row)].work.microseconds(t) * 1e-6;
}

}  // namespace

VaxTime vaxBoxTime(const BoxStats& s, const VaxOperationTimes& t) {
  const auto d = [](std::uint64_t v) { return double(v); };
  VaxTime out;
  out.tiling = cost(CELL_CLEARED, d(s.cells), t) + cost(BOX_POLYGON, d(s.polygons), t) +
               cost(TILED_FRAGMENT, d(s.tiledFragments), t);
  out.shadows =
      cost(CASTER_CELL, d(s.casters) * d(s.cells), t) +
      cost(CASTER_RECORD, d(s.casters) * d(s.sfRecords), t) +
      cost(POINT_SOURCE, d(s.pointSources), t) + cost(VOLUME_CELL, d(s.volumes) * d(s.cells), t) +
      cost(SHADOW_FACE, d(s.shadowFaces), t) + cost(SHADOW_FRAGMENT, d(s.shadowFragments), t) +
      cost(RECORD_CREATED, d(s.sfRecords + s.sbRecords), t);
  out.shading = cost(SHADED_CELL, d(s.visibleCells), t) + cost(LIGHT_TERM, d(s.lightTerms), t) +
                cost(DISTANCE_TERM, d(s.distanceTerms), t) +
                cost(SPECULAR_TERM, d(s.specularTerms), t) +
                cost(TRANSPARENT_CELL, d(s.transparentCells), t);
  out.display = cost(COMMAND_WORD, d(s.words), t);
  return out;
}

VaxTime vaxFrameSetupTime(const FrameStats& s, const VaxOperationTimes& t) {
  const auto d = [](std::uint64_t v) { return double(v); };
  VaxTime out;
  out.setup = cost(VERTEX, d(s.vertices), t) + cost(FRAME_POLYGON, d(s.polygons), t) +
              cost(FACE_TEST, d(s.faceTests), t) + cost(VOLUME_BUILT, d(s.volumes), t) +
              cost(VOLUME_FACE, d(s.volumeFaces), t) + cost(VOLUME_EDGE, d(s.volumeEdges), t);
  return out;
}

std::string formatDuration(double seconds) {
  char buf[64];
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "?";
  if (seconds < 10.0) {
    std::snprintf(buf, sizeof buf, "%.2f s", seconds);
  } else if (seconds < 60.0) {
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  } else if (seconds < 3600.0) {
    const long s = std::lround(seconds);
    std::snprintf(buf, sizeof buf, "%ld min %ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60.0);
    std::snprintf(buf, sizeof buf, "%ld h %ld min", m / 60, m % 60);
  }
  return buf;
}

std::string vaxModelSummary(const VaxTime& t, int boxes) {
  return "VAX-11/780 model: " + formatDuration(t.total()) + " for " + std::to_string(boxes) +
         " boxes (set-up " + formatDuration(t.setup) + ", tiling " + formatDuration(t.tiling) +
         ", shadows " + formatDuration(t.shadows) + ", shading " + formatDuration(t.shading) +
         ", display " + formatDuration(t.display) + "; docs/vax-pace.md)";
}

}  // namespace tempus
