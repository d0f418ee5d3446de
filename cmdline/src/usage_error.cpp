#include "cmdline/usage_error.h"

#include <algorithm>
#include <cstddef>
#include <iostream>
#include <vector>

namespace cmdline {

namespace {

// The deepest subcommand the parse reached, or `app` itself.
CLI::App* reached(CLI::App& app) {
  CLI::App* current = &app;
  for (bool deeper = true; deeper;) {
    deeper = false;
    for (CLI::App* sub : current->get_subcommands({})) {
      if (sub->parsed()) {
        current = sub;
        deeper = true;
        break;
      }
    }
  }
  return current;
}

// "tempus" for the top level, "tempus render" for a subcommand.
std::string commandName(const std::string& program, const CLI::App& app, const CLI::App& command) {
  std::string out;
  for (const CLI::App* c = &command; c && c != &app; c = c->get_parent())
    out = " " + c->get_name() + out;
  return program + out;
}

// The closest of `candidates` to `word`, when it is close enough to be a slip of the fingers.
std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int bestDistance = 0;
  for (const std::string& c : candidates) {
    const int d = editDistance(word, c);
    if (best.empty() || d < bestDistance) {
      best = c;
      bestDistance = d;
    }
  }
  const int allowed = std::max(1, int(word.size()) / 3);
  return !best.empty() && bestDistance <= allowed ? best : std::string();
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string c = closest(word, candidates);
  return c.empty() ? std::string() : " (did you mean '" + c + "'?)";
}

std::vector<std::string> optionNames(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options()) {
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::vector<std::string> subcommandNames(CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::App* sub : command.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  }
  return out;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lowerFirst(std::string s) {
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z' && !(s.size() > 1 && s[1] >= 'A' && s[1] <= 'Z'))
    s[0] = char(s[0] - 'A' + 'a');
  return s;
}

}  // namespace

int editDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: Levenshtein with adjacent transpositions.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = int(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = int(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string usageError(CLI::App& app, const CLI::ParseError& e, const std::string& program) {
  CLI::App* command = reached(app);
  const std::string where =
      command == &app ? std::string() : " for '" + commandName(program, app, *command) + "'";
  // What the parse could not place says most: an unknown option or subcommand is reported before
  // anything it made CLI11 miss ("FILE is required" after "--bogus").
  std::vector<std::string> left = command->remaining();
  if (command != &app) {
    for (const std::string& s : app.remaining()) left.push_back(s);
  }
  for (const std::string& word : left) {
    if (word.size() > 1 && word[0] == '-') {
      const std::string name = word.substr(0, word.find('='));
      return "unknown option '" + name + "'" + where + didYouMean(name, optionNames(*command));
    }
  }
  if (!left.empty()) {
    const std::vector<std::string> subs = subcommandNames(*command);
    if (!subs.empty()) {
      return "unknown subcommand '" + left.front() + "'" + where + didYouMean(left.front(), subs) +
             "; expected " + join(subs);
    }
    return "unexpected argument '" + left.front() + "'" + where;
  }
  const std::string what = e.what();
  if (e.get_name() == "RequiredError") {
    if (startsWith(what, "A subcommand is required") || startsWith(what, "Subcommand required")) {
      return "a subcommand is required" + where + ": one of " + join(subcommandNames(*command));
    }
    if (endsWith(what, " is required"))
      return "missing " + what.substr(0, what.size() - 12) + where;
  }
  if (e.get_name() == "ConversionError" || e.get_name() == "ValidationError") {
    // "--threads: Value 0 not in range 1 to 512" and "Could not convert: --n = x".
    const std::size_t colon = what.find(": ");
    if (startsWith(what, "Could not convert: ")) return "invalid value: " + what.substr(19) + where;
    if (colon != std::string::npos && startsWith(what, "-")) {
      return "invalid value for " + what.substr(0, colon) + ": " +
             lowerFirst(what.substr(colon + 2)) + where;
    }
    return "invalid value: " + lowerFirst(what) + where;
  }
  return lowerFirst(what) + where;
}

int handleParseError(CLI::App& app, const CLI::ParseError& e, const std::string& program,
                     int badInputCode) {
  if (e.get_exit_code() == int(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --help-all
  std::cerr << program << ": error: " << usageError(app, e, program) << "\n"
            << "Run '" << commandName(program, app, *reached(app)) << " --help' for usage.\n";
  return badInputCode;
}

}  // namespace cmdline
