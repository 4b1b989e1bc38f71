// The service's decisions on an HTTP request (serve/http.h).
#include "serve/http.h"

#include <boost/asio/ip/address.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <cctype>
#include <sstream>

#include "serve/http_beast.h"

namespace kouxing::serve {

namespace beast = boost::beast;
namespace http = beast::http;

namespace {

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool isLoopback(const std::string& address) {
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

// The names a request's Host may give for a service on `address`.
std::vector<std::string> hostNames(const std::string& address) {
  if (isLoopback(address)) return {"127.0.0.1", "localhost", "[::1]"};
  if (address == "0.0.0.0" || address == "::") return {};  // any of the machine's: checked by the token
  return {address.find(':') != std::string::npos ? "[" + address + "]" : address};
}

bool tokenGiven(const HttpRequest& r, const std::string& token) {
  if (r.authorization.starts_with("Bearer ") && sameSecret(std::string_view(r.authorization).substr(7), token))
    return true;
  const auto q = r.target.find('?');
  if (q == std::string::npos) return false;
  std::stringstream query(r.target.substr(q + 1));
  for (std::string pair; std::getline(query, pair, '&');)
    if (pair.starts_with("token=") && sameSecret(std::string_view(pair).substr(6), token)) return true;
  return false;
}

HttpDecision refused(int status, std::string message, std::string logged = {}) {
  HttpDecision d;
  d.status = status;
  d.message = std::move(message);
  d.logged = std::move(logged);
  return d;
}

}  // namespace

HttpRequest requestOf(const http::request<http::string_body>& m, bool withBody) {
  HttpRequest r;
  r.method = std::string(m.method_string());
  r.target = std::string(m.target());
  r.host = std::string(m[http::field::host]);
  r.origin = std::string(m[http::field::origin]);
  r.authorization = std::string(m[http::field::authorization]);
  r.upgrade = beast::websocket::is_upgrade(m);
  if (withBody) r.body = m.body();
  return r;
}

ParsedRequest parseHttpRequest(std::string_view raw, std::size_t bodyLimit) {
  http::request_parser<http::string_body> parser;
  parser.header_limit(static_cast<std::uint32_t>(kHeaderBytes));
  parser.body_limit(bodyLimit);
  parser.eager(true);
  beast::error_code ec;
  std::size_t used = 0;
  while (!parser.is_done() && used < raw.size()) {
    const std::size_t n = parser.put(boost::asio::buffer(raw.data() + used, raw.size() - used), ec);
    if (ec == http::error::need_more) {
      ec = {};
      break;
    }
    if (ec) break;
    used += n;
    if (n == 0) break;
  }
  ParsedRequest parsed;
  if (ec == http::error::body_limit) return parsed.status = 413, parsed;
  if (ec == http::error::header_limit) return parsed.status = 431, parsed;
  if (ec) return parsed.status = 400, parsed;
  if (!parser.is_done()) return parsed;  // the bytes end before the request does
  parsed.request = requestOf(parser.get(), true);
  return parsed;
}

HttpDecision decide(const HttpRequest& r, const HttpPolicy& policy) {
  const std::string path = r.target.substr(0, r.target.find('?'));
  if (!hostAllowed(r.host, policy.address, policy.port))
    return refused(403, "this service answers to its own address only\n",
                   "refused: Host \"" + r.host + "\" is not this service");
  if (!originAllowed(r.origin, policy.address, policy.port, policy.allowedOrigins))
    return refused(403, "pages from " + r.origin + " may not use this service\n",
                   "refused: Origin \"" + r.origin + "\"");
  if (policy.token && !tokenGiven(r, *policy.token))
    return refused(401, "this service needs its token (?token=… or Authorization: Bearer …)\n",
                   "refused: no token or a wrong one");
  if (policy.connections > policy.connectionLimit)
    return refused(503, "too many connections: try again later\n",
                   "refused: " + std::to_string(policy.connections - 1) + " connections open");
  HttpDecision d;
  d.path = path;
  if (r.upgrade) {
    if (path != "/ws") return refused(404, "the WebSocket is at /ws\n");
    return d.route = HttpRoute::WebSocket, d;
  }
  if (path == "/say") {
    if (r.method != "POST") return refused(405, "POST /say\n");
    return d.route = HttpRoute::Say, d;
  }
  if (r.method != "GET" && r.method != "HEAD") return refused(405, "GET only\n");
  if (path == "/health") return d.route = HttpRoute::Health, d;
  if (path == "/favicon.ico") return d.route = HttpRoute::Favicon, d;
  if (path == "/head.glb") return d.route = HttpRoute::Head, d;
  if (path == "/avatar.glb") return d.route = HttpRoute::Avatar, d;
  d.path = path == "/" ? "/index.html" : path;
  if (!policy.hasFile || !policy.hasFile(d.path)) return refused(404, "not found\n");
  return d.route = HttpRoute::File, d;
}

bool hostAllowed(std::string_view host, const std::string& address, int port) {
  if (host.empty()) return false;
  const std::string h = lowered(host);
  const auto names = hostNames(address);
  if (names.empty()) return true;
  for (const auto& name : names)
    if (h == name + ":" + std::to_string(port) || (port == 80 && h == name)) return true;
  return false;
}

bool originAllowed(std::string_view origin, const std::string& address, int port,
                   const std::vector<std::string>& allowedOrigins) {
  if (origin.empty()) return true;  // not a browser page (a browser always sends one on a WebSocket)
  const std::string o = lowered(origin);
  for (const auto& allowed : allowedOrigins)
    if (o == lowered(allowed)) return true;
  if (!o.starts_with("http://")) return false;
  for (const auto& name : hostNames(address))
    if (o == "http://" + name + ":" + std::to_string(port)) return true;
  return false;
}

bool sameSecret(std::string_view given, std::string_view secret) {
  if (secret.empty()) return false;
  std::size_t diff = given.size() ^ secret.size();
  for (std::size_t i = 0; i < given.size(); ++i)
    diff |= static_cast<unsigned char>(given[i] ^ secret[i % secret.size()]);
  return diff == 0;
}

}  // namespace kouxing::serve
