// Parsing kouxing-speak's output and following its timing (speech/speech.h).
#include "speech/speech.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "speech/align.h"

namespace kouxing::speech {
namespace {

// The next line of `text` from `at` (without its newline); false at the end.
bool nextLine(std::string_view text, std::size_t& at, std::string_view& line) {
  if (at >= text.size()) return false;
  const std::size_t end = text.find('\n', at);
  if (end == std::string_view::npos) throw SpeechError("the helper's output ends inside a line");
  line = text.substr(at, end - at);
  at = end + 1;
  return true;
}

long long number(std::string_view s, int lineNumber, long long lo, long long hi) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || value < lo || value > hi)
    throw SpeechError("line " + std::to_string(lineNumber) + " of the helper's output: '" +
                      std::string(s.substr(0, 40)) + "' is not a number from " + std::to_string(lo) + " to " +
                      std::to_string(hi));
  return value;
}

}  // namespace

int Speech::durationMs() const {
  return sampleRate > 0 ? static_cast<int>(static_cast<long long>(samples.size()) * 1000 / sampleRate) : 0;
}

Speech parseSpeech(std::string_view text) {
  Speech speech;
  std::size_t at = 0;
  std::string_view line;
  int lineNumber = 0;
  auto need = [&](const char* what) {
    if (!nextLine(text, at, line)) throw SpeechError(std::string("the helper's output ends before ") + what);
    ++lineNumber;
  };
  need("its header");
  if (line != "kouxing-speak 1") throw SpeechError("the helper's output does not start with 'kouxing-speak 1'");
  need("its sample rate");
  if (!line.starts_with("rate ")) throw SpeechError("line 2 of the helper's output is not 'rate HZ'");
  speech.sampleRate = static_cast<int>(number(line.substr(5), lineNumber, 8000, 192000));
  constexpr long long kMaxMs = 24LL * 3600 * 1000;
  while (true) {
    need("its samples");
    if (line.starts_with("samples ")) {
      const long long count = number(line.substr(8), lineNumber, 0, 1LL << 31);
      if (text.size() - at != static_cast<std::size_t>(count) * 2)
        throw SpeechError("the helper announced " + std::to_string(count) + " samples but sent " +
                          std::to_string((text.size() - at) / 2));
      speech.samples.resize(static_cast<std::size_t>(count));
      for (std::size_t i = 0; i < speech.samples.size(); ++i) {
        const auto lo = static_cast<unsigned char>(text[at + 2 * i]),
                   hi = static_cast<unsigned char>(text[at + 2 * i + 1]);
        speech.samples[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
      }
      break;
    }
    // event MS KIND NAME
    if (!line.starts_with("event "))
      throw SpeechError("line " + std::to_string(lineNumber) + " of the helper's output is not an event");
    std::string_view rest = line.substr(6);
    const std::size_t s1 = rest.find(' '), s2 = s1 == std::string_view::npos ? s1 : rest.find(' ', s1 + 1);
    if (s2 == std::string_view::npos)
      throw SpeechError("line " + std::to_string(lineNumber) + ": an event needs a time, a kind and a name");
    SpeechEvent e;
    e.ms = static_cast<int>(number(rest.substr(0, s1), lineNumber, 0, kMaxMs));
    const std::string_view kind = rest.substr(s1 + 1, s2 - s1 - 1);
    e.kind = kind == "phoneme" ? SpeechEvent::Kind::Phoneme
             : kind == "word"  ? SpeechEvent::Kind::Word
             : kind == "end"   ? SpeechEvent::Kind::End
                               : throw SpeechError("line " + std::to_string(lineNumber) + ": unknown event kind");
    e.name = std::string(rest.substr(s2 + 1));
    if (!speech.events.empty() && e.ms < speech.events.back().ms)
      throw SpeechError("line " + std::to_string(lineNumber) + ": events go back in time");
    speech.events.push_back(std::move(e));
  }
  return speech;
}

namespace {

// A stop's closure where the voice gives none (after a pause, where its silence is the pause's).
constexpr int kClosureAfterPauseMs = 60;

bool isStop(const frontend::TimedPhone& p) {
  const frontend::PhoneClass kind = frontend::phoneClass(p.phone, p.role);
  return p.role == frontend::PhoneRole::Initial &&
         (kind == frontend::PhoneClass::UnaspiratedStop || kind == frontend::PhoneClass::AspiratedStop);
}

}  // namespace

frontend::PhoneTrack followSpeech(const frontend::PhoneTrack& track, const Alignment& alignment, int speechMs,
                                  int leadMs, int tailMs) {
  const std::vector<AlignedSyllable>& spoken = alignment.syllables;
  if (spoken.size() != track.syllables.size())
    throw SpeechError("the alignment has " + std::to_string(spoken.size()) + " syllables for the track's " +
                      std::to_string(track.syllables.size()));
  frontend::PhoneTrack out = track;
  if (spoken.empty()) return out;
  for (std::size_t i = 0; i < spoken.size(); ++i) {
    out.syllables[i].startMs = leadMs + spoken[i].startMs;
    out.syllables[i].endMs = leadMs + spoken[i].endMs;
  }
  // Each syllable's phones: the initial to the end of espeak-ng's first phoneme, the others
  // sharing the rest by their old durations.
  std::vector<std::vector<std::size_t>> phonesOf(spoken.size());
  for (std::size_t p = 0; p < track.phones.size(); ++p)
    if (const int s = track.phones[p].syllable; s >= 0 && static_cast<std::size_t>(s) < spoken.size())
      phonesOf[static_cast<std::size_t>(s)].push_back(p);
  for (std::size_t i = 0; i < spoken.size(); ++i) {
    const std::vector<std::size_t>& phones = phonesOf[i];
    if (phones.empty()) continue;
    const int start = out.syllables[i].startMs, end = out.syllables[i].endMs;
    std::size_t first = 0;
    int restStart = start;
    const bool initial =
        track.phones[phones[0]].role == frontend::PhoneRole::Initial && phones.size() > 1 && spoken[i].phonemes >= 2;
    if (initial && isStop(track.phones[phones[0]])) {
      // espeak-ng's stop phoneme begins with the burst and runs on through the voice onset (an
      // aspirated stop's aspiration): the stop's phone is its closure, ending at the burst (where
      // the lips of b and p part), and what follows the burst is the vowel's onset. The closure is
      // the silence before it (below); after a pause it takes kClosureAfterPauseMs of the pause.
      out.phones[phones[0]].startMs = std::max(0, start - kClosureAfterPauseMs);
      out.phones[phones[0]].endMs = start;
      first = 1;
    } else if (initial) {
      restStart = leadMs + spoken[i].firstPhonemeEndMs;
      out.phones[phones[0]].startMs = start;
      out.phones[phones[0]].endMs = restStart;
      first = 1;
    }
    double total = 0;
    for (std::size_t k = first; k < phones.size(); ++k)
      total += track.phones[phones[k]].endMs - track.phones[phones[k]].startMs;
    double acc = 0;
    for (std::size_t k = first; k < phones.size(); ++k) {
      auto& p = out.phones[phones[k]];
      const double share = total > 0 ? (track.phones[phones[k]].endMs - track.phones[phones[k]].startMs) / total
                                     : 1.0 / static_cast<double>(phones.size() - first);
      p.startMs = restStart + static_cast<int>(std::lround(acc * (end - restStart)));
      acc += share;
      p.endMs = k + 1 == phones.size() ? end : restStart + static_cast<int>(std::lround(acc * (end - restStart)));
    }
  }
  // Pauses fill the gaps; a gap with no pause goes to the phone before it, or to the stop or
  // affricate after it, whose silent closure it is. The first phone (the leading silence) starts
  // at 0 and the last ends tailMs after the speech.
  for (std::size_t p = 0; p < out.phones.size(); ++p) {
    auto& phone = out.phones[p];
    if (phone.syllable < 0) {
      phone.startMs = p == 0 ? 0 : out.phones[p - 1].endMs;
      int next = -1;
      for (std::size_t q = p + 1; q < out.phones.size() && next < 0; ++q)
        if (out.phones[q].syllable >= 0) next = out.phones[q].startMs;
      phone.endMs = next >= 0 ? std::max(next, phone.startMs) : leadMs + speechMs + tailMs;
    } else if (p > 0 && phone.startMs > out.phones[p - 1].endMs) {
      const frontend::PhoneClass kind = frontend::phoneClass(phone.phone, phone.role);
      if (phone.role == frontend::PhoneRole::Initial && kind >= frontend::PhoneClass::UnaspiratedStop &&
          kind <= frontend::PhoneClass::AspiratedAffricate) {
        phone.startMs = out.phones[p - 1].endMs;
      } else {
        out.phones[p - 1].endMs = phone.startMs;
      }
    } else if (p > 0 && phone.startMs < out.phones[p - 1].endMs) {
      phone.startMs = out.phones[p - 1].endMs;
      phone.endMs = std::max(phone.endMs, phone.startMs);
    }
  }
  if (!out.phones.empty() && out.phones.back().syllable >= 0)
    out.phones.back().endMs = std::max(out.phones.back().endMs, leadMs + speechMs + tailMs);
  // Each syllable spans its phones, so that the syllables and the phones tile alike.
  for (std::size_t i = 0; i < spoken.size(); ++i)
    if (!phonesOf[i].empty()) {
      out.syllables[i].startMs = out.phones[phonesOf[i].front()].startMs;
      out.syllables[i].endMs = out.phones[phonesOf[i].back()].endMs;
    }
  return out;
}

frontend::PhoneTrack stretchTrack(const frontend::PhoneTrack& track, int totalMs) {
  frontend::PhoneTrack out = track;
  const int from = track.durationMs();
  if (from <= 0 || totalMs <= 0) return out;
  auto scale = [&](int t) { return static_cast<int>(static_cast<long long>(t) * totalMs / from); };
  for (auto& p : out.phones) p.startMs = scale(p.startMs), p.endMs = scale(p.endMs);
  for (auto& s : out.syllables) s.startMs = scale(s.startMs), s.endMs = scale(s.endMs);
  return out;
}

std::vector<std::int16_t> pcmSamples(std::string_view pcm) {
  std::vector<std::int16_t> samples(pcm.size() / 2);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<unsigned char>(pcm[2 * i]) |
                                                                      static_cast<unsigned char>(pcm[2 * i + 1]) << 8));
  return samples;
}

std::string pcmBytes(const Speech& speech, int leadMs, int totalMs) {
  const auto rate = static_cast<long long>(speech.sampleRate);
  const auto lead = static_cast<std::size_t>(rate * leadMs / 1000),
             total = static_cast<std::size_t>(rate * totalMs / 1000);
  std::string out(std::max(total, lead + speech.samples.size()) * 2, '\0');
  for (std::size_t i = 0; i < speech.samples.size(); ++i) {
    const auto v = static_cast<std::uint16_t>(speech.samples[i]);
    out[(lead + i) * 2] = static_cast<char>(v & 0xff);
    out[(lead + i) * 2 + 1] = static_cast<char>(v >> 8);
  }
  out.resize(total * 2);
  return out;
}

}  // namespace kouxing::speech
