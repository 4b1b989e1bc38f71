// kouxing batch: a manifest of sentences (JSON Lines or TSV) rendered into a folder, one line at a
// time, each output written whole (media/output.h); a failing line is reported and the rest go on;
// a rerun skips the lines whose outputs are all there. Schedulers split it: --shard K/N takes every
// N-th line from K, read from Slurm's job-array or Kubernetes' indexed-job variables when not
// given; --jobs N runs N worker processes of this program, each handed the next line as it comes
// free. The manifest is read once, by this process, as a stream (a file, a pipe, a FIFO or -:
// memory stays flat in its length but for the ids seen, kept to refuse a duplicate), and the
// summary is written as it goes, in the manifest's order.
#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <unordered_set>
#include <vector>

#include "cli/common.h"
#include "export/basis.h"
#include "frontend/track_io.h"
#include "gltf/animated.h"
#include "media/audio_file.h"
#include "media/output.h"
#include "media/sink.h"
#include "muscle/controls.h"
#include "pipeline/export.h"
#include "pipeline/manifest.h"
#include "pipeline/pipeline.h"
#include "support/files.h"
#include "support/json.h"

namespace kouxing::cli {

namespace fs = std::filesystem;

namespace {

const char* kBatchHelp =
    "usage: kouxing batch MANIFEST -o DIR/ [--outputs mp4,wav,textgrid,curves,glb] [--jobs N]\n"
    "                     [--shard K/N | --shard-count N] [--format jsonl|tsv] [--stream-wait S]\n"
    "                     [say's options for every line]\n"
    "\n"
    "Renders every sentence of MANIFEST into DIR (made if missing): DIR/ID.mp4, ID.wav,\n"
    "ID.TextGrid, ID.csv (the curves, as kouxing curves prints them) and ID.glb (as kouxing export\n"
    "makes it, its speech beside it as ID.wav), each written whole. MANIFEST is JSON Lines (an\n"
    "object a line) or, named *.tsv or with --format tsv, TSV (a header line naming the columns);\n"
    "a file, or a stream read once as it comes (a pipe, a FIFO, <(...), - for standard input); a\n"
    "line over 1 MiB stops it (exit 2). Blank lines and lines starting with # are skipped. Each\n"
    "line has an id (letters, digits and UTF-8, no path separators, not starting with '.', at\n"
    "most 100 bytes, none twice) and one of text, syllables or textgrid (files relative to the\n"
    "manifest, or to the current folder for a stream), and may set audio (a recording, relative\n"
    "to the same), rate, voice, pitch, view, size, fps, frame, background, seed, still\n"
    "(true/false) and outputs (a list, or comma-separated in TSV). The command line's options apply to every line; a\n"
    "line's own fields override them.\n"
    "  --outputs L  the outputs of lines that do not say (default mp4)\n"
    "  --shard K/N  this run's share: the lines K, K+N, K+2N, … (0 <= K < N); unset, from Slurm's\n"
    "               SLURM_ARRAY_TASK_ID (less SLURM_ARRAY_TASK_MIN, over SLURM_ARRAY_TASK_STEP) of\n"
    "               SLURM_ARRAY_TASK_COUNT, or Kubernetes' JOB_COMPLETION_INDEX of --shard-count N\n"
    "  --jobs N     worker processes on this machine, each given the next line when it is free\n"
    "               (1-64; default one a core: on two cores, two workers made a corpus 1.34x as\n"
    "               fast as one, docs/corpus.md)\n"
    "  --format F   jsonl or tsv (default: tsv for a name ending in .tsv, else jsonl)\n"
    "  --stream-wait S  give up on a stream that sends nothing for S seconds (default 300)\n"
    "A line whose outputs are all in DIR is skipped (a killed run resumes). At the end the summary\n"
    "goes to DIR/summary.json (DIR/summary-K-of-N.json for a shard): each line's id, status (done,\n"
    "skipped or failed), seconds, frames and message. Progress goes to a terminal. Exit 1 when a\n"
    "line failed (each is listed), 2 when the manifest or an option is wrong (a manifest that\n"
    "stops being readable part way still gets its summary of the lines before).\n";

constexpr std::size_t kMaxLineBytes = 1 << 20;
constexpr std::size_t kFailuresListed = 100;

std::string extensionOf(const std::string& output) {
  if (output == "textgrid") return ".TextGrid";
  if (output == "curves") return ".csv";
  return "." + output;
}

// A line's fields that become say's options of the same meaning.
const std::map<std::string, std::string> kValueFields = {
    {"rate", "--rate"}, {"voice", "--voice"}, {"pitch", "--pitch"},           {"view", "--view"}, {"size", "--size"},
    {"fps", "--fps"},   {"frame", "--frame"}, {"background", "--background"}, {"seed", "--seed"}};
// Fields naming a file relative to the manifest.
const std::map<std::string, std::string> kFileFields = {
    {"syllables", "--syllables"}, {"textgrid", "--textgrid"}, {"audio", "--audio"}};

using Line = pipeline::ManifestLine;

// The manifest's sentences, read once as a stream (support::InputLines: a file, a pipe, a FIFO or
// standard input; memory that of one line) through the parser (pipeline/manifest.h). A line over
// 1 MiB, a stream that stalls or a wrong TSV header stops the read (kouxing::Error, its line).
class Manifest {
 public:
  Manifest(const std::string& path, bool tsv, std::vector<std::string> defaultOutputs, double waitSeconds)
      : path_(path == "-" ? "<stdin>" : path),
        lines_(path, kMaxLineBytes, waitSeconds),
        parser_(tsv, std::move(defaultOutputs)) {}

