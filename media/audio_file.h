// Audio files, read and written with libsndfile (Debian's libsndfile1-dev): a speaker's
// recording for `say --audio`, and the speech alone for `say --wav`.
#pragma once

#include <string>

#include "media/output.h"
#include "speech/speech.h"

namespace kouxing::media {

// The recording as 16-bit mono samples (channels averaged) at its own rate (speech/recording.h).
// Throws kouxing::Error (ErrorKind::Input) naming the file and what is wrong: not a regular file (a FIFO, device or
// folder is refused at once, never opened for reading), not audio, cut short, a sample rate the AAC encoder cannot
// take, shorter than 100 ms or longer than an hour.
speech::Speech readAudioFile(const std::string& path);

// 16-bit little-endian mono samples as a WAV file into `output` (committed with the command).
void writeWav(Output& output, int sampleRate, const std::string& pcm);

}  // namespace kouxing::media
