#pragma once
// What the gmr27 commands share: reading a file or standard input, writing the video output to
// an image file, refusing an output that is an input, reporting errors, and the exit codes.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <cli/exit_codes.h>
#include <fileio/output_file.h>
#include <fileio/same_file.h>

#include <grinnell/device/device.h>
#include <grinnell/protocol/word_script.h>
#include <grinnell/protocol/word_sink.h>

namespace gmr27 {

// The exit codes: the one table of all four programs (cli/exit_codes.h).
using cli::EXIT_OK;
inline constexpr int EXIT_RUNTIME = cli::EXIT_ENVIRONMENT;
using cli::EXIT_BAD_INPUT;

// The most any command holds of one input file or of standard input (docs/gmr27.md, "Limits").
// Larger inputs are refused naming this bound; `gmr27 disasm` and `gmr27 replay` stream
// raw words and traces instead of holding them.
inline constexpr std::size_t MAX_INPUT_BYTES = 256u * 1024u * 1024u;

// The whole of `path` ("-" for standard input), or nothing with the error printed and `code`
// set: 2 for a directory, device, FIFO or socket, or an input over MAX_INPUT_BYTES; 1 when the
// file cannot be opened or read.
std::optional<std::string> readInput(const std::string& path, int& code);

// "WxH" as two positive numbers.
bool parseSize(const std::string& text, int& width, int& height, std::string& error);

// Writes the width x height window of the device's video output whose bottom-left is device
// (0, 0) to `path` (format from the extension, through imageio, atomically). The window is
// clamped to the displayed frame.
bool writeVideo(const grinnell::device::Device& device, int width, int height,
                const std::string& path, std::string& error);
// The same, committed together with `others` (their content already ended): all or none of them.
// An empty `path` commits only the others.
bool writeVideoWith(const grinnell::device::Device& device, int width, int height,
                    const std::string& path, const std::vector<fileio::OutputFile*>& others,
                    std::string& error);

// True, with the error printed, when an output (an empty path or "-" is none) is one of the
// inputs or another output (fileio/same_file.h): the command then writes nothing and exits 2.
bool refuseSameFile(const std::vector<fileio::NamedFile>& outputs,
                    const std::vector<fileio::NamedFile>& inputs);

// Delivers a script's words to a sink with its box marks (.box) and host reads (.read) in their
// places.
void feedScript(const grinnell::protocol::Script& script, grinnell::protocol::WordSink& sink);

void printError(const std::string& message);  // "gmr27: message" on standard error

}  // namespace gmr27