  // The next sentence, or nothing at the end.
  std::optional<Line> next() {
    std::string text;
    while (lines_.next(text)) {
      try {
        if (auto line = parser_.line(text, lines_.number())) return line;
      } catch (const Error& e) {
        throw BadInput(e.in(path_));
      }
    }
    return std::nullopt;
  }
  bool isStream() const { return lines_.isStream(); }
  const std::string& name() const { return path_; }

 private:
  std::string path_;
  support::InputLines lines_;
  pipeline::ManifestParser parser_;
};

// What became of a line.
struct Entry {
  std::size_t number = 0;
  std::string id, status, message;
  double seconds = 0;
  std::size_t frames = 0;
};

std::string entryJson(const Entry& e) {
  support::Json j{
      {"line", e.number}, {"id", e.id}, {"status", e.status}, {"seconds", std::round(e.seconds * 1000) / 1000}};
  if (e.status != "skipped" && e.status != "failed") j["frames"] = e.frames;
  if (!e.message.empty()) j["message"] = e.message;
  return j.dump(-1, ' ', false, support::Json::error_handler_t::replace);  // one line; bad bytes as U+FFFD
}

struct Shard {
  std::size_t k = 0, n = 1;
};

std::optional<long long> wholeVariable(const char* name) {
  const char* value = std::getenv(name);
  if (!value || !*value) return std::nullopt;
  const auto v = decimalNumber(value);
  if (!v || *v != std::floor(*v) || *v < 0 || *v > 1e9)
    throw UsageError(std::string(name) + "=" + shown(value) + " is not a whole number");
  return static_cast<long long>(*v);
}

Shard shardOf(const Args& a) {
  Shard s;
  const auto count = wholeOption(a, "--shard-count", 1, 1000000);
  if (auto given = option(a, "--shard")) {
    const auto slash = given->find('/');
    const auto k = slash == std::string::npos ? std::nullopt : decimalNumber(given->substr(0, slash));
    const auto n = slash == std::string::npos ? std::nullopt : decimalNumber(given->substr(slash + 1));
    if (!k || !n || *k != std::floor(*k) || *n != std::floor(*n) || *n < 1 || *k < 0 || *k >= *n || *n > 1000000)
      throw UsageError("--shard takes K/N with 0 <= K < N (e.g. 0/4)");
    if (count) throw UsageError("give --shard or --shard-count, not both");
    return {static_cast<std::size_t>(*k), static_cast<std::size_t>(*n)};
  }
  if (const auto id = wholeVariable("SLURM_ARRAY_TASK_ID")) {
    const auto total = wholeVariable("SLURM_ARRAY_TASK_COUNT");
    if (!total || *total < 1) throw UsageError("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
    const long long first = wholeVariable("SLURM_ARRAY_TASK_MIN").value_or(0);
    const long long step = std::max(1LL, wholeVariable("SLURM_ARRAY_TASK_STEP").value_or(1));
    const long long k = (*id - first) / step;
    if (*id < first || k >= *total)
      throw UsageError("SLURM_ARRAY_TASK_ID " + std::to_string(*id) + " is not one of the array's " +
                       std::to_string(*total) + " tasks from " + std::to_string(first));
    return {static_cast<std::size_t>(k), static_cast<std::size_t>(*total)};
  }
  if (const auto index = wholeVariable("JOB_COMPLETION_INDEX")) {
    if (!count) throw UsageError("JOB_COMPLETION_INDEX is set: give --shard-count N (the Job's completions)");
    if (*index >= *count)
      throw UsageError("JOB_COMPLETION_INDEX " + std::to_string(*index) + " is not below --shard-count " +
                       std::to_string(*count));
    return {static_cast<std::size_t>(*index), static_cast<std::size_t>(*count)};
  }
  if (count) throw UsageError("--shard-count is for Kubernetes' indexed jobs (JOB_COMPLETION_INDEX is not set)");
  return s;
}

// The options of the batch that every line gets (say's, and the assets'), as say would parse them.
Args lineArgs(const Args& batch, const Line& line, const fs::path& manifestDir) {
  Args a;
  for (const auto& [key, value] : batch.options)
    if (key != "-o" && key != "--outputs" && key != "--jobs" && key != "--shard" && key != "--shard-count" &&
        key != "--worker" && key != "--summary-part")
      a.options[key] = value;
  for (const auto& [field, value] : line.fields) {
    if (auto v = kValueFields.find(field); v != kValueFields.end()) a.options[v->second] = value;
    if (auto f = kFileFields.find(field); f != kFileFields.end())
      a.options[f->second] = fs::path(value).is_absolute() ? value : (manifestDir / value).string();
  }
  if (auto still = line.fields.find("still"); still != line.fields.end()) {
    if (still->second == "true")
      a.options["--still"] = "";
    else
      a.options.erase("--still");
  }
  if (auto text = line.fields.find("text"); text != line.fields.end()) a.positional = {text->second};
  return a;
}

// The curves as `kouxing curves` prints them (speech's columns, and the alive layer's unless still).
std::string curvesCsvOf(const pipeline::Performance& performance, const Args& a) {
  return curvesCsv(performance.curves, aliveOptions(a).any() ? muscle::kControlCount : muscle::kSpeechControlCount);
}

// Done before: every output in `outDir` as a file (a folder of an output's name is not one; the
// line is made, and fails where the folder stands in its way).
bool outputsDone(const fs::path& outDir, const Line& line) {
  std::error_code ec;
  for (const auto& o : line.outputs)
    if (!fs::is_regular_file(outDir / (line.id + extensionOf(o)), ec)) return false;
  return true;
}

// Renders the lines; reuses the head, its painter (while the picture stays) and the morph basis.
class Renderer {
 public:
  Renderer(const Args& batch, fs::path manifestDir, fs::path outDir)
      : batch_(batch), manifestDir_(std::move(manifestDir)), outDir_(std::move(outDir)) {}

  // The line's outputs, all of them or none (an exception, the temporary files removed).
  std::size_t render(const Line& line) {
    const Args a = lineArgs(batch_, line, manifestDir_);
    const auto has = [&](const char* o) {
      return std::find(line.outputs.begin(), line.outputs.end(), o) != line.outputs.end();
    };
    const auto path = [&](const char* o) { return (outDir_ / (line.id + extensionOf(o))).string(); };
    try {
      const pipeline::Picture picture = pictureOptions(a, "portrait");
      if (has("mp4") && (picture.width() % 2 || picture.height() % 2))
        throw UsageError("video needs an even width and height (size)");
      if (!frontend_) frontend_.emplace(makeFrontend(a));
      const pipeline::Performance performance = performanceOf(a, nullptr, &*frontend_);
      if (has("wav") && !performance.spoken.speech) throw BadInput("no speech for the wav (voice none)");
      if (has("textgrid")) {
        std::ostringstream grid;
        frontend::writeTextGrid(grid, performance.spoken.track);
        emit(path("textgrid"), grid.str());
      }
      if (has("curves")) emit(path("curves"), curvesCsvOf(performance, a));
      if (has("wav") || (has("glb") && performance.spoken.speech))
        media::writeWav(outputs().prepare(path("wav")), performance.spoken.speech->sampleRate,
                        performance.videoAudio());
      if (has("glb")) emit(path("glb"), glb(a, performance, picture, line.id));
      if (has("mp4")) {
        media::Mp4Sink sink(outputs().prepare(path("mp4")));
        pipeline::play(performance, painterFor(a, picture), sink);
      }
      outputs().commitAll();
      return performance.curves.frames.size();
    } catch (...) {
      outputs().abandonAll();
      throw;
    }
  }

 private:
  const muscle::FaceModel& model(const Args& a) {
    if (!model_) model_ = std::make_shared<const muscle::FaceModel>(loadFaceModel(a));
    return *model_;
  }

  pipeline::Painter& painterFor(const Args& a, const pipeline::Picture& picture) {
    std::string key;
    for (const char* k : {"--size", "--view", "--frame", "--background", "--subdivision"})
      key += option(a, k).value_or("") + "\n";
    if (!painter_ || key != painterKey_) {
      painter_.reset();  // one GL context at a time
      model(a);
      painter_.emplace(model_, picture);
      painterKey_ = key;
    }
    return *painter_;
  }

  std::string glb(const Args& a, const pipeline::Performance& performance, const pipeline::Picture& picture,
                  const std::string& id) {
    if (!basis_) {  // the tables and the basis once: the assets are the batch's, not a line's
      const pipeline::AssetPaths paths = assetPaths(a);
      const visemes::VisemeTable table = pipeline::loadVisemeTable(paths);
      shapes_.emplace(pipeline::loadShapeTable(paths, table));
      const auto corpus = pipeline::fittingCorpus(*frontend_, loadDurations(a), table, coartOptions(a));
      basis_.emplace(exporting::fitMorphBasis(model(a), corpus.training, corpus.heldOut));
    }
    pipeline::SceneOptions options;
    options.subdivisionLevels = picture.subdivisionLevels;
    options.picture = picture;
    if (performance.spoken.speech) {
      options.audioFile = id + ".wav";
      options.audioStartMs = performance.spoken.audioStartMs;
    }
    return gltf::writeAnimatedGltf(pipeline::animatedScene(model(a), *basis_, performance.curves, *shapes_, options),
                                   true);
  }

  const Args& batch_;
  fs::path manifestDir_, outDir_;
  std::shared_ptr<const muscle::FaceModel> model_;
  std::optional<frontend::Frontend> frontend_;
  std::optional<pipeline::Painter> painter_;
  std::string painterKey_;
  std::optional<exporting::MorphBasis> basis_;
  std::optional<exporting::ShapeTable> shapes_;
};

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A line rendered, as its entry (failed with the reason when it could not be).
Entry renderEntry(Renderer& renderer, const Line& line, const std::string& manifestName) {
  Entry e;
  e.number = line.number;
  e.id = line.id;
  const auto started = Clock::now();
  try {
    e.frames = renderer.render(line);
    e.status = "done";
  } catch (const std::bad_alloc&) {
    e.status = "failed", e.message = "out of memory";
  } catch (const std::exception& ex) {
    e.status = "failed";
    e.message = manifestName + ":" + std::to_string(line.number) + " (" + line.id + "): " + shown(ex.what());
  }
  e.seconds = secondsSince(started);
  return e;
}

// A line as the parent hands it to a worker (one JSON object a line), and back.
std::string lineJson(const Line& line) {
  support::Json j{{"line", line.number}, {"index", line.index}, {"id", line.id}, {"outputs", line.outputs}};
  j["fields"] = support::Json::object();
  for (const auto& [key, value] : line.fields) j["fields"][key] = value;
  return j.dump(-1, ' ', false, support::Json::error_handler_t::replace) + "\n";
}

Line lineFromJson(const std::string& text) {
  const support::Json o = support::Json::parse(text, nullptr, false);
  if (o.is_discarded() || !o.is_object()) throw Error(ErrorKind::Limit, "a worker was handed a broken line");
  Line line;
  line.number = o.value("line", std::size_t{0});
  line.index = o.value("index", std::size_t{0});
  line.id = o.value("id", "");
  line.outputs = o.value("outputs", std::vector<std::string>{});
  const support::Json fields = o.value("fields", support::Json::object());  // kept: items() refers to it
  for (const auto& [key, value] : fields.items()) line.fields[key] = value.get<std::string>();
  return line;
}

void writeWhole(int fd, const std::string& bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t wrote = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) throw Error(ErrorKind::Limit, std::string("a worker's socket (") + std::strerror(errno) + ")");
    done += static_cast<std::size_t>(wrote);
  }
}

// Bytes from a socket into `buffer` until it holds a whole line; false at the end (the other side
// closed). Blocking.
bool readLineFrom(int fd, std::string& buffer, std::string& line) {
  for (;;) {
    if (const auto end = buffer.find('\n'); end != std::string::npos) {
      line = buffer.substr(0, end);
      buffer.erase(0, end + 1);
      return true;
    }
    char chunk[65536];
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
}

// A worker of --jobs: lines from the parent over its socket, each rendered and its entry sent
// back, until the parent closes the socket.
int workerMain(const Args& a, const std::string& manifestName, const fs::path& manifestDir, const fs::path& outDir,
               int fd) {
  Renderer renderer(a, manifestDir, outDir);
  std::string buffer, text;
  while (readLineFrom(fd, buffer, text))
    writeWhole(fd, entryJson(renderEntry(renderer, lineFromJson(text), manifestName)) + "\n");
  return 0;
}

// Counts and lists what the lines came to, for the summary and the end.
struct Tally {
  std::size_t done = 0, skipped = 0, failed = 0, frames = 0;
  std::vector<std::string> failures;
  void add(const Entry& e) {
    if (e.status == "done") ++done, frames += e.frames;
    if (e.status == "skipped") ++skipped;
    if (e.status == "failed" && failures.size() < kFailuresListed) failures.push_back(e.message);
    if (e.status == "failed") ++failed;
  }
};

// The summary, written as the entries come (committed at the end).
class Summary {
 public:
  // Its own output, not among the lines' (which are committed a line at a time).
  explicit Summary(const std::string& path) : out_(path) {}
  void commit() { out_.commit(); }
  void add(const Entry& e) {
    out_.write(std::string(first_ ? "{\"lines\": [\n  " : ",\n  ") + entryJson(e));
    first_ = false;
    tally.add(e);
  }
  void finish(Shard shard, double seconds) {
    support::Json totals{{"shard", std::to_string(shard.k) + "/" + std::to_string(shard.n)},
                         {"done", tally.done},
                         {"skipped", tally.skipped},
                         {"failed", tally.failed},
                         {"frames", tally.frames},
                         {"seconds", std::round(seconds * 1000) / 1000}};
    const std::string tail = totals.dump(
        -1, ' ', false, support::Json::error_handler_t::replace);  // {"done":…}: its members after the lines
    out_.write(std::string(first_ ? "{\"lines\": [" : "\n") + "],\n" + tail.substr(1) + "\n");
  }
  Tally tally;

 private:
  media::Output out_;
  bool first_ = true;
};

void progress(const Tally& t, bool final) {
  std::fprintf(stderr, "\rkouxing: batch: %zu lines: %zu done, %zu skipped, %zu failed%s",
               t.done + t.skipped + t.failed, t.done, t.skipped, t.failed, final ? "\n" : "");
}

Entry entryFromJson(const std::string& text) {
  const support::Json o = support::Json::parse(text, nullptr, false);
  Entry e;
  if (o.is_discarded() || !o.is_object()) return e;
  e.number = o.value("line", std::size_t{0});
  e.id = o.value("id", "");
  e.status = o.value("status", "");
  e.seconds = o.value("seconds", 0.0);
  e.frames = o.value("frames", std::size_t{0});
  e.message = o.value("message", "");
  return e;
}

// Where the lines are drawn: in this process (--jobs 1), or by N worker processes of this program,
// each handed one line at a time over a socket as it comes free (so the parent reads the manifest
// once, as a stream, and a slow line holds up no other). A worker that dies fails its line, and
// another takes its place.
class Pool {
 public:
  // A finished line: its place among the shard's sentences, and its entry.
  using Finished = std::pair<std::size_t, Entry>;

  Pool(const Args& a, const std::string& manifestName, const fs::path& manifestDir, const fs::path& outDir, int jobs)
      : args_(a), manifestName_(manifestName), manifestDir_(manifestDir) {
    if (jobs == 1) {
      local_.emplace(a, manifestDir, outDir);
      return;
    }
    self_ = fs::read_symlink("/proc/self/exe").string();
    workers_.resize(static_cast<std::size_t>(jobs));
    for (auto& w : workers_) spawn(w);
  }
  ~Pool() {
    for (auto& w : workers_)
      if (w.fd >= 0) ::close(w.fd);  // a worker ends at its socket's end
    for (auto& w : workers_)
      if (w.pid > 0) ::waitpid(w.pid, nullptr, 0);
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  bool idle() const {
    if (local_) return !localDone_;
    return std::any_of(workers_.begin(), workers_.end(), [](const Worker& w) { return w.fd >= 0 && !w.busy; });
  }
  bool busy() const {
    if (local_) return localDone_.has_value();
    return std::any_of(workers_.begin(), workers_.end(), [](const Worker& w) { return w.busy; });
  }

  // Gives `line` (the shard's sentence `place`) to a free worker.
  void start(std::size_t place, const Line& line) {
    if (local_) {
      localDone_ = Finished{place, renderEntry(*local_, line, manifestName_)};
      return;
    }
    Worker& w = *std::find_if(workers_.begin(), workers_.end(), [](const Worker& v) { return v.fd >= 0 && !v.busy; });
    w.busy = true, w.place = place, w.number = line.number, w.id = line.id;
    w.started = Clock::now();
    try {
      writeWhole(w.fd, lineJson(line));
    } catch (const Error&) {
      // it died before taking the line: found as it ends, below
    }
  }

  // Waits for at least one line to finish (or a worker to die), and returns those that did.
  std::vector<Finished> wait() {
    std::vector<Finished> finished;
    if (local_) {
      if (localDone_) finished.push_back(std::move(*localDone_));
      localDone_.reset();
      return finished;
    }
    std::vector<pollfd> polled;
    for (auto& w : workers_)
      if (w.fd >= 0) polled.push_back({w.fd, POLLIN, 0});
    if (polled.empty()) throw Error(ErrorKind::Limit, "every worker stopped (their messages are above)");
    if (::poll(polled.data(), polled.size(), -1) < 0 && errno != EINTR)
      throw Error(ErrorKind::Limit, std::string("cannot wait for the workers (") + std::strerror(errno) + ")");
    for (const pollfd& p : polled) {
      if (!p.revents) continue;
      Worker& w = *std::find_if(workers_.begin(), workers_.end(), [&](const Worker& v) { return v.fd == p.fd; });
      char chunk[65536];
      const ssize_t n = ::read(w.fd, chunk, sizeof chunk);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n > 0) {
        w.buffer.append(chunk, static_cast<std::size_t>(n));
        if (const auto end = w.buffer.find('\n'); end != std::string::npos && w.busy) {
          finished.emplace_back(w.place, entryFromJson(w.buffer.substr(0, end)));
          w.buffer.erase(0, end + 1);
          w.busy = false;
        }
        continue;
      }
      died(w, finished);
    }
    return finished;
  }

 private:
  struct Worker {
    pid_t pid = -1;
    int fd = -1;
    bool busy = false;
    std::size_t place = 0, number = 0;
    std::string id, buffer;
    Clock::time_point started;
  };

  void spawn(Worker& w) {
    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
      throw Error(ErrorKind::Limit, std::string("cannot make a worker's socket (") + std::strerror(errno) + ")");
    std::vector<std::string> args = {self_, "batch", manifestName_};
    for (const auto& [key, value] : args_.options) {
      if (key == "--jobs" || key == "--manifest-dir" || key == "--worker-socket") continue;
      args.push_back(key);
      if (!value.empty() || (key != "--still" && !key.starts_with("--no-"))) args.push_back(value);
    }
    for (const std::string& extra : {std::string("--manifest-dir"), manifestDir_.string(),
                                     std::string("--worker-socket"), std::to_string(ends[1])})
      args.push_back(extra);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(ends[0]), ::close(ends[1]);
      throw Error(ErrorKind::Limit, std::string("cannot start a worker (") + std::strerror(errno) + ")");
    }
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed batch takes its workers with it
      if (getppid() != parent) _exit(3);
      ::fcntl(ends[1], F_SETFD, 0);  // the worker's end stays open across exec; the others close
      // llvmpipe drawing on the worker's own thread: the workers keep the cores busy between them
      // (10 lines, two workers: 26.3 s with llvmpipe's threads, 25.0 s without)
      setenv("LP_NUM_THREADS", "0", 0);
      std::vector<char*> argv;
      for (auto& arg : args) argv.push_back(arg.data());
      argv.push_back(nullptr);
      execv(self_.c_str(), argv.data());
      _exit(3);
    }
    ::close(ends[1]);
    w = Worker{};
    w.pid = pid, w.fd = ends[0];
  }

