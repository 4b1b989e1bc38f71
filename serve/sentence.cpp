// One sentence cut into the chunks `kouxing serve` streams (serve/sentence.h). The ARKit weights
// are solved from the posed head as the exports solve them (export/solve.h); the viseme codes and
// TalkingHead's fields are the export's (export/formats.h), cut at the chunks' edges.
#include "serve/sentence.h"

#include <samplerate.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "export/formats.h"
#include "export/shapes.h"
#include "frontend/phones.h"
#include "frontend/syllable.h"
#include "frontend/utterance.h"
#include "kouxing/error.h"

namespace kouxing::serve {

namespace {

using support::Json;

// Four decimals, as the exports write weights; kept as a double so that JSON prints it short.
double rounded(float w) { return std::round(static_cast<double>(w) * 1e4) / 1e4; }
// The same as JSON: 0 as "0", not "0.0" (most of ARKit's 52 are 0 in most frames).
Json weightJson(float w) {
  const double r = rounded(w);
  return r == 0 ? Json(0) : Json(r);
}

std::string pcmBase64(const std::int16_t* samples, std::size_t count) {
  std::string bytes(count * 2, '\0');
  for (std::size_t i = 0; i < count; ++i) {
    const auto v = static_cast<std::uint16_t>(samples[i]);
    bytes[2 * i] = static_cast<char>(v & 0xff);
    bytes[2 * i + 1] = static_cast<char>(v >> 8);
  }
  return exporting::base64(bytes);
}

}  // namespace

std::vector<std::int16_t> streamAudio(const pipeline::Performance& performance, int rate) {
  const auto& speech = performance.spoken.speech;
  if (!speech) return {};
  // The lead silence as speech::pcmBytes (the video's audio) counts it, then the speech.
  const auto lead =
      static_cast<std::size_t>(static_cast<long long>(speech->sampleRate) * performance.spoken.audioStartMs / 1000);
  std::vector<std::int16_t> audio(lead, 0);
  audio.insert(audio.end(), speech->samples.begin(), speech->samples.end());
  if (rate == 0 || rate == speech->sampleRate) return audio;
  std::vector<float> in(audio.size()),
      out(audio.size() * static_cast<std::size_t>(rate) / static_cast<std::size_t>(speech->sampleRate) + 64);
  src_short_to_float_array(audio.data(), in.data(), static_cast<int>(audio.size()));
  SRC_DATA data{};
  data.data_in = in.data();
  data.input_frames = static_cast<long>(in.size());
  data.data_out = out.data();
  data.output_frames = static_cast<long>(out.size());
  data.src_ratio = static_cast<double>(rate) / speech->sampleRate;
  if (const int error = src_simple(&data, SRC_SINC_BEST_QUALITY, 1))
    throw Error(ErrorKind::Internal, std::string("resampling the speech: ") + src_strerror(error));
  std::vector<std::int16_t> resampled(static_cast<std::size_t>(data.output_frames_gen));
  src_float_to_short_array(out.data(), resampled.data(), static_cast<int>(resampled.size()));
  return resampled;
}

SentenceStream::SentenceStream(std::string id, pipeline::Performance performance, visemes::VisemeTrack visemes,
                               const SayRequest& request, const exporting::ShapeSolver& solver)
    : id_(std::move(id)),
      performance_(std::move(performance)),
      visemes_(std::move(visemes)),
      solver_(solver),
      fps_(performance_.fps),
      chunkMs_(request.chunkMs) {
  if (performance_.spoken.speech) {
    sampleRate_ = request.sampleRate ? request.sampleRate : performance_.spoken.speech->sampleRate;
    audio_ = streamAudio(performance_, sampleRate_);
  }
  framesPerChunk_ = static_cast<std::size_t>(std::max(1L, std::lround(chunkMs_ * fps_ / 1000.0)));
  const std::size_t frames = performance_.curves.frames.size();
  chunks_ = std::max<std::size_t>(1, (frames + framesPerChunk_ - 1) / framesPerChunk_);
}

std::size_t SentenceStream::sampleAt(std::size_t frame) const {
  if (frame >= performance_.curves.frames.size()) return audio_.size();
  return std::min(pipeline::frameSample(frame, sampleRate_, fps_), audio_.size());
}

int SentenceStream::chunkStartMs(std::size_t k) const {
  return static_cast<int>(static_cast<long long>(k * framesPerChunk_) * 1000 / fps_);
}

std::string SentenceStream::start() const {
  const auto& track = performance_.spoken.track;
  Json fields;
  fields["id"] = id_;
  fields["sampleRate"] = sampleRate_;
  fields["samples"] = audio_.size();
  fields["fps"] = fps_;
  fields["frames"] = performance_.curves.frames.size();
  fields["durationMs"] = static_cast<long long>(performance_.curves.frames.size()) * 1000 / fps_;
  fields["chunkMs"] = chunkMs_;
  fields["chunks"] = chunks_;
  fields["voice"] = performance_.spoken.voice;
  Json phones = Json::array();
  for (const auto& p : track.phones) {
    Json phone;
    phone["ipa"] = p.syllable < 0 ? std::string() : std::string(frontend::ipa(p.phone));
    phone["startMs"] = p.startMs;
    phone["endMs"] = p.endMs;
    phone["syllable"] = p.syllable;
    phones.push_back(phone);
  }
  fields["phones"] = phones;
  Json syllables = Json::array();
  for (const auto& s : track.syllables)
    syllables.push_back({{"text", s.spoken.text},
                         {"pinyin", frontend::spokenPinyin(s.spoken)},
                         {"startMs", s.startMs},
                         {"endMs", s.endMs}});
  fields["syllables"] = syllables;
  return message("start", fields);
}

std::vector<float> SentenceStream::weightsAt(std::size_t frame) {
  if (frame != lastSolvedFrame_) {
    lastSolved_ = solver_.solve(performance_.curves.frames[frame]).weights;
    lastSolvedFrame_ = frame;
  }
  return lastSolved_;
}

std::string SentenceStream::chunk(std::size_t k) {
  if (k >= chunks_)
    throw Error(ErrorKind::Internal,
                "SentenceStream::chunk: chunk " + std::to_string(k) + " of " + std::to_string(chunks_));
  const std::size_t firstFrame = k * framesPerChunk_;
  const std::size_t endFrame = std::min(firstFrame + framesPerChunk_, performance_.curves.frames.size());
  const bool last = k + 1 == chunks_;
  const int startMs = chunkStartMs(k), endMs = last ? std::numeric_limits<int>::max() : chunkStartMs(k + 1);
  const std::size_t fromSample = sampleAt(firstFrame), toSample = fromSample + chunkSamples(k);

  Json fields;
  fields["id"] = id_;
  fields["seq"] = k;
  fields["startMs"] = startMs;
  fields["samples"] = toSample - fromSample;
  fields["audio"] = pcmBase64(audio_.data() + fromSample, toSample - fromSample);

  // ARKit's weights of this chunk's frames, and of the frame before it: a shape that falls to 0
  // here is still in TalkingHead's anim, so that it is set back to 0 rather than left where it was.
  const auto& names = exporting::shapeNames(exporting::ShapeSet::Arkit);
  std::vector<std::vector<float>> weights;
  std::vector<float> before(names.size(), 0.0f);
  if (firstFrame > 0) before = weightsAt(firstFrame - 1);
  for (std::size_t f = firstFrame; f < endFrame; ++f) weights.push_back(weightsAt(f));
  Json rows = Json::array();
  for (const auto& w : weights) {
    Json row = Json::array();
    for (float v : w) row.push_back(weightJson(v));
    rows.push_back(row);
  }
  fields["arkit"] = {{"frame", firstFrame}, {"weights", rows}};
  // the head's and eyes' turns, as Live Link Face's nine rotations (radians: export/formats.h)
  Json turns = Json::array();
  for (std::size_t f = firstFrame; f < endFrame; ++f) {
    Json row = Json::array();
    for (float r : exporting::liveLinkRotations(performance_.curves.frames[f])) row.push_back(weightJson(r));
    turns.push_back(row);
  }
  fields["head"] = {{"frame", firstFrame}, {"rotations", turns}};

  Json th;
  exporting::addTalkingHeadVisemes(th, visemes_, startMs, endMs);
  exporting::addTalkingHeadWords(th, performance_.spoken.track, startMs, endMs);
  Json anim;
  anim["name"] = "kouxing";
  anim["delay"] = startMs;
  Json dt = Json::array();
  // TalkingHead puts the k-th value at the sum of the first k + 1 durations (export/formats.h)
  for (std::size_t f = firstFrame; f < endFrame; ++f) dt.push_back(f == firstFrame ? 0.0 : 1000.0 / fps_);
  anim["dt"] = dt;
  Json vs = Json::object();
  for (std::size_t s = 0; s < names.size(); ++s) {
    bool moves = rounded(before[s]) != 0;
    for (const auto& w : weights) moves = moves || rounded(w[s]) != 0;
    if (!moves) continue;
    Json series = Json::array();
    for (const auto& w : weights) series.push_back(weightJson(w[s]));
    vs[std::string(names[s])] = series;
  }
  anim["vs"] = vs;
  th["anims"] = Json::array({anim});
  fields["talkinghead"] = th;
  return message("chunk", fields);
}

std::size_t SentenceStream::chunkSamples(std::size_t k) const {
  if (k >= chunks_) return 0;
  const std::size_t to = k + 1 == chunks_ ? audio_.size() : sampleAt((k + 1) * framesPerChunk_);
  return to - sampleAt(k * framesPerChunk_);
}

}  // namespace kouxing::serve
