// Recordings through libsndfile (speech/recording.h).
#include "speech/recording.h"

#include <sndfile.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace kouxing::speech {

namespace {

// libsndfile's failure to open, said as what is wrong with the file.
std::string openFailure(int code) {
  switch (code) {
    case SF_ERR_UNRECOGNISED_FORMAT: return "not an audio file libsndfile can read (WAV, FLAC, Ogg Vorbis, AIFF, …)";
    case SF_ERR_MALFORMED_FILE: return "its header is damaged";
    case SF_ERR_UNSUPPORTED_ENCODING: return "its audio is in an encoding libsndfile cannot decode";
    case SF_ERR_SYSTEM: return std::string("cannot read it (") + std::strerror(errno) + ")";
    default:
      // libsndfile's internal errors ("SF_INFO struct incomplete") come from headers that give
      // no sample rate, no channels or no format
      return "its header does not describe audio (no sample rate, no channels or no format)";
  }
}

std::string duration(long long ms) {
  const long long s = ms / 1000;
  if (s < 60) return std::to_string(ms) + " ms";
  return std::to_string(s / 3600) + " h " + std::to_string(s / 60 % 60) + " min " + std::to_string(s % 60) + " s";
}

struct Closer {
  void operator()(SNDFILE* f) const { sf_close(f); }
};

Speech decode(SNDFILE* opened, const SF_INFO& info) {
  const std::unique_ptr<SNDFILE, Closer> file(opened);
  // A file cut short still opens, with fewer frames: libsndfile's log says what the header promised.
  char log[4096] = {0};
  sf_command(file.get(), SFC_GET_LOG_INFO, log, sizeof log - 1);
  if (std::strstr(log, "should be")) throw RecordingError("cut short (its header promises more audio than it holds)");
  if (info.channels < 1 || info.channels > 256) throw RecordingError(std::to_string(info.channels) + " channels");
  if (info.samplerate < 8000 || info.samplerate > 96000)
    throw RecordingError("sample rate " + std::to_string(info.samplerate) +
                         " Hz, which the video's AAC encoder cannot take (8000–96000 Hz)");
  if (info.frames < 0) throw RecordingError("its length is unknown (a stream, not a file)");
  // (the length in seconds first: frames × 1000 can overflow for a header's SF_COUNT_MAX)
  const long long seconds = static_cast<long long>(info.frames) / info.samplerate;
  if (info.frames > static_cast<sf_count_t>(kMaxRecordingSeconds) * info.samplerate)
    throw RecordingError((seconds > 100LL * 3600 ? std::string("more than 100 h") : duration(seconds * 1000)) +
                         " long; kouxing takes at most 60 minutes in one run (split the recording)");
  const long long ms = static_cast<long long>(info.frames) * 1000 / info.samplerate;
  if (ms < kMinRecordingMs)
    throw RecordingError("only " + std::to_string(ms) + " ms long: too short to hold speech (at least " +
                         std::to_string(kMinRecordingMs) + " ms)");
  // Read in blocks, averaged as they come: memory for the mono samples only, and a header
  // promising more than the file holds costs nothing before it is found out.
  Speech out;
  out.sampleRate = info.samplerate;
  const auto channels = static_cast<std::size_t>(info.channels);
  std::vector<short> block(4096 * channels);
  sf_count_t total = 0;
  while (total < info.frames) {
    const sf_count_t want = std::min<sf_count_t>(4096, info.frames - total);
    const sf_count_t got = sf_readf_short(file.get(), block.data(), want);
    for (sf_count_t f = 0; f < got; ++f) {
      long sum = 0;
      for (std::size_t c = 0; c < channels; ++c) sum += block[static_cast<std::size_t>(f) * channels + c];
      out.samples.push_back(static_cast<std::int16_t>(sum / info.channels));
    }
    total += std::max<sf_count_t>(got, 0);
    if (got < want) break;
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR || total != info.frames)
    throw RecordingError("cut short or damaged (read " + std::to_string(total) + " of " + std::to_string(info.frames) +
                         " frames)");
  return out;
}

// libsndfile's virtual IO over a span of memory.
struct MemoryFile {
  std::string_view bytes;
  sf_count_t at = 0;
};
sf_count_t memoryLength(void* user) { return static_cast<sf_count_t>(static_cast<MemoryFile*>(user)->bytes.size()); }
sf_count_t memorySeek(sf_count_t offset, int whence, void* user) {
  auto* m = static_cast<MemoryFile*>(user);
  const sf_count_t size = static_cast<sf_count_t>(m->bytes.size());
  const sf_count_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? m->at : size;
  if (offset > size || offset < -size) return -1;  // also keeps base + offset from overflowing
  const sf_count_t to = base + offset;
  if (to < 0 || to > size) return -1;
  return m->at = to;
}
sf_count_t memoryRead(void* buffer, sf_count_t count, void* user) {
  auto* m = static_cast<MemoryFile*>(user);
  const sf_count_t left = static_cast<sf_count_t>(m->bytes.size()) - m->at;
  const sf_count_t n = std::max<sf_count_t>(0, std::min(count, left));
  if (n > 0) std::memcpy(buffer, m->bytes.data() + m->at, static_cast<std::size_t>(n));
  m->at += n;
  return n;
}
sf_count_t memoryWrite(const void*, sf_count_t, void*) { return 0; }
sf_count_t memoryTell(void* user) { return static_cast<MemoryFile*>(user)->at; }

}  // namespace

Speech decodeRecording(std::string_view bytes) {
  SF_VIRTUAL_IO io{memoryLength, memorySeek, memoryRead, memoryWrite, memoryTell};
  MemoryFile memory{bytes};
  SF_INFO info{};
  SNDFILE* file = sf_open_virtual(&io, SFM_READ, &info, &memory);
  if (!file) throw RecordingError(openFailure(sf_error(nullptr)));
  return decode(file, info);
}

Speech decodeRecordingFd(int fd) {
  SF_INFO info{};
  SNDFILE* file = sf_open_fd(fd, SFM_READ, &info, SF_FALSE);
  if (!file) throw RecordingError(openFailure(sf_error(nullptr)));
  return decode(file, info);
}

}  // namespace kouxing::speech
