// gmr27: the Grinnell GMR-27 on the command line (docs/gmr27.md).
//
//   gmr27 run INPUT... [-o FILE] [--config SPEC] [--set NAME=VALUE]... [--strict] [--check] [--raw]
//             [--events[=all]]
//   gmr27 asm SCRIPT [-o FILE] [--trace] [--size WxH]
//   gmr27 disasm [FILE] [--offsets] [--raw]
//   gmr27 replay TRACE [-o FILE] [--pace SECONDS_PER_BOX] [--strict] [--window [--scale N]
//                [--hold SECONDS] [--screenshot FILE]] [--quiet]
//   gmr27 serve --socket PATH [--config SPEC] [-o FILE] [--size WxH] [--window [--scale N]]
//               [--no-queue] [--events] [--quiet] [--hello-timeout S] [--idle-timeout S]
//               [--reply-timeout S] [--max-connecting N] [--mode OCTAL] [--group GROUP]
//   gmr27 send [FILE] --device unix:PATH [--no-wait] [--pace SECONDS_PER_BOX]
//
// Each subcommand's --help ends with its exit codes, from the one table (cli/exit_codes.h).
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <cli/choices.h>
#include <cli/exit_codes.h>
#include <cmdline/usage_error.h>
#include <cli/numbers.h>
#include <fileio/standard_output.h>
#include <tempus_version/version.h>

#include "commands.h"
#include "host_io.h"

namespace {

// Each subcommand and its options, in the order --help lists them.
CLI::App* addRun(CLI::App& app, gmr27::RunOptions& run) {
  CLI::App* runCmd = app.add_subcommand("run", "Execute a word script and write the video output");
  runCmd->add_option(
      "INPUT", run.inputs,
      "Word scripts or raw words, run in turn on one device ('-' or nothing: standard input)");
  runCmd->add_flag("--raw", run.raw, "Read every input as raw 16-bit little-endian words");
  runCmd->add_option(
      "-o,--output", run.output,
      "Write the video output to FILE (format from the extension: .png, .ppm, .tif ...)");
  runCmd->add_option("--config", run.config,
                     "Device configuration: default or maryland (overrides .config)");
  runCmd
      ->add_option("--set", run.sets,
                   "A configuration switch, NAME=VALUE (docs/conformance.md); repeat for more")
      ->allow_extra_args(false);
  runCmd->add_option("--size", run.size,
                     "Write only the WxH window at the bottom left (default: the frame)");
  runCmd->add_flag(
      "--strict", run.strict,
      "Fail at the first error event (a word a correct program would not send); notes are printed");
  runCmd->add_flag("--check", run.check, "Evaluate the script's .expect statements");
  runCmd
      ->add_flag("--events{summary}", run.events,
                 "Summarise the device's events (each kind's count and first word); --events=all "
                 "lists each")
      ->transform(cli::choice(gmr27::EVENTS_MODE_NAMES));
  return runCmd;
}

CLI::App* addAsm(CLI::App& app, gmr27::AsmOptions& as) {
  CLI::App* asmCmd = app.add_subcommand("asm", "Assemble a word script into raw words or a trace");
  asmCmd->add_option("SCRIPT", as.script, "Word script ('-' or nothing: standard input)");
  asmCmd->add_option("-o,--output", as.output, "Output file ('-': standard output)");
  asmCmd->add_flag("--trace", as.trace,
                   "Write a trace file (with box marks and reads) instead of raw words");
  asmCmd->add_option("--config", as.config,
                     "Configuration recorded in the trace (overrides .config)");
  asmCmd->add_option("--size", as.size, "Image size recorded in the trace, WxH");
  return asmCmd;
}

CLI::App* addDisasm(CLI::App& app, gmr27::DisasmOptions& dis) {
  CLI::App* disCmd =
      app.add_subcommand("disasm", "List raw 16-bit little-endian words or a trace as mnemonics");
  disCmd->add_option("FILE", dis.input, "Raw words or a trace ('-' or nothing: standard input)");
  disCmd->add_flag("--offsets", dis.offsets, "Follow each word with its offset and octal value");
  disCmd->add_flag("--raw", dis.raw, "Read the input as raw 16-bit little-endian words");
  return disCmd;
}

CLI::App* addReplay(CLI::App& app, gmr27::ReplayOptions& rep) {
  CLI::App* repCmd =
      app.add_subcommand("replay", "Execute a trace file and write the video output");
  repCmd->add_option("TRACE", rep.trace, "Trace file ('-' or nothing: standard input)");
  repCmd->add_option("-o,--output", rep.output,
                     "Write the video output to FILE (the trace's WxH window)");
  repCmd->add_option("--pace", rep.pace, "Seconds to spend on each box (paced by the box marks)")
      ->check(cli::finite(0.0, 3600.0));
  repCmd->add_flag(
      "--strict", rep.strict,
      "Fail at the first error event (a word a correct program would not send); notes are printed");
  repCmd
      ->add_flag("--events{summary}", rep.events,
                 "Summarise the device's events (each kind's count and first word); --events=all "
                 "lists each")
      ->transform(cli::choice(gmr27::EVENTS_MODE_NAMES));
  repCmd->add_flag(
      "--window", rep.window,
      "Show the video output live in a window (keys: H; Space pauses, N steps, Escape stops)");
  repCmd->add_flag("--paused", rep.paused, "With --window: start paused, before the first box");
  repCmd->add_option("--scale", rep.scale, "Window pixels per device pixel, 1 to 4")
      ->transform(cli::decimal<int>())
      ->check(CLI::Range(1, 4));
  repCmd
      ->add_option("--hold", rep.hold,
                   "After the trace, keep the window SECONDS (default: until Escape or closed)")
      ->check(cli::finite(0.0, 3600.0));
  repCmd->add_option("--screenshot", rep.screenshot,
                     "After the trace, write the window's pixels to FILE");
  repCmd->add_flag("--quiet", rep.quiet, "No progress line and no final line on stderr");
  return repCmd;
}

CLI::App* addServe(CLI::App& app, gmr27::ServeOptions& serve) {
  CLI::App* serveCmd = app.add_subcommand(
      "serve",
      "Serve the device on a UNIX socket: host programs in turn, the picture kept (docs/live.md)");
  serveCmd->add_option("--socket", serve.socket, "The socket to create (a stale one is replaced)")
      ->required();
  serveCmd->add_option("--config", serve.config,
                       "Device configuration: default or maryland, with switches");
  serveCmd->add_option("-o,--output", serve.output,
                       "When stopped (SIGINT, SIGTERM, Escape), write the video output to FILE");
  serveCmd->add_option("--size", serve.size,
                       "Write only the WxH window at the bottom left (default: the frame)");
  serveCmd->add_flag("--window", serve.window, "Show the video output live in a window (keys: H)");
  serveCmd->add_option("--scale", serve.scale, "Window pixels per device pixel, 1 to 4")
      ->transform(cli::decimal<int>())
      ->check(CLI::Range(1, 4));
  serveCmd->add_flag("--no-queue", serve.noQueue,
                     "Tell a client that arrives while another is served that the device is busy, "
                     "rather than queue it");
  serveCmd
      ->add_flag(
          "--events{summary}", serve.events,
          "Summarise the device's events when stopped; --events=all lists each as it happens")
      ->transform(cli::choice(gmr27::EVENTS_MODE_NAMES));
  serveCmd->add_flag("--quiet", serve.quiet, "No line per client");
  serveCmd
      ->add_option("--hello-timeout", serve.helloTimeout,
                   "Seconds a new connection has to say HELLO before it is dropped")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  serveCmd
      ->add_option("--idle-timeout", serve.idleTimeout,
                   "Seconds the served client may send nothing before the next client is served")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  serveCmd
      ->add_option(
          "--reply-timeout", serve.replyTimeout,
          "Seconds a client has to take one whole reply (READBACK ...) before it is dropped")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  serveCmd
      ->add_option("--max-connecting", serve.maxConnecting,
                   "Connections that have not said HELLO; more are told the device is busy at once")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  serveCmd
      ->add_option(
          "--mode", serve.mode,
          "The socket's permission bits, octal, at least 0600 (0660: the group may connect too)")
      ->capture_default_str();
  serveCmd->add_option("--group", serve.group,
                       "The socket's group, a name or a number (with --mode 0660)");
  return serveCmd;
}

CLI::App* addSend(CLI::App& app, gmr27::SendOptions& send) {
  CLI::App* sendCmd = app.add_subcommand(
      "send", "Send a trace or a word script to a device server; print each read's words");
  sendCmd->add_option("FILE", send.input,
                      "Trace, word script or raw words ('-' or nothing: standard input)");
  sendCmd->add_flag("--raw", send.raw, "Read the input as raw 16-bit little-endian words");
  sendCmd->add_option("--device", send.device, "The server: unix:PATH")->required();
  sendCmd->add_flag("--no-wait", send.noWait,
                    "Fail with 'device busy' rather than wait for another client");
  sendCmd->add_option("--pace", send.pace, "Seconds to spend on each box (paced by the box marks)")
      ->check(cli::finite(0.0, 3600.0));
  return sendCmd;
}

}  // namespace

