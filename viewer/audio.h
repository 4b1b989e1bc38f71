// The viewer's sound: a sentence's 16-bit mono samples played through SDL2's audio (Debian's
// libsdl2; SDL_AUDIODRIVER=disk writes what would be played to a file, which the tests read), and
// the clock the picture follows: how much of the sound has been heard. Without a device, nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kouxing::viewer {

class AudioOut {
 public:
  // A device for `sampleRate` samples a second played `speed` times as fast (0.5–2: the device
  // is told the samples run at rate × speed, as tape played faster: pitch moves with speed).
  // Nothing, and `whyNot` said, when SDL finds no device.
  static std::unique_ptr<AudioOut> open(int sampleRate, double speed, std::string& whyNot);
  ~AudioOut();
  AudioOut(const AudioOut&) = delete;
  AudioOut& operator=(const AudioOut&) = delete;

  // Plays `samples` from sample `from` on (the device starts when it was paused).
  void play(std::shared_ptr<const std::vector<std::int16_t>> samples, std::size_t from);
  void pause();
  // Where the listener is, in samples of the sound: those handed to the device less what is still
  // in its buffer, moved on by the time since the device last asked (so it does not stand still
  // between its requests). Past the end: the sound's length.
  double heardSamples() const;
  bool finished() const;  // the last sample has been heard
  // Every sample has gone to the device, and the device has asked again since: closing it now cuts
  // nothing off.
  bool drained() const;
  // When the device first handed over samples of what play() gave it, in steady_clock
  // microseconds (0: not yet): the first sound after an Enter.
  std::int64_t firstSoundMicros() const;
  // When the first sample that is not silence was handed over (its place in the device's buffer
  // counted in): the first sound one can hear. 0: not yet.
  std::int64_t firstAudibleMicros() const;
  int sampleRate() const;
  double speed() const;
  std::string driverName() const;

 private:
  AudioOut();
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace kouxing::viewer
