// surfsup: checks and formats SurfsUp data files (.surf).
//
//   surfsup check FILE...            prints each file's symbol table and every diagnostic
//   surfsup format [--check] FILE... rewrites each file in the canonical layout
//
// Each subcommand's --help ends with its exit codes, from the one table (cli/exit_codes.h).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <cli/exit_codes.h>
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
    const bool ok = surfsup::load(file, table, diagnostics);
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

int format(const std::vector<std::string>& files, bool checkOnly) {
  Status status;
  for (const std::string& file : files) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      std::cerr << file << ": error: no such file (or not a regular file)\n";
      status.badInput = true;
      continue;
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (!in) {
      std::cerr << file << ": error: cannot read: " << std::strerror(errno) << "\n";
      status.environment = true;
      continue;
    }
    const std::string original = buffer.str();
    surfsup::Diagnostics diagnostics;
    const std::optional<std::string> formatted =
        surfsup::formatText(file, original, diagnostics);
    // The whole scene must read without error too: a file with errors is never rewritten.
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
    if (*formatted == original) continue;
    if (checkOnly) {
      std::cout << file << ": would be reformatted\n";
      status.badInput = true;
      continue;
    }
    std::string error;
    if (!rewrite(file, *formatted, error)) {
      std::cerr << file << ": error: " << error << "; the file was not changed\n";
      status.environment = true;
      continue;
    }
    std::cout << file << ": reformatted\n";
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
      app.add_subcommand("check", "Read each file with its includes; print the symbol table "
                                  "(objects, statistics, validation) and every diagnostic");
  checkCommand->add_option("FILE", checkFiles, "data files to check")->required();
  checkCommand->footer(cli::footerFor("surfsup check"));

  std::vector<std::string> formatFiles;
  bool checkOnly = false;
  CLI::App* formatCommand = app.add_subcommand(
      "format", "Rewrite each file in place in the canonical layout (comments, includes and "
                "statement order kept); a file with errors is left as it is");
  formatCommand->add_option("FILE", formatFiles, "data files to format")->required();
  formatCommand->add_flag("--check", checkOnly,
                          "Write nothing; report each file that would change (exit 2 if any)");
  formatCommand->footer(cli::footerFor("surfsup format"));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return EXIT_BAD_INPUT;
  }
  try {
    if (*checkCommand) return check(checkFiles);
    return format(formatFiles, checkOnly);
  } catch (const std::exception& e) {
    std::cerr << "surfsup: error: " << e.what() << "\n";
    return EXIT_ENVIRONMENT;
  }
}