  // A worker's socket ended: the worker is gone. Its line (if it had one) fails with the reason,
  // and a new worker takes its place; one that died idle is not replaced.
  void died(Worker& w, std::vector<Finished>& finished) {
    int status = 0;
    ::close(w.fd);
    w.fd = -1;
    ::waitpid(w.pid, &status, 0);
    w.pid = -1;
    if (!w.busy) return;
    Entry e;
    e.number = w.number, e.id = w.id, e.status = "failed";
    e.seconds = secondsSince(w.started);
    e.message = manifestName_ + ":" + std::to_string(w.number) + " (" + w.id + "): the worker drawing it " +
                (WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                     : "exited with status " + std::to_string(WEXITSTATUS(status)));
    finished.emplace_back(w.place, e);
    spawn(w);
  }

  const Args& args_;
  std::string manifestName_, self_;
  fs::path manifestDir_;
  std::optional<Renderer> local_;
  std::optional<Finished> localDone_;
  std::vector<Worker> workers_;
};

// The shard's entries into the summary in the manifest's order, whatever order they finish in.
class InOrder {
 public:
  explicit InOrder(Summary& summary, bool showProgress) : summary_(summary), showProgress_(showProgress) {}
  void put(std::size_t place, Entry e) {
    waiting_.emplace(place, std::move(e));
    for (auto it = waiting_.begin(); it != waiting_.end() && it->first == next_; it = waiting_.erase(it), ++next_) {
      summary_.add(it->second);
      if (showProgress_) progress(summary_.tally, false);
    }
  }
  std::size_t waiting() const { return waiting_.size(); }

