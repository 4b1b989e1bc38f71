// kouxing: the command-line tool. The only place that opens files by path: it reads the
// input and the tables, calls the pure stages, and writes outputs whole or not at all.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "coart/blend.h"
#include "coart/plot.h"
#include "frontend/errors.h"
#include "frontend/track_io.h"
#include "frontend/utterance.h"
#include "muscle/controls.h"
#include "muscle/face_model.h"
#include "muscle/landmarks.h"
#include "muscle/measure.h"
#include "muscle/rig.h"
#include "render/gl_context.h"
#include "render/gltf_io.h"
#include "render/png.h"
#include "render/renderer.h"
#include "visemes/assign.h"
#include "visemes/standards.h"
#include "visemes/table.h"

namespace fs = std::filesystem;
using namespace kouxing;
using namespace kouxing::frontend;

namespace {

constexpr const char* kVersion = "kouxing 0.1.0";
constexpr std::size_t kMaxInputBytes = 16 * 1024 * 1024;

// Bad input: exit 2 with "kouxing: PLACE: message".
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kMainHelp =
    "usage: kouxing COMMAND [OPTIONS]\n"
    "\n"
    "Mandarin text to a speaking head. Commands:\n"
    "  phones TEXT|-   timed phones of Han, pinyin or mixed text\n"
    "  pinyin TEXT|-   tone-numbered pinyin, one line per input line\n"
    "  visemes TEXT|-  the viseme timeline (also as Oculus, Azure or ARKit visemes)\n"
    "  curves TEXT|-   control curves per frame after coarticulation, and an SVG plot\n"
    "  check CASES     scripted regression over phoneme cases (pass/fail, JSON, JUnit)\n"
    "  pose [C=V …]    render the head in one pose to a PNG\n"
    "  rig HEAD.glb    make the rig file of a head (landmarks, lip contours, muscles)\n"
    "  measure [C=V …|TEXT] lip geometry of a pose, or of a sentence per frame, in mm (CSV)\n"
    "  controls        the Controls schema: names and ranges\n"
    "\n"
    "  kouxing COMMAND --help   options of one command\n"
    "  kouxing --version\n";

const char* kPhonesHelp =
    "usage: kouxing phones TEXT|- [--rate S] [--format tsv|json|textgrid|syllables]\n"
    "       kouxing phones --syllables FILE|- [--format …]\n"
    "       kouxing phones --textgrid FILE|- [--format …]\n"
    "\n"
    "Timed phones. TEXT is Han characters, pinyin (tone numbers or marks) or a mix; '-' reads\n"
    "standard input. Instead of text, --syllables reads a syllable table (pinyin duration_ms\n"
    "[pause_after_ms] per line) and --textgrid a Praat TextGrid with a phones tier (e.g. from\n"
    "the Montreal Forced Aligner), so that a recording's timing drives the face.\n"
    "\n"
    "  --rate S          speech rate in syllables per second (default 4.5; 2 is careful reading)\n"
    "  --format F        tsv (default): start_ms end_ms phone initial final syllable tone\n"
    "                    json, textgrid (Praat), syllables (a syllable table)\n"
    "  --durations FILE  duration table instead of the default assets/durations.yaml\n"
    "  -o FILE           write to FILE (whole or not at all) instead of standard output\n";

const char* kPinyinHelp =
    "usage: kouxing pinyin TEXT|- [--tones written|citation|surface]\n"
    "\n"
    "Tone-numbered pinyin (neutral tone 5, ü as v), one line per input line.\n"
    "  --tones written   (default) as dictionaries write it: the 一 and 不 changes, no 3-3 sandhi\n"
    "  --tones citation  every syllable in its dictionary tone\n"
    "  --tones surface   as spoken: also third-tone sandhi\n"
    "  -o FILE           write to FILE instead of standard output\n";

const char* kPoseHelp =
    "usage: kouxing pose [CONTROL=VALUE …] -o FILE.png [--view front|side|both|three-quarter]\n"
    "                    [--size WxH] [--head HEAD.glb]\n"
    "\n"
    "Renders the head headless (EGL; Mesa's llvmpipe without a GPU) to a PNG, posed by the\n"
    "muscle core. CONTROL names come from the Controls schema (kouxing controls lists them);\n"
    "values are 0…1 (−1…1 for lip_tilt and tongue_out), clamped with a warning.\n"
    "  --view V    front (default), side, three-quarter, or both (front and side side by side)\n"
    "  --size WxH  image size of one view (default 640x480)\n"
    "  --background RRGGBB  background colour in hex (default 292b30)\n"
    "  --frame F   head (default) or mouth: a close-up of the lips\n"
    "  --head F    a head in glTF binary instead of the default assets/head.glb\n"
    "  --rig F     its rig (kouxing rig makes one; found from the geometry when left out)\n";

const char* kRigHelp =
    "usage: kouxing rig HEAD.glb [--landmarks POINTS.yaml] -o RIG.yaml\n"
    "\n"
    "Rigs a head in glTF binary: finds the mouth (or starts from the points you marked, as the\n"
    "paper does: p0_left_corner, p1_upper_lip_top, p2_lower_lip_bottom, each [x, y, z] in\n"
    "metres or a vertex index), then derives the lip contours and tags, the jaw joints,\n"
    "Waters' muscles for each side, the sphincter and the weight regions. The head must look\n"
    "down +Z with +Y up, in metres, with a mouth opening into a cavity.\n";

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool help = false;
};

Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& valued) {
  Args a;
  for (int i = first; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--help" || s == "-h") {
      a.help = true;
    } else if (s == "--update") {  // the one flag without a value
      a.options[s] = "1";
    } else if (s.size() > 1 && s[0] == '-' && s != "-") {
      std::string key = s, value;
      if (auto eq = s.find('='); eq != std::string::npos) key = s.substr(0, eq), value = s.substr(eq + 1);
      if (std::find(valued.begin(), valued.end(), key) == valued.end())
        throw UsageError("unknown option '" + key + "'");
      if (value.empty()) {
        if (i + 1 >= argc) throw UsageError("option '" + key + "' needs a value");
        value = argv[++i];
      }
      a.options[key] = value;
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

std::string readAll(std::istream& in, const std::string& name) {
  std::string data;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    data.append(buf, static_cast<std::size_t>(in.gcount()));
    if (data.size() > kMaxInputBytes) throw BadInput(name + ": input larger than 16 MiB");
  }
  return data;
}

std::string readPath(const std::string& path) {
  if (path == "-") return readAll(std::cin, "<stdin>");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot open");
  return readAll(in, path);
}

// Where the data lives: $KOUXING_DATA, else assets/ beside the executable.
fs::path dataDir() {
  if (const char* env = std::getenv("KOUXING_DATA"); env && *env) return env;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return exe.parent_path() / "assets";
}

std::string readData(const std::string& name) {
  fs::path p = dataDir() / name;
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + p.string() + " (run scripts/setup, or set KOUXING_DATA)");
  return readAll(in, p.string());
}

