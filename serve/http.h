// What kouxing serve answers to an HTTP request, decided without a socket: the request's parts
// as values in, a route (a file, the WebSocket, POST /say, …) or a refusal with its status out.
// The server (serve/server.h) reads the request with Boost.Beast under the limits below and acts
// on the decision; the fuzz target (fuzz/fuzz_serve_http.cpp) feeds parseHttpRequest arbitrary
// bytes and checks what decide() makes of them.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kouxing::serve {

// A request header's most bytes: past it the answer is 431.
inline constexpr std::size_t kHeaderBytes = 16 * 1024;

// The parts of a request the service looks at.
struct HttpRequest {
  std::string method;  // as sent: GET, HEAD, POST, …
  std::string target;  // the path and the query
  std::string host, origin, authorization;
  bool upgrade = false;  // a WebSocket handshake
  std::string body;
};

// Reads one request from `raw` as the service does (a header of at most kHeaderBytes, a body of
// at most `bodyLimit`): the request, or the status that refuses it (400 malformed, 413 a body
// over the limit, 431 a header over it; 0 when `raw` ends before the request does).
struct ParsedRequest {
  std::optional<HttpRequest> request;
  int status = 0;
};
ParsedRequest parseHttpRequest(std::string_view raw, std::size_t bodyLimit);

// Who the service is and what it allows, for decide().
struct HttpPolicy {
  std::string address;  // listened on
  int port = 0;
  std::vector<std::string> allowedOrigins;  // besides its own page's
  std::optional<std::string> token;         // required when given
  int connections = 0, connectionLimit = 64;
  std::function<bool(const std::string& path)> hasFile;  // the page's files ("/index.html", …)
};

enum class HttpRoute { Refused, WebSocket, Say, Health, Favicon, Head, Avatar, File };

struct HttpDecision {
  HttpRoute route = HttpRoute::Refused;
  int status = 200;     // a refusal's (403, 401, 503, 404, 405)
  std::string message;  // a refusal's answer, a line
  std::string logged;   // what the log says of a refusal (empty: nothing)
  std::string path;     // the target's path ("/" is "/index.html" for a file)
};
HttpDecision decide(const HttpRequest& request, const HttpPolicy& policy);

// Whether a request's Host and Origin headers are acceptable to a service listening on
// `address`:`port`. An empty origin is a client that is not a browser page.
bool hostAllowed(std::string_view host, const std::string& address, int port);
bool originAllowed(std::string_view origin, const std::string& address, int port,
                   const std::vector<std::string>& allowedOrigins);
// Whether the `given` token is the `secret`, in a time that depends only on the given one's
// length: neither where they first differ nor the secret's length shows in it.
bool sameSecret(std::string_view given, std::string_view secret);

}  // namespace kouxing::serve
