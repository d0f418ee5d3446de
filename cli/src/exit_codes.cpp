#include <cli/exit_codes.h>

#include <algorithm>
#include <cstdio>

namespace cli {

const std::vector<ExitRow>& exitTable() {
  static const std::vector<ExitRow> table = {
      {EXIT_OK, {"*"}, "success"},
      {EXIT_OK,
       {"gmr27 serve"},
       "stopped by SIGINT, SIGTERM or its window: the -o file written, the socket removed"},
      {EXIT_OK,
       {"tempus render", "tempus reproduce", "gmr27 replay"},
       "the window closed (Escape, or closed) after the picture was complete"},
      {EXIT_ENVIRONMENT,
       {"*"},
       "the environment failed: a file could not be read or written (no partial file is left), "
       "a library failed"},
      {EXIT_ENVIRONMENT,
       {"tempus render", "gmr27 serve", "gmr27 send"},
       "the link failed: no server at the socket, a busy device, a server that went away"},
      {EXIT_ENVIRONMENT,
       {"gmr27 serve"},
       "the socket cannot be made (a server already listens there, the path is not a socket or not "
       "this user's, the mode or group cannot be set), or the -o file cannot be written (checked "
       "at the start, and when stopped)"},
      {EXIT_ENVIRONMENT,
       {"surfsup check", "surfsup format"},
       "also when one file had errors and another could not be read or written: 1 before 2"},
      {EXIT_BAD_INPUT,
       {"*"},
       "bad input: usage, or a file with errors, each named as file:line:col or by word offset; "
       "nothing is written"},
      {EXIT_BAD_INPUT,
       {"tempus render", "tempus reproduce"},
       "a scene the device cannot take: an unknown --config, --lut or --device, or an image the "
       "device cannot hold"},
      {EXIT_BAD_INPUT,
       {"gmr27 run", "gmr27 replay"},
       "a failed .expect check, a strict-mode event, or nothing to do (no -o, --check, --events "
       "or --window)"},
      {EXIT_BAD_INPUT, {"gmr27 serve"}, "a bad --mode or --group, or an unknown --config"},
      {EXIT_BAD_INPUT,
       {"surfsup format"},
       "with --check: a file that is not in the canonical layout"},
      {EXIT_INTERRUPTED,
       {"tempus render", "tempus reproduce", "gmr27 replay"},
       "stopped by Escape, closing the window or SIGINT before the picture was complete; nothing "
       "of "
       "it written (finished figures of reproduce are kept)"},
      {EXIT_TERMINATED,
       {"tempus render", "tempus reproduce", "gmr27 replay"},
       "stopped by SIGTERM, as 130"},
  };
  return table;
}

const std::vector<std::string_view>& allCommands() {
  static const std::vector<std::string_view> commands = {
      "tempus render", "tempus reproduce", "tempus points", "tempus inspect", "gmr27 run",
      "gmr27 asm",     "gmr27 disasm",     "gmr27 replay",  "gmr27 serve",    "gmr27 send",
      "surfsup check", "surfsup format",   "perfplot",
  };
  return commands;
}

std::vector<const ExitRow*> rowsFor(std::string_view command) {
  std::vector<const ExitRow*> rows;
  for (const ExitRow& row : exitTable()) {
    const bool all = row.commands.size() == 1 && row.commands.front() == "*";
    if (all || std::find(row.commands.begin(), row.commands.end(), command) != row.commands.end()) {
      rows.push_back(&row);
    }
  }
  return rows;
}

std::string footerFor(std::string_view command) {
  std::string out = "Exit codes (the README's table, \"Exit codes\"):";
  for (const ExitRow* row : rowsFor(command)) {
    char code[16];
    std::snprintf(code, sizeof code, "\n  %-4d ", row->code);
    out += code;
    out += row->meaning;
  }
  return out + "\n";
}

std::string markdownTable() {
  std::string out = "| code | returned by | meaning |\n|---|---|---|\n";
  for (const ExitRow& row : exitTable()) {
    std::string who;
    for (std::string_view c : row.commands) {
      if (!who.empty()) who += ", ";
      who += c == "*" ? std::string("every program") : "`" + std::string(c) + "`";
    }
    out +=
        "| " + std::to_string(row.code) + " | " + who + " | " + std::string(row.meaning) + " |\n";
  }
  return out;
}

}  // namespace cli