// Writes the output whole: to a temporary name beside the target, then renamed.
void emit(const std::optional<std::string>& path, const std::string& text) {
  if (!path || *path == "-") {
    std::cout << text << std::flush;
    return;
  }
  fs::path target(*path);
  fs::path tmp = target;
  tmp += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw BadInput(*path + ": cannot write");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw BadInput(*path + ": cannot write");
  }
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
    return readAll(std::cin, name);
  }
  name = "<text>";
  return a.positional[0];
}

void printWarnings(const std::string& name, const Utterance& u) {
  for (const auto& w : u.warnings)
    std::cerr << "kouxing: " << name << ":" << w.line << ":" << w.column << ": warning: " << w.message << "\n";
}

Frontend makeFrontend() { return Frontend(Lexicon::fromBytes(readData("lexicon.bin"))); }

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

// The timed phones of the input: TEXT or -, or --syllables / --textgrid; --rate, --durations.
PhoneTrack phoneTrack(const Args& a) {
  double rate = 4.5;
  if (auto r = option(a, "--rate")) {
    char* end = nullptr;
    rate = std::strtod(r->c_str(), &end);
    if (end != r->c_str() + r->size() || !(rate >= kMinRate && rate <= kMaxRate))
      throw UsageError("--rate must be a number from 0.5 to 20 (syllables per second)");
  }
  const DurationModel model = loadDurations(a);
  std::string name;
  try {
    if (auto table = option(a, "--syllables")) {
      name = *table == "-" ? "<stdin>" : *table;
      return timeGivenSyllables(readSyllableTable(readPath(*table)), model);
    }
    if (auto grid = option(a, "--textgrid")) {
      name = *grid == "-" ? "<stdin>" : *grid;
      return readTextGrid(readPath(*grid), model);
    }
    std::string text = inputText(a, name);
    Frontend fe = makeFrontend();
    Utterance u = fe.analyse(text);
    printWarnings(name, u);
    if (u.syllables.empty()) throw BadInput(name + ": nothing to say (no Mandarin syllables in the input)");
    return timePhones(u, model, rate);
  } catch (const InputError& e) {
    throw BadInput(name + ":" + std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.what());
  }
}

int cmdPhones(const Args& a) {
  if (a.help) return std::cout << kPhonesHelp, 0;
  const std::string format = option(a, "--format").value_or("tsv");
  if (format != "tsv" && format != "json" && format != "textgrid" && format != "syllables")
    throw UsageError("--format must be tsv, json, textgrid or syllables");
  const PhoneTrack track = phoneTrack(a);
  std::ostringstream out;
  if (format == "tsv")
    writeTsv(out, track);
  else if (format == "json")
    writeJson(out, track);
  else if (format == "textgrid")
    writeTextGrid(out, track);
  else
    writeSyllableTable(out, track);
  emit(option(a, "-o"), out.str());
  return 0;
}

int cmdPinyin(const Args& a) {
  if (a.help) return std::cout << kPinyinHelp, 0;
  const std::string tones = option(a, "--tones").value_or("written");
  ToneKind kind;
  if (tones == "written")
    kind = ToneKind::Written;
  else if (tones == "citation")
    kind = ToneKind::Citation;
  else if (tones == "surface")
    kind = ToneKind::Surface;
  else
    throw UsageError("--tones must be written, citation or surface");
  std::string name;
  std::string text = inputText(a, name);
  Frontend fe = makeFrontend();
  std::string out;
  std::size_t pos = 0;
  int line = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    const bool last = nl == std::string::npos;
    if (last) nl = text.size();
    ++line;
    std::string_view row(text.data() + pos, nl - pos);
    if (last && row.empty() && line > 1) break;
    try {
      Utterance u = fe.analyse(row);
      for (auto& w : u.warnings) w.line = line;
      printWarnings(name, u);
      out += formatPinyin(u.syllables, kind);
      out += '\n';
    } catch (const InputError& e) {
      throw BadInput(name + ":" + std::to_string(line) + ":" + std::to_string(e.column()) + ": " + e.what());
    }
    if (last) break;
    pos = nl + 1;
  }
  emit(option(a, "-o"), out);
  return 0;
}

