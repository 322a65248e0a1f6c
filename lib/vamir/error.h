#pragma once
// Exceptions thrown by vamir. Library code never terminates the application: it throws one of
// these, with a full sentence naming what was wrong and where, and the CLI maps them to exit codes.
#include <stdexcept>
#include <string>
#include <vector>

namespace vamir {

/// Bad input data: a malformed or truncated file, fractions that break a rule, absurd sizes.
/// The CLI exits with code 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A bad parameter value or unknown name given by the caller. The CLI exits with code 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A run stopped because its caller asked it to (a cancellation flag was set). Nothing was
/// written. The CLI exits with code 130, as a shell does for Ctrl-C.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("interrupted") {}
};

/// `items` joined by ", ", for the lists of known names in messages.
inline std::string comma_list(const std::vector<std::string>& items) {
  std::string list;
  for (const std::string& item : items) list += (list.empty() ? "" : ", ") + item;
  return list;
}

}  // namespace vamir
