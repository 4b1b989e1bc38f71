// libsndfile at the edge (media/audio_file.h).
#include "media/audio_file.h"

#include <fcntl.h>
#include <sndfile.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

#include "kouxing/error.h"
#include "speech/recording.h"

namespace kouxing::media {

speech::Speech readAudioFile(const std::string& path) {
  // Opened without blocking (a FIFO must not hang here) and read only if it is a regular file.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(ErrorKind::Input, std::string("cannot open it (") + std::strerror(errno) + ")", path);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    const char* what = S_ISDIR(st.st_mode)    ? "a folder"
                       : S_ISFIFO(st.st_mode) ? "a FIFO"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a file";
    throw Error(ErrorKind::Input, std::string(what) + ", not an audio file (a recording must be a regular file)", path);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  try {
    speech::Speech s = speech::decodeRecordingFd(fd);
    ::close(fd);
    return s;
  } catch (const speech::RecordingError& e) {
    ::close(fd);
    throw e.in(path);
  }
}

void writeWav(Output& output, int sampleRate, const std::string& pcm) {
  SF_INFO info{};
  info.samplerate = sampleRate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open_fd(output.fd(), SFM_WRITE, &info, SF_FALSE);
  if (!file) throw Error(ErrorKind::Input, std::string("cannot write (") + sf_strerror(nullptr) + ")", output.path());
  const std::vector<std::int16_t> samples = speech::pcmSamples(pcm);
  const sf_count_t written = sf_write_short(file, samples.data(), static_cast<sf_count_t>(samples.size()));
  const std::string why = sf_strerror(file);
  const bool closed = sf_close(file) == 0;
  if (written != static_cast<sf_count_t>(samples.size()) || !closed)
    throw Error(ErrorKind::Input, "cannot write (" + why + ")", output.path());
}

}  // namespace kouxing::media
