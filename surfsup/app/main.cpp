// surfsup: checks and formats SurfsUp data files (.surf).
//
//   surfsup check FILE...             prints each file's symbol table and every diagnostic
//   surfsup format FILE...            prints each file in the canonical layout on stdout
//   surfsup format -i FILE...         rewrites each file in place in the canonical layout
//   surfsup format --check FILE...    writes nothing; names each file that would change
//   surfsup format --diff FILE...     prints a unified diff (made by diff(1)) of each change
//
// Each subcommand's --help ends with its exit codes, from the one table (cli/exit_codes.h).
#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cli/exit_codes.h>
#include <cmdline/usage_error.h>
#include <fileio/input_file.h>
#include <fileio/output_file.h>
#include <fileio/standard_output.h>
#include <tempus_version/version.h>

#include "surfsup/formatter.h"
#include "surfsup/print.h"
#include "surfsup/reader.h"

namespace {

using cli::EXIT_BAD_INPUT;
using cli::EXIT_ENVIRONMENT;

struct Status {
  bool environment = false;
  bool badInput = false;
  int code() const { return environment ? EXIT_ENVIRONMENT : badInput ? EXIT_BAD_INPUT : 0; }
};

int check(const std::vector<std::string>& files) {
  Status status;
  for (const std::string& file : files) {
    surfsup::SymbolTable table;
    surfsup::Diagnostics diagnostics;
    // A file that cannot be read has no symbol table to show: its error is all there is.
    std::error_code ec;
    const bool readable =
        std::filesystem::is_regular_file(file, ec) && std::ifstream(file, std::ios::binary).good();
    const bool ok = surfsup::load(file, table, diagnostics);
    if (!readable) {
      std::cerr << diagnostics.str();
      status.badInput = true;
      continue;
    }
    if (files.size() > 1) std::cout << "== " << file << "\n";
    surfsup::printSymbolTable(table, std::cout);
    std::cout.flush();
    std::cerr << diagnostics.str();
    if (!ok) {
      std::cerr << file << ": " << diagnostics.errorCount()
                << (diagnostics.errorCount() == 1 ? " error\n" : " errors\n");
      status.badInput = true;
    }
  }
  return status.code();
}

// Writes `text` over `path` the one way every output is written (fileio): a symlink, hard links,
// the owner and the mode stay as they were, a file of another user is refused, and on any failure
// the file is left as it was.
bool rewrite(const std::string& path, const std::string& text, std::string& error) {
  std::unique_ptr<fileio::OutputFile> out = fileio::OutputFile::create(path, error);
  if (!out) return false;
  out->write(text);  // a failed write is reported by commit()
  return out->commit(error);
}

// Prints a unified diff of `original` (the file `path`) against `formatted`, made by diff(1):
// the file is its first input and the formatted text, through a pipe, its second. False with
// `error` when diff cannot be run or fails (its exit status 2).
bool printDiff(const std::string& path, const std::string& formatted, std::string& error) {
  std::cout.flush();
  int pipeEnds[2];
  if (pipe(pipeEnds) != 0) {
    error = std::string("cannot run diff: ") + std::strerror(errno);
    return false;
  }
  const std::string oldLabel = path, newLabel = path + " (formatted)";
  const pid_t child = fork();
  if (child < 0) {
    error = std::string("cannot run diff: ") + std::strerror(errno);
    close(pipeEnds[0]);
    close(pipeEnds[1]);
    return false;
  }
  if (child == 0) {
    dup2(pipeEnds[0], STDIN_FILENO);
    close(pipeEnds[0]);
    close(pipeEnds[1]);
    execlp("diff", "diff", "-u", "--label", oldLabel.c_str(), "--label", newLabel.c_str(), "--",
           path.c_str(), "-", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipeEnds[0]);
  std::signal(SIGPIPE, SIG_IGN);
  const char* p = formatted.data();
  std::size_t left = formatted.size();
  while (left > 0) {
    const ssize_t n = ::write(pipeEnds[1], p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    p += n;
    left -= std::size_t(n);
  }
  close(pipeEnds[1]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {}
  if (!WIFEXITED(status) || WEXITSTATUS(status) > 1) {
    error = WIFEXITED(status) && WEXITSTATUS(status) == 127
                ? "cannot run diff: diff(1) is not installed"
                : "diff(1) failed";
    return false;
  }
  return true;
}

enum class FormatMode { Print, InPlace, Check, Diff };

int format(const std::vector<std::string>& files, FormatMode mode) {
  Status status;
  for (const std::string& file : files) {
    fileio::InputText input =
        fileio::readInputFile(file, surfsup::MAX_FILE_BYTES, "the limit of a scene file");
    if (input.status != fileio::InputStatus::Ok) {
      std::cerr << file << ": error: " << input.error << "\n";
      (input.status == fileio::InputStatus::BadInput ? status.badInput : status.environment) = true;
      continue;
    }
    const std::string original = std::move(input.text);
    surfsup::Diagnostics diagnostics;
    const std::optional<std::string> formatted = surfsup::formatText(file, original, diagnostics);
    // The whole scene must read without error too: a file with errors is never formatted.
    if (formatted) {
      surfsup::SymbolTable table;
      surfsup::load(file, table, diagnostics);
    }
    std::cerr << diagnostics.str();
    if (!formatted || diagnostics.hasErrors()) {
      std::cerr << file << ": not formatted: the file has errors\n";
      status.badInput = true;
      continue;
    }
    if (mode == FormatMode::Print) {
      std::cout << *formatted;
      continue;
    }
    if (*formatted == original) continue;
    std::string error;
    switch (mode) {
      case FormatMode::Check:
        std::cout << file << ": would be reformatted\n";
        status.badInput = true;
        break;
      case FormatMode::Diff:
        if (!printDiff(file, *formatted, error)) {
          std::cerr << "surfsup: error: " << error << "\n";
          status.environment = true;
        }
        break;
      case FormatMode::InPlace:
        if (!rewrite(file, *formatted, error)) {
          std::cerr << file << ": error: " << error << "; the file was not changed\n";
          status.environment = true;
          break;
        }
        std::cout << file << ": reformatted\n";
        break;
      case FormatMode::Print: break;
    }
  }
  return status.code();
}

}  // namespace

int main(int argc, char** argv) {
  fileio::checkStandardOutputAtExit("surfsup: error: ");
  CLI::App app{"surfsup: checks and formats SurfsUp data files (.surf)"};
  app.footer("Grammar: docs/surfsup-format.md. Each subcommand's --help lists its exit codes.");
  app.set_version_flag("--version", tempus_version::line("surfsup"));
  app.require_subcommand(1);

  std::vector<std::string> checkFiles;
  CLI::App* checkCommand =
      app.add_subcommand("check",
                         "Read each file with its includes; print the symbol table "
                         "(objects, statistics, validation) and every diagnostic");
  checkCommand->add_option("FILE", checkFiles, "data files to check")->required();
  checkCommand->footer(cli::footerFor("surfsup check"));

  std::vector<std::string> formatFiles;
  bool inPlace = false, checkOnly = false, diff = false;
  CLI::App* formatCommand = app.add_subcommand(
      "format",
      "Print each file in the canonical layout on standard output (comments, includes "
      "and statement order kept); a file with errors is not formatted");
  formatCommand->add_option("FILE", formatFiles, "data files to format")->required();
  CLI::Option* inPlaceFlag = formatCommand->add_flag(
      "-i,--in-place", inPlace, "Rewrite each file that would change, in place");
  CLI::Option* checkFlag = formatCommand->add_flag(
      "--check", checkOnly, "Write nothing; report each file that would change (exit 2 if any)");
  CLI::Option* diffFlag = formatCommand->add_flag(
      "--diff", diff,
      "Write nothing; print a unified diff (made by diff(1)) of each file that would change");
  inPlaceFlag->excludes(checkFlag)->excludes(diffFlag);
  checkFlag->excludes(diffFlag);
  formatCommand->footer(cli::footerFor("surfsup format"));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cmdline::handleParseError(app, e, "surfsup", EXIT_BAD_INPUT);
  }
  try {
    if (*checkCommand) return check(checkFiles);
    const FormatMode mode = inPlace     ? FormatMode::InPlace
                            : checkOnly ? FormatMode::Check
                            : diff      ? FormatMode::Diff
                                        : FormatMode::Print;
    return format(formatFiles, mode);
  } catch (const std::exception& e) {
    std::cerr << "surfsup: error: " << e.what() << "\n";
    return EXIT_ENVIRONMENT;
  }
}
