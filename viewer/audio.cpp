#include "viewer/audio.h"

#include <SDL.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>

namespace kouxing::viewer {
namespace {

std::int64_t steadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

struct AudioOut::State {
  SDL_AudioDeviceID device = 0;
  int sampleRate = 0, deviceRate = 0, bufferSamples = 0;
  double speed = 1;
  std::mutex mutex;  // guards samples and position against the device's thread
  std::shared_ptr<const std::vector<std::int16_t>> samples;
  std::size_t position = 0;  // the next sample handed over
  std::int64_t lastRequestMicros = 0;
  std::atomic<std::int64_t> firstSound{0}, firstAudible{0};
  bool playing = false;
};

AudioOut::AudioOut() : state_(std::make_unique<State>()) {}

std::unique_ptr<AudioOut> AudioOut::open(int sampleRate, double speed, std::string& whyNot) {
  if (!SDL_WasInit(SDL_INIT_AUDIO) && SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    whyNot = std::string("SDL audio did not start: ") + SDL_GetError();
    return nullptr;
  }
  std::unique_ptr<AudioOut> out(new AudioOut());
  State& s = *out->state_;
  s.sampleRate = sampleRate;
  s.speed = speed;
  s.deviceRate = static_cast<int>(sampleRate * speed + 0.5);
  SDL_AudioSpec want{}, have{};
  want.freq = s.deviceRate;
  want.format = AUDIO_S16SYS;
  want.channels = 1;
  want.samples = 512;  // 32 ms at 16 kHz: the picture's clock is at most this far ahead
  want.userdata = &s;
  want.callback = [](void* user, Uint8* stream, int bytes) {
    auto& st = *static_cast<State*>(user);
    std::lock_guard lock(st.mutex);
    auto* out16 = reinterpret_cast<std::int16_t*>(stream);
    const auto wanted = static_cast<std::size_t>(bytes) / sizeof(std::int16_t);
    std::size_t copied = 0;
    if (st.samples && st.playing && st.position < st.samples->size()) {
      copied = std::min(wanted, st.samples->size() - st.position);
      std::memcpy(out16, st.samples->data() + st.position, copied * sizeof(std::int16_t));
      if (copied > 0 && st.firstSound.load() == 0) st.firstSound = steadyMicros();
      if (st.firstAudible.load() == 0) {
        const auto* begin = out16;
        const auto* sound = std::find_if(begin, begin + copied, [](std::int16_t v) { return v != 0; });
        if (sound != begin + copied)
          st.firstAudible = steadyMicros() + static_cast<std::int64_t>((sound - begin) * 1e6 / st.deviceRate);
      }
    }
    std::fill(out16 + copied, out16 + wanted, std::int16_t{0});
    if (st.playing) st.position += wanted;  // past the end too: silence is heard as time going on
    st.lastRequestMicros = steadyMicros();
  };
  // The format as asked: SDL converts to the device's.
  s.device = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
  if (s.device == 0) {
    whyNot = std::string("no audio device (") + SDL_GetError() + ")";
    return nullptr;
  }
  s.bufferSamples = have.samples;
  return out;
}

AudioOut::~AudioOut() {
  if (state_->device) SDL_CloseAudioDevice(state_->device);
}

void AudioOut::play(std::shared_ptr<const std::vector<std::int16_t>> samples, std::size_t from) {
  State& s = *state_;
  {
    std::lock_guard lock(s.mutex);
    if (samples != s.samples) s.firstSound = 0, s.firstAudible = 0;
    s.samples = std::move(samples);
    s.position = from;
    s.playing = true;
    s.lastRequestMicros = 0;
  }
  SDL_PauseAudioDevice(s.device, 0);
}

void AudioOut::pause() {
  State& s = *state_;
  SDL_PauseAudioDevice(s.device, 1);
  std::lock_guard lock(s.mutex);
  s.playing = false;
}

double AudioOut::heardSamples() const {
  State& s = *state_;
  std::lock_guard lock(s.mutex);
  const std::size_t length = s.samples ? s.samples->size() : 0;
  double heard = static_cast<double>(s.position) - s.bufferSamples;
  if (s.playing && s.lastRequestMicros > 0) {
    const double since = static_cast<double>(steadyMicros() - s.lastRequestMicros) * 1e-6 * s.deviceRate;
    heard += std::min(since, static_cast<double>(s.bufferSamples));
  }
  // before the first request the device has played nothing of it
  if (s.lastRequestMicros == 0) heard = static_cast<double>(s.position);
  return std::clamp(heard, 0.0, static_cast<double>(length));
}

bool AudioOut::finished() const {
  std::size_t length = 0;
  {
    std::lock_guard lock(state_->mutex);
    if (!state_->samples) return false;
    length = state_->samples->size();
  }
  return heardSamples() >= static_cast<double>(length);
}
bool AudioOut::drained() const {
  std::lock_guard lock(state_->mutex);
  return state_->samples &&
         state_->position >= state_->samples->size() + static_cast<std::size_t>(state_->bufferSamples);
}

std::int64_t AudioOut::firstSoundMicros() const { return state_->firstSound.load(); }
std::int64_t AudioOut::firstAudibleMicros() const { return state_->firstAudible.load(); }
int AudioOut::sampleRate() const { return state_->sampleRate; }
double AudioOut::speed() const { return state_->speed; }
std::string AudioOut::driverName() const {
  const char* name = SDL_GetCurrentAudioDriver();
  return name ? name : "";
}

}  // namespace kouxing::viewer
