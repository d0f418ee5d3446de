#pragma once
// Numbered snapshots: a picture kept while a program runs (the live window's S key), written to
// STEM-NNN.png in the current folder, NNN the first number from 001 that names no file yet, so
// a snapshot never replaces an earlier one. Written like every image (image_io.h: fileio's
// OutputFile, committed whole, no partial file on failure).
#include <cstdint>
#include <string>
#include <vector>

#include <imageio/image_io.h>

namespace imageio {

// The path the next snapshot of `stem` gets ("fig07-001.png"), or "" when 999 are taken.
std::string nextSnapshotPath(const std::string& stem);

// Writes width x height RGB bytes (row 0 at the top) as the next snapshot of `stem`. Returns the
// line to print: "snapshot: wrote PATH (W x H)", or "snapshot: error: ..." when it failed.
std::string writeSnapshot(const std::string& stem, int width, int height,
                          const std::vector<std::uint8_t>& rgb);

}  // namespace imageio
