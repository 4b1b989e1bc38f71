// kouxing serve's network side (serve/server.h) on Boost.Beast and Boost.Asio: one thread runs
// every socket (all session state lives on it, so it needs no locks), a pool of workers makes the
// sentences and posts each message back to it. A session's messages wait in its own queue, so a
// client that reads slowly holds up nobody else; past Limits::bufferedBytes it loses the sentence
// with a message.
#include "serve/server.h"

#include <malloc.h>

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "kouxing/error.h"
#include "kouxing/version.h"
#include "serve/http_beast.h"
#include "serve/sentence.h"
#include "support/files.h"
#include "support/json.h"

namespace kouxing::serve {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

std::mutex logMutex;
void log(const std::string& line) {
  const std::lock_guard lock(logMutex);
  std::cerr << "kouxing serve: " << line << "\n" << std::flush;
}

double msBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

std::string oneDecimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string contentType(const std::string& path) {
  const std::string ext = lowered(std::filesystem::path(path).extension().string());
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".glb") return "model/gltf-binary";
  if (ext == ".png") return "image/png";
  return "application/octet-stream";
}

std::string errorCodeOf(const Error& e) {
  switch (e.kind()) {
    case ErrorKind::Input: return "bad-text";
    case ErrorKind::Argument: return "bad-option";
    case ErrorKind::Voice: return "voice-failed";
    case ErrorKind::Limit: return "too-long";
    case ErrorKind::Data: return "server-data";
    case ErrorKind::Internal: return "internal";
  }
  return "internal";
}

struct Shared;
class WsSession;

// What every session shares: the options, the hooks, the threads, the page's files.
struct Shared {
  Shared(const ServeOptions& o, const Hooks& h) : options(o), hooks(h) {}
  const ServeOptions& options;
  const Hooks& hooks;
  asio::io_context* io = nullptr;
  asio::thread_pool* workers = nullptr;
  int port = 0;
  std::map<std::string, std::string> files;  // URL path → file on disk, fixed at start
  int connections = 0;                       // on the io thread
  unsigned long long nextSession = 1;
  bool stopping = false;
  std::list<std::weak_ptr<WsSession>> sockets;  // for the shutdown
  std::mutex headMutex;
  std::optional<std::string> headGlb, avatarGlb;  // made on the first GET /head.glb, /avatar.glb
};

// One open connection, counted against Limits::connections while it lives.
struct ConnectionCount {
  explicit ConnectionCount(Shared& s) : shared(s) { ++shared.connections; }
  ~ConnectionCount() {
    // the last one gone: what the connections held goes back to the system (glibc keeps freed
    // memory in its arenas otherwise: 15 MiB over the soak's 48 hostile clients)
    if (--shared.connections == 0) ::malloc_trim(0);
  }
  ConnectionCount(const ConnectionCount&) = delete;
  ConnectionCount& operator=(const ConnectionCount&) = delete;
  Shared& shared;
};

// A sentence being made and sent.
struct Job {
  SayRequest request;
  std::atomic<bool> cancelled{false};
  // On the io thread: what has been queued for the client (not dropped), and when the stream's
  // clock started (its "start" queued).
  std::size_t chunks = 0, samples = 0;
  Clock::time_point clockStart{};
  Clock::time_point asked = Clock::now();
  bool firstChunkLogged = false;
};

