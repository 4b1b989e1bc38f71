// Fuzz target: an HTTP request to kouxing serve (serve/http.h), headers and body, on arbitrary
// bytes: read as the service reads one (its header and body limits), decided under a policy with a
// token, and a POST /say's body parsed. Checks what must hold whatever the bytes: a refusal has a
// status of the service's; nothing gets past without the token, a Host of the service's and an
// Origin allowed; the WebSocket is only at /ws; a file is only one of the page's.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "serve/http.h"
#include "serve/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kouxing::serve;
  const std::string_view raw(reinterpret_cast<const char*>(data), size);
  Limits limits;
  limits.textBytes = 200;
  const ParsedRequest parsed = parseHttpRequest(raw, limits.messageBytes);
  if (!parsed.request) {
    if (parsed.status != 0 && parsed.status != 400 && parsed.status != 413 && parsed.status != 431) std::abort();
    return 0;
  }
  const HttpRequest& r = *parsed.request;
  if (r.body.size() > limits.messageBytes) std::abort();
  HttpPolicy policy;
  policy.address = "127.0.0.1";
  policy.port = 8765;
  policy.token = "0123456789abcdef0123456789abcdef";
  policy.connections = static_cast<int>(size % 3) + 63;  // under, at and over the limit
  policy.connectionLimit = 64;
  policy.hasFile = [](const std::string& path) { return path == "/index.html" || path == "/page.js"; };
  const HttpDecision d = decide(r, policy);
  if (d.route == HttpRoute::Refused) {
    for (int allowed : {401, 403, 404, 405, 503})
      if (d.status == allowed) return 0;
    std::abort();
  }
  // past the checks: the service's Host, an allowed Origin, the token, room for it
  if (!hostAllowed(r.host, policy.address, policy.port) ||
      !originAllowed(r.origin, policy.address, policy.port, policy.allowedOrigins) ||
      policy.connections > policy.connectionLimit)
    std::abort();
  const bool bearer = r.authorization == "Bearer " + *policy.token;
  if (!bearer && r.target.find("token=" + *policy.token) == std::string::npos) std::abort();
  if (d.route == HttpRoute::WebSocket && (!r.upgrade || d.path != "/ws")) std::abort();
  if (d.route == HttpRoute::File && !policy.hasFile(d.path)) std::abort();
  if (d.route == HttpRoute::Say) {
    if (r.method != "POST") std::abort();
    try {
      const FileRequest f = parseFileRequest(r.body, limits);
      if (f.format != "mp4" && f.format != "glb" && f.format != "wav") std::abort();
    } catch (const ProtocolError&) {
    }
  }
  return 0;
}
