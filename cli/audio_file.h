// Audio files, read and written with libsndfile (Debian's libsndfile1-dev): a speaker's
// recording for `say --audio`, and the speech alone for `say --wav`.
#pragma once

#include <string>

#include "cli/output.h"
#include "speech/speech.h"

namespace kouxing::cli {

// The recording as 16-bit mono samples (channels averaged) at its own rate. Throws BadInput
// naming the file and libsndfile's reason for a file it cannot read (not audio, cut short), and
// for a sample rate the AAC encoder cannot take (8–96 kHz).
speech::Speech readAudioFile(const std::string& path);

// 16-bit little-endian mono samples as a WAV file into `output` (committed with the command).
void writeWav(Output& output, int sampleRate, const std::string& pcm);

}  // namespace kouxing::cli
