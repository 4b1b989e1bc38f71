// The commands' shared parts (see common.h).
#include "cli/common.h"

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/common.hpp>
#include <iostream>
#include <memory>

#include "cli/output.h"
#include "frontend/errors.h"
#include "frontend/text.h"
#include "frontend/track_io.h"
#include "gltf/gltf_io.h"
#include "muscle/landmarks.h"
#include "speech/align.h"

namespace kouxing::cli {

namespace fs = std::filesystem;
using namespace kouxing::frontend;

namespace {
constexpr std::size_t kMaxInputBytes = 16 * 1024 * 1024;
}  // namespace

Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& valued,
               const std::vector<std::string>& flags) {
  Args a;
  bool optionsEnded = false;  // after "--", everything is an argument (text may start with '-')
  auto set = [&](const std::string& key, std::string value) {
    if (!a.options.emplace(key, std::move(value)).second) throw UsageError("option '" + key + "' given twice");
  };
  for (int i = first; i < argc; ++i) {
    std::string s = argv[i];
    if (optionsEnded) {
      a.positional.push_back(s);
    } else if (s == "--") {
      optionsEnded = true;
    } else if (s == "--help" || s == "-h") {
      a.help = true;
    } else if (s == "--update" || std::find(flags.begin(), flags.end(), s) != flags.end()) {  // flags
      set(s, "1");
    } else if (s.size() > 1 && s[0] == '-' && s != "-") {
      std::string key = s, value;
      if (auto eq = s.find('='); eq != std::string::npos) key = s.substr(0, eq), value = s.substr(eq + 1);
      if (std::find(valued.begin(), valued.end(), key) == valued.end())
        throw UsageError("unknown option '" + key + "'");
      if (value.empty()) {
        if (i + 1 >= argc) throw UsageError("option '" + key + "' needs a value");
        value = argv[++i];
      }
      set(key, value);
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

// Reads a descriptor to its end, at most 16 MiB; `name` for the messages.
// sizeHint: a regular file's size, read straight into one buffer (the 9.6 MB lexicon: growing
// the string by appends touched twice the memory, a third of kouxing's start-up)
std::string readAll(int fd, const std::string& name, std::size_t sizeHint = 0) {
  std::string data;
  if (sizeHint > 0 && sizeHint <= kMaxInputBytes) {
    data.resize(sizeHint);
    std::size_t got = 0;
    while (got < sizeHint) {
      const ssize_t n = ::read(fd, data.data() + got, sizeHint - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw BadInput(name + ": cannot read (" + std::strerror(errno) + ")");
      if (n == 0) break;  // the file shrank
      got += static_cast<std::size_t>(n);
    }
    data.resize(got);
  }
  char buf[65536];
  while (true) {  // the rest, if the file grew, or all of a pipe
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw BadInput(name + ": cannot read (" + std::strerror(errno) + ")");
    if (n == 0) return data;
    data.append(buf, static_cast<std::size_t>(n));
    if (data.size() > kMaxInputBytes) throw BadInput(name + ": input larger than 16 MiB");
  }
}

std::string readPath(const std::string& path) {
  if (path == "-") return readAll(0, "<stdin>");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw BadInput(path + ": cannot open (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw BadInput(path + ": is a folder, not a file");
  }
  try {
    std::string data = readAll(fd, path, S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) : 0);
    ::close(fd);
    return data;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

// Where the data lives: $KOUXING_DATA, else assets/ beside the executable.
fs::path dataDir() {
  if (const char* env = std::getenv("KOUXING_DATA"); env && *env) return env;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return exe.parent_path() / "assets";
}

std::string readData(const std::string& name) {
  const fs::path p = dataDir() / name;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw BadInput(p.string() + ": missing (run scripts/setup to build kouxing's data, or set KOUXING_DATA)");
  return readPath(p.string());
}

// Into the prepared output (cli/output.h), committed with the others when the command succeeds.
void emit(const std::optional<std::string>& path, const std::string& text) {
  if (!path || *path == "-")
    writeStdout(text);
  else
    outputs().prepare(*path).write(text);
}

void requirePng(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png" && path != "-")
    throw UsageError("-o: kouxing writes PNG images; name the file .png (not '" + fs::path(path).extension().string() +
                     "')");
}

std::optional<std::string> option(const Args& a, const std::string& key) {
  auto it = a.options.find(key);
  if (it == a.options.end()) return std::nullopt;
  return it->second;
}

std::string inputText(const Args& a, std::string& name) {
  if (a.positional.empty()) throw UsageError("no text given (pass TEXT, or - to read standard input)");
  if (a.positional.size() > 1) throw UsageError("give the text as one argument (quote it)");
  if (a.positional[0] == "-") {
    name = "<stdin>";
    return readAll(0, name);
  }
  name = "<text>";
  return a.positional[0];
}

void printWarnings(const std::string& name, const Utterance& u) {
  for (const auto& w : u.warnings)
    std::cerr << "kouxing: "
              << shown(name + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": warning: " + w.message)
              << "\n";
}

namespace {
// The lexicon mapped, not read: its 9.6 MB copied into fresh memory cost half of a short
// command's start-up. Read instead where mapping fails.
Lexicon loadLexicon() {
  const fs::path p = dataDir() / "lexicon.bin";
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    const auto size = static_cast<std::size_t>(st.st_size);
    void* mapped = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd);
    if (mapped != MAP_FAILED) {
      std::shared_ptr<const void> owner(mapped, [size](const void* m) { ::munmap(const_cast<void*>(m), size); });
      return Lexicon::fromView(std::string_view(static_cast<const char*>(mapped), size), std::move(owner));
    }
  } else if (fd >= 0) {
    ::close(fd);
  }
  return Lexicon::fromBytes(readData("lexicon.bin"));
}
}  // namespace

Frontend makeFrontend() { return Frontend(loadLexicon()); }

Frontend makeFrontend(const Args& a) {
  const std::string latin = option(a, "--latin").value_or("skip");
  if (latin != "skip" && latin != "spell") throw UsageError("--latin must be skip or spell");
  return Frontend(loadLexicon(), latin == "spell" ? LatinWords::Spell : LatinWords::Skip);
}

DurationModel loadDurations(const Args& a) {
  auto path = option(a, "--durations");
  std::string name = path ? *path : (dataDir() / "durations.yaml").string();
  std::string text = path ? readPath(*path) : readData("durations.yaml");
  try {
    return parseDurationModel(text);
  } catch (const InputError& e) {
    throw BadInput(name + ":" + std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.what());
  }
}

namespace {

// The most speech one run takes, checked from the timed phones before any frame is made: an
// hour is 108,000 frames at 30 fps (say renders at 0.37-0.45× real time here, bench/say-rtf);
// 24 hours of text took 907 MB in curves and ended past the sampler's range.
constexpr long long kMaxSpeechMs = 3600LL * 1000;
constexpr long long kMaxFrames = 360'000;  // an hour at 100 fps

}  // namespace

PhoneTrack withinLimits(PhoneTrack track, const std::string& name, int fps) {
  const long long ms = track.durationMs();
  if (ms > kMaxSpeechMs)
    throw BadInput(name + ": " + std::to_string(ms / 60000) +
                   " minutes of speech; kouxing takes at most 60 minutes in one run (split the text)");
  const long long frames = ms * fps / 1000;
  if (frames > kMaxFrames)
    throw BadInput(name + ": " + std::to_string(frames) + " frames at --fps " + std::to_string(fps) + "; at most " +
                   std::to_string(kMaxFrames) + " in one run");
  return track;
}

std::optional<double> decimalNumber(std::string_view text) {
  // [+-]digits[.digits][e[+-]digits] or [+-].digits…: no hexadecimal, no inf or nan, no spaces
  std::size_t k = 0;
  if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
  const std::size_t intStart = k;
  while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
  std::size_t digits = k - intStart;
  if (k < text.size() && text[k] == '.') {
    const std::size_t fracStart = ++k;
    while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
    digits += k - fracStart;
  }
  if (digits == 0) return std::nullopt;
  if (k < text.size() && (text[k] == 'e' || text[k] == 'E')) {
    ++k;
    if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
    const std::size_t expStart = k;
    while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
    if (k == expStart) return std::nullopt;
  }
  if (k != text.size()) return std::nullopt;
  const double value = std::strtod(std::string(text).c_str(), nullptr);
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

double rateOption(const Args& a) {
  double rate = 4.5;
  if (auto r = option(a, "--rate")) {
    const auto v = decimalNumber(*r);
    if (!v || !(*v >= kMinRate && *v <= kMaxRate))
      throw UsageError("--rate must be a decimal number from 0.5 to 20 (syllables per second)");
    rate = *v;
  }
  return rate;
}

// The timed phones of the input: TEXT or -, or --syllables / --textgrid; --rate, --durations.
PhoneTrack phoneTrack(const Args& a) {
  const double rate = rateOption(a);
  const DurationModel model = loadDurations(a);
  const int fps = coartOptions(a).fps;
  std::string name;
  if ((option(a, "--syllables") || option(a, "--textgrid")) && !a.positional.empty() && !option(a, "--audio"))
    throw UsageError("give the text, or --syllables / --textgrid, not both (the table or TextGrid has the syllables)");
  if (option(a, "--syllables") && option(a, "--textgrid")) throw UsageError("give --syllables or --textgrid, not both");
  if (option(a, "--latin") && (option(a, "--syllables") || option(a, "--textgrid")))
    throw UsageError("--latin says how Latin words in text are read; a syllable table or TextGrid has none");
  try {
    if (auto table = option(a, "--syllables")) {
      name = *table == "-" ? "<stdin>" : *table;
      return withinLimits(timeGivenSyllables(readSyllableTable(readPath(*table)), model), name, fps);
    }
    if (auto grid = option(a, "--textgrid")) {
      name = *grid == "-" ? "<stdin>" : *grid;
      return withinLimits(readTextGrid(readPath(*grid), model), name, fps);
    }
    std::string text = inputText(a, name);
    Frontend fe = makeFrontend(a);
    Utterance u = fe.analyse(text);
    printWarnings(name, u);
    if (u.syllables.empty()) throw BadInput(name + ": nothing to say (no Mandarin syllables in the input)");
    return withinLimits(timePhones(u, model, rate), name, fps);
  } catch (const InputError& e) {
    throw BadInput(name + ":" + std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.what());
  }
}

PhoneTrack voicedTrack(const Args& a) {
  PhoneTrack track = phoneTrack(a);
  if (const auto voice = voiceOptions(a, "none")) {
    if (option(a, "--syllables") || option(a, "--textgrid"))
      throw UsageError("--voice espeak times text; a syllable table or TextGrid has its own timing");
    std::string notInstalled;
    if (!speakInput(a, track, *voice, notInstalled)) throw BadInput("--voice espeak: " + notInstalled);
  }
  return track;
}

std::string inputName(const Args& a) { return !a.positional.empty() && a.positional[0] == "-" ? "<stdin>" : "<text>"; }

std::optional<speech::VoiceOptions> voiceOptions(const Args& a, const std::string& fallback) {
  const std::string voice = option(a, "--voice").value_or(fallback);
  if (voice == "none") {
    if (option(a, "--pitch")) throw UsageError("--pitch sets the voice's pitch: not with --voice none");
    return std::nullopt;
  }
  speech::VoiceOptions options;
  if (voice != "espeak") {
    if (!voice.starts_with("espeak+") || voice.size() == 7)
      throw UsageError("--voice must be espeak, espeak+VARIANT (one of espeak-ng's variants, e.g. espeak+f2) or none");
    options.variant = voice.substr(7);
  }
  if (auto pitch = option(a, "--pitch")) {
    char* end = nullptr;
    const long value = std::strtol(pitch->c_str(), &end, 10);
    if (pitch->empty() || end != pitch->c_str() + pitch->size() || value < 0 || value > 100)
      throw UsageError("--pitch must be a whole number from 0 to 100 (espeak-ng's pitch; 50 is the voice's own)");
    options.pitch = static_cast<int>(value);
  }
  if (auto rate = option(a, "--rate")) options.rate = std::strtod(rate->c_str(), nullptr);  // checked by phoneTrack
  return options;
}

std::optional<speech::Speech> speakInput(const Args& a, PhoneTrack& track, const speech::VoiceOptions& options,
                                         std::string& notInstalled) {
  try {
    speech::Alignment alignment;
    auto spoken = speech::speakTrack(track, loadDurations(a), options, notInstalled, &alignment);
    // Where the voice ran syllables together, say so: their phones share a neighbour's time.
    const auto first = std::find_if(alignment.syllables.begin(), alignment.syllables.end(),
                                    [](const speech::AlignedSyllable& s) { return !s.sounded; });
    if (first != alignment.syllables.end()) {
      const auto& at = track.syllables[static_cast<std::size_t>(first - alignment.syllables.begin())].spoken;
      std::cerr << "kouxing: "
                << shown(inputName(a) + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                         ": note: the voice did not sound " + std::to_string(alignment.unsounded) +
                         " syllable(s) on their own (the first from '" + at.text + "'); they share a neighbour's time")
                << "\n";
    }
    return spoken;
  } catch (const speech::UnknownVoice& e) {
    throw UsageError(std::string("--voice: ") + e.what());
  } catch (const speech::VoiceError& e) {
    const std::string place =
        e.line > 0 ? inputName(a) + ":" + std::to_string(e.line) + ":" + std::to_string(e.column) + ": " : "";
    throw VoiceFailed(place + "the voice failed: " + e.what());
  }
}

// The files a .gltf names, by the head files' input policy: only inside the .gltf's folder
// (openat2 with RESOLVE_BENEATH: no "..", no absolute paths, no symbolic links on the way), only
// regular files (opened without blocking, so a FIFO cannot hang the program), and no more than
// 16 MiB in all, checked from the size before reading.
gltf::ExternalFiles filesBeside(const std::string& gltfPath) {
  auto budget = std::make_shared<std::size_t>(kMaxInputBytes);
  return [folder = fs::path(gltfPath).parent_path(), budget](const std::string& relative,
                                                             std::string& why) -> std::optional<std::string> {
    const int dir = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) return why = std::strerror(errno), std::nullopt;
    open_how how{};
    how.flags = O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY;
    how.resolve = RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS | RESOLVE_NO_MAGICLINKS;
    const int fd = static_cast<int>(::syscall(SYS_openat2, dir, relative.c_str(), &how, sizeof how));
    const int openError = errno;
    ::close(dir);
    if (fd < 0)
      return why = openError == ELOOP   ? "a symbolic link (not followed)"
                   : openError == EXDEV ? "outside the .gltf's folder"
                                        : std::strerror(openError),
             std::nullopt;
    struct stat st {};
    std::optional<std::string> bytes;
    if (::fstat(fd, &st) != 0)
      why = std::strerror(errno);
    else if (!S_ISREG(st.st_mode))
      why = "not a regular file";
    else if (static_cast<std::uint64_t>(st.st_size) > *budget)
      why = "larger than the 16 MiB a head's files may have in all";
    else {
      std::string data(static_cast<std::size_t>(st.st_size), '\0');
      std::size_t done = 0;
      while (done < data.size()) {
        const ssize_t n = ::read(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<std::size_t>(n);
      }
      if (done == data.size())
        *budget -= data.size(), bytes = std::move(data);
      else
        why = "could not be read whole";
    }
    ::close(fd);
    return bytes;
  };
}

// A head in glTF (GLB, or .gltf with its buffers beside it); a file that is not one is bad
// input named by its path.
muscle::Head loadHead(const std::string& path) {
  try {
    return gltf::readHeadGltf(readPath(path), filesBeside(path));
  } catch (const BadInput&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw BadInput(path + ": " + e.what());
  }
}

// "rig: 1:17: message" from the rig loaders → "FILE:1:17: message" (or "FILE: message").
BadInput rigInputError(const std::string& path, const muscle::RigError& e) {
  const std::string what = std::string(e.what()).substr(5);
  return BadInput(path + (!what.empty() && std::isdigit(static_cast<unsigned char>(what[0])) ? ":" : ": ") + what);
}

// The head and its rig: --head/--rig, or the default head built at set-up.
muscle::FaceModel loadFaceModel(const Args& a) {
  const std::string headPath = option(a, "--head").value_or((dataDir() / "head.glb").string());
  const std::string rigPath =
      option(a, "--rig").value_or(option(a, "--head") ? "" : (dataDir() / "head.rig.yaml").string());
  muscle::Head head = loadHead(headPath);
  muscle::FaceRig rig;
  try {
    rig = rigPath.empty() ? muscle::deriveRig(head.skin, muscle::findMouthLandmarks(head.skin))
                          : muscle::parseRigYaml(readPath(rigPath), head.skin);
  } catch (const muscle::RigError& e) {
    throw rigInputError(rigPath, e);
  } catch (const muscle::NoMouthFound& e) {
    throw BadInput(headPath + ": " + e.what());
  }
  return muscle::FaceModel(std::move(head), std::move(rig));
}

// CONTROL=VALUE arguments into a control vector.
muscle::Controls parseControls(const std::vector<std::string>& assignments) {
  muscle::Controls controls{};
  std::vector<bool> given(muscle::kControlCount, false);
  for (const auto& assignment : assignments) {
    const auto eq = assignment.find('=');
    const auto control = muscle::controlFromName(assignment.substr(0, eq));
    if (eq == std::string::npos || !control)
      throw UsageError("'" + assignment + "' is not CONTROL=VALUE with a control of the schema (e.g. jaw_open=0.4)");
    const auto parsed = decimalNumber(std::string_view(assignment).substr(eq + 1));
    if (!parsed) throw UsageError("'" + assignment + "': the value must be a decimal number");
    const auto v = static_cast<float>(*parsed);
    if (given[static_cast<std::size_t>(*control)]) throw UsageError("'" + assignment.substr(0, eq) + "' given twice");
    given[static_cast<std::size_t>(*control)] = true;
    controls[static_cast<int>(*control)] = v;
  }
  return controls;
}

// What a message may show of the input: controls (NUL, ESC, BEL, bidi overrides, …) and
// ill-formed bytes escaped as \xNN or \u{…}; runs of more than 200 characters without a space cut.
std::string shown(std::string_view message) {
  constexpr int kLongestRun = 200;
  std::string out;
  int run = 0;
  frontend::forEachCodePoint(message, [&](char32_t cp, std::string_view raw) {
    run = (cp == ' ' || cp == '\n') ? 0 : run + 1;
    if (run > kLongestRun) {
      if (run == kLongestRun + 1) out += "…";
      return;
    }
    char buf[16];
    if (cp == frontend::kIllFormed || (cp < 0x80 && cp != '\n' && frontend::isControl(cp))) {
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(raw[0])));
      out += buf;
    } else if (cp != '\n' && frontend::isControl(cp)) {
      std::snprintf(buf, sizeof buf, "\\u{%04X}", static_cast<unsigned>(cp));
      out += buf;
    } else {
      out += raw;
    }
  });
  return out;
}

std::string fixed3(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(v));
  std::string s = buf;
  return s == "-0.000" ? "0.000" : s;
}

// The viseme table at `path`, or the default one.
visemes::VisemeTable loadVisemeTableAt(const std::optional<std::string>& path) {
  const std::string name = path ? *path : (dataDir() / "visemes.yaml").string();
  const std::string text = path ? readPath(*path) : readData("visemes.yaml");
  try {
    return visemes::parseVisemeTable(text);
  } catch (const InputError& e) {
    throw BadInput(name + ":" + std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.what());
  }
}

visemes::VisemeTable loadVisemeTable(const Args& a) { return loadVisemeTableAt(option(a, "--table")); }

std::string shortest(float v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// The coarticulation options; `method` names the method instead of --coart.
coart::Options coartOptions(const Args& a, const std::optional<std::string>& method) {
  coart::Options o;
  try {
    o.method = coart::methodFromName(method ? *method : option(a, "--coart").value_or("cohen-massaro"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (auto fps = option(a, "--fps")) {
    char* end = nullptr;
    const long v = std::strtol(fps->c_str(), &end, 10);
    if (end != fps->c_str() + fps->size() || v < 1 || v > 1000)
      throw UsageError("--fps must be a whole number from 1 to 1000");
    o.fps = static_cast<int>(v);
  }
  auto strength = [&](const char* key, float& out) {
    if (auto s = option(a, key)) {
      const auto v = decimalNumber(*s);
      if (!v || !(*v >= 0 && *v <= 1.5)) throw UsageError(std::string(key) + " must be a decimal number from 0 to 1.5");
      out = static_cast<float>(*v);
    }
  };
  strength("--jaw", o.jawStrength);
  strength("--lips", o.lipStrength);
  return o;
}

Picture pictureOptions(const Args& a, const std::string& defaultFrame) {
  Picture p;
  if (auto size = option(a, "--size")) {
    auto parsed = render::parseImageSize(*size);
    if (!parsed)
      throw UsageError("--size must be WxH with both between 16 and " + std::to_string(render::kMaxImageSide) +
                       ", e.g. 640x480");
    p.options.size = *parsed;
  }
  if (auto bg = option(a, "--background")) {
    std::string hex = *bg;
    if (!hex.empty() && hex[0] == '#') hex.erase(0, 1);
    if (hex.size() != 6 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
      throw UsageError("--background must be a hex colour such as 292b30 or #ffffff");
    const unsigned long rgb = std::stoul(hex, nullptr, 16);
    p.options.background = {((rgb >> 16) & 255) / 255.0f, ((rgb >> 8) & 255) / 255.0f, (rgb & 255) / 255.0f};
  }
  p.frame = option(a, "--frame").value_or(defaultFrame);
  if (p.frame != "head" && p.frame != "face" && p.frame != "mouth")
    throw UsageError("--frame must be head, face or mouth");
  const std::string view = option(a, "--view").value_or("front");
  if (view == "both")
    p.views = {render::View::Front, render::View::Side};
  else if (view == "all")
    p.views = {render::View::Front, render::View::ThreeQuarter, render::View::Side};
  else if (view == "front" || view == "side" || view == "three-quarter")
    p.views = {render::viewFromName(view)};
  else
    throw UsageError("--view must be front, side, three-quarter, both or all");
  p.options.view = p.views.front();
  if (auto levels = option(a, "--subdivision")) {
    if (levels->size() != 1 || (*levels)[0] < '0' || (*levels)[0] > '3')
      throw UsageError("--subdivision must be 0, 1, 2 or 3 (Catmull–Clark levels around the mouth)");
    p.subdivisionLevels = (*levels)[0] - '0';
  }
  return p;
}

void frameModel(Picture& p, const muscle::FaceModel& model) {
  if (p.frame == "mouth") {
    p.options.framed = true;
    p.options.frameCentre = model.rig().mouth.p3Centre;
    p.options.frameRadius = model.rig().mouthWidth * 0.95f;
  } else if (p.frame == "face") {
    p.options.fill = true;
  }
}

render::Image drawPicture(render::Renderer& renderer, Picture p) {
  p.options.view = p.views.front();
  render::Image picture = renderer.draw(p.options);
  for (std::size_t k = 1; k < p.views.size(); ++k) {
    p.options.view = p.views[k];
    picture = render::sideBySide(picture, renderer.draw(p.options));
  }
  return picture;
}

}  // namespace kouxing::cli
