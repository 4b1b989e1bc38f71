// kouxing's one error type. Every library function that cannot do what it was asked throws a
// kouxing::Error: what kind of trouble it is (which decides what a program does about it) and,
// where an input is to blame, the input's name and the 1-based line and column in it, as fields.
// what() is "INPUT:LINE:COLUMN: message" (as compilers print it) with the parts that are known.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace kouxing {

enum class ErrorKind {
  Input,     // the input (text, a table, a head, a recording, a timing file) is bad: fix it
  Argument,  // an option or argument out of its range (a frame rate of 0, an unknown voice)
  Data,      // kouxing's own data is missing or broken (an asset, OpenCC's dictionary): install it
  Voice,     // the voice was asked for and could not speak (the helper failed or was killed)
  Limit,     // more than one run takes (an image too large, hours of speech), or more than the
             // system gives (memory, file descriptors, processes): split the work, or give it more
  Internal,  // a fault of kouxing's own (an invariant broken, a library refusing what kouxing asked):
             // report it; exit status 3
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string message, std::string input = {}, int line = 0, int column = 0)
      : std::runtime_error(placed(message, input, line, column)),
        kind_(kind),
        message_(std::move(message)),
        input_(std::move(input)),
        line_(line),
        column_(column) {}

  ErrorKind kind() const noexcept { return kind_; }
  const std::string& message() const noexcept { return message_; }  // without the place
  const std::string& input() const noexcept { return input_; }      // a path, "<text>", …; empty when none
  int line() const noexcept { return line_; }                       // 1-based; 0 when not known
  int column() const noexcept { return column_; }                   // 1-based, in characters; 0 when not known

  // The same error in the input called `name` (a caller that knows which input it parsed).
  Error in(std::string name) const { return Error(kind_, message_, std::move(name), line_, column_); }

  // "INPUT:LINE:COLUMN: message", leaving out what is not known.
  static std::string placed(const std::string& message, const std::string& input, int line, int column) {
    std::string place = input;
    if (line > 0) place += (place.empty() ? "" : ":") + std::to_string(line);
    if (line > 0 && column > 0) place += ":" + std::to_string(column);
    return place.empty() ? message : place + ": " + message;
  }

 private:
  ErrorKind kind_;
  std::string message_, input_;
  int line_, column_;
};

// The exit status of a kouxing program that stops on an error of this kind (docs/formats.md's
// table, checked against this by tests/contracts_test.cpp): 2 the input, an argument, kouxing's
// data or a limit; 3 a fault of kouxing's own; 4 the voice. 0 is success, 1 kExitSomeFailed.
constexpr int exitStatusOf(ErrorKind kind) noexcept {
  switch (kind) {
    case ErrorKind::Internal: return 3;
    case ErrorKind::Voice: return 4;
    case ErrorKind::Input:
    case ErrorKind::Argument:
    case ErrorKind::Data:
    case ErrorKind::Limit: return 2;
  }
  return 3;
}
inline constexpr int kExitSomeFailed = 1;  // `check` ran and a case failed; `batch` ran and a line failed

// An invariant broken: an Internal error naming the function, the condition and what it means.
[[noreturn]] inline void assertionFailed(const char* function, const char* condition, const std::string& message) {
  throw Error(ErrorKind::Internal, std::string(function) + ": " + message + " (" + condition + " is false)");
}

}  // namespace kouxing

// Checks an invariant of kouxing's own code, in every build (the checks are cheap, and a broken
// invariant must not become a wrong picture or file): when `condition` is false, throws
// kouxing::Error of kind Internal saying the function, the message and the condition, as Magnum's
// CORRADE_ASSERT does (exit status 3: a fault to report).
#define KOUXING_ASSERT(condition, message)                                         \
  do {                                                                             \
    if (!(condition)) ::kouxing::assertionFailed(__func__, #condition, (message)); \
  } while (false)