// The most answers (pongs, errors, ends) that may wait for a client that does not read.
constexpr std::size_t kMostWaitingControls = 256;

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, Shared& shared, unsigned long long number, std::string peer)
      : ws_(std::move(socket)),
        shared_(shared),
        count_(shared),
        timer_(*shared.io),
        number_(number),
        peer_(std::move(peer)) {}

  void run(http::request<http::string_body> request) {
    // The kernel's share of what waits for this client, fixed (not grown by autotuning): past it
    // the session's own queue holds it, counted against Limits::bufferedBytes.
    boost::system::error_code ignored;
    beast::get_lowest_layer(ws_).socket().set_option(asio::socket_base::send_buffer_size(256 * 1024), ignored);
    websocket::stream_base::timeout timeout{};
    timeout.handshake_timeout = std::chrono::seconds(10);
    timeout.idle_timeout = std::chrono::seconds(shared_.options.limits.idleSeconds);
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.read_message_max(shared_.options.limits.messageBytes);
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& r) {
      r.set(http::field::server, std::string("kouxing/") + KOUXING_VERSION_STRING);
    }));
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) { self->accepted(ec); });
  }

  // The service stops: the sentences are dropped and the client told "going away".
  void shutdown() {
    if (closed_) return;
    cancelAll("shutdown");
    closed_ = true;
    timer_.cancel();
    ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) {});
  }

  // From a worker, by way of the io thread.
  void deliver(const std::shared_ptr<Job>& job, std::string text, int atMs, std::size_t samples, bool isStart) {
    if (job->cancelled || closed_) return;
    const auto now = Clock::now();
    if (isStart) job->clockStart = now;
    Clock::time_point release = now;
    if (job->request.pace == Pace::RealTime && !isStart)
      release = job->clockStart + std::chrono::milliseconds(atMs - job->request.aheadMs);
    if (!isStart) {
      ++job->chunks;
      job->samples += samples;
      if (!job->firstChunkLogged) {
        job->firstChunkLogged = true;
        log(who() + ": \"" + job->request.id + "\": first chunk queued " + oneDecimal(msBetween(job->asked, now)) +
            " ms after it was asked for");
      }
    }
    enqueue(Out{std::move(text), job, release, samples, !isStart});
    if (releasedBytes() > shared_.options.limits.bufferedBytes) {
      log(who() + ": \"" + job->request.id + "\": the client is not reading (" + std::to_string(releasedBytes()) +
          " bytes waiting): sentence dropped");
      cancel(job, "slow-reader");
      urgent(errorMessage({"slow-reader",
                           "more than " + std::to_string(shared_.options.limits.bufferedBytes) +
                               " bytes were waiting for this client to read: the sentence was dropped",
                           job->request.id}));
    }
  }

  // A worker finished `job` (its end message, or the error that stopped it).
  void finished(const std::shared_ptr<Job>& job, std::optional<ProtocolError> error) {
    if (!job->cancelled && !closed_) {
      if (error) {
        log(who() + ": \"" + job->request.id + "\": " + error->code + ": " + error->message);
        enqueue(Out{errorMessage(*error), nullptr, Clock::now(), 0, false});
      } else {
        enqueue(Out{endMessage(job->request.id, job->chunks, job->samples), nullptr, Clock::time_point{}, 0, false});
        log(who() + ": \"" + job->request.id + "\": " + std::to_string(job->chunks) + " chunks, " +
            std::to_string(job->samples) + " samples");
      }
    }
    if (current_ == job) current_.reset();
    startNext();
  }

 private:
  struct Out {
    std::string text;
    std::shared_ptr<Job> job;  // the sentence it belongs to (none: a control message)
    Clock::time_point release;
    std::size_t samples = 0;
    bool chunk = false;
  };

  std::string who() const { return "#" + std::to_string(number_) + " " + peer_; }

  void accepted(beast::error_code ec) {
    if (ec) return log(who() + ": WebSocket handshake failed: " + ec.message());
    log(who() + ": connected");
    enqueue(Out{helloMessage(std::string("kouxing ") + KOUXING_VERSION_STRING, shared_.hooks.sampleRate,
                             shared_.hooks.fps, arkitNames(), shared_.options.limits),
                nullptr, Clock::now(), 0, false});
    read();
  }

  static std::vector<std::string> arkitNames() {
    std::vector<std::string> names;
    for (auto n : exporting::shapeNames(exporting::ShapeSet::Arkit)) names.emplace_back(n);
    return names;
  }

  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onRead(ec); });
  }

  void onRead(beast::error_code ec) {
    if (ec) {
      if (ec == websocket::error::message_too_big)
        log(who() + ": a message longer than " + std::to_string(shared_.options.limits.messageBytes) +
            " bytes: connection closed");
      else if (ec == websocket::error::bad_frame_payload)
        log(who() + ": a text frame that is not UTF-8: connection closed (1007)");
      else if (ec != websocket::error::closed && ec != asio::error::operation_aborted)
        log(who() + ": " + ec.message());
      log(who() + ": disconnected");
      cancelAll("closed");
      closed_ = true;
      timer_.cancel();
      return;
    }
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    if (!ws_.got_text()) {
      complain({"bad-message", "binary frames are not part of the protocol: send JSON text", {}});
    } else {
      try {
        handle(parseClientMessage(text, shared_.options.limits));
      } catch (const ProtocolError& e) {
        complain(e);
      }
    }
    if (!closed_) read();
  }

  void complain(const ProtocolError& e) {
    log(who() + ": " + e.code + ": " + e.message);
    urgent(errorMessage(e));
  }

  void handle(const ClientMessage& message) {
    if (const auto* say = std::get_if<SayRequest>(&message)) {
      SayRequest r = *say;
      if (r.id.empty()) r.id = std::to_string(nextId_++);
      if (current_ && queued_.size() >= shared_.options.limits.queued)
        throw ProtocolError{
            "too-many-queued",
            "already " + std::to_string(queued_.size()) + " sentences waiting: wait for one to end, or stop", r.id};
      queued_.push_back(std::move(r));
      startNext();
    } else if (const auto* stop = std::get_if<StopRequest>(&message)) {
      for (auto it = queued_.begin(); it != queued_.end();) {
        if (stop->id && it->id != *stop->id) {
          ++it;
          continue;
        }
        urgent(endMessage(it->id, 0, 0, "stop"));
        it = queued_.erase(it);
      }
      if (current_ && (!stop->id || current_->request.id == *stop->id)) cancel(current_, "stop");
    } else {
      urgent(pongMessage());
    }
  }

  void startNext() {
    if (current_ || queued_.empty() || closed_ || shared_.stopping) return;
    auto job = std::make_shared<Job>();
    job->request = std::move(queued_.front());
    queued_.pop_front();
    current_ = job;
    asio::post(*shared_.workers, [self = shared_from_this(), job] { self->produce(job); });
  }

  // On a worker: the sentence made and cut into messages, each posted to the io thread.
  void produce(const std::shared_ptr<Job>& job) {
    std::optional<ProtocolError> error;
    if (job->cancelled) return asio::post(*shared_.io, [self = shared_from_this(), job] { self->finished(job, {}); });
    const auto post = [this, self = shared_from_this(), job](std::string text, int atMs, std::size_t samples,
                                                             bool isStart) {
      asio::post(*shared_.io, [self, job, text = std::move(text), atMs, samples, isStart]() mutable {
        self->deliver(job, std::move(text), atMs, samples, isStart);
      });
    };
    try {
      pipeline::Performance performance = shared_.hooks.perform(job->request);
      const auto frames = performance.curves.frames.size();
      if (frames > static_cast<std::size_t>(shared_.options.limits.speechSeconds) * performance.fps)
        throw ProtocolError{"too-long",
                            "the sentence lasts more than " + std::to_string(shared_.options.limits.speechSeconds) +
                                " s: send it in parts",
                            job->request.id};
      auto visemes = shared_.hooks.visemes(performance.spoken.track);
      SentenceStream stream(job->request.id, std::move(performance), std::move(visemes), job->request,
                            *shared_.hooks.arkit);
      post(stream.start(), 0, 0, true);
      for (std::size_t k = 0; k < stream.chunks() && !job->cancelled; ++k)
        post(stream.chunk(k), stream.chunkStartMs(k), stream.chunkSamples(k), false);
    } catch (const ProtocolError& e) {
      error = e;
    } catch (const Error& e) {
      error = ProtocolError{errorCodeOf(e), e.what(), job->request.id};
    } catch (const std::exception& e) {
      error = ProtocolError{"internal", std::string("the service failed: ") + e.what(), job->request.id};
    }
    asio::post(*shared_.io, [self = shared_from_this(), job, error] { self->finished(job, error); });
  }

  // The job's messages not yet being written are dropped and its end said at once.
  void cancel(const std::shared_ptr<Job>& job, const std::string& reason) {
    if (job->cancelled) return;
    job->cancelled = true;
    for (auto it = out_.begin(); it != out_.end();) {
      if (it->job == job && !(writing_ && it == out_.begin())) {
        if (it->chunk) {
          --job->chunks;
          job->samples -= it->samples;
        }
        bytes_ -= it->text.size();
        it = out_.erase(it);
      } else {
        ++it;
      }
    }
    if (!closed_) urgent(endMessage(job->request.id, job->chunks, job->samples, reason));
  }

  void cancelAll(const std::string& reason) {
    queued_.clear();
    if (current_) cancel(current_, reason);
  }

  std::size_t releasedBytes() const {
    const auto now = Clock::now();
    std::size_t n = 0;
    for (const auto& o : out_)
      if (o.release <= now) n += o.text.size();
    return n;
  }

  void enqueue(Out out) {
    if (closed_) return;
    bytes_ += out.text.size();
    if (!out.job) ++controls_;
    out_.push_back(std::move(out));
    if (!out_.back().job && overQueued()) return;
    pump();
  }

  // Every reply waiting for the client counts against its limit, not only a sentence's chunks: a
  // client that sends pings or garbage and never reads would have the service queue an answer to
  // each for ever. Past kMostWaitingControls such replies, or the byte limit, it is closed.
  bool overQueued() {
    const std::size_t waiting = releasedBytes();
    if (controls_ <= kMostWaitingControls && waiting <= shared_.options.limits.bufferedBytes) return false;
    log(who() + ": the client is not reading its replies (" + std::to_string(controls_) + " answers, " +
        std::to_string(waiting) + " bytes waiting): connection closed");
    closed_ = true;  // first: what is cancelled below queues no more answers
    cancelAll("slow-reader");
    timer_.cancel();
    out_.erase(writing_ && !out_.empty() ? std::next(out_.begin()) : out_.begin(),
               out_.end());  // not one being written
    bytes_ = out_.empty() ? 0 : out_.front().text.size();
    controls_ = !out_.empty() && !out_.front().job ? 1 : 0;
    boost::system::error_code ignored;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(ws_).socket().close(ignored);
    return true;
  }

  // A control message (an error, a pong, the end of a stopped sentence): ahead of any chunk
  // that waits for its time.
  void urgent(std::string text) {
    if (closed_) return;
    const auto now = Clock::now();
    auto at = out_.begin();
    if (writing_ && at != out_.end()) ++at;
    while (at != out_.end() && at->release <= now) ++at;
    bytes_ += text.size();
    ++controls_;
    out_.insert(at, Out{std::move(text), nullptr, now, 0, false});
    if (overQueued()) return;
    timer_.cancel();
    pump();
  }

  void pump() {
    if (writing_ || out_.empty() || closed_) return;
    const auto now = Clock::now();
    if (out_.front().release > now) {
      timer_.expires_at(out_.front().release);
      timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
        if (!ec) self->pump();
      });
      return;
    }
    writing_ = true;
    ws_.text(true);
    ws_.async_write(asio::buffer(out_.front().text),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) { self->written(ec); });
  }

  void written(beast::error_code ec) {
    writing_ = false;
    if (!out_.empty()) {
      bytes_ -= out_.front().text.size();
      if (!out_.front().job) --controls_;
      out_.pop_front();
    }
    if (ec) {
      if (ec != asio::error::operation_aborted) log(who() + ": writing: " + ec.message());
      cancelAll("closed");
      closed_ = true;
      return;
    }
    pump();
  }

  websocket::stream<beast::tcp_stream> ws_;
  Shared& shared_;
  ConnectionCount count_;
  beast::flat_buffer buffer_;
  asio::steady_timer timer_;
  unsigned long long number_;
  std::string peer_;
  std::deque<Out> out_;
  std::size_t bytes_ = 0, controls_ = 0;  // controls_: the replies waiting that are not a sentence's
  bool writing_ = false, closed_ = false;
  std::shared_ptr<Job> current_;
  std::deque<SayRequest> queued_;
  unsigned long long nextId_ = 1;
};

