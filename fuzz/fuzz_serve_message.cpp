// Fuzz target: a client's message to kouxing serve (serve/protocol.h) and a POST /say body, on
// arbitrary bytes: each is a request or a ProtocolError, and what the service answers with is
// JSON that reads back.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "serve/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kouxing::serve;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Limits limits;
  limits.textBytes = 200;
  try {
    const ClientMessage m = parseClientMessage(text, limits);
    if (const auto* say = std::get_if<SayRequest>(&m)) {
      if (say->text.size() > limits.textBytes || say->id.size() > 64) std::abort();
      if (say->sampleRate != 0 && (say->sampleRate < 8000 || say->sampleRate > 48000)) std::abort();
      if (say->chunkMs < 40 || say->chunkMs > 2000) std::abort();
    }
  } catch (const ProtocolError& e) {
    if (kouxing::support::Json::parse(errorMessage(e), nullptr, false).is_discarded()) std::abort();
  }
  try {
    const FileRequest r = parseFileRequest(text, limits);
    if (r.format != "mp4" && r.format != "glb" && r.format != "wav") std::abort();
  } catch (const ProtocolError&) {
  }
  return 0;
}
