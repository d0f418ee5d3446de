#pragma once
// The gmr27 subcommands. Each returns the process exit code (host_io.h).
#include <string>
#include <vector>

#include "event_report.h"

namespace gmr27 {

struct RunOptions {
  std::vector<std::string> inputs{"-"};  // scripts or raw words, run in turn on one device
  bool raw = false;                      // every input is raw words
  std::string output;                    // empty: no image file
  std::string config;                    // empty: the first script's .config, else "default"
  std::vector<std::string> sets;         // "name=value"
  std::string size;                      // "WxH"; empty: the whole displayed frame
  bool strict = false;
  bool check = false;
  EventsMode events = EventsMode::Off;  // event_report.h
};
int runCommand(const RunOptions& options);

struct AsmOptions {
  std::string script = "-";
  std::string output = "-";
  bool trace = false;
  std::string config;
  std::string size;
};
int asmCommand(const AsmOptions& options);

struct DisasmOptions {
  std::string input = "-";
  bool offsets = false;
  bool raw = false;  // the input is raw words whatever its bytes
};
int disasmCommand(const DisasmOptions& options);

struct ReplayOptions {
  std::string trace = "-";
  std::string output;
  double pace = 0.0;  // seconds per box
  bool strict = false;
  EventsMode events = EventsMode::Off;  // event_report.h
  bool window = false;                  // show the video output live
  int scale = 1;                        // window pixels per device pixel
  double hold = -1.0;      // after the trace: keep the window this long (negative: until Escape)
  std::string screenshot;  // after the trace: the window's pixels to this image file
  bool paused = false;     // with --window: start paused (Space resumes, N steps)
  bool quiet = false;      // no progress line and no final line
};
int replayCommand(const ReplayOptions& options);

struct ServeOptions {
  std::string socket;
  std::string config = "default";
  std::string output;  // written when the server stops
  std::string size;    // "WxH" window of the output; empty: the whole displayed frame
  bool window = false;
  int scale = 1;
  bool noQueue = false;  // a client arriving while another is served is told the device is busy
  EventsMode events = EventsMode::Off;  // event_report.h
  bool quiet = false;                   // no line per client
  // Deadlines in seconds and the cap on connections without HELLO (docs/live.md, "The server").
  double helloTimeout = 5.0;
  double idleTimeout = 60.0;
  double replyTimeout = 10.0;
  int maxConnecting = 64;
  std::string mode = "0600";  // the socket's permission bits, octal
  std::string group;          // the socket's group (name or number); empty: the server's own
};
int serveCommand(const ServeOptions& options);

struct SendOptions {
  std::string input = "-";
  bool raw = false;     // the input is raw words whatever its bytes
  std::string device;   // unix:PATH
  bool noWait = false;  // fail with "device busy" rather than wait for another client
  double pace = 0.0;    // seconds per box
};
int sendCommand(const SendOptions& options);

}  // namespace gmr27
