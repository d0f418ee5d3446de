// The exit codes live in one table (cli/exit_codes.h); the README and every --help are made from it.
#include <cli/exit_codes.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Standard output of `command`, with its exit status.
std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  status = ::pclose(pipe);
  return out;
}

std::string programOf(const std::string& command) {
  const std::string name = command.substr(0, command.find(' '));
  if (name == "tempus") return TEMPUS_PROGRAM;
  if (name == "gmr27") return GMR27_PROGRAM;
  if (name == "surfsup") return SURFSUP_PROGRAM;
  return PERFPLOT_PROGRAM;
}

const char* const BEGIN = "<!-- exit-codes: made from cli/src/exit_codes.cpp -->\n";
const char* const END = "<!-- exit-codes: end -->\n";

TEST(ExitCodes, TheReadmeShowsTheTable) {
  const std::string path = std::string(TEMPUS_SOURCE_DIR) + "/README.md";
  std::string readme = readFile(path);
  const std::size_t begin = readme.find(BEGIN);
  const std::size_t end = readme.find(END);
  ASSERT_NE(begin, std::string::npos) << "README.md has no line " << BEGIN;
  ASSERT_NE(end, std::string::npos) << "README.md has no line " << END;
  ASSERT_LT(begin, end);
  const std::size_t from = begin + std::string(BEGIN).size();
  const std::string copy = readme.substr(from, end - from);
  const char* update = std::getenv("TEMPUS_UPDATE_GOLDEN");
  if (update && std::string(update) == "1" && copy != cli::markdownTable()) {
    readme.replace(from, end - from, cli::markdownTable());
    std::ofstream(path, std::ios::binary) << readme;
    GTEST_SKIP() << "README.md's table rewritten from the table";
  }
  EXPECT_EQ(copy, cli::markdownTable())
      << "README.md's exit codes differ from cli/src/exit_codes.cpp; after a deliberate change, "
         "TEMPUS_UPDATE_GOLDEN=1 rewrites the README's copy";
}

TEST(ExitCodes, EveryHelpEndsWithItsRows) {
  for (std::string_view c : cli::allCommands()) {
    const std::string command(c);
    const std::string sub =
        command.find(' ') == std::string::npos ? "" : command.substr(command.find(' ') + 1);
    int status = -1;
    const std::string help =
        run("'" + programOf(command) + "' " + sub + " --help 2>/dev/null", status);
    EXPECT_EQ(status, 0) << command << " --help";
    std::string want = cli::footerFor(command);
    while (!want.empty() && want.back() == '\n') want.pop_back();
    // The help ends with the footer (CLI11 adds one line break after it).
    std::string got = help;
    while (!got.empty() && got.back() == '\n') got.pop_back();
    ASSERT_GE(got.size(), want.size()) << command;
    EXPECT_EQ(got.substr(got.size() - want.size()), want) << command << " --help:\n" << help;
  }
}

TEST(ExitCodes, EachCommandHasSuccessBadInputAndEnvironment) {
  for (std::string_view c : cli::allCommands()) {
    std::set<int> codes;
    for (const cli::ExitRow* row : cli::rowsFor(c)) codes.insert(row->code);
    EXPECT_TRUE(codes.count(cli::EXIT_OK) && codes.count(cli::EXIT_ENVIRONMENT) &&
                codes.count(cli::EXIT_BAD_INPUT))
        << c;
  }
  // Every command a row names is one of the programs' subcommands.
  const auto& all = cli::allCommands();
  for (const cli::ExitRow& row : cli::exitTable()) {
    for (std::string_view c : row.commands) {
      EXPECT_TRUE(c == "*" || std::find(all.begin(), all.end(), c) != all.end()) << c;
    }
  }
}

TEST(ExitCodes, StopsAreTheShellsSignalCodes) {
  const auto rows = cli::rowsFor("tempus render");
  std::set<int> codes;
  for (const cli::ExitRow* row : rows) codes.insert(row->code);
  EXPECT_TRUE(codes.count(130) && codes.count(143));
  codes.clear();
  for (const cli::ExitRow* row : cli::rowsFor("gmr27 serve")) codes.insert(row->code);
  EXPECT_FALSE(codes.count(130) || codes.count(143)) << "gmr27 serve exits 0 on SIGINT and SIGTERM";
}

}  // namespace
