// A speaker's recording decoded by libsndfile (Debian's libsndfile1-dev: WAV, FLAC, Ogg Vorbis,
// AIFF, …) into 16-bit mono samples (channels averaged) at its own rate, and checked before any
// work: a sample rate the video's AAC encoder takes (8–96 kHz), at least 100 ms (a voice needs
// some), at most an hour whatever the rate, and every frame its header promises. libsndfile's
// own messages are translated into what is wrong with the file.
#pragma once

#include <stdexcept>
#include <string_view>

#include "kouxing/error.h"
#include "speech/speech.h"

namespace kouxing::speech {

// What is wrong with the recording (the caller names the file).
struct RecordingError : Error {
  explicit RecordingError(const std::string& message) : Error(ErrorKind::Input, message) {}
};

inline constexpr int kMinRecordingMs = 100;
inline constexpr int kMaxRecordingSeconds = 3600;

// From the bytes of a file (a memory file for libsndfile).
Speech decodeRecording(std::string_view bytes);
// From an open regular file (read from its start; the descriptor stays open).
Speech decodeRecordingFd(int fd);

}  // namespace kouxing::speech
