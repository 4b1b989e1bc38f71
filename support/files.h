// Reading an input whole by its path, bounded: what every edge of kouxing (the CLI, the library's
// asset loaders, the tools) reads files with, so that all refuse the same things.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <string>

namespace kouxing::support {

// The most one input may hold (a text, a table, a head's files): 16 MiB.
inline constexpr std::size_t kMaxInputBytes = 16 * 1024 * 1024;

// Reads a descriptor to its end; `name` for the messages; `sizeHint` (a regular file's size)
// reads it straight into one buffer. Throws kouxing::Error (ErrorKind::Input) naming `name`.
std::string readDescriptor(int fd, const std::string& name, std::size_t sizeHint = 0);

// What a file of this mode (stat's st_mode) is, for messages: "a file" for a regular one, else
// "a folder", "a FIFO", "a socket", "a device" or "not a regular file".
const char* kindOfFile(mode_t mode);

// The bytes of the file at `path` ("-" is standard input, named "<stdin>", read as a stream). A
// folder, a FIFO, a socket or a device (anything but a regular file: opened without blocking,
// so a FIFO with no writer does not hold it), a file that cannot be opened or one of more than
// 16 MiB is a kouxing::Error naming the path.
std::string readFile(const std::string& path);

// The lines of an input documented as a stream (batch's manifest), read as they come: a regular
// file, a pipe or a FIFO ("-" is standard input); a folder, a device or a socket is refused when
// it is opened. Bounded: a line longer than `maxLineBytes` stops the read (an Error naming the
// line), and so does a stream that sends nothing for `waitSeconds` (a FIFO with no writer, a
// producer that stalls). Memory stays that of one line, however many there are.
class InputLines {
 public:
  InputLines(const std::string& path, std::size_t maxLineBytes, double waitSeconds);
  ~InputLines();
  InputLines(const InputLines&) = delete;
  InputLines& operator=(const InputLines&) = delete;

  // The next line without its line end (a last line without one counts), or false at the end.
  bool next(std::string& line);
  std::size_t number() const { return number_; }  // of the line `next` gave, from 1
  bool isStream() const { return stream_; }       // a pipe, a FIFO or standard input

 private:
  bool fill();  // more bytes into buffer_; false at the end

  std::string name_;
  int fd_ = -1;
  bool ownFd_ = false, stream_ = false, ended_ = false;
  std::size_t maxLineBytes_;
  int waitMs_;
  std::size_t number_ = 0;
  std::string buffer_;
  std::size_t at_ = 0;  // where buffer_'s unread bytes start
};

// The folder of the program or shared library that holds this code (/proc/self/exe's folder
// for the kouxing program, that of libkouxing.so for a program linking the library): where its
// data is found, assets/ beside it in the build tree or ../share/kouxing when installed.
std::filesystem::path codeFolder();

// The installed or built file `relative` (e.g. "kouxing-speak", "share/kouxing"): beside the code
// (the build tree), else under the prefix above the code's folder (an installation: PREFIX/bin
// or PREFIX/lib, or PREFIX/lib/<multiarch>, beside PREFIX/share). Empty when neither exists.
std::filesystem::path installedPath(const std::filesystem::path& besideCode, const std::filesystem::path& underPrefix);

}  // namespace kouxing::support
