#pragma once
// The command-line options of the teaching features and of tempus reproduce, kept beside them so
// main.cpp only wires them in.
#include <CLI/CLI.hpp>  // CLI11's one documented header; iwyu names its parts

#include "commands.h"
#include "reproduce.h"

namespace tempus::app {

// --pace, --outlines, --frames, --gif, --view, --volumes and --inspect on `tempus render`.
void addTeachingOptions(CLI::App& render, RenderArgs& args);

// The `reproduce` subcommand.
CLI::App* addReproduceCommand(CLI::App& app, ReproduceArgs& args);

}  // namespace tempus::app