// One HTTP request (then the connection closes), or the handshake that becomes a WsSession.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, Shared& shared)
      : stream_(std::move(socket)),
        shared_(shared),
        count_(std::make_unique<ConnectionCount>(shared)),
        number_(shared.nextSession++) {
    boost::system::error_code ec;
    const auto endpoint = stream_.socket().remote_endpoint(ec);
    peer_ = ec ? "?" : endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
  }

  void run() {
    parser_.emplace();
    parser_->body_limit(shared_.options.limits.messageBytes);
    parser_->header_limit(static_cast<std::uint32_t>(kHeaderBytes));
    stream_.expires_after(std::chrono::seconds(15));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onRead(ec); });
  }

 private:
  std::string who() const { return "#" + std::to_string(number_) + " " + peer_; }

  void onRead(beast::error_code ec) {
    if (ec == http::error::body_limit) return respond(http::status::payload_too_large, "request too long\n");
    if (ec == http::error::header_limit) {  // answered, not dropped: a client learns why
      log(who() + ": refused: a request header over 16 kB");
      return respond(http::status::request_header_fields_too_large, "request header over 16 kB\n");
    }
    if (ec) {
      if (ec != http::error::end_of_stream && ec != beast::error::timeout) log(who() + ": reading: " + ec.message());
      return;
    }
    request_ = parser_->release();
    const HttpRequest asked = requestOf(request_, false);  // the body is makeFile's to read
    HttpPolicy policy;
    policy.address = shared_.options.address;
    policy.port = shared_.port;
    policy.allowedOrigins = shared_.options.allowedOrigins;
    policy.token = shared_.options.token;
    policy.connections = shared_.connections;
    policy.connectionLimit = shared_.options.limits.connections;
    policy.hasFile = [this](const std::string& path) { return shared_.files.count(path) > 0; };
    const HttpDecision d = decide(asked, policy);
    switch (d.route) {
      case HttpRoute::Refused:
        if (!d.logged.empty()) log(who() + ": " + d.logged);
        return respond(static_cast<http::status>(d.status), d.message);
      case HttpRoute::WebSocket: {
        count_.reset();  // the WebSocket session counts itself
        auto session = std::make_shared<WsSession>(stream_.release_socket(), shared_, number_, peer_);
        shared_.sockets.remove_if([](const std::weak_ptr<WsSession>& w) { return w.expired(); });
        shared_.sockets.push_back(session);
        session->run(std::move(request_));
        return;
      }
      case HttpRoute::Say: return makeFile();
      case HttpRoute::Health: return respond(http::status::ok, "{\"ok\": true}\n", "application/json");
      case HttpRoute::Favicon: return respond(http::status::no_content, "");
      case HttpRoute::Head: return sendHead(false);
      case HttpRoute::Avatar: return sendHead(true);
      case HttpRoute::File: break;
    }
    const std::string& file = shared_.files.at(d.path);
    try {
      respond(http::status::ok, support::readFile(file), contentType(file));
    } catch (const std::exception& e) {
      log(who() + ": " + e.what());
      respond(http::status::internal_server_error, "the file could not be read\n");
    }
  }

  // On a worker, then answered from the io thread.
  void work(std::function<std::pair<std::string, std::string>()> make) {
    asio::post(*shared_.workers, [self = shared_from_this(), make = std::move(make)] {
      http::status status = http::status::ok;
      std::pair<std::string, std::string> result;
      try {
        result = make();
      } catch (const ProtocolError& e) {
        status = http::status::bad_request;
        result = {errorMessage(e) + "\n", "application/json"};
      } catch (const Error& e) {
        status = e.kind() == ErrorKind::Voice || e.kind() == ErrorKind::Data ? http::status::internal_server_error
                                                                             : http::status::bad_request;
        result = {errorMessage({errorCodeOf(e), e.what(), {}}) + "\n", "application/json"};
      } catch (const std::exception& e) {
        status = http::status::internal_server_error;
        result = {errorMessage({"internal", e.what(), {}}) + "\n", "application/json"};
      }
      if (status != http::status::ok) log(self->who() + ": " + result.first.substr(0, result.first.size() - 1));
      asio::post(*self->shared_.io,
                 [self, status, result = std::move(result)] { self->respond(status, result.first, result.second); });
    });
  }

  void makeFile() {
    const std::string body = request_.body();
    const Limits limits = shared_.options.limits;
    const Hooks& hooks = shared_.hooks;
    work([body, limits, &hooks] {
      const FileRequest r = parseFileRequest(body, limits);
      const char* type = r.format == "mp4" ? "video/mp4" : r.format == "glb" ? "model/gltf-binary" : "audio/wav";
      return std::pair<std::string, std::string>{hooks.file(r), type};
    });
  }

  void sendHead(bool armature) {
    Shared& shared = shared_;
    work([&shared, armature] {
      const std::lock_guard lock(shared.headMutex);
      auto& glb = armature ? shared.avatarGlb : shared.headGlb;
      if (!glb) glb = shared.hooks.head(armature);
      return std::pair<std::string, std::string>{*glb, "model/gltf-binary"};
    });
  }

  void respond(http::status status, std::string body, const std::string& type = "text/plain; charset=utf-8") {
    auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
    response->set(http::field::server, std::string("kouxing/") + KOUXING_VERSION_STRING);
    response->set(http::field::content_type, type);
    response->set(http::field::cache_control, "no-store");
    response->set("X-Content-Type-Options", "nosniff");
    response->keep_alive(false);
    if (request_.method() != http::verb::head) response->body() = std::move(body);
    response->prepare_payload();
    stream_.expires_after(std::chrono::seconds(60));
    http::async_write(stream_, *response, [self = shared_from_this(), response](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  beast::tcp_stream stream_;
  Shared& shared_;
  std::unique_ptr<ConnectionCount> count_;
  unsigned long long number_;
  std::string peer_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  http::request<http::string_body> request_;
};

void accept(tcp::acceptor& acceptor, Shared& shared) {
  acceptor.async_accept(*shared.io, [&acceptor, &shared](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (ec != asio::error::operation_aborted) log("accepting: " + ec.message());
      if (!acceptor.is_open() || shared.stopping) return;
    } else {
      auto session = std::make_shared<HttpSession>(std::move(socket), shared);
      session->run();
    }
    accept(acceptor, shared);
  });
}

// The page's files under the web folder, by the URL path each is served at.
std::map<std::string, std::string> webFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  if (dir.empty() || !std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    files["/" + std::filesystem::relative(entry.path(), dir).generic_string()] = entry.path().string();
  }
  return files;
}

}  // namespace