 private:
  Summary& summary_;
  bool showProgress_;
  std::size_t next_ = 0;
  std::map<std::size_t, Entry> waiting_;
};

// How many finished entries may wait behind a slow line before the manifest's reading pauses.
constexpr std::size_t kEntriesAhead = 4096;

// Reads the manifest once, handing the shard's lines to the pool as it has room; lines with an
// error and lines done before are entered here. A manifest that stops being readable (a line
// over its cap, a stalled stream) stops the reading: the lines under way finish, the summary
// is written, and then the error is thrown.
void runManifest(Manifest& manifest, std::optional<Line> first, const fs::path& outDir, Shard shard, Pool& pool,
                 InOrder& inOrder) {
  std::optional<Error> stopped;
  bool ended = false;
  std::size_t place = 0;
  auto nextLine = [&]() -> std::optional<Line> {
    if (first) return std::exchange(first, std::nullopt);
    try {
      if (auto line = manifest.next()) return line;
    } catch (const Error& e) {
      stopped = e;
    }
    ended = true;
    return std::nullopt;
  };
  for (;;) {
    while (!ended && pool.idle() && inOrder.waiting() < kEntriesAhead) {
      auto line = nextLine();
      if (!line) break;
      if (line->index % shard.n != shard.k) continue;
      Entry e;
      e.number = line->number, e.id = line->id;
      if (!line->error.empty()) {
        e.status = "failed";
        e.message = manifest.name() + ":" + std::to_string(line->number) + ": " + line->error;
      } else if (outputsDone(outDir, *line)) {
        e.status = "skipped";
      } else {
        pool.start(place++, *line);
        continue;
      }
      inOrder.put(place++, e);
    }
    if (!pool.busy()) {
      if (ended) break;
      if (!pool.idle()) throw Error(ErrorKind::Limit, "every worker stopped (their messages are above)");
      continue;
    }
    for (auto& [at, entry] : pool.wait()) inOrder.put(at, std::move(entry));
  }
  if (stopped) throw *stopped;
}

}  // namespace

