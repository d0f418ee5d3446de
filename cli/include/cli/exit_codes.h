#pragma once
// The exit codes of all four programs (tempus, gmr27, surfsup, perfplot), in one table. Each
// subcommand's --help ends with its rows (footerFor), and the README's table is the same rows as
// Markdown (markdownTable); a test checks both against this table.
#include <string>
#include <string_view>
#include <vector>

namespace cli {

inline constexpr int EXIT_OK = 0;
inline constexpr int EXIT_ENVIRONMENT = 1;
inline constexpr int EXIT_BAD_INPUT = 2;
// A run stopped before its picture was complete: 128 + the signal's number, the shells' own
// convention, so a stop by Escape or the window reads as the Ctrl-C it stands for.
inline constexpr int EXIT_INTERRUPTED = 130;  // Escape, the window closed, or SIGINT
inline constexpr int EXIT_TERMINATED = 143;   // SIGTERM

struct ExitRow {
  int code;
  // The subcommands that can return it, as "program subcommand" ("perfplot" has none), or "*" for
  // every one of them.
  std::vector<std::string_view> commands;
  std::string_view meaning;
};

// The table, in the order the help and the README show it.
const std::vector<ExitRow>& exitTable();

// Every subcommand of the four programs, as the table names them.
const std::vector<std::string_view>& allCommands();

// The rows that `command` ("tempus render") can return, in table order.
std::vector<const ExitRow*> rowsFor(std::string_view command);

// The --help footer of `command`: "Exit codes (the README's table, "Exit codes"):" and one line
// per row, ending with a line break.
std::string footerFor(std::string_view command);

// The README's table: a Markdown table of every row, naming the subcommands of each.
std::string markdownTable();

}  // namespace cli
