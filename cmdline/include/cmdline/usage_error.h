#pragma once
// One voice for command-line errors. CLI11 reports a usage error in its own words ("A subcommand
// is required" for an unknown subcommand, "FILE is required" when an unknown option came first);
// usageError() says what was wrong in the programs' form, naming the program, the word the user
// typed and, when one is close, what they probably meant:
//
//   tempus: error: unknown subcommand 'rendr' (did you mean 'render'?)
//   surfsup: error: unknown option '--bogus' for 'surfsup check'
//   gmr27: error: missing FILE for 'gmr27 disasm'
//   tempus: error: invalid value for --threads: ...
#include <string>

#include <CLI/CLI.hpp>

namespace cmdline {

// The message (without "program: error: ") for the error `e` that `app.parse()` threw. `app` is
// the program's top-level App, looked at after the failed parse for what was left over;
// `program` its name ("tempus").
std::string usageError(CLI::App& app, const CLI::ParseError& e, const std::string& program);

// Handles what app.parse() threw: help is printed on stdout and gives 0; any other error is
// printed on stderr as "PROGRAM: error: MESSAGE" followed by "Run 'PROGRAM --help' for usage.",
// and gives `badInputCode`.
int handleParseError(CLI::App& app, const CLI::ParseError& e, const std::string& program,
                     int badInputCode);

// The edit distance between two words (insertions, deletions, substitutions, transpositions).
int editDistance(const std::string& a, const std::string& b);

}  // namespace cmdline
