// libsndfile at the edge (cli/audio_file.h).
#include "cli/audio_file.h"

#include <sndfile.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "cli/common.h"

namespace kouxing::cli {

namespace fs = std::filesystem;

speech::Speech readAudioFile(const std::string& path) {
  if (fs::is_directory(path)) throw BadInput(path + ": a folder, not an audio file");
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (!file) throw BadInput(path + ": cannot read it as audio (" + sf_strerror(nullptr) + ")");
  // A file cut short still opens, with fewer frames: libsndfile's log says what the header promised.
  char log[4096] = {0};
  sf_command(file, SFC_GET_LOG_INFO, log, sizeof log - 1);
  if (std::string(log).find("should be") != std::string::npos) {
    sf_close(file);
    throw BadInput(path + ": cut short (its header promises more audio than the file holds)");
  }
  constexpr sf_count_t kMaxFrames = 96000LL * 3600;  // an hour at the highest rate taken
  if (info.channels < 1 || info.frames < 0 || info.frames > kMaxFrames) {
    sf_close(file);
    throw BadInput(path + ": " + (info.frames > kMaxFrames ? "longer than an hour" : "no audio channels"));
  }
  if (info.samplerate < 8000 || info.samplerate > 96000) {
    sf_close(file);
    throw BadInput(path + ": sample rate " + std::to_string(info.samplerate) +
                   " Hz, which the AAC encoder cannot take (8000–96000 Hz)");
  }
  std::vector<short> interleaved(static_cast<std::size_t>(info.frames) * static_cast<std::size_t>(info.channels));
  const sf_count_t read = sf_readf_short(file, interleaved.data(), info.frames);
  const int error = sf_error(file);
  sf_close(file);
  if (error != SF_ERR_NO_ERROR || read != info.frames)
    throw BadInput(path + ": cut short or damaged (read " + std::to_string(read) + " of " +
                   std::to_string(info.frames) + " frames)");
  speech::Speech out;
  out.sampleRate = info.samplerate;
  out.samples.resize(static_cast<std::size_t>(read));
  for (std::size_t f = 0; f < out.samples.size(); ++f) {
    long sum = 0;
    for (int c = 0; c < info.channels; ++c)
      sum += interleaved[f * static_cast<std::size_t>(info.channels) + static_cast<std::size_t>(c)];
    out.samples[f] = static_cast<std::int16_t>(sum / info.channels);
  }
  return out;
}

void writeWav(Output& output, int sampleRate, const std::string& pcm) {
  SF_INFO info{};
  info.samplerate = sampleRate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open_fd(output.fd(), SFM_WRITE, &info, SF_FALSE);
  if (!file) throw BadInput(output.path() + ": cannot write (" + sf_strerror(nullptr) + ")");
  std::vector<short> samples(pcm.size() / 2);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i] = static_cast<short>(static_cast<std::uint16_t>(static_cast<unsigned char>(pcm[2 * i]) |
                                                               (static_cast<unsigned char>(pcm[2 * i + 1]) << 8)));
  const sf_count_t written = sf_write_short(file, samples.data(), static_cast<sf_count_t>(samples.size()));
  const std::string why = sf_strerror(file);
  const bool closed = sf_close(file) == 0;
  if (written != static_cast<sf_count_t>(samples.size()) || !closed)
    throw BadInput(output.path() + ": cannot write (" + why + ")");
}

}  // namespace kouxing::cli