// A head in glTF binary; a file that is not one is bad input named by its path.
muscle::Head loadHead(const std::string& path) {
  try {
    return render::readHeadGlb(readPath(path));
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
  for (const auto& assignment : assignments) {
    const auto eq = assignment.find('=');
    const auto control = muscle::controlFromName(assignment.substr(0, eq));
    if (eq == std::string::npos || !control)
      throw UsageError("'" + assignment + "' is not CONTROL=VALUE with a control of the schema (e.g. jaw_open=0.4)");
    char* end = nullptr;
    const std::string value = assignment.substr(eq + 1);
    const float v = std::strtof(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v))
      throw UsageError("'" + assignment + "': the value must be a number");
    controls[static_cast<int>(*control)] = v;
  }
  return controls;
}

int cmdPose(const Args& a) {
  if (a.help) return std::cout << kPoseHelp, 0;
  auto out = option(a, "-o");
  if (!out) throw UsageError("pose needs -o FILE.png");
  render::RenderOptions options;
  if (auto size = option(a, "--size")) {
    auto parsed = render::parseImageSize(*size);
    if (!parsed) throw UsageError("--size must be WxH with both between 16 and 8192, e.g. 640x480");
    options.size = *parsed;
  }
  if (auto bg = option(a, "--background")) {
    std::string hex = *bg;
    if (!hex.empty() && hex[0] == '#') hex.erase(0, 1);
    if (hex.size() != 6 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
      throw UsageError("--background must be a hex colour such as 292b30 or #ffffff");
    const unsigned long rgb = std::stoul(hex, nullptr, 16);
    options.background = {((rgb >> 16) & 255) / 255.0f, ((rgb >> 8) & 255) / 255.0f, (rgb & 255) / 255.0f};
  }
  const std::string frame = option(a, "--frame").value_or("head");
  if (frame != "head" && frame != "mouth") throw UsageError("--frame must be head or mouth");
  const std::string view = option(a, "--view").value_or("front");
  if (view != "front" && view != "side" && view != "both" && view != "three-quarter")
    throw UsageError("--view must be front, side, both or three-quarter");
  muscle::Controls controls = parseControls(a.positional);
  if (muscle::clampControls(controls) > 0) std::cerr << "kouxing: warning: control values clamped to their ranges\n";
  const muscle::FaceModel model = loadFaceModel(a);
  const muscle::Head head = model.deform(controls);
  if (frame == "mouth") {
    options.framed = true;
    options.frameCentre = model.rig().mouth.p3Centre;
    options.frameRadius = model.rig().mouthWidth * 0.95f;
  }
  render::EglHeadlessContext context;
  render::Renderer renderer(head);
  render::Image image;
  if (view == "both") {
    options.view = render::View::Front;
    render::Image front = renderer.draw(options);
    options.view = render::View::Side;
    image = render::sideBySide(front, renderer.draw(options));
  } else {
    options.view = render::viewFromName(view);
    image = renderer.draw(options);
  }
  emit(out, render::encodePng(image));
  return 0;
}

const char* kMeasureHelp =
    "usage: kouxing measure [CONTROL=VALUE …] [-o FILE.csv] [--head HEAD.glb] [--rig RIG.yaml]\n"
    "       kouxing measure TEXT|- [options of curves]   (per frame of the spoken sentence)\n"
    "\n"
    "Lip geometry of one pose, measured on the posed mesh, as CSV:\n"
    "time_ms,aperture_mm,width_mm,protrusion_upper_mm,protrusion_lower_mm,jaw_mm\n"
    "(aperture: inner lips at the midline, negative when pressed; width: corner to corner;\n"
    "protrusion: along +Z from rest; jaw: opening at the incisors). With --compare-table or\n"
    "--compare-coart, each measure's largest difference from that run goes to stderr.\n";

std::string fixed3(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(v));
  std::string s = buf;
  return s == "-0.000" ? "0.000" : s;
}

const char* kVisemesHelp =
    "usage: kouxing visemes TEXT|- [--table F.yaml] [--format tsv|json|oculus|azure|arkit]\n"
    "       (or --syllables FILE / --textgrid FILE instead of TEXT; --rate S as for phones)\n"
    "\n"
    "The viseme timeline: one segment per phone, its Mandarin viseme class (assets/visemes.yaml\n"
    "or --table). tsv: start_ms end_ms viseme phone; oculus: start_ms end_ms and the OVRLipSync\n"
    "viseme; azure: start_ms and the Azure/SAPI viseme id; arkit: start_ms,end_ms and the 52 ARKit\n"
    "blend shape weights.\n";

const char* kCurvesHelp =
    "usage: kouxing curves TEXT|- [--coart cohen-massaro|linear] [--fps N | --times MS,MS,...]\n"
    "                     [--format csv|json] [--table F.yaml] [--jaw A] [--lips A] [--plot F.svg]\n"
    "                     [--compare-table G.yaml] [--compare-coart METHOD] [-o FILE]\n"
    "       (or --syllables FILE / --textgrid FILE instead of TEXT; --rate S as for phones)\n"
    "\n"
    "Control curves after coarticulation, one row per frame: time_ms and every control in schema\n"
    "order. --times samples at the given times (whole ms, ascending order in the output) instead\n"
    "of frames. --jaw and --lips scale the jaw and lip parts (0 mumbles … 1.5 enunciates).\n"
    "--compare-table and --compare-coart run the same phones through another table or method:\n"
    "each control's largest difference goes to stderr, and the plot draws the other curves dashed.\n";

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

