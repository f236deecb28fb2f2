#pragma once
// The executables' answer to a bad command line (house rule): one line on stderr,
// "<program>: <what CLI11 found>", naming the option and the value, and exit code 2.
// --help (and CLI11's other zero-exit "errors") still print their text and give 0.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <string>

namespace overwatch::nodes::apps {

inline int ExitOnParseError(const CLI::App& app, const CLI::ParseError& e,
                            const std::string& program) {
  if (e.get_exit_code() == 0) return app.exit(e);
  std::string what = e.what();
  std::replace(what.begin(), what.end(), '\n', ' ');
  std::cerr << program << ": " << what << " (see --help)\n";
  return 2;
}

}  // namespace overwatch::nodes::apps
