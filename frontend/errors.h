// Errors about bad input carry the place (1-based line and column, in characters) so the CLI
// can print "INPUT:LINE:COLUMN: message" and exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace kouxing {

class InputError : public std::runtime_error {
 public:
  InputError(int line, int column, const std::string& message)
      : std::runtime_error(message), line_(line), column_(column) {}
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_, column_;
};

// Data the frontend needs is missing or broken (OpenCC's dictionary): not the input's fault
// and not a bug, so the CLI says what to install (exit 2).
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kouxing