int cmdVisemes(const Args& a) {
  if (a.help) return std::cout << kVisemesHelp, 0;
  const std::string format = option(a, "--format").value_or("tsv");
  if (format != "tsv" && format != "json" && format != "oculus" && format != "azure" && format != "arkit")
    throw UsageError("--format must be tsv, json, oculus, azure or arkit");
  const auto table = loadVisemeTable(a);
  const auto track = visemes::assignVisemes(phoneTrack(a), table);
  std::ostringstream o;
  if (format == "tsv") {
    o << "start_ms\tend_ms\tviseme\tphone\n";
    for (const auto& s : track)
      o << s.startMs << '\t' << s.endMs << '\t' << visemes::visemeClassName(s.viseme) << '\t' << frontend::ipa(s.phone)
        << '\n';
  } else if (format == "json") {
    o << "{\n  \"visemes\": [";
    for (std::size_t i = 0; i < track.size(); ++i)
      o << (i ? "," : "") << "\n    {\"start_ms\": " << track[i].startMs << ", \"end_ms\": " << track[i].endMs
        << ", \"viseme\": \"" << visemes::visemeClassName(track[i].viseme) << "\", \"phone\": \""
        << frontend::ipa(track[i].phone) << "\", \"oculus\": \"" << visemes::oculusViseme(track[i].viseme)
        << "\", \"azure\": " << visemes::azureVisemeId(track[i].viseme) << "}";
    o << "\n  ]\n}\n";
  } else if (format == "oculus") {
    o << "start_ms\tend_ms\tviseme\n";
    for (const auto& s : track) o << s.startMs << '\t' << s.endMs << '\t' << visemes::oculusViseme(s.viseme) << '\n';
  } else if (format == "azure") {
    o << "audio_offset_ms\tviseme_id\n";
    for (const auto& s : track) o << s.startMs << '\t' << visemes::azureVisemeId(s.viseme) << '\n';
  } else {
    o << "start_ms,end_ms";
    for (auto name : visemes::arkitShapeNames()) o << ',' << name;
    o << '\n';
    for (const auto& s : track) {
      std::array<float, 52> w{};
      for (auto [k, v] : visemes::arkitWeights(s.viseme)) w[static_cast<std::size_t>(k)] = v;
      o << s.startMs << ',' << s.endMs;
      for (float v : w) o << ',' << shortest(v);
      o << '\n';
    }
  }
  emit(option(a, "-o"), o.str());
  return 0;
}

// The coarticulation options; `method` names the method instead of --coart.
coart::Options coartOptions(const Args& a, const std::optional<std::string>& method = std::nullopt) {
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
      char* end = nullptr;
      out = std::strtof(s->c_str(), &end);
      if (end != s->c_str() + s->size() || !(out >= 0 && out <= 1.5f))
        throw UsageError(std::string(key) + " must be between 0 and 1.5");
    }
  };
  strength("--jaw", o.jawStrength);
  strength("--lips", o.lipStrength);
  return o;
}

// "assets/visemes.yaml, Cohen-Massaro": which table and method a run used.
std::string describeRun(const std::optional<std::string>& tablePath, coart::Method method) {
  return (tablePath ? *tablePath : std::string("default table")) +
         (method == coart::Method::Linear ? ", linear" : ", Cohen-Massaro");
}

// The same phones through the table of --compare-table and/or the method of --compare-coart, at
// the same times: what an edit changes. Nothing when neither is given.
struct Comparison {
  coart::ControlCurves curves;
  std::string label;
};
std::optional<Comparison> compareCurves(const Args& a, const frontend::PhoneTrack& phones,
                                        const std::vector<int>& timesMs) {
  const auto compareTable = option(a, "--compare-table"), compareCoart = option(a, "--compare-coart");
  if (!compareTable && !compareCoart) return std::nullopt;
  const auto options = compareCoart ? coartOptions(a, *compareCoart) : coartOptions(a);
  const auto tablePath = compareTable ? compareTable : option(a, "--table");
  const auto table = loadVisemeTableAt(tablePath);
  Comparison c;
  c.curves.timesMs = timesMs;
  c.curves.frames = coart::Sampler(visemes::assignVisemes(phones, table), table, options).at(timesMs);
  c.label = describeRun(tablePath, options.method);
  return c;
}

// One stderr line per quantity whose values differ between two runs over the same times (its
// largest difference and when), then how many did not.
template <typename Row>
void reportDifferences(const std::string& against, const std::vector<std::string>& names,
                       const std::vector<int>& timesMs, const std::vector<Row>& rows, const std::vector<Row>& others,
                       const std::string& unit) {
  std::size_t unchanged = 0;
  for (std::size_t q = 0; q < names.size(); ++q) {
    float largest = 0;
    int at = 0;
    for (std::size_t i = 0; i < rows.size() && i < others.size(); ++i)
      if (const float d = std::fabs(rows[i][q] - others[i][q]); d > largest) largest = d, at = timesMs[i];
    if (largest < 1e-6f) {
      ++unchanged;
      continue;
    }
    std::cerr << "kouxing: against " << against << ": " << names[q] << " differs by up to " << fixed3(largest) << unit
              << " (at " << at << " ms)\n";
  }
  std::cerr << "kouxing: against " << against << ": " << unchanged << " of " << names.size() << " unchanged\n";
}

// "0,125,250": whole milliseconds, sorted ascending.
std::vector<int> parseTimes(const std::string& list) {
  constexpr int kMaxTimes = 1'000'000;
  std::vector<int> times;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string item = list.substr(at, comma - at);
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || end != item.c_str() + item.size() || v < 0 || v > 100'000'000)
      throw UsageError("--times: '" + item.substr(0, 40) + "' at character " + std::to_string(at + 1) +
                       " is not a time in whole ms from 0 to 100000000");
    if (times.size() == kMaxTimes) throw UsageError("--times: more than 1000000 times");
    times.push_back(static_cast<int>(v));
    at = comma + 1;
  }
  std::sort(times.begin(), times.end());
  return times;
}