int run(const ServeOptions& options, const Hooks& hooks) {
  // First, so that it goes last: sessions still in the io context's queue when it is destroyed
  // count themselves out of it.
  Shared shared(options, hooks);
  asio::io_context io(1);
  const int workerCount =
      options.workers > 0 ? options.workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  asio::thread_pool workers(static_cast<std::size_t>(workerCount));
  shared.io = &io;
  shared.workers = &workers;
  shared.files = webFiles(hooks.webDir);

  tcp::acceptor acceptor(io);
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(options.address, ec);
  if (ec) throw Error(ErrorKind::Argument, "--listen: \"" + options.address + "\" is not an IP address");
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(options.port));
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw Error(ErrorKind::Argument,
                "cannot listen on " + options.address + ":" + std::to_string(options.port) + ": " + ec.message());
  shared.port = acceptor.local_endpoint().port();
  const std::string shownAddress =
      options.address.find(':') != std::string::npos ? "[" + options.address + "]" : options.address;
  log("listening on http://" + shownAddress + ":" + std::to_string(shared.port) + "/ (WebSocket /ws), " +
      std::to_string(workerCount) + " workers" + (options.token ? ", token required" : "") +
      (shared.files.empty() ? ", no page (its files are not installed)" : ""));
  if (options.listening) options.listening(shared.port);
  accept(acceptor, shared);

  asio::signal_set signals(io, SIGTERM, SIGINT);
  asio::steady_timer deadline(io);
  std::function<void()> shutdownCheck;
  std::optional<Clock::time_point> stopAsked;
  signals.async_wait([&](beast::error_code error, int signal) {
    if (error) return;
    stopAsked = Clock::now();
    log(std::string(signal == SIGTERM ? "SIGTERM" : "SIGINT") + ": closing");
    shared.stopping = true;
    acceptor.close();
    for (auto& weak : shared.sockets)
      if (auto s = weak.lock()) s->shutdown();
    // Done when every connection has closed; those that do not close in 3 s are cut.
    const auto cutAt = *stopAsked + std::chrono::seconds(3);
    shutdownCheck = [&, cutAt] {
      if (shared.connections == 0 || Clock::now() >= cutAt) return io.stop();
      deadline.expires_after(std::chrono::milliseconds(20));
      deadline.async_wait([&shutdownCheck](beast::error_code e) {
        if (!e) shutdownCheck();
      });
    };
    shutdownCheck();
  });
  io.run();
  // The workers finish what they hold (a sentence is cut at its next chunk; a file is made
  // whole), but not for ever: a worker stuck past the deadline (a voice or ffmpeg that hangs)
  // does not keep the service from exiting.
  std::mutex joinMutex;
  std::condition_variable joinedSignal;
  bool joined = false;
  std::thread joiner([&] {
    workers.join();
    const std::lock_guard lock(joinMutex);
    joined = true;
    joinedSignal.notify_all();
  });
  {
    // until a second before the deadline, counted from the signal (the rest for leaving)
    std::unique_lock lock(joinMutex);
    const auto giveUpAt = stopAsked.value_or(Clock::now()) + std::chrono::seconds(kShutdownSeconds - 1);
    if (!joinedSignal.wait_until(lock, giveUpAt, [&] { return joined; })) {
      log("a worker did not finish within " + std::to_string(kShutdownSeconds - 1) +
          " s of the signal: exiting without it");
      if (hooks.abandon) hooks.abandon();
      std::fflush(nullptr);
      std::_Exit(0);
    }
  }
  joiner.join();
  log("stopped");
  return 0;
}

}  // namespace kouxing::serve