int cmdBatch(const Args& a) {
  if (a.help) return std::cout << kBatchHelp, 0;
  const auto started = Clock::now();
  if (a.positional.size() != 1)
    throw UsageError("batch takes one MANIFEST (JSON Lines or TSV; - reads standard input)");
  const std::string manifestPath = a.positional[0];
  const auto out = option(a, "-o");
  if (!out) throw UsageError("batch needs -o DIR/");
  const fs::path outDir(*out);
  std::vector<std::string> defaultOutputs = pipeline::manifestList(option(a, "--outputs").value_or("mp4"));
  for (const auto& o : defaultOutputs)
    if (std::find(pipeline::kManifestOutputs.begin(), pipeline::kManifestOutputs.end(), o) ==
        pipeline::kManifestOutputs.end())
      throw UsageError("--outputs: unknown output '" + shown(o) + "' (mp4, wav, textgrid, curves or glb)");
  const int cores = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 64u));
  const int jobs = wholeOption(a, "--jobs", 1, 64).value_or(cores);
  const Shard shard = shardOf(a);

  // A worker of --jobs: lines from the parent's socket (the manifest is the parent's to read).
  if (option(a, "--worker-socket")) {
    const int fd = static_cast<int>(*wholeOption(a, "--worker-socket", 0, 1 << 20));
    return workerMain(a, manifestPath == "-" ? "<stdin>" : manifestPath, option(a, "--manifest-dir").value_or("."),
                      outDir, fd);
  }

  const auto format = option(a, "--format");
  if (format && *format != "jsonl" && *format != "tsv") throw UsageError("--format takes jsonl or tsv");
  const std::string extension = fs::path(manifestPath).extension().string();
  const bool tsv = format ? *format == "tsv" : extension == ".tsv" || extension == ".TSV";
  double wait = 300;
  if (const auto given = option(a, "--stream-wait")) {
    const auto seconds = decimalNumber(*given);
    if (!seconds || *seconds < 0.001 || *seconds > 86400)
      throw UsageError("--stream-wait takes seconds from 0.001 to 86400");
    wait = *seconds;
  }
  // Opened, and its first sentence read (a TSV's header checked), before the folder is made: a
  // wrong manifest (a folder, a device, a socket, a bad header) makes nothing.
  Manifest manifest(manifestPath, tsv, defaultOutputs, wait);
  std::optional<Line> first = manifest.next();
  // files named by the lines are relative to the manifest's folder; a stream's to the current one
  const fs::path manifestDir = manifest.isStream() ? fs::path(".") : fs::path(manifestPath).parent_path();
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (!fs::is_directory(outDir)) throw BadInput(*out + ": cannot make the folder (" + ec.message() + ")");
  // what a run killed by SIGKILL (no handler sees it) left: this host's, of processes now gone
  media::removeAbandonedTemporaries(outDir.string());

  const bool showProgress = isatty(STDERR_FILENO);
  const std::string summaryName =
      shard.n == 1 ? "summary.json" : "summary-" + std::to_string(shard.k) + "-of-" + std::to_string(shard.n) + ".json";
  Summary summary((outDir / summaryName).string());
  std::optional<Error> stopped;
  {
    Pool pool(a, manifest.name(), manifestDir, outDir, jobs);
    InOrder inOrder(summary, showProgress);
    try {
      runManifest(manifest, std::move(first), outDir, shard, pool, inOrder);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::Input) throw;
      stopped = e;  // the lines read before it are kept in the summary
    }
  }
  if (showProgress) progress(summary.tally, true);
  summary.finish(shard, secondsSince(started));
  summary.commit();
  const Tally& t = summary.tally;
  std::cerr << "kouxing: batch: " << t.done << " done, " << t.skipped << " skipped (done before), " << t.failed
            << " failed; " << t.frames << " frames; summary in " << shown((outDir / summaryName).string()) << "\n";
  for (const auto& f : t.failures) std::cerr << "kouxing: batch: failed: " << f << "\n";
  if (t.failed > t.failures.size())
    std::cerr << "kouxing: batch: and " << t.failed - t.failures.size() << " more (the summary lists them)\n";
  if (stopped) throw BadInput(*stopped);  // the manifest stopped being readable: exit 2, after the summary
  return t.failed ? kExitSomeFailed : 0;
}

}  // namespace kouxing::cli
