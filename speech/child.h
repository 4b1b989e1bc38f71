// A helper program run as a bounded, supervised child process: its input written and its
// standard output and error read together (poll, so neither pipe can fill and stall it), a
// deadline on the whole run, its output capped, and its process group ended and waited for on
// every way out, including kouxing's own SIGINT, SIGTERM, SIGHUP and SIGQUIT; the child ends
// itself when kouxing dies (PR_SET_PDEATHSIG). Linux.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "kouxing/error.h"

namespace kouxing::speech {

// The child could not be run, did not finish in time, or wrote more than it may.
struct ChildError : Error {
  explicit ChildError(const std::string& message) : Error(ErrorKind::Voice, message) {}
};

struct ChildLimits {
  int deadlineMs = 10000;                  // from the start to the exit of the child
  std::size_t maxOutputBytes = 1u << 30;   // on its standard output; more ends it (ChildError)
  std::size_t maxMessageBytes = 1u << 16;  // of its standard error kept (the rest is read, dropped)
  // The whole output's size as its own beginning announces it (0 while it does not say yet);
  // more than that ends the child. It may throw to refuse what is announced.
  std::function<std::size_t(std::string_view output)> announcedBytes;
};

struct ChildResult {
  bool exited = false;  // false: ended by a signal
  int status = 0;       // its exit status, or the signal's number
  std::string output, message;
};

// Runs argv[0] with `input` on its standard input. Throws ChildError (with what happened and,
// for a deadline, how long it was) and anything announcedBytes throws, the child ended first.
ChildResult runChild(const std::vector<std::string>& argv, std::string_view input, const ChildLimits& limits);

// The deadline for a helper: `baseMs` plus `perItemMs` for each of `items`, unless the
// environment variable `variable` gives one in seconds (a decimal number above 0).
int deadlineMs(const char* variable, int baseMs, int perItemMs, std::size_t items);

}  // namespace kouxing::speech