int cmdCurves(const Args& a) {
  if (a.help) return std::cout << kCurvesHelp, 0;
  const std::string format = option(a, "--format").value_or("csv");
  if (format != "csv" && format != "json") throw UsageError("--format must be csv or json");
  const auto options = coartOptions(a);
  const auto table = loadVisemeTable(a);
  const auto phones = phoneTrack(a);
  const coart::Sampler sampler(visemes::assignVisemes(phones, table), table, options);
  coart::ControlCurves curves;
  if (auto times = option(a, "--times")) {
    if (option(a, "--fps")) throw UsageError("give --fps or --times, not both");
    curves.fps = 0;
    curves.timesMs = parseTimes(*times);
    curves.frames = sampler.at(curves.timesMs);
  } else {
    curves = sampler.sample();
  }
  std::ostringstream o;
  if (format == "csv") {
    o << "time_ms";
    for (int k = 0; k < muscle::kControlCount; ++k) o << ',' << muscle::controlName(static_cast<muscle::Control>(k));
    o << '\n';
    for (std::size_t i = 0; i < curves.frames.size(); ++i) {
      o << curves.timesMs[i];
      for (float v : curves.frames[i]) o << ',' << shortest(v);
      o << '\n';
    }
  } else {
    o << "{\n  \"fps\": " << (curves.fps ? std::to_string(curves.fps) : "null") << ",\n  \"controls\": [";
    for (int k = 0; k < muscle::kControlCount; ++k)
      o << (k ? ", " : "") << '"' << muscle::controlName(static_cast<muscle::Control>(k)) << '"';
    o << "],\n  \"frames\": [";
    for (std::size_t i = 0; i < curves.frames.size(); ++i) {
      o << (i ? "," : "") << "\n    {\"time_ms\": " << curves.timesMs[i] << ", \"values\": [";
      for (int k = 0; k < muscle::kControlCount; ++k) o << (k ? ", " : "") << shortest(curves.frames[i][k]);
      o << "]}";
    }
    o << "\n  ]\n}\n";
  }
  const auto compared = compareCurves(a, phones, curves.timesMs);
  if (compared) {
    std::vector<std::string> names;
    for (int k = 0; k < muscle::kControlCount; ++k)
      names.emplace_back(muscle::controlName(static_cast<muscle::Control>(k)));
    reportDifferences(compared->label, names, curves.timesMs, curves.frames, compared->curves.frames, "");
  }
  if (auto plot = option(a, "--plot")) {
    const std::string title = a.positional.empty() ? "kouxing curves" : a.positional[0];
    std::vector<coart::PlotSeries> series = {{&curves, describeRun(option(a, "--table"), options.method)}};
    if (compared) series.push_back({&compared->curves, compared->label});
    emit(plot, coart::plotSvg(series, phones,
                              title + (options.method == coart::Method::Linear ? " (linear)" : " (Cohen-Massaro)")));
  }
  emit(option(a, "-o"), o.str());
  return 0;
}

int cmdMeasure(const Args& a) {
  if (a.help) return std::cout << kMeasureHelp, 0;
  // CONTROL=VALUE arguments measure one pose; anything else is a sentence, measured per frame.
  const bool pose =
      a.positional.empty() || std::all_of(a.positional.begin(), a.positional.end(), [](const std::string& s) {
        return s.find('=') != std::string::npos && muscle::controlFromName(s.substr(0, s.find('=')));
      });
  const muscle::FaceModel model = loadFaceModel(a);
  const muscle::LipMeter meter(model);
  std::vector<int> timesMs;
  std::vector<muscle::Controls> frames;
  std::optional<Comparison> compared;
  if (pose && !option(a, "--syllables") && !option(a, "--textgrid")) {
    muscle::Controls controls = parseControls(a.positional);
    if (muscle::clampControls(controls) > 0) std::cerr << "kouxing: warning: control values clamped to their ranges\n";
    timesMs.push_back(0);
    frames.push_back(controls);
  } else {
    const auto table = loadVisemeTable(a);
    const auto phones = phoneTrack(a);
    auto curves = coart::sampleCurves(visemes::assignVisemes(phones, table), table, coartOptions(a));
    timesMs = std::move(curves.timesMs);
    frames = std::move(curves.frames);
    compared = compareCurves(a, phones, timesMs);
  }
  auto measureAll = [&](const std::vector<muscle::Controls>& poses) {
    std::vector<std::array<float, 5>> rows;
    for (const auto& controls : poses) {
      const auto m = meter.measure(model.deform(controls));
      rows.push_back({m.apertureMm, m.widthMm, m.protrusionUpperMm, m.protrusionLowerMm, m.jawMm});
    }
    return rows;
  };
  const auto rows = measureAll(frames);
  if (compared)
    reportDifferences(compared->label,
                      {"aperture_mm", "width_mm", "protrusion_upper_mm", "protrusion_lower_mm", "jaw_mm"}, timesMs,
                      rows, measureAll(compared->curves.frames), " mm");
  std::string out = "time_ms,aperture_mm,width_mm,protrusion_upper_mm,protrusion_lower_mm,jaw_mm\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out += std::to_string(timesMs[i]);
    for (const float v : rows[i]) out += "," + fixed3(v);
    out += "\n";
  }
  emit(option(a, "-o"), out);
  return 0;
}

