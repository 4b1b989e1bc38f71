// serve-client: a WebSocket client of `kouxing serve` for its tests and benchmark (Boost.Beast,
// blocking, a thread a client). It says sentences, checks each answer is whole (start, chunks
// numbered from 0, end; the samples add up), and writes what it got.
//
//   serve-client PORT [--clients N] [--repeat R] [--pcm F] [--phones F] [--messages F]
//                [--stop-after N] [--options JSON] [--origin O] [--host H] [--idle-client]
//                [--garbage-client] [--expect-refused] [--timeout S] [--retry-busy S] TEXT…
//
// Each of N clients says every TEXT R times, one after another (waiting for each end). --pcm and
// --phones take the first client's first sentence: its audio (16-bit little-endian) and phones
// (start_ms, end_ms, phone, a line each). The lines on stdout: "sentence CLIENT TEXT_INDEX
// first_chunk_ms first_viseme_ms end_ms duration_ms chunks samples interrupted" for each, then
// "ok", or what was wrong (exit 1). --idle-client opens one more connection that asks for the
// sentences and never reads; --garbage-client one that sends malformed messages and must get an
// error for each and still be answered. --expect-refused: the handshake must be refused (403, 401
// or 503; with --idle-client, while that connection is open).
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::string port;
  int clients = 1, repeat = 1, stopAfter = -1, timeoutSeconds = 120;
  double retryBusySeconds = 0;  // --retry-busy S: a declined handshake (503: too many connections) tried again
  std::string pcm, phones, messages, origin, host, token;
  bool withToken = false;        // --token given, even empty: it is sent
  std::size_t paddingBytes = 0;  // --header-bytes N: an X-Padding header of N bytes
  std::string httpMethod, httpPath, httpBody, httpOut;
  Json extra = Json::object();
  bool idle = false, garbage = false, expectRefused = false;
  std::vector<std::string> texts;
};

std::mutex outputMutex;
std::vector<std::string> failures;

void fail(const std::string& what) {
  const std::lock_guard lock(outputMutex);
  failures.push_back(what);
}

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::vector<std::uint8_t> fromBase64(const std::string& s) {
  static const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  unsigned value = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    const auto d = digits.find(c);
    if (d == std::string::npos) continue;
    value = (value << 6) | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((value >> bits) & 0xff));
    }
  }
  return out;
}

using Socket = websocket::stream<tcp::socket>;

// `smallWindow`: a receive buffer of 4 KiB, for the client that never reads (so that what the
// service sends it piles up in the service, not in this machine's socket buffers).
std::unique_ptr<Socket> connect(asio::io_context& io, const Options& o, bool smallWindow = false) {
  tcp::resolver resolver(io);
  auto ws = std::make_unique<Socket>(io);
  if (smallWindow) {
    ws->next_layer().open(tcp::v4());
    ws->next_layer().set_option(asio::socket_base::receive_buffer_size(4096));
  }
  ws->next_layer().connect(*resolver.resolve("127.0.0.1", o.port).begin());
  ws->set_option(websocket::stream_base::decorator([o](websocket::request_type& r) {
    if (!o.origin.empty()) r.set(beast::http::field::origin, o.origin);
  }));
  ws->read_message_max(64 << 20);
  ws->handshake(o.host.empty() ? "127.0.0.1:" + o.port : o.host, o.withToken ? "/ws?token=" + o.token : "/ws");
  return ws;
}

Json readJson(Socket& ws) {
  beast::flat_buffer buffer;
  ws.read(buffer);
  return Json::parse(beast::buffers_to_string(buffer.data()));
}

void send(Socket& ws, const Json& j) {
  ws.text(true);
  ws.write(asio::buffer(j.dump()));
}

