// Every file kouxing writes goes through here: the output appears whole at its path, or the
// path keeps what it had. The rules (docs/formats.md, "Outputs"):
//  - a regular file (new or existing) is written to a temporary name in its own folder
//    (".kouxing-HOST-PID-XXXXXX": short, so any name that fits the folder fits; the host and the
//    process, so that a later run can tell an abandoned one from a running one's), synced, checked by its writer
//    (a video: media/video_writer.h), and renamed over the target only when the whole command has
//    succeeded; an existing file keeps its permissions (and, for root, its owner), and one the
//    user may not write is refused;
//  - a symbolic link is followed: the file it points to is replaced and the link stays (a link
//    to nothing is refused);
//  - a character device or FIFO (/dev/null, a terminal, a pipe) is written through; a folder,
//    block device or socket is refused;
//  - "-" is standard output; a write error there (a full disk, a closed pipe) is an error too;
//  - temporary files are removed on every way out: an error, an exception, and (in a program
//    that calls removeTemporariesOnSignals, as the kouxing CLI does) SIGINT, SIGTERM, SIGHUP,
//    SIGQUIT or SIGPIPE.
// Problems are kouxing::Error (ErrorKind::Input) naming the path and the system's reason, found when the output is
// prepared, before the work starts.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace kouxing::media {

class Output {
 public:
  // Checks the target and, for a regular file, creates the temporary file.
  explicit Output(std::string path);
  ~Output();  // not committed: the temporary file is removed
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  const std::string& path() const { return path_; }
  // Where a program writing by path (ffmpeg, libsndfile) should write: the temporary file, or
  // the special file itself.
  const std::string& writePath() const { return writePath_; }
  int fd() const { return fd_; }
  bool throughSpecialFile() const { return special_; }

  void write(std::string_view bytes);  // throws an Error with the system's reason
  void sync();                         // fsync and close: every write error shows here at the latest
  void commit();                       // sync(), then the rename over the target

 private:
  std::string path_, target_, writePath_;
  int fd_ = -1;
  bool special_ = false, stdout_ = false, synced_ = false, committed_ = false;
  int slot_ = -1;  // in the signal handler's list of temporary files
};

// The outputs of one command run, committed together when it succeeds (a failed run with two
// outputs replaces neither).
class Outputs {
 public:
  // Prepares `path` (again: the same Output); "-" is standard output.
  Output& prepare(const std::string& path);
  // Syncs and checks every output, then renames each into place.
  void commitAll();
  void abandonAll();  // removes every temporary file

 private:
  std::vector<std::unique_ptr<Output>> outputs_;
};
Outputs& outputs();  // the process's

// A folder of files that replaces the earlier set in FOLDER (say's frames): files are written
// into FOLDER/.kouxing-XXXXXX/, moved into FOLDER when the run succeeds, and earlier
// frame_NNNNN.png files that the run did not write are removed then; other files stay. The folder
// is made if missing (and removed again if the run fails and it is empty).
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& folder);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  // Writes frame_NNNNN.png, NNNNN = `index` (0, 1, 2, … in order).
  void write(std::size_t index, std::string_view bytes);
  void commit();

 private:
  std::string folder_, staging_;
  std::size_t written_ = 0;
  bool made_ = false, committed_ = false;
  int slot_ = -1;
};

// Installs handlers for SIGINT, SIGTERM, SIGHUP and SIGQUIT that stop the writer process and
// remove every temporary file before the signal ends the process, and ignores SIGPIPE. A
// program's choice (the library never changes a process's signal handling by itself).
void removeTemporariesOnSignals();

// The process writing into an output by its path (ffmpeg), or 0 when it has ended: a signal
// stops it before the temporary files are removed.
void listWriterProcess(pid_t process);
// Starts that process and lists it with the signals above held, so that none comes between its
// start and its listing (it would find no writer to stop, and the writer would make the removed
// temporary file again): `start` gets the signal mask to give the program (the caller's own) and
// returns its process id, or -1 when it could not start it.
pid_t startWriterProcess(const std::function<pid_t(const sigset_t& programMask)>& start);

// The start of this process's temporary names in a folder: ".kouxing-HOST-PID-" (HOST this
// machine's name cut to 32 of [A-Za-z0-9._], PID this process's).
std::string temporaryPrefix();

// Removes from `folder` the temporary files and folders (".kouxing-HOST-PID-…") of this host's
// processes that are gone (killed by SIGKILL, which no handler sees); those of running processes,
// and of other hosts sharing the folder (a cluster's shared disk), stay. Returns how many went.
std::size_t removeAbandonedTemporaries(const std::string& folder);

// Writes to standard output, throwing an Error("standard output: …") on a write error.
void writeStdout(std::string_view bytes);

}  // namespace kouxing::media