const char* kCheckHelp =
    "usage: kouxing check CASES.yaml [--update] [--table F.yaml] [--json REPORT.json] [--junit REPORT.xml]\n"
    "\n"
    "Scripted regression over phoneme cases. Each case has an input (text, syllables FILE or\n"
    "textgrid FILE), options (rate, coart, fps, jaw, lips) and expectations: visemes (the class\n"
    "sequence without pauses), closes (lip_close reaches 0.95 inside every listed phone), closed\n"
    "(the posed lips touch, aperture <= 0, inside every listed phone), leads (a control already at a\n"
    "value at a phone's onset), range (a control within [min, max] at a phone's centre), wider (the\n"
    "mouth wider at one phone than at another), rest (every control back near 0 in long pauses),\n"
    "golden (curves equal a CSV file within a tolerance; --update rewrites it). Prints PASS/FAIL per\n"
    "case with the reason, exits 1 when a case fails. Format: docs/formats.md.\n";

struct CaseReport {
  std::string name;
  std::vector<std::string> failures;
};

std::string jsonText(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

int cmdCheck(const Args& a) {
  if (a.help) return std::cout << kCheckHelp, 0;
  if (a.positional.size() != 1) throw UsageError("check takes one cases file");
  const std::string casesPath = a.positional[0];
  const fs::path base = fs::path(casesPath).parent_path();
  YAML::Node root;
  try {
    root = YAML::Load(readPath(casesPath));
  } catch (const YAML::Exception& e) {
    throw BadInput(casesPath + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " +
                   e.msg);
  }
  auto bad = [&](const YAML::Node& n, const std::string& what) {
    return BadInput(casesPath + ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1) +
                    ": " + what);
  };
  if (!root.IsMap() || !root["cases"] || !root["cases"].IsSequence())
    throw bad(root, "a cases file has a list 'cases'");
  auto need = [&](const YAML::Node& map, const char* key) {
    if (!map.IsMap() || !map[key]) throw bad(map, std::string("missing '") + key + "'");
    return map[key];
  };
  const bool update = a.options.count("--update") > 0;
  Args tableArgs;
  if (auto t = option(a, "--table"))
    tableArgs.options["--table"] = *t;
  else if (root["table"])
    tableArgs.options["--table"] = (base / root["table"].as<std::string>()).string();
  const auto table = loadVisemeTable(tableArgs);
  const DurationModel durations = loadDurations(Args{});
  const Frontend fe = makeFrontend();
  std::optional<muscle::FaceModel> model;
  std::optional<muscle::LipMeter> meter;
  std::vector<CaseReport> reports;
  for (const auto& c : root["cases"]) {
    CaseReport report;
    try {
      report.name = c["name"] ? c["name"].as<std::string>() : "case " + std::to_string(reports.size() + 1);
      // input
      PhoneTrack phones;
      const YAML::Node opts = c["options"];
      const double rate = opts && opts["rate"] ? opts["rate"].as<double>() : 4.5;
      try {
        if (c["text"]) {
          Utterance u = fe.analyse(c["text"].as<std::string>());
          if (u.syllables.empty()) throw bad(c["text"], report.name + ": nothing to say");
          phones = timePhones(u, durations, rate);
        } else if (c["syllables"]) {
          phones = timeGivenSyllables(readSyllableTable(readPath((base / c["syllables"].as<std::string>()).string())),
                                      durations);
        } else if (c["textgrid"]) {
          phones = readTextGrid(readPath((base / c["textgrid"].as<std::string>()).string()), durations);
        } else {
          throw bad(c, report.name + ": a case needs text, syllables or textgrid");
        }
      } catch (const InputError& e) {
        throw bad(c, report.name + ": " + e.what());
      }
      Args coartArgs;
      for (const char* key : {"coart", "fps", "jaw", "lips"})
        if (opts && opts[key]) coartArgs.options[std::string("--") + key] = opts[key].as<std::string>();
      const auto options = coartOptions(coartArgs);
      const auto segments = visemes::assignVisemes(phones, table);
      const coart::Sampler sampler(segments, table, options);
      const auto curves = sampler.sample();
      auto valueAt = [&](int ms, muscle::Control control) { return sampler.at(ms)[static_cast<int>(control)]; };
      auto controlNamed = [&](const YAML::Node& n) {
        auto control = muscle::controlFromName(n.as<std::string>());
        if (!control) throw bad(n, "unknown control '" + n.as<std::string>() + "'");
        return *control;
      };
      auto occurrences = [&](const std::string& ipaName) {
        std::vector<const visemes::VisemeSegment*> out;
        for (const auto& seg : segments)
          if (frontend::ipa(seg.phone) == ipaName) out.push_back(&seg);
        return out;
      };
      auto posed = [&](const muscle::Controls& controls) {
        if (!model) {
          model.emplace(loadFaceModel(Args{}));
          meter.emplace(*model);
        }
        return meter->measure(model->deform(controls));
      };
      const int halfFrame = 1000 / options.fps / 2 + 1;
      for (const auto& e : c["expect"]) {
        if (!e.IsMap() || e.size() != 1) throw bad(e, report.name + ": each expectation is one key: value");
        const std::string kind = e.begin()->first.as<std::string>();
        const YAML::Node v = e.begin()->second;
        if (kind == "visemes") {
          std::vector<std::string> got, want;
          for (const auto& seg : segments)
            if (seg.viseme != visemes::VisemeClass::SIL) got.emplace_back(visemes::visemeClassName(seg.viseme));
          for (const auto& w : v) want.push_back(w.as<std::string>());
          if (got != want) {
            std::string g;
            for (const auto& x : got) g += x + " ";
            report.failures.push_back("visemes are " + g);
          }
        } else if (kind == "closes" || kind == "closed") {
          for (const auto& p : v) {
            const auto occ = occurrences(p.as<std::string>());
            if (occ.empty()) report.failures.push_back(kind + ": no phone '" + p.as<std::string>() + "' in the input");
            for (const auto* seg : occ) {
              float best = kind == "closes" ? 0.0f : 1e9f;
              for (std::size_t i = 0; i < curves.frames.size(); ++i) {
                const int t = curves.timesMs[i];
                if (t < seg->startMs - halfFrame || t > seg->endMs + halfFrame) continue;
                if (kind == "closes")
                  best = std::max(best, curves.frames[i][static_cast<int>(muscle::Control::LipClose)]);
                else
                  best = std::min(best, posed(curves.frames[i]).apertureMm);
              }
              if (kind == "closes" && best < 0.95f)
                report.failures.push_back("lip_close reaches only " + shortest(best) + " in " + p.as<std::string>() +
                                          " at " + std::to_string(seg->startMs) + " ms");
              if (kind == "closed" && best > 0)
                report.failures.push_back("the lips stay " + shortest(best) + " mm apart in " + p.as<std::string>() +
                                          " at " + std::to_string(seg->startMs) + " ms");
            }
          }
        } else if (kind == "leads" || kind == "range") {
          const auto control = controlNamed(need(v, "control"));
          const std::string phone = need(v, "phone").as<std::string>();
          const auto occ = occurrences(phone);
          if (occ.empty()) report.failures.push_back(kind + ": no phone '" + phone + "' in the input");
          for (const auto* seg : occ) {
            if (kind == "leads") {
              const float min = need(v, "min").as<float>(), got = valueAt(seg->startMs, control);
              if (got < min)
                report.failures.push_back(std::string(muscle::controlName(control)) + " is " + shortest(got) +
                                          " at the onset of " + phone + " (" + std::to_string(seg->startMs) +
                                          " ms), wanted >= " + shortest(min));
            } else {
              const float got = valueAt((seg->startMs + seg->endMs) / 2, control);
              const float lo = v["min"] ? v["min"].as<float>() : -1e9f, hi = v["max"] ? v["max"].as<float>() : 1e9f;
              if (got < lo || got > hi)
                report.failures.push_back(std::string(muscle::controlName(control)) + " is " + shortest(got) + " in " +
                                          phone + " at " + std::to_string(seg->startMs) + " ms, wanted within [" +
                                          shortest(lo) + ", " + shortest(hi) + "]");
            }
          }
        } else if (kind == "wider") {
          const std::string at = need(v, "at").as<std::string>(), than = need(v, "than").as<std::string>();
          const auto oa = occurrences(at), ob = occurrences(than);
          if (oa.empty() || ob.empty()) {
            report.failures.push_back("wider: the input lacks '" + (oa.empty() ? at : than) + "'");
          } else {
            auto width = [&](const visemes::VisemeSegment* seg) {
              return posed(sampler.at((seg->startMs + seg->endMs) / 2)).widthMm;
            };
            const float wa = width(oa.front()), wb = width(ob.front());
            if (!(wa > wb))
              report.failures.push_back("mouth width at " + at + " is " + shortest(wa) + " mm, not more than at " +
                                        than + " (" + shortest(wb) + " mm)");
          }
        } else if (kind == "rest") {
          const float tolerance = v.as<float>();
          bool any = false;
          for (const auto& seg : segments) {
            if (seg.viseme != visemes::VisemeClass::SIL || seg.endMs - seg.startMs < table.restPauseMs) continue;
            any = true;
            const auto values = sampler.at((seg.startMs + seg.endMs) / 2);
            for (int k = 0; k < muscle::kControlCount; ++k)
              if (std::fabs(values[k]) > tolerance)
                report.failures.push_back(std::string(muscle::controlName(static_cast<muscle::Control>(k))) + " is " +
                                          shortest(values[k]) + " in the pause at " + std::to_string(seg.startMs) +
                                          " ms");
          }
          if (!any) report.failures.push_back("rest: the input has no pause long enough");
        } else if (kind == "golden") {
          const fs::path file = base / need(v, "file").as<std::string>();
          const float tolerance = v["tolerance"] ? v["tolerance"].as<float>() : 1e-4f;
          std::ostringstream csv;
          csv << "time_ms";
          for (int k = 0; k < muscle::kControlCount; ++k)
            csv << ',' << muscle::controlName(static_cast<muscle::Control>(k));
          csv << '\n';
          for (std::size_t i = 0; i < curves.frames.size(); ++i) {
            csv << curves.timesMs[i];
            for (float x : curves.frames[i]) csv << ',' << shortest(x);
            csv << '\n';
          }
          if (update) {
            emit(file.string(), csv.str());
            continue;
          }
          std::ifstream in(file);
          if (!in) {
            report.failures.push_back("golden " + file.string() + " is missing (run with --update)");
            continue;
          }
          std::string line, header;
          std::getline(in, header);
          std::size_t row = 0;
          float worst = 0;
          while (std::getline(in, line) && row < curves.frames.size()) {
            std::istringstream ls(line);
            std::string cell;
            std::getline(ls, cell, ',');
            for (int k = 0; k < muscle::kControlCount && std::getline(ls, cell, ','); ++k)
              worst = std::max(worst, std::fabs(std::strtof(cell.c_str(), nullptr) - curves.frames[row][k]));
            ++row;
          }
          if (row != curves.frames.size())
            report.failures.push_back("golden has " + std::to_string(row) + " frames, curves " +
                                      std::to_string(curves.frames.size()));
          else if (worst > tolerance)
            report.failures.push_back("curves differ from " + file.filename().string() + " by " + shortest(worst) +
                                      " (tolerance " + shortest(tolerance) + ")");
        } else {
          throw bad(e, report.name + ": unknown expectation '" + kind + "'");
        }
      }
    } catch (const YAML::Exception& e) {
      throw BadInput(casesPath + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": " + e.msg);
    }
    reports.push_back(std::move(report));
  }
  int failed = 0;
  for (const auto& r : reports) {
    failed += !r.failures.empty();
    std::cout << (r.failures.empty() ? "PASS  " : "FAIL  ") << r.name << "\n";
    for (const auto& f : r.failures) std::cout << "        " << f << "\n";
  }
  std::cout << reports.size() - failed << " passed, " << failed << " failed\n";
  if (auto json = option(a, "--json")) {
    std::string o = "{\n  \"cases\": [";
    for (std::size_t i = 0; i < reports.size(); ++i) {
      o += std::string(i ? "," : "") + "\n    {\"name\": " + jsonText(reports[i].name) +
           ", \"pass\": " + (reports[i].failures.empty() ? "true" : "false") + ", \"failures\": [";
      for (std::size_t k = 0; k < reports[i].failures.size(); ++k)
        o += (k ? ", " : "") + jsonText(reports[i].failures[k]);
      o += "]}";
    }
    o += "\n  ],\n  \"passed\": " + std::to_string(reports.size() - failed) +
         ",\n  \"failed\": " + std::to_string(failed) + "\n}\n";
    emit(json, o);
  }
  if (auto junit = option(a, "--junit")) {
    std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"kouxing check\" tests=\"" +
                    std::to_string(reports.size()) + "\" failures=\"" + std::to_string(failed) + "\">\n";
    for (const auto& r : reports) {
      o += "  <testcase name=\"" + coart::escapeXml(r.name) + "\" classname=\"" +
           coart::escapeXml(fs::path(casesPath).stem().string()) + "\"";
      if (r.failures.empty()) {
        o += "/>\n";
        continue;
      }
      std::string all;
      for (const auto& f : r.failures) all += f + "\n";
      o += ">\n    <failure message=\"" + coart::escapeXml(r.failures.front()) + "\">" + coart::escapeXml(all) +
           "</failure>\n  </testcase>\n";
    }
    o += "</testsuite>\n";
    emit(junit, o);
  }
  return failed ? 1 : 0;
}

