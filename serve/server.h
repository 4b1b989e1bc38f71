// kouxing serve: a local HTTP and WebSocket service (Boost.Beast) that speaks sentences as they
// are asked for: a client sends text over /ws and gets back, chunk by chunk, the audio, ARKit
// weights, TalkingHead's streamAudio fields and the phones (serve/protocol.h, docs/serve.md);
// POST /say returns a whole file; / is a page where a head speaks in the browser. What it says
// comes through Hooks, so that this module opens no table itself: the CLI (cli/serve.cpp) gives
// it the functions `say` and `export` run.
//
// Security: loopback unless told otherwise; every request's Host must name this service (no DNS
// rebinding) and a browser's Origin must be this service's own page or one allowed; with a token,
// every request must carry it. Clients never name files.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "export/solve.h"
#include "pipeline/pipeline.h"
#include "serve/http.h"  // hostAllowed, originAllowed: the checks every request passes
#include "serve/protocol.h"
#include "visemes/assign.h"

namespace kouxing::serve {

// The shortest token the service takes, in bytes (`openssl rand -hex 16` makes one of 32).
inline constexpr std::size_t kShortestToken = 16;
// The most seconds from SIGTERM to the service's exit.
inline constexpr int kShutdownSeconds = 8;

struct Hooks {
  // A sentence's performance, as `say` makes it for the request's text and options. May throw a
  // kouxing::Error (said to the client with its place) and runs on a worker thread.
  std::function<pipeline::Performance(const SayRequest&)> perform;
  // The Oculus-style viseme track of a performance's phones (for TalkingHead's fields).
  std::function<visemes::VisemeTrack(const frontend::PhoneTrack&)> visemes;
  // ARKit's 52 shapes solved from the posed head (shared by the workers; solve() is const).
  std::shared_ptr<const exporting::ShapeSolver> arkit;
  // POST /say: the bytes of a whole file (mp4, glb or wav) for a request; runs on a worker.
  std::function<std::string(const FileRequest&)> file;
  // GET /head.glb: the head with ARKit's shapes as morph targets, for the page; GET /avatar.glb
  // the same in a Ready Player Me armature, for TalkingHead (`armature` true). Runs on a worker.
  std::function<std::string(bool armature)> head;
  // Called when the service exits with workers still busy past the shutdown deadline (they are
  // not waited for): remove what they were writing. May be empty.
  std::function<void()> abandon;
  std::string webDir;      // the page's files (index.html, …); empty: no page
  int sampleRate = 22050;  // the voice's own
  int fps = 30;
};

struct ServeOptions {
  std::string address = "127.0.0.1";
  int port = 8765;                          // 0: any free port (said on stderr and in portFile)
  std::function<void(int port)> listening;  // told the port once listening (for --port-file)
  std::optional<std::string> token;         // required of every request when given (kShortestToken bytes or more)
  std::vector<std::string> allowedOrigins;  // besides the service's own ("http://HOST:PORT")
  Limits limits;
  int workers = 0;  // threads making sentences; 0: one a core
};

// Serves until SIGTERM or SIGINT, then closes every connection (WebSocket close "going away") and
// returns 0: within kShutdownSeconds, whatever a worker waits on (connections still open after 3 s
// are cut; workers still busy 7 s after the signal are not waited for: Hooks::abandon, then the
// process exits 0). Throws a kouxing::Error when it cannot listen.
int run(const ServeOptions& options, const Hooks& hooks);

}  // namespace kouxing::serve
