// The messages of `kouxing serve`: parsing a client's, writing the service's (serve/protocol.h).
#include "serve/protocol.h"

#include <cmath>

namespace kouxing::serve {

namespace {

using support::Json;

[[noreturn]] void fail(const std::string& code, const std::string& message, const std::string& id = {}) {
  throw ProtocolError{code, message, id};
}

// A member that must be a string when present.
std::optional<std::string> stringMember(const Json& object, const char* key, const std::string& id) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (!it->is_string()) fail("bad-message", std::string("\"") + key + "\" must be a string", id);
  return it->get<std::string>();
}

// A member that must be true or false when present.
std::optional<bool> booleanMember(const Json& object, const char* key, const std::string& id) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (!it->is_boolean()) fail("bad-message", std::string("\"") + key + "\" must be true or false", id);
  return it->get<bool>();
}

// A member that must be a number from `least` to `most` when present.
std::optional<double> numberMember(const Json& object, const char* key, double least, double most,
                                   const std::string& id) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) fail("bad-message", std::string("\"") + key + "\" must be a number", id);
  const double value = it->get<double>();
  if (!std::isfinite(value) || value < least || value > most)
    fail("bad-message",
         std::string("\"") + key + "\" must be from " + support::shortest(static_cast<float>(least)) + " to " +
             support::shortest(static_cast<float>(most)),
         id);
  return value;
}

std::optional<int> wholeMember(const Json& object, const char* key, int least, int most, const std::string& id) {
  const auto value = numberMember(object, key, least, most, id);
  if (!value) return std::nullopt;
  if (*value != std::floor(*value)) fail("bad-message", std::string("\"") + key + "\" must be a whole number", id);
  return static_cast<int>(*value);
}

SayRequest sayRequest(const Json& object, const Limits& limits) {
  SayRequest r;
  r.id = stringMember(object, "id", {}).value_or("");
  if (r.id.size() > 64) fail("bad-message", "\"id\" is longer than 64 bytes");
  const auto text = stringMember(object, "text", r.id);
  if (!text) fail("bad-message", "say needs \"text\" (Han characters or pinyin)", r.id);
  if (text->size() > limits.textBytes)
    fail("text-too-long",
         "the text has " + std::to_string(text->size()) + " bytes; at most " + std::to_string(limits.textBytes) +
             " are spoken at once",
         r.id);
  r.text = *text;
  r.rate = numberMember(object, "rate", 0.5, 20, r.id);
  r.voice = stringMember(object, "voice", r.id);
  if (r.voice && *r.voice != "espeak" && !r.voice->starts_with("espeak+"))
    fail("bad-message", "\"voice\" must be espeak or espeak+VARIANT", r.id);
  r.pitch = wholeMember(object, "pitch", 0, 100, r.id);
  r.sampleRate = wholeMember(object, "sampleRate", 8000, 48000, r.id).value_or(0);
  r.chunkMs = wholeMember(object, "chunkMs", 40, 2000, r.id).value_or(r.chunkMs);
  if (const auto pace = stringMember(object, "pace", r.id)) {
    if (*pace == "realtime")
      r.pace = Pace::RealTime;
    else if (*pace != "fast")
      fail("bad-message", "\"pace\" must be fast or realtime", r.id);
  }
  r.aheadMs = wholeMember(object, "aheadMs", 0, 10000, r.id).value_or(r.aheadMs);
  r.still = booleanMember(object, "still", r.id);
  if (const auto seed = numberMember(object, "seed", 0, 9007199254740992.0, r.id)) {
    if (*seed != std::floor(*seed)) fail("bad-message", "\"seed\" must be a whole number", r.id);
    r.seed = static_cast<std::uint64_t>(*seed);
  }
  return r;
}

}  // namespace

ClientMessage parseClientMessage(std::string_view text, const Limits& limits) {
  if (text.size() > limits.messageBytes) fail("bad-message", "the message is longer than the limit");
  const Json object = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (object.is_discarded()) fail("bad-json", "the message is not JSON (a UTF-8 object)");
  if (!object.is_object()) fail("bad-message", "a message is a JSON object with a \"type\"");
  if (const auto v = object.find("v"); v != object.end() && *v != Json(kProtocolVersion))
    fail("unsupported-version", "this service speaks protocol version " + std::to_string(kProtocolVersion));
  const auto type = object.find("type");
  if (type == object.end() || !type->is_string()) fail("bad-message", "a message needs a \"type\" (say, stop, ping)");
  const std::string name = type->get<std::string>();
  if (name == "say") return sayRequest(object, limits);
  if (name == "stop") return StopRequest{stringMember(object, "id", {})};
  if (name == "ping") return PingRequest{};
  fail("unknown-type", "unknown message type (say, stop, ping)");
}

std::string message(std::string_view type, const Json& fields) {
  Json out;
  out["type"] = type;
  out["v"] = kProtocolVersion;
  for (const auto& [key, value] : fields.items()) out[key] = value;
  return out.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string errorMessage(const ProtocolError& error) {
  Json fields;
  if (!error.id.empty()) fields["id"] = error.id;
  fields["code"] = error.code;
  fields["message"] = error.message;
  return message("error", fields);
}

std::string helloMessage(std::string_view server, int sampleRate, int fps, const std::vector<std::string>& arkitNames,
                         const Limits& limits) {
  Json fields;
  fields["server"] = server;
  fields["sampleRate"] = sampleRate;
  fields["fps"] = fps;
  fields["arkit"] = arkitNames;
  fields["limits"] = {{"textBytes", limits.textBytes},     {"messageBytes", limits.messageBytes},
                      {"queued", limits.queued},           {"bufferedBytes", limits.bufferedBytes},
                      {"idleSeconds", limits.idleSeconds}, {"speechSeconds", limits.speechSeconds}};
  return message("hello", fields);
}

std::string pongMessage() { return message("pong", Json::object()); }

std::string endMessage(const std::string& id, std::size_t chunks, std::size_t samples, const std::string& reason) {
  Json fields;
  fields["id"] = id;
  fields["chunks"] = chunks;
  fields["samples"] = samples;
  fields["interrupted"] = !reason.empty();
  if (!reason.empty()) fields["reason"] = reason;
  return message("end", fields);
}

FileRequest parseFileRequest(std::string_view body, const Limits& limits) {
  if (body.size() > limits.messageBytes) fail("bad-message", "the request is longer than the limit");
  const Json object = Json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (object.is_discarded()) fail("bad-json", "the request body is not JSON (a UTF-8 object)");
  if (!object.is_object()) fail("bad-message", "the request body is a JSON object with \"text\" and \"format\"");
  FileRequest r;
  r.say = sayRequest(object, limits);
  r.format = stringMember(object, "format", r.say.id).value_or("mp4");
  if (r.format != "mp4" && r.format != "glb" && r.format != "wav")
    fail("bad-message", "\"format\" must be mp4, glb or wav", r.say.id);
  return r;
}

}  // namespace kouxing::serve
