#pragma once
// What tempus's files say about what they hold (docs/gmr27.md, "What the image files say";
// docs/renderer.md, "Records and the inspector"). Nothing here depends on the time or on the
// machine, so the same scene with the same build gives the same bytes.
#include <string>

#include <imageio/image_io.h>
#include <tempus/box_writer.h>
#include <tempus/scene.h>
#include <surfsup/symbol_table.h>

namespace tempus::app {

// "tempus 0.1.0": the program and the project's version.
std::string programVersion();

// A picture of the video output: display codes, described as sRGB, with the program, the scene's
// file name, the device configuration and the colour map (or "none: the image bypassed the
// device" for a frame too large for it).
imageio::Metadata videoMetadata(const std::string& scenePath, bool throughDevice,
                                DeviceLayout layout, ColourMapKind colourMap);

// The records: no colour space, the program, the scene's file name, the camera as pbrt writes it
// (worldToCamera and worldToNDC) and each light's kind, n and sampling.
imageio::Metadata recordsMetadata(const std::string& scenePath, const Scene& scene,
                                  const surfsup::SymbolTable& table);

}  // namespace tempus::app