int main(int argc, char** argv) {
  fileio::checkStandardOutputAtExit("gmr27: ");
  CLI::App app{
      "gmr27: the Grinnell GMR-27 display generator, emulated.\n"
      "Each subcommand's --help lists its exit codes."};
  app.set_version_flag("--version", tempus_version::line("gmr27"));
  app.require_subcommand(1);

  gmr27::RunOptions run;
  CLI::App* runCmd = addRun(app, run);
  gmr27::AsmOptions as;
  CLI::App* asmCmd = addAsm(app, as);
  gmr27::DisasmOptions dis;
  CLI::App* disCmd = addDisasm(app, dis);
  gmr27::ReplayOptions rep;
  CLI::App* repCmd = addReplay(app, rep);
  gmr27::ServeOptions serve;
  CLI::App* serveCmd = addServe(app, serve);
  gmr27::SendOptions send;
  CLI::App* sendCmd = addSend(app, send);
  for (CLI::App* cmd : {runCmd, asmCmd, disCmd, repCmd, serveCmd, sendCmd}) {
    cmd->footer(cli::footerFor("gmr27 " + cmd->get_name()));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cmdline::handleParseError(app, e, "gmr27", gmr27::EXIT_BAD_INPUT);
  }
  if (runCmd->parsed()) return gmr27::runCommand(run);
  if (asmCmd->parsed()) return gmr27::asmCommand(as);
  if (disCmd->parsed()) return gmr27::disasmCommand(dis);
  if (repCmd->parsed()) return gmr27::replayCommand(rep);
  if (serveCmd->parsed()) return gmr27::serveCommand(serve);
  if (sendCmd->parsed()) return gmr27::sendCommand(send);
  return gmr27::EXIT_BAD_INPUT;
}
