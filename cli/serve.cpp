// kouxing serve: the live service (serve/server.h) with the functions `say` and `export` run as
// its hooks, so that what a client hears and sees is what `say` would make of the same text and
// options.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <string>

#include "cli/common.h"
#include "export/shapes.h"
#include "gltf/animated.h"
#include "media/audio_file.h"
#include "media/sink.h"
#include "pipeline/export.h"
#include "serve/server.h"
#include "support/files.h"
#include "visemes/assign.h"

namespace kouxing::cli {

namespace {

const char* kServeHelp =
    "usage: kouxing serve [--port N] [--listen ADDR] [--token T] [--allow-origin ORIGIN]…\n"
    "                     [--port-file F] [--workers N] [--max-text BYTES] [--max-connections N]\n"
    "                     [--max-buffered KIB] [--idle-timeout S] [--voice espeak[+VARIANT]]\n"
    "                     [--table F.yaml] [--durations F.yaml] [--coart METHOD] [--fps N]\n"
    "                     [--jaw A] [--lips A] [--head HEAD.glb] [--rig RIG.yaml]\n"
    "\n"
    "A local service that speaks sentences as clients ask for them (docs/serve.md):\n"
    "  ws://HOST:PORT/ws  send {\"type\":\"say\",\"text\":\"你好\"} (options: id, rate, voice, pitch,\n"
    "                 sampleRate, chunkMs, pace, aheadMs) and get back \"start\" (the phones and\n"
    "                 syllables, timed), \"chunk\"s (16-bit PCM audio in base64, ARKit weights per\n"
    "                 frame, TalkingHead's streamAudio fields) and \"end\"; {\"type\":\"stop\"} cuts\n"
    "                 the sentence short\n"
    "  POST /say      {\"text\": …, \"format\": \"mp4\"|\"glb\"|\"wav\"}: the whole file\n"
    "  GET /          a page where the head speaks what is typed (three.js), /head.glb its head\n"
    "Loopback only unless --listen ADDR; every request's Host must name the service and a page's\n"
    "Origin must be its own (or --allow-origin); --listen on another address needs --token (or\n"
    "KOUXING_TOKEN; 16 bytes or more), which each request then carries (?token=T or\n"
    "Authorization: Bearer T).\n"
    "SIGTERM or SIGINT closes every connection and exits 0.\n"
    "  --port N        the port (default 8765; 0: any free one, said on stderr and in --port-file)\n"
    "  --workers N     threads making sentences (default: one a core)\n"
    "  --max-text B    bytes of text a sentence (default 4000); --max-connections N (64);\n"
    "                  --max-buffered KIB made but not read before a sentence is dropped (8192);\n"
    "                  --idle-timeout S (120)\n"
    "  the voice and coarticulation options, --head and --rig as for say (the client chooses rate,\n"
    "  voice and pitch per sentence)\n";

// The request's options as say's, for performanceOf.
Args argsOf(const Args& served, const serve::SayRequest& r) {
  Args a = served;
  a.positional = {r.text};
  if (r.rate) a.options["--rate"] = support::shortest(static_cast<float>(*r.rate));
  if (r.voice) a.options["--voice"] = *r.voice;
  if (r.pitch) a.options["--pitch"] = std::to_string(*r.pitch);
  if (r.still && *r.still) a.options["--still"] = "";
  if (r.still && !*r.still) a.options.erase("--still");
  if (r.seed) a.options["--seed"] = std::to_string(*r.seed);
  return a;
}

// The folders the requests are writing in now, removed if the service exits before they end.
std::mutex gFoldersMutex;
std::set<std::string> gFolders;

// A request's own folder in the temporary folder: made by mkdtemp (a new name, created
// exclusively, mode 0700), so that no other user can plant a link or a FIFO where its files go
// (a predictable name there let one make the service overwrite a file or stall); removed with
// what is in it.
class PrivateFolder {
 public:
  PrivateFolder() {
    std::error_code ec;
    std::string path = (std::filesystem::temp_directory_path(ec) / "kouxing-serve-XXXXXX").string();
    if (ec) path = "/tmp/kouxing-serve-XXXXXX";
    if (!::mkdtemp(path.data()))
      throw Error(ErrorKind::Limit, std::string("cannot make a request's folder (") + std::strerror(errno) + ")");
    path_ = path;
    const std::lock_guard lock(gFoldersMutex);
    gFolders.insert(path_);
  }
  ~PrivateFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
    const std::lock_guard lock(gFoldersMutex);
    gFolders.erase(path_);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The bytes of a file written by the media code (by path: ffmpeg writes the video) into a
// private folder of its own, then removed.
std::string throughFile(const std::string& extension, const std::function<void(media::Output&)>& write) {
  const PrivateFolder folder;
  const std::string path = folder.path() + "/out" + extension;
  {
    media::Output output(path);
    write(output);
    output.commit();
  }
  return support::readFile(path);
}

}  // namespace

int cmdServe(const Args& a) {
  if (a.help) return std::cout << kServeHelp, 0;
  if (!a.positional.empty()) throw UsageError("serve takes no TEXT: clients send it");
  serve::ServeOptions o;
  o.port = wholeOption(a, "--port", 0, 65535).value_or(o.port);
  o.address = option(a, "--listen").value_or("127.0.0.1");
  o.token = option(a, "--token");
  const char* fromEnvironment = std::getenv("KOUXING_TOKEN");
  if (!o.token && fromEnvironment) o.token = fromEnvironment;
  // a token a client could guess is none: an empty one matched every request that carried one
  if (o.token && o.token->size() < serve::kShortestToken)
    throw UsageError(std::string(option(a, "--token") ? "--token" : "KOUXING_TOKEN") + " is " +
                     std::to_string(o.token->size()) + " bytes: a token needs at least " +
                     std::to_string(serve::kShortestToken) + " (openssl rand -hex 16 makes one of 32)");
  const bool loopback = o.address.starts_with("127.") || o.address == "::1";
  if (!loopback && !o.token)
    throw UsageError("--listen " + o.address + " opens the service to a network: give it --token T (or KOUXING_TOKEN)");
  if (auto origins = option(a, "--allow-origin")) {
    std::stringstream list(*origins);
    for (std::string origin; std::getline(list, origin, ',');)
      if (!origin.empty()) o.allowedOrigins.push_back(origin);
  }
  o.workers = wholeOption(a, "--workers", 0, 64).value_or(0);
  o.limits.textBytes = static_cast<std::size_t>(wholeOption(a, "--max-text", 1, 1 << 20).value_or(4000));
  o.limits.connections = wholeOption(a, "--max-connections", 1, 10000).value_or(o.limits.connections);
  o.limits.bufferedBytes =
      static_cast<std::size_t>(wholeOption(a, "--max-buffered", 16, 1 << 20).value_or(8192)) * 1024;
  o.limits.idleSeconds = wholeOption(a, "--idle-timeout", 1, 86400).value_or(o.limits.idleSeconds);
  if (const auto portFile = option(a, "--port-file"))
    o.listening = [path = *portFile](int port) {
      media::Output out(path);
      out.write(std::to_string(port) + "\n");
      out.commit();
    };
  if (option(a, "--syllables") || option(a, "--textgrid") || option(a, "--audio"))
    throw UsageError("serve speaks what clients send: --syllables, --textgrid and --audio are for say");

  // Loaded once here, so that a bad option or file is said before the service listens.
  const visemes::VisemeTable table = loadVisemeTable(a);
  loadDurations(a);
  const coart::Options coart = coartOptions(a);
  const auto model = std::make_shared<const muscle::FaceModel>(loadFaceModel(a));
  const pipeline::AssetPaths paths = assetPaths(a);
  const exporting::ShapeTable shapes = pipeline::loadShapeTable(paths, table);

  serve::Hooks hooks;
  hooks.fps = coart.fps;
  hooks.arkit = std::make_shared<const exporting::ShapeSolver>(*model, shapes[exporting::ShapeSet::Arkit]);
  hooks.perform = [a](const serve::SayRequest& r) {
    if (r.text.empty()) throw BadInput("<text>: no text to say");
    // One frontend a worker thread (a Frontend belongs to one thread), made by its first sentence.
    thread_local std::optional<frontend::Frontend> frontend;
    if (!frontend) frontend.emplace(makeFrontend(a));
    return performanceOf(argsOf(a, r), nullptr, &*frontend);
  };
  // The viseme table as on disk now, as perform reads it (an edited table takes effect at the
  // next sentence, in the curves and in TalkingHead's visemes alike).
  hooks.visemes = [a](const frontend::PhoneTrack& track) { return visemes::assignVisemes(track, loadVisemeTable(a)); };

  // The morph basis the glb files carry, fitted once (about 3 s) when first asked for.
  auto basisMutex = std::make_shared<std::mutex>();
  auto basis = std::make_shared<std::optional<exporting::MorphBasis>>();
  auto fittedBasis = [a, table, coart, model, basisMutex, basis]() -> const exporting::MorphBasis& {
    const std::lock_guard lock(*basisMutex);
    if (!*basis) {
      const auto corpus = pipeline::fittingCorpus(makeFrontend(a), loadDurations(a), table, coart);
      basis->emplace(exporting::fitMorphBasis(*model, corpus.training, corpus.heldOut));
    }
    return **basis;
  };
  const pipeline::Picture picture = pictureOptions(a, "portrait");
  auto glb = [model, shapes, picture, fittedBasis](const coart::ControlCurves& curves, bool armature,
                                                   bool neckNode = false) {
    pipeline::SceneOptions options;
    options.shapeSets = {exporting::ShapeSet::Arkit};
    options.readyPlayerMeArmature = armature;
    options.neckNode = neckNode;
    options.picture = picture;
    return gltf::writeAnimatedGltf(pipeline::animatedScene(*model, fittedBasis(), curves, shapes, options), true);
  };
  hooks.head = [glb, coart](bool armature) {
    coart::ControlCurves rest;
    rest.fps = coart.fps;
    rest.timesMs = {0};
    rest.frames = {muscle::Controls{}};
    return glb(rest, armature, /*neckNode=*/true);  // the page turns the head on it
  };
  // Files are made one at a time: the media code's temporary files and ffmpeg are per process.
  auto fileMutex = std::make_shared<std::mutex>();
  hooks.file = [a, hooks, glb, model, picture, fileMutex](const serve::FileRequest& r) {
    const pipeline::Performance performance = hooks.perform(r.say);
    if (r.format == "glb") return glb(performance.curves, false);
    if (!performance.spoken.speech && r.format == "wav") throw BadInput("<text>: no speech to send (no voice)");
    const std::lock_guard lock(*fileMutex);
    if (r.format == "wav")
      return throughFile(".wav", [&](media::Output& out) {
        media::writeWav(out, performance.spoken.speech->sampleRate, performance.videoAudio());
      });
    thread_local std::optional<pipeline::Painter> painter;
    if (!painter) painter.emplace(model, pipeline::framedOn(picture, *model));
    return throughFile(".mp4", [&](media::Output& out) {
      media::Mp4Sink sink(out);
      pipeline::play(performance, *painter, sink);
    });
  };
  const auto web = paths.dataDir / "web";
  if (std::filesystem::is_regular_file(web / "index.html")) hooks.webDir = web.string();
  hooks.abandon = [] {  // the service exits with a request still being made: its files go
    const std::lock_guard lock(gFoldersMutex);
    for (const auto& folder : gFolders) {
      std::error_code ignored;
      std::filesystem::remove_all(folder, ignored);
    }
  };
  hooks.sampleRate = 22050;  // espeak-ng's: what a sentence's audio is at unless a client asks for another
  return serve::run(o, hooks);
}

}  // namespace kouxing::cli
