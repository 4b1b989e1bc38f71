// The frontend's errors, both kouxing::Error (include/kouxing/error.h): bad input with its line
// and column (in characters), and missing data. The caller that knows the input's name adds it
// with Error::in(name).
#pragma once

#include <string>

#include "kouxing/error.h"

namespace kouxing {

class InputError : public Error {
 public:
  InputError(int line, int column, const std::string& message) : Error(ErrorKind::Input, message, {}, line, column) {}
};

// Data the frontend needs is missing or broken (OpenCC's dictionary): not the input's fault
// and not a bug, so the CLI says what to install (exit 2).
class DataError : public Error {
 public:
  explicit DataError(const std::string& message) : Error(ErrorKind::Data, message) {}
};

}  // namespace kouxing
