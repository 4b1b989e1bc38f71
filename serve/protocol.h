// The messages of `kouxing serve` (docs/serve.md): what a client asks over its WebSocket (JSON text
// frames), checked against the service's limits, and what the service answers. Pure: text in,
// values or text out; the server (serve/server.h) moves them.
//
// Client → service: {"type": "say", "text": …, options} asks for a sentence; {"type": "stop"}
// interrupts (a chat agent's barge-in); {"type": "ping"}. Service → client: "hello" on connecting,
// then for each sentence "start" (its timing, phones and syllables), "chunk"s in order (16-bit PCM
// audio, ARKit weights per frame, TalkingHead's streamAudio fields), "end"; "error" for what it
// could not do. Every message carries the protocol version "v".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "support/json.h"
#include "support/numbers.h"

namespace kouxing::serve {

inline constexpr int kProtocolVersion = 1;

// What one client may ask, and what the service holds for it.
struct Limits {
  std::size_t textBytes = 4000;                 // a sentence's text (UTF-8 bytes)
  std::size_t messageBytes = 64 * 1024;         // a client's message (WebSocket) or request body (HTTP)
  std::size_t queued = 4;                       // sentences waiting behind the one being sent
  std::size_t bufferedBytes = 8 * 1024 * 1024;  // made but not yet taken by the client: more drops the sentence
  int connections = 64;                         // open at once; more are answered 503
  int idleSeconds = 120;                        // a connection that says nothing this long is closed
  int speechSeconds = 120;                      // the longest sentence spoken
};

// An error said to the client: a code a program can test, and a message a person can read.
struct ProtocolError {
  std::string code;  // bad-json, bad-message, unsupported-version, text-too-long, …
  std::string message;
  std::string id;  // the sentence it is about, when known
};

enum class Pace { Fast, RealTime };

struct SayRequest {
  std::string id;                    // the client's name for it (at most 64 bytes); the service numbers those without
  std::string text;                  // Han characters or pinyin
  std::optional<double> rate;        // syllables a second, 0.5–20
  std::optional<std::string> voice;  // "espeak", "espeak+VARIANT"
  std::optional<int> pitch;          // 0–100
  int sampleRate = 0;                // of the audio sent, 8000–48000; 0: the voice's own
  int chunkMs = 200;                 // audio and weights a chunk, 40–2000 ms
  Pace pace = Pace::Fast;            // fast: as they are made; realtime: no more than aheadMs ahead
  int aheadMs = 400;                 // with realtime: how far the stream runs ahead of real time
  // The face beyond speech (docs/alive.md): unset, as the service was started (`serve --still`,
  // `--seed`); still true: speech only, false: alive; seed, 0–2^53: another performance of it.
  std::optional<bool> still;
  std::optional<std::uint64_t> seed;
};

struct StopRequest {
  std::optional<std::string> id;  // none: the sentence being sent and every one queued
};
struct PingRequest {};

using ClientMessage = std::variant<SayRequest, StopRequest, PingRequest>;

// A client's message, or a ProtocolError (thrown) saying what is wrong with it.
ClientMessage parseClientMessage(std::string_view text, const Limits& limits);

// The service's messages, each one JSON object on one line.
std::string errorMessage(const ProtocolError& error);
std::string helloMessage(std::string_view server, int sampleRate, int fps, const std::vector<std::string>& arkitNames,
                         const Limits& limits);
std::string pongMessage();
// "end" of sentence `id`: the chunks and samples sent; `reason` (stop, slow-reader, shutdown) when
// it was cut short.
std::string endMessage(const std::string& id, std::size_t chunks, std::size_t samples, const std::string& reason = {});

// The body of POST /say: a JSON object with "text", "format" (mp4, glb or wav) and the say
// message's options. Throws ProtocolError.
struct FileRequest {
  SayRequest say;
  std::string format;
};
FileRequest parseFileRequest(std::string_view body, const Limits& limits);
// Every message has "type" and "v" first; `fields` are added after them.
std::string message(std::string_view type, const support::Json& fields);

}  // namespace kouxing::serve