// One client: every text, `repeat` times, one sentence at a time.
void runClient(int number, const Options& o, std::map<std::size_t, std::vector<std::uint8_t>>& audioByText) {
  try {
    asio::io_context io;
    std::unique_ptr<Socket> ws;
    // as a polite client does with "503: try again later", for --retry-busy seconds
    for (const auto giveUp = Clock::now() + std::chrono::duration<double>(o.retryBusySeconds);;) {
      try {
        ws = connect(io, o);
        break;
      } catch (const beast::system_error& e) {
        if (e.code() != websocket::error::upgrade_declined || Clock::now() >= giveUp) throw;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    const Json hello = readJson(*ws);
    if (hello.value("type", "") != "hello" || hello.value("v", 0) != 1) return fail("no hello: " + hello.dump());
    std::ofstream messages;
    if (!o.messages.empty() && number == 0) messages.open(o.messages);
    for (int r = 0; r < o.repeat; ++r) {
      for (std::size_t t = 0; t < o.texts.size(); ++t) {
        Json say = o.extra;
        say["type"] = "say";
        say["v"] = 1;
        say["text"] = o.texts[t];
        say["id"] = "c" + std::to_string(number) + "-" + std::to_string(r) + "-" + std::to_string(t);
        const auto asked = Clock::now();
        send(*ws, say);
        double firstChunk = -1, firstViseme = -1;
        std::vector<std::uint8_t> audio;
        std::size_t chunks = 0, samples = 0;
        Json start;
        bool stopped = false;
        for (;;) {
          const Json m = readJson(*ws);
          if (messages.is_open()) {
            Json shown = m;
            if (shown.contains("audio"))
              shown["audio"] = "(" + std::to_string(m["audio"].get<std::string>().size()) + " base64)";
            messages << shown.dump() << "\n";
          }
          const std::string type = m.value("type", "");
          if (type == "error") return fail("client " + std::to_string(number) + ": error: " + m.dump());
          if (m.value("id", "") != say["id"]) return fail("a message of another sentence: " + m.dump());
          if (type == "start") {
            start = m;
          } else if (type == "chunk") {
            if (start.is_null()) return fail("a chunk before start");
            if (m["seq"] != chunks)
              return fail("chunk " + m["seq"].dump() + " where " + std::to_string(chunks) + " was due");
            if (firstChunk < 0) firstChunk = msSince(asked);
            if (firstViseme < 0 && !m["talkinghead"]["visemes"].empty()) firstViseme = msSince(asked);
            const auto bytes = fromBase64(m["audio"]);
            if (bytes.size() != 2 * m["samples"].get<std::size_t>()) return fail("a chunk's audio is not its samples");
            audio.insert(audio.end(), bytes.begin(), bytes.end());
            samples += m["samples"].get<std::size_t>();
            if (m["arkit"]["weights"].empty() && chunks + 1 < start["chunks"].get<std::size_t>())
              return fail("a chunk without weights");
            ++chunks;
            if (o.stopAfter >= 0 && static_cast<int>(chunks) == o.stopAfter && !stopped) {
              send(*ws, {{"type", "stop"}, {"id", say["id"]}});
              stopped = true;
            }
          } else if (type == "end") {
            const bool interrupted = m.value("interrupted", false);
            if (m["chunks"] != chunks || m["samples"] != samples)
              return fail("end says " + m["chunks"].dump() + " chunks and " + m["samples"].dump() + " samples; " +
                          std::to_string(chunks) + " and " + std::to_string(samples) + " came");
            if (!interrupted && (chunks != start["chunks"] || samples != start["samples"]))
              return fail("a sentence ended before its last chunk: " + m.dump());
            if (stopped && !interrupted) return fail("stopped, but the sentence played to its end");
            {
              const std::lock_guard lock(outputMutex);
              std::printf("sentence %d %zu %.1f %.1f %.1f %d %zu %zu %d\n", number, t, firstChunk, firstViseme,
                          msSince(asked), start["durationMs"].get<int>(), chunks, samples, interrupted ? 1 : 0);
              if (!interrupted) {
                auto& known = audioByText[t];
                if (known.empty())
                  known = audio;
                else if (known != audio)
                  failures.push_back("text " + std::to_string(t) + ": another audio than before");
              }
            }
            if (number == 0 && r == 0 && t == 0) {
              if (!o.pcm.empty())
                std::ofstream(o.pcm, std::ios::binary)
                    .write(reinterpret_cast<const char*>(audio.data()), static_cast<std::streamsize>(audio.size()));
              if (!o.phones.empty()) {
                std::ofstream phones(o.phones);
                for (const auto& p : start["phones"]) {
                  const std::string ipa = p["ipa"];
                  phones << p["startMs"].get<int>() << "\t" << p["endMs"].get<int>() << "\t"
                         << (ipa.empty() ? "sil" : ipa) << "\n";
                }
              }
            }
            break;
          } else {
            return fail("unexpected message: " + m.dump());
          }
        }
      }
    }
    ws->close(websocket::close_code::normal);
  } catch (const std::exception& e) {
    fail("client " + std::to_string(number) + ": " + e.what());
  }
}

// Malformed messages, each to be answered with an error, then a ping to be answered.
void runGarbage(const Options& o) {
  try {
    asio::io_context io;
    auto ws = connect(io, o);
    readJson(*ws);  // hello
    const std::vector<std::string> bad = {"not json",
                                          "[1,2]",
                                          "{}",
                                          "{\"type\":\"say\"}",
                                          "{\"type\":\"dance\"}",
                                          "{\"type\":\"say\",\"text\":\"ni3\",\"rate\":\"fast\"}",
                                          "{\"type\":\"say\",\"v\":7,\"text\":\"ni3\"}"};
    for (const auto& text : bad) {
      ws->text(true);
      ws->write(asio::buffer(text));
      const Json m = readJson(*ws);
      if (m.value("type", "") != "error") return fail("garbage " + text + " was answered " + m.dump());
    }
    ws->binary(true);
    ws->write(asio::buffer(std::string("\x01\x02", 2)));
    if (readJson(*ws).value("type", "") != "error") return fail("a binary frame was not answered with an error");
    send(*ws, {{"type", "ping"}});
    if (readJson(*ws).value("type", "") != "pong") return fail("no pong after the garbage");
    // A text frame that is not UTF-8 fails the connection (RFC 6455 §8.1: close code 1007).
    ws->text(true);
    ws->write(asio::buffer(std::string("\xff\xfe{")));
    try {
      readJson(*ws);
      fail("a text frame that is not UTF-8 was answered");
    } catch (const beast::system_error& e) {
      if (ws->reason().code != websocket::close_code::bad_payload)
        fail(std::string("a text frame that is not UTF-8: ") + e.what());
    }
  } catch (const std::exception& e) {
    fail(std::string("garbage client: ") + e.what());
  }
}

// --http METHOD PATH [--body B] [--out F]: one request; prints the status, writes the body to F.
int httpRequest(const Options& o) {
  namespace http = beast::http;
  asio::io_context io;
  tcp::resolver resolver(io);
  beast::tcp_stream stream(io);
  stream.connect(resolver.resolve("127.0.0.1", o.port));
  http::request<http::string_body> request(http::string_to_verb(o.httpMethod), o.httpPath, 11);
  request.set(http::field::host, o.host.empty() ? "127.0.0.1:" + o.port : o.host);
  if (!o.origin.empty()) request.set(http::field::origin, o.origin);
  if (o.withToken) request.set(http::field::authorization, "Bearer " + o.token);
  if (o.paddingBytes) request.set("X-Padding", std::string(o.paddingBytes, 'a'));
  if (!o.httpBody.empty()) {
    request.set(http::field::content_type, "application/json");
    request.body() = o.httpBody;
  }
  request.prepare_payload();
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(256 << 20);
  http::read(stream, buffer, parser);
  const auto& response = parser.get();
  if (!o.httpOut.empty())
    std::ofstream(o.httpOut, std::ios::binary)
        .write(response.body().data(), static_cast<std::streamsize>(response.body().size()));
  std::printf("%d\n", response.result_int());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--clients")
      o.clients = std::stoi(value());
    else if (arg == "--repeat")
      o.repeat = std::stoi(value());
    else if (arg == "--retry-busy")
      o.retryBusySeconds = std::stod(value());
    else if (arg == "--stop-after")
      o.stopAfter = std::stoi(value());
    else if (arg == "--timeout")
      o.timeoutSeconds = std::stoi(value());
    else if (arg == "--pcm")
      o.pcm = value();
    else if (arg == "--phones")
      o.phones = value();
    else if (arg == "--messages")
      o.messages = value();
    else if (arg == "--origin")
      o.origin = value();
    else if (arg == "--host")
      o.host = value();
    else if (arg == "--options")
      o.extra = Json::parse(value());
    else if (arg == "--header-bytes")
      o.paddingBytes = static_cast<std::size_t>(std::stoul(value()));
    else if (arg == "--token")
      o.token = value(), o.withToken = true;
    else if (arg == "--http")
      o.httpMethod = value(), o.httpPath = value();
    else if (arg == "--body")
      o.httpBody = value();
    else if (arg == "--out")
      o.httpOut = value();
    else if (arg == "--idle-client")
      o.idle = true;
    else if (arg == "--garbage-client")
      o.garbage = true;
    else if (arg == "--expect-refused")
      o.expectRefused = true;
    else if (o.port.empty())
      o.port = arg;
    else
      o.texts.push_back(arg);
  }
  if (!o.httpMethod.empty()) return httpRequest(o);
  asio::io_context idleIo;  // before the socket that uses it, so that it goes after
  std::unique_ptr<Socket> idle;
  if (o.idle) {
    idle = connect(idleIo, o, true);
    for (int k = 0; k < 3; ++k)
      for (const auto& text : o.texts) send(*idle, {{"type", "say"}, {"text", text}});
  }
  if (o.expectRefused) {
    try {
      asio::io_context io;
      connect(io, o);
    } catch (const beast::system_error& e) {
      if (e.code() == websocket::error::upgrade_declined) return std::puts("refused"), 0;
      std::printf("failed otherwise: %s\n", e.what());
      return 1;
    }
    std::puts("not refused");
    return 1;
  }
  // The whole run is bounded: a hung service fails the test instead of holding it.
  std::thread([t = o.timeoutSeconds] {
    std::this_thread::sleep_for(std::chrono::seconds(t));
    std::fprintf(stderr, "serve-client: no answer within %d s\n", t);
    std::_Exit(1);
  }).detach();

  std::map<std::size_t, std::vector<std::uint8_t>> audioByText;
  std::vector<std::thread> threads;
  for (int c = 0; c < o.clients; ++c) threads.emplace_back(runClient, c, std::cref(o), std::ref(audioByText));
  if (o.garbage) threads.emplace_back(runGarbage, std::cref(o));
  for (auto& t : threads) t.join();
  for (const auto& f : failures) std::printf("FAIL %s\n", f.c_str());
  if (!failures.empty()) return 1;
  std::puts("ok");
  return 0;
}