int cmdRig(const Args& a) {
  if (a.help) return std::cout << kRigHelp, 0;
  auto out = option(a, "-o");
  if (!out) throw UsageError("rig needs -o RIG.yaml");
  if (a.positional.size() != 1) throw UsageError("rig takes one head file (HEAD.glb)");
  const std::string headPath = a.positional[0];
  const muscle::Head head = loadHead(headPath);
  muscle::MouthLandmarks mouth;
  try {
    if (auto points = option(a, "--landmarks")) {
      try {
        mouth = muscle::findMouthLandmarks(head.skin, muscle::parseMarkedPoints(readPath(*points), head.skin));
      } catch (const muscle::RigError& e) {
        throw rigInputError(*points, e);
      }
    } else {
      mouth = muscle::findMouthLandmarks(head.skin);
    }
    emit(out, muscle::writeRigYaml(muscle::deriveRig(head.skin, mouth)));
  } catch (const muscle::NoMouthFound& e) {
    throw BadInput(headPath + ": " + e.what());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  try {
    if (argc < 2) {
      std::cerr << kMainHelp;
      return 2;
    }
    const std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") return std::cout << kMainHelp, 0;
    if (cmd == "--version") return std::cout << kVersion << "\n", 0;
    if (cmd == "phones")
      return cmdPhones(
          parseArgs(argc, argv, 2, {"--rate", "--format", "--durations", "--syllables", "--textgrid", "-o"}));
    if (cmd == "pinyin") return cmdPinyin(parseArgs(argc, argv, 2, {"--tones", "-o"}));
    if (cmd == "pose")
      return cmdPose(
          parseArgs(argc, argv, 2, {"-o", "--view", "--size", "--head", "--rig", "--background", "--frame"}));
    const std::vector<std::string> trackOptions = {"--rate",     "--durations", "--syllables",
                                                   "--textgrid", "--table",     "-o"};
    auto with = [&](std::vector<std::string> extra) {
      extra.insert(extra.end(), trackOptions.begin(), trackOptions.end());
      return extra;
    };
    if (cmd == "measure")
      return cmdMeasure(parseArgs(
          argc, argv, 2,
          with({"--head", "--rig", "--coart", "--fps", "--jaw", "--lips", "--compare-table", "--compare-coart"})));
    if (cmd == "visemes") return cmdVisemes(parseArgs(argc, argv, 2, with({"--format"})));
    if (cmd == "check") return cmdCheck(parseArgs(argc, argv, 2, {"--update", "--table", "--json", "--junit"}));
    if (cmd == "curves")
      return cmdCurves(parseArgs(argc, argv, 2,
                                 with({"--format", "--coart", "--fps", "--times", "--jaw", "--lips", "--plot",
                                       "--compare-table", "--compare-coart"})));
    if (cmd == "controls") {
      for (int i = 0; i < muscle::kControlCount; ++i) {
        const auto c = static_cast<muscle::Control>(i);
        std::cout << muscle::controlName(c) << (muscle::controlMinimum(c) < 0 ? "\t-1..1\n" : "\t0..1\n");
      }
      return 0;
    }
    if (cmd == "rig") return cmdRig(parseArgs(argc, argv, 2, {"-o", "--landmarks"}));
    throw UsageError("unknown command '" + cmd + "'");
  } catch (const UsageError& e) {
    std::cerr << "kouxing: " << e.what() << "\n(kouxing --help lists the commands)\n";
    return 2;
  } catch (const BadInput& e) {
    std::cerr << "kouxing: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "kouxing: internal error: " << e.what() << "\n";
    return 1;
  }
}
