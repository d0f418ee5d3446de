#pragma once
// A cost model of the paper's machine: how long a VAX-11/780 running TEMPUS (Pascal, under VMS)
// took over each buffer box, from the operations the paper's algorithm does there (box_stats.h).
// `tempus render --pace vax` waits that long before each box reaches the device.
//
// Models: each kind of work (a tiled fragment, a shadow-face fragment, a record created, a cell
// reset and scanned per point source, a shaded cell and each light's term, a command word sent)
// as a fixed count of machine operations, and each kind of operation as a fixed time.
// Sources: the paper, "A Modified Depth-Buffer" ("The system is implemented in Pascal (with a bit
// of Fortran) and runs on a VAX 11/780 under VMS"); Emer and Clark, "A Characterization of
// Processor Performance in the VAX-11/780" (ISCA 1984): a 200 ns microcycle and about 10.6 cycles
// for the average instruction of a timesharing load; the "VAX MIPS" unit, defined by this
// machine (about 1 MIPS). docs/vax-pace.md states every number and where it comes from.
// Not emulated: the operating system, paging, other users of the timesharing machine, and the
// Fortran parts; the Grinnell's own drawing time (no figures survive, docs/gmr27.md).
//
// UNVERIFIED: the operation times and counts are estimates (docs/vax-pace.md); only their order
// of magnitude is claimed.
#include <string>
#include <vector>

#include "tempus/teaching/box_stats.h"

namespace tempus {

// The time of each kind of operation, in microseconds.
struct VaxOperationTimes {
  double integer = 1.0;  // an integer, address, compare or branch operation of compiled code
  double floating =
      2.0;              // an F_floating add, subtract, multiply or compare (FPA), operands included
  double divide = 6.0;  // an F_floating divide
  double root = 40.0;   // a square root through the run-time library, call included
  double power = 120.0;    // x^g through the run-time library (a logarithm and an exponential)
  double call = 15.0;      // a Pascal procedure call and return (CALLS, RET)
  double allocate = 40.0;  // NEW of one record from the heap
  double word = 1.0;       // one command word through the DR11-B to the display
};

// The operations one unit of work takes.
struct VaxWork {
  double integer = 0, floating = 0, divide = 0, root = 0, power = 0, call = 0, allocate = 0,
         word = 0;
  double microseconds(const VaxOperationTimes& t) const;
};

// One row of the model: a kind of work, what it is counted per, and its operations.
struct VaxWorkRow {
  std::string name;
  std::string per;
  VaxWork work;
};
// Every row, in the order docs/vax-pace.md lists them.
const std::vector<VaxWorkRow>& vaxWorkTable();

// Seconds, by stage.
struct VaxTime {
  double setup = 0;    // the frame's set-up (projection, classification, volumes): before box 0
  double tiling = 0;   // clearing the box, tiling
  double shadows = 0;  // steps (1) to (6)
  double shading = 0;  // shading and transparency
  double display = 0;  // the box's words to the Grinnell
  double total() const { return setup + tiling + shadows + shading + display; }
};

VaxTime vaxBoxTime(const BoxStats& stats, const VaxOperationTimes& times = {});
VaxTime vaxFrameSetupTime(const FrameStats& stats, const VaxOperationTimes& times = {});

// "4 min 12 s", "12.5 s", "0.31 s".
std::string formatDuration(double seconds);

// "VAX-11/780 model: 2 min 28 s for 64 boxes (set-up ..., tiling ..., shadows ..., shading ...,
// display ...; docs/vax-pace.md)": a frame's modelled time as tempus render prints it.
std::string vaxModelSummary(const VaxTime& t, int boxes);

}  // namespace tempus
