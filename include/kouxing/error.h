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

}  // namespace kouxing
