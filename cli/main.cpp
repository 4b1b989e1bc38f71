// kouxing: the command-line tool, and with cli/common.cpp and cli/check.cpp the only place that
// opens files by path: it reads the input and the tables, calls the pure stages, and writes
// outputs whole or not at all.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/common.h"
#include "coart/blend.h"
#include "coart/plot.h"
#include "coart/rhythm.h"
#include "export/formats.h"
#include "export/solve.h"
#include "frontend/errors.h"
#include "frontend/text.h"
#include "frontend/track_io.h"
#include "frontend/utterance.h"
#include "gltf/gltf_io.h"
#include "media/output.h"
#include "muscle/controls.h"
#include "muscle/face_model.h"
#include "muscle/landmarks.h"
#include "muscle/measure.h"
#include "muscle/rig.h"
#include "pipeline/measures.h"
#include "render/gl_context.h"
#include "render/png.h"
#include "render/renderer.h"
#include "speech/voice.h"
#include "support/json.h"
#include "visemes/assign.h"
#include "visemes/standards.h"
#include "visemes/table.h"

using namespace kouxing;
using namespace kouxing::frontend;
using namespace kouxing::cli;
namespace fs = std::filesystem;

namespace {

constexpr const char* kVersion = "kouxing 0.1.0";

const char* kMainHelp =
    "usage: kouxing COMMAND [OPTIONS]\n"
    "\n"
    "Mandarin text to a speaking head. Commands:\n"
    "  say TEXT|- -o OUT.mp4  the talking head: video (or PNG frames) of the sentence\n"
    "  export TEXT -o OUT.glb  the same for other players: animated glTF, Live Link Face CSV,\n"
    "                  Audio2Face or VRM weights, TalkingHead's speakAudio object\n"
    "  batch MANIFEST -o DIR/  a corpus: every line's video, audio, TextGrid, curves or glb;\n"
    "                  resumable, split by Slurm or Kubernetes (--shard) and over cores (--jobs)\n"
    "  view [TEXT]     an interactive window: the head speaking, its timeline and curves, scripted\n"
    "                  or by hand (the built-in viewer; needs a display)\n"
    "  serve           a local service: sentences in over WebSocket, audio and weights streamed\n"
    "                  back as they are made (TalkingHead, ARKit), files over HTTP, a web page\n"
    "  keyframes TEXT -o F.png  one key frame per syllable, front above side (the paper's figure 7)\n"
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
    "  kouxing --version\n"
    "  kouxing COMMAND [OPTIONS] -- TEXT   text that starts with '-' (e.g. -5度)\n";

const char* kPhonesHelp =
    "usage: kouxing phones TEXT|- [--rate S] [--format tsv|json|textgrid|syllables]\n"
    "                      [--voice espeak[+VARIANT]] [--pitch P]\n"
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
    "  --voice espeak    time the phones as espeak-ng speaks them (kouxing-speak; what say uses):\n"
    "                    its phonemes aligned to the syllables; with --rate the voice speaks at\n"
    "                    about that pace. espeak+VARIANT: one of espeak-ng's voice variants\n"
    "                    (f1-f5, m1-m8, klatt, …); --pitch P its pitch, 0-100 (50 its own).\n"
    "                    Exit 4 when the voice fails or what it spoke does not align to the text\n"
    "  -o FILE           write to FILE (whole or not at all) instead of standard output\n";

const char* kPinyinHelp =
    "usage: kouxing pinyin TEXT|- [--tones written|neutral|citation|surface] [--latin skip|spell]\n"
    "\n"
    "Tone-numbered pinyin (neutral tone 5, ü as v), one line per input line.\n"
    "  --tones written   (default) as pinyin-pro and python-pinyin print it: the 一 and 不 changes,\n"
    "                    a lightly read syllable in its full tone (知道 zhi1 dao4), no 3-3 sandhi\n"
    "  --tones neutral   as written, a lightly read syllable neutral (zhi1 dao5), as the\n"
    "                    Xiandai Hanyu Cidian marks it\n"
    "  --tones citation  every syllable in its dictionary tone\n"
    "  --tones surface   as spoken: light syllables neutral, third-tone sandhi\n"
    "  -o FILE           write to FILE instead of standard output\n";

const char* kPoseHelp =
    "usage: kouxing pose [CONTROL=VALUE …] -o FILE.png [--view front|side|three-quarter|both|all]\n"
    "                    [--size WxH] [--frame F] [--subdivision N] [--head HEAD.glb] [--rig RIG.yaml]\n"
    "                    [--hair H] [--hair-colour C] [--eye-colour C] [--skin-tone T] [--shirt C]\n"
    "                    [--look full|fast] [--looks F.yaml] [--face F.yaml]\n"
    "\n"
    "Renders the head headless (EGL; Mesa's llvmpipe without a GPU) to a PNG, posed by the\n"
    "muscle core. CONTROL names come from the Controls schema (kouxing controls lists them);\n"
    "values are 0…1 (−1…1 for lip_tilt and tongue_out), clamped with a warning.\n"
    "  --view V    front (default), side, three-quarter, both (front and side side by side, as\n"
    "              the paper's figure 7) or all (front, three-quarter and side)\n"
    "  --size WxH  image size of one view (default 640x480)\n"
    "  --background RRGGBB  a plain background of this colour (hex; default a studio backdrop\n"
    "              shading from a lighter middle to 292b30 at the corners)\n"
    "  --frame F   head (default), portrait (head and shoulders, as in a video call), face (the\n"
    "              head filling the frame), mouth (the lips) or eyes (both eyes and the brows)\n"
    "  --subdivision N  Catmull–Clark levels of the skin around the mouth, 0–3 (default 1; the\n"
    "              rest of the face gets one less); 0 draws the muscle core's mesh as it is\n"
    "  --head F    a head in glTF (.glb, or .gltf with its buffers beside it) instead of assets/head.glb\n"
    "  --rig F     its rig (kouxing rig makes one; found from the geometry when left out)\n"
    "  --hair H    the haircut: short (default), crop, buzz or none (assets/looks.yaml, or\n"
    "              --looks F); --hair-colour, --eye-colour, --skin-tone and --shirt name its\n"
    "              colours the same way (black, dark-brown, medium, navy by default)\n"
    "  --look L    full (default: hair, brows and lashes grown as strands, the eyes drawn per\n"
    "              pixel, the key light's soft shadows, the skin's fine detail) or fast (brows\n"
    "              and lashes painted, no hair, no shadows: for corpus work)\n"
    "  --face F    the face table (assets/face.yaml: where the lids rest, the iris's and the\n"
    "              fissure's size, the brows' and the hairline's places, with their sources)\n";

const char* kRigHelp =
    "usage: kouxing rig HEAD.glb [--landmarks POINTS.yaml | --rig RIG.yaml] [--calibrate]\n"
    "                   [--targets TARGETS.yaml] [--table F.yaml] -o RIG.yaml\n"
    "\n"
    "Rigs a head in glTF (.glb or .gltf): finds the mouth (or starts from the points you marked, as the\n"
    "paper does: p0_left_corner, p1_upper_lip_top, p2_lower_lip_bottom, each [x, y, z] in\n"
    "metres or a vertex index), then derives the lip contours and tags, the jaw joints,\n"
    "Waters' muscles for each side, the sphincter and the weight regions. The head must look\n"
    "down +Z with +Y up, in metres, with a mouth opening into a cavity.\n"
    "\n"
    "  --rig F        start from this rig instead of deriving one\n"
    "  --calibrate    fit the muscle core's maxima so that the viseme classes, posed by the\n"
    "                 viseme table (--table) as sustained syllables, measure inside the ranges of\n"
    "                 the lip targets (--targets, default assets/lip_targets.yaml: measured lips as\n"
    "                 fractions of the rest mouth width); writes the residuals into the rig and a\n"
    "                 table of them to stderr. A target out of reach is an error (exit 2) naming\n"
    "                 it and by how much; nothing is written then.\n";

int cmdPhones(const Args& a) {
  if (a.help) return std::cout << kPhonesHelp, 0;
  const std::string format = option(a, "--format").value_or("tsv");
  if (format != "tsv" && format != "json" && format != "textgrid" && format != "syllables")
    throw UsageError("--format must be tsv, json, textgrid or syllables");
  PhoneTrack track = voicedTrack(a);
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
  else if (tones == "neutral")
    kind = ToneKind::Neutral;
  else if (tones == "surface")
    kind = ToneKind::Surface;
  else
    throw UsageError("--tones must be written, neutral, citation or surface");
  std::string name;
  std::string text = inputText(a, name);
  std::string out;
  Utterance warnings;  // the document's, each at its line
  try {
    out = pinyinDocument(makeFrontend(a), text, kind, warnings.warnings);
  } catch (const InputError& e) {
    printWarnings(name, warnings);  // those of the lines before
    throw BadInput(e.in(name));
  }
  printWarnings(name, warnings);
  emit(option(a, "-o"), out);
  return 0;
}

int cmdPose(const Args& a) {
  if (a.help) return std::cout << kPoseHelp, 0;
  auto out = option(a, "-o");
  if (!out) throw UsageError("pose needs -o FILE.png");
  requirePng(*out);
  const pipeline::Picture picture = pictureOptions(a);
  muscle::Controls controls = parseControls(a.positional);
  if (muscle::clampControls(controls) > 0) std::cerr << "kouxing: warning: control values clamped to their ranges\n";
  pipeline::Painter painter(std::make_shared<const muscle::FaceModel>(loadFaceModel(a)), picture);
  emit(out, render::encodePng(painter.paint(controls)));
  return 0;
}

const char* kMeasureHelp =
    "usage: kouxing measure [CONTROL=VALUE …] [-o FILE.csv] [--head HEAD.glb] [--rig RIG.yaml]\n"
    "       kouxing measure TEXT|- [options of curves]   (per frame of the spoken sentence)\n"
    "\n"
    "Lip geometry of one pose, measured on the posed mesh (the muscle core's own mesh, the\n"
    "cage of the smooth surface that pose and say draw; docs/internals.md), as CSV:\n"
    "time_ms,aperture_mm,width_mm,protrusion_upper_mm,protrusion_lower_mm,jaw_mm\n"
    "(aperture: inner lips at the midline, negative when pressed; width: corner to corner;\n"
    "protrusion: along +Z from rest; jaw: opening at the incisors). With --compare-table or\n"
    "--compare-coart, each measure's largest difference from that run goes to stderr.\n"
    "  --centres     one row per phone of the sentence, at its centre, with the phone and its\n"
    "                viseme class after the time (time_ms,phone,viseme,aperture_mm,…), and\n"
    "                for a vowel nucleus its share of its sustained target (LIPS.md §3: aperture\n"
    "                for a, width for u, ü, i, o; (value − rest) / (sustained − rest), sustained\n"
    "                being the same syllable alone at 2 syllables a second); --voice espeak\n"
    "                times the sentence as the voice speaks it (what say shows)\n"
    "  --plot F.svg  the tracks of a sentence plotted with its phones and syllables, and on stderr\n"
    "                how many syllables' nuclei have their own aperture peak (rising at least\n"
    "                0.5 mm above the lowest aperture toward each neighbouring nucleus)\n";

const char* kVisemesHelp =
    "usage: kouxing visemes TEXT|- [--table F.yaml] [--format tsv|json|oculus|azure|arkit]\n"
    "                      [--head HEAD.glb] [--rig RIG.yaml] [--shape-table F.yaml]\n"
    "       (or --syllables FILE / --textgrid FILE instead of TEXT; --rate S as for phones)\n"
    "\n"
    "The viseme timeline: one segment per phone, its Mandarin viseme class (assets/visemes.yaml\n"
    "or --table). tsv: start_ms end_ms viseme phone; oculus: start_ms end_ms and the OVRLipSync\n"
    "viseme; azure: start_ms and the Azure/SAPI viseme id; arkit: start_ms,end_ms and the 52 ARKit\n"
    "blend shape weights of each segment's class, solved from the head (--head, --rig) posed at the\n"
    "class's target against the shapes of assets/shapes.yaml (--shape-table), as `kouxing export`\n"
    "solves each frame.\n";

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

int cmdVisemes(const Args& a) {
  if (a.help) return std::cout << kVisemesHelp, 0;
  const std::string format = option(a, "--format").value_or("tsv");
  if (format != "tsv" && format != "json" && format != "oculus" && format != "azure" && format != "arkit")
    throw UsageError("--format must be tsv, json, oculus, azure or arkit");
  const auto table = loadVisemeTable(a);
  const auto track = visemes::assignVisemes(voicedTrack(a), table);
  std::ostringstream o;
  if (format == "tsv") {
    o << "start_ms\tend_ms\tviseme\tphone\n";
    for (const auto& s : track)
      o << s.startMs << '\t' << s.endMs << '\t' << visemes::visemeClassName(s.viseme) << '\t' << frontend::ipa(s.phone)
        << '\n';
  } else if (format == "json") {
    support::Json doc{{"visemes", support::Json::array()}};
    for (const auto& s : track)
      doc["visemes"].push_back({{"start_ms", s.startMs},
                                {"end_ms", s.endMs},
                                {"viseme", visemes::visemeClassName(s.viseme)},
                                {"phone", frontend::ipa(s.phone)},
                                {"oculus", visemes::oculusViseme(s.viseme)},
                                {"azure", visemes::azureVisemeId(s.viseme)}});
    o << support::writeJson(doc);
  } else if (format == "oculus") {
    o << "start_ms\tend_ms\tviseme\n";
    for (const auto& s : track) o << s.startMs << '\t' << s.endMs << '\t' << visemes::oculusViseme(s.viseme) << '\n';
  } else if (format == "azure") {
    o << "audio_offset_ms\tviseme_id\n";
    for (const auto& s : track) o << s.startMs << '\t' << visemes::azureVisemeId(s.viseme) << '\n';
  } else {
    // Each class's ARKit weights: solved from the head posed at the class's target, against the
    // shapes of assets/shapes.yaml, as `kouxing export` solves every frame.
    const muscle::FaceModel model = loadFaceModel(a);
    const exporting::ShapeSolver solver(model,
                                        pipeline::loadShapeTable(assetPaths(a), table)[exporting::ShapeSet::Arkit]);
    std::array<std::optional<std::vector<float>>, visemes::kVisemeClassCount> solved;
    o << "start_ms,end_ms";
    for (auto name : visemes::arkitShapeNames()) o << ',' << name;
    o << '\n';
    for (const auto& s : track) {
      auto& w = solved[static_cast<std::size_t>(s.viseme)];
      if (!w) w = solver.solve(table.classes[static_cast<std::size_t>(s.viseme)].target).weights;
      o << s.startMs << ',' << s.endMs;
      for (float v : *w) o << ',' << exporting::fourDecimals(v);
      o << '\n';
    }
  }
  emit(option(a, "-o"), o.str());
  return 0;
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
    std::cerr << "kouxing: against " << shown(against) << ": " << names[q] << " differs by up to " << fixed3(largest)
              << unit << " (at " << at << " ms)\n";
  }
  std::cerr << "kouxing: against " << shown(against) << ": " << unchanged << " of " << names.size() << " unchanged\n";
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
  const pipeline::Spoken spoken = voicedSpeech(a);
  const auto& phones = spoken.track;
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
  // The alive layer's controls, unless --still (or --times: speech alone): those columns are left
  // out then, and the output is speech's alone.
  const alive::Options life = aliveOptions(a);
  const bool alive = life.any() && !option(a, "--times");
  if (alive) curves = pipeline::withLife(curves, spoken, loadAliveTable(a), life);  // from the voice's audio too
  const int columns = alive ? muscle::kControlCount : muscle::kSpeechControlCount;
  std::ostringstream o;
  if (format == "csv") {
    o << curvesCsv(curves, columns);
  } else {
    support::Json doc{{"fps", curves.fps ? support::Json(curves.fps) : support::Json()},
                      {"controls", support::Json::array()},
                      {"frames", support::Json::array()}};
    for (int k = 0; k < columns; ++k) doc["controls"].push_back(muscle::controlName(static_cast<muscle::Control>(k)));
    for (std::size_t i = 0; i < curves.frames.size(); ++i)
      doc["frames"].push_back({{"time_ms", curves.timesMs[i]},
                               {"values", support::Json(std::vector<double>(curves.frames[i].begin(),
                                                                            curves.frames[i].begin() + columns))}});
    o << support::writeJson(doc);
  }
  const auto compared = compareCurves(a, phones, curves.timesMs);
  if (compared) {
    std::vector<std::string> names;  // the other run is speech alone
    for (int k = 0; k < muscle::kSpeechControlCount; ++k)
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
  // NAME=VALUE words all of them, but a NAME that is no control: a pose misspelled, not a sentence
  // (read as text it was "unknown syllable 'bogus'")
  const auto nameOf = [](const std::string& s) { return s.substr(0, s.find('=')); };
  const bool assignments =
      !a.positional.empty() && std::all_of(a.positional.begin(), a.positional.end(), [&](const std::string& s) {
        const std::string name = nameOf(s);
        return s.find('=') != std::string::npos && !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
                 return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
               });
      });
  if (assignments && !pose)
    for (const auto& s : a.positional)
      if (!muscle::controlFromName(nameOf(s)))
        throw UsageError("unknown control '" + nameOf(s) + "' (kouxing controls lists them; a sentence is TEXT)");
  const muscle::FaceModel model = loadFaceModel(a);
  const muscle::LipMeter meter(model);
  const bool centres = a.options.count("--centres") > 0;
  if (centres && (pose && !option(a, "--syllables") && !option(a, "--textgrid")))
    throw UsageError("--centres measures the phones of a sentence, not one pose");
  if (centres && option(a, "--plot")) throw UsageError("give --centres or --plot, not both");
  std::vector<std::string> centreLabels;  // "phone,viseme" per row with --centres
  std::vector<int> timesMs;
  std::vector<muscle::Controls> frames;
  std::optional<Comparison> compared;
  std::optional<PhoneTrack> spokenPhones;
  std::vector<std::string> shares;  // with --centres: a nucleus's share of its sustained target
  if (pose && !option(a, "--syllables") && !option(a, "--textgrid")) {
    muscle::Controls controls = parseControls(a.positional);
    if (muscle::clampControls(controls) > 0) std::cerr << "kouxing: warning: control values clamped to their ranges\n";
    timesMs.push_back(0);
    frames.push_back(controls);
  } else {
    const auto table = loadVisemeTable(a);
    spokenPhones = voicedTrack(a);
    const auto& phones = *spokenPhones;
    const auto track = visemes::assignVisemes(phones, table);
    const coart::Sampler sampler(track, table, coartOptions(a));
    if (centres) {  // one row per phone, at its centre
      for (const auto& s : track) {
        timesMs.push_back((s.startMs + s.endMs) / 2);
        centreLabels.push_back(std::string(frontend::ipa(s.phone)) + "," +
                               std::string(visemes::visemeClassName(s.viseme)));
      }
      frames = sampler.at(timesMs);
      shares = pipeline::sustainedShares(phones, track, table, frames, model, loadDurations(a), coartOptions(a));
    } else {
      auto curves = sampler.sample();
      timesMs = std::move(curves.timesMs);
      frames = std::move(curves.frames);
    }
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
  if (auto plot = option(a, "--plot")) {
    if (pose) throw UsageError("--plot draws the tracks of a sentence, not of one pose");
    const auto& phones = *spokenPhones;
    std::vector<float> aperture;
    for (const auto& r : rows) aperture.push_back(r[0]);
    const auto peaks = coart::nucleusPeaks(phones, timesMs, aperture, 0.5f);
    const auto own = std::count_if(peaks.begin(), peaks.end(), [](const auto& p) { return p.own; });
    const std::string share =
        std::to_string(own) + " of " + std::to_string(peaks.size()) + " syllables with their own aperture peak";
    std::string without;
    for (const auto& p : peaks)
      if (!p.own && p.syllable >= 0 && static_cast<std::size_t>(p.syllable) < phones.syllables.size())
        without += (without.empty() ? "; without: " : ", ") +
                   frontend::spokenPinyin(phones.syllables[static_cast<std::size_t>(p.syllable)].spoken) + " at " +
                   std::to_string(p.startMs) + " ms";
    std::cerr << "kouxing: " << share << " (at least 0.5 mm above the aperture toward each neighbour)" << without
              << "\n";
    // one lane per measure (mm), each between its own extremes rounded out to whole mm
    static constexpr const char* kNames[] = {"aperture", "width", "upper lip fwd", "lower lip fwd", "jaw"};
    std::vector<coart::PlotLane> lanes;
    for (std::size_t q = 0; q < 5; ++q) {
      coart::PlotLane lane{kNames[q], 1e30f, -1e30f, "", "", {{}}};
      for (const auto& r : rows) {
        lane.values[0].push_back(r[q]);
        lane.lo = std::min(lane.lo, r[q]);
        lane.hi = std::max(lane.hi, r[q]);
      }
      lane.lo = std::floor(lane.lo);
      lane.hi = std::max(std::ceil(lane.hi), lane.lo + 1);
      lane.loLabel = std::to_string(static_cast<int>(lane.lo));
      lane.hiLabel = std::to_string(static_cast<int>(lane.hi)) + " mm";
      lanes.push_back(std::move(lane));
    }
    const std::string title =
        (a.positional.empty() ? std::string("kouxing measure") : a.positional[0]) + " (" + share + ")";
    emit(plot, coart::plotLanesSvg(lanes, {{&timesMs, "measured"}}, phones, title));
  }
  std::string out = std::string(centres ? "time_ms,phone,viseme," : "time_ms,") +
                    "aperture_mm,width_mm,protrusion_upper_mm,protrusion_lower_mm,jaw_mm" +
                    (centres ? ",share\n" : "\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out += std::to_string(timesMs[i]);
    if (centres) out += "," + centreLabels[i];
    for (const float v : rows[i]) out += "," + fixed3(v);
    if (centres) out += "," + (i < shares.size() ? shares[i] : std::string());
    out += "\n";
  }
  emit(option(a, "-o"), out);
  return 0;
}

int cmdRig(const Args& a) {
  if (a.help) return std::cout << kRigHelp, 0;
  auto out = option(a, "-o");
  if (!out) throw UsageError("rig needs -o RIG.yaml");
  if (a.positional.size() != 1) throw UsageError("rig takes one head file (HEAD.glb)");
  if (option(a, "--rig") && option(a, "--landmarks")) throw UsageError("give --rig or --landmarks, not both");
  const bool calibrating = a.options.count("--calibrate") > 0;
  if (!calibrating && (option(a, "--targets") || option(a, "--table")))
    throw UsageError("--targets and --table go with --calibrate");
  const std::string headPath = a.positional[0];
  const muscle::Head head = loadHead(headPath);
  muscle::FaceRig rig;
  try {
    if (auto given = option(a, "--rig")) {
      try {
        rig = muscle::parseRigYaml(readPath(*given), head.skin);
      } catch (const muscle::RigError& e) {
        throw rigInputError(*given, e);
      }
    } else if (auto points = option(a, "--landmarks")) {
      try {
        rig = muscle::deriveRig(
            head.skin, muscle::findMouthLandmarks(head.skin, muscle::parseMarkedPoints(readPath(*points), head.skin)));
      } catch (const muscle::RigError& e) {
        throw rigInputError(*points, e);
      }
    } else {
      rig = muscle::deriveRig(head.skin, muscle::findMouthLandmarks(head.skin));
    }
  } catch (const muscle::NoMouthFound& e) {
    throw BadInput(headPath + ": " + e.what());
  }
  if (calibrating)
    rig = calibrateRig(a, head, rig);
  else if (rig.calibration.empty())
    std::cerr << "kouxing: note: the rig's maxima are not calibrated; --calibrate fits them to measured lips\n";
  emit(out, muscle::writeRigYaml(rig));
  return 0;
}

// Prepares the outputs that the options in `keys` name (media/output.h) before the command runs,
// so that a missing folder or an unwritable path is found before the work; commits them all
// when it returns.
int run(int (*command)(const Args&), const Args& a, std::initializer_list<const char*> keys) {
  // Two outputs naming one file would overwrite each other: refused before the work (a device
  // such as /dev/null may take both).
  std::vector<std::pair<std::string, std::string>> named;  // (the file, its option)
  for (const char* key : keys) {
    auto path = option(a, key);
    if (!path || *path == "-" || path->ends_with('/')) continue;
    std::error_code ec;
    const fs::file_status st = fs::status(*path, ec);
    if (fs::exists(st) && !fs::is_regular_file(st)) continue;
    const std::string canonical = fs::weakly_canonical(fs::absolute(*path, ec), ec).string();
    for (const auto& [other, otherKey] : named)
      if (other == canonical)
        throw UsageError(std::string(otherKey) + " and " + key + " name the same file (" + *path +
                         "): give each output a file of its own");
    named.emplace_back(canonical, key);
  }
  if (!a.help)
    for (const char* key : keys)
      if (auto path = option(a, key); path && *path != "-" && !(std::string_view(key) == "-o" && path->ends_with('/')))
        outputs().prepare(*path);
  const int status = command(a);
  std::cout.flush();
  if (!std::cout) throw BadInput(std::string("standard output: cannot write (") + std::strerror(errno) + ")");
  outputs().commitAll();
  return status;
}

int runCommand(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::cerr << kMainHelp;
      return 2;
    }
    const std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") return std::cout << kMainHelp, 0;
    if (cmd == "--version") return std::cout << kVersion << "\n", 0;
    if (cmd == "phones")
      return run(cmdPhones,
                 parseArgs(argc, argv, 2,
                           {"--rate", "--format", "--durations", "--syllables", "--textgrid", "-o", "--voice",
                            "--pitch", "--latin"}),
                 {"-o"});
    // the looks' options (cli/common.h), for the commands that draw the head
    auto withLook = [](std::vector<std::string> valued) {
      valued.insert(valued.end(), kLookValued.begin(), kLookValued.end());
      return valued;
    };
    if (cmd == "pinyin") return run(cmdPinyin, parseArgs(argc, argv, 2, {"--tones", "--latin", "-o"}), {"-o"});
    if (cmd == "pose")
      return run(cmdPose,
                 parseArgs(argc, argv, 2,
                           withLook({"-o", "--view", "--size", "--head", "--rig", "--background", "--frame",
                                     "--subdivision"})),
                 {"-o"});
    const std::vector<std::string> trackOptions = {"--rate",  "--durations", "--syllables", "--textgrid", "--table",
                                                   "--latin", "--voice",     "--pitch",     "-o"};
    auto with = [&](std::vector<std::string> extra) {
      extra.insert(extra.end(), trackOptions.begin(), trackOptions.end());
      return extra;
    };
    // the alive layer's options (cli/common.h), for the commands that play a sentence
    auto alive = [](std::vector<std::string> valued) {
      valued.insert(valued.end(), kAliveValued.begin(), kAliveValued.end());
      return valued;
    };
    auto flagsWithAlive = [](std::vector<std::string> flags) {
      flags.insert(flags.end(), kAliveFlags.begin(), kAliveFlags.end());
      return flags;
    };
    if (cmd == "measure")
      return run(cmdMeasure,
                 parseArgs(argc, argv, 2,
                           with({"--head", "--rig", "--coart", "--fps", "--jaw", "--lips", "--compare-table",
                                 "--compare-coart", "--plot"}),
                           {"--centres"}),
                 {"-o", "--plot"});
    if (cmd == "visemes")
      return run(cmdVisemes, parseArgs(argc, argv, 2, with({"--format", "--head", "--rig", "--shape-table"})), {"-o"});
    if (cmd == "check")
      return run(cmdCheck,
                 parseArgs(argc, argv, 2,
                           {"--update", "--table", "--json", "--junit", "--head", "--rig", "--rate", "--voice"}),
                 {"--json", "--junit"});
    if (cmd == "curves")
      return run(cmdCurves,
                 parseArgs(argc, argv, 2,
                           alive(with({"--format", "--coart", "--fps", "--times", "--jaw", "--lips", "--plot",
                                       "--compare-table", "--compare-coart"})),
                           kAliveFlags),
                 {"-o", "--plot"});
    if (cmd == "controls") {
      if (argc > 2 && std::string_view(argv[2]) != "--help" && std::string_view(argv[2]) != "-h")
        throw UsageError(std::string("controls takes no arguments (it was given '") + argv[2] + "')");
      for (int i = 0; i < muscle::kControlCount; ++i) {
        const auto c = static_cast<muscle::Control>(i);
        std::cout << muscle::controlName(c) << (muscle::controlMinimum(c) < 0 ? "\t-1..1\n" : "\t0..1\n");
      }
      return 0;
    }
    if (cmd == "say")
      return run(cmdSay,
                 parseArgs(argc, argv, 2,
                           withLook(alive(with({"--coart", "--fps", "--jaw", "--lips", "--head", "--rig", "--size",
                                                "--view", "--frame", "--background", "--subdivision", "--audio",
                                                "--wav", "--textgrid-out", "--jobs"}))),
                           flagsWithAlive({"--timings"})),
                 {"-o", "--wav", "--textgrid-out"});
    if (cmd == "export")
      return run(cmdExport,
                 parseArgs(argc, argv, 2,
                           withLook(alive(with({"--coart", "--fps", "--jaw", "--lips", "--head", "--rig", "--size",
                                                "--view", "--frame", "--subdivision", "--audio", "--format", "--shapes",
                                                "--shape-table", "--armature", "--lipsync"}))),
                           flagsWithAlive({"--fit-table"})),
                 {"-o"});
    // the options that make a played sentence's picture, shared by the commands that draw one
    auto drawn = [](std::vector<std::string> valued) {
      for (const char* o : {"--coart", "--fps", "--jaw", "--lips", "--head", "--rig", "--size", "--view", "--frame",
                            "--background", "--subdivision"})
        valued.emplace_back(o);
      return valued;
    };
    if (cmd == "batch")  // -o is a folder: each line's outputs are the batch's own to commit
      return run(
          cmdBatch,
          parseArgs(argc, argv, 2,
                    withLook(alive(drawn({"-o", "--outputs", "--jobs", "--shard", "--shard-count", "--worker-socket",
                                          "--manifest-dir", "--format", "--stream-wait", "--rate", "--durations",
                                          "--table", "--latin", "--voice", "--pitch"}))),
                    kAliveFlags),
          {});
    if (cmd == "keyframes")
      return run(cmdKeyframes,
                 parseArgs(argc, argv, 2,
                           withLook(with({"--coart", "--jaw", "--lips", "--head", "--rig", "--size", "--view",
                                          "--frame", "--background", "--subdivision", "--compare", "--shape-table"}))),
                 {"-o"});
    if (cmd == "view")
      return run(
          cmdView,
          parseArgs(
              argc, argv, 2,
              withLook(alive(with({"--coart",       "--fps",           "--jaw",           "--lips",   "--head",
                                   "--rig",         "--size",          "--view",          "--frame",  "--background",
                                   "--subdivision", "--compare-table", "--compare-coart", "--window", "--speed",
                                   "--frames",      "--screenshot",    "--window-shot",   "--script", "--log"}))),
              flagsWithAlive({"--loop", "--mute", "--no-vsync", "--once", "--timings"})),
          {});
    if (cmd == "serve")
      return run(
          cmdServe,
          parseArgs(
              argc, argv, 2,
              withLook(alive(with(drawn({"--port", "--listen", "--token", "--allow-origin", "--port-file", "--workers",
                                         "--max-text", "--max-connections", "--max-buffered", "--idle-timeout"})))),
              kAliveFlags),
          {});
    if (cmd == "rig")
      return run(cmdRig,
                 parseArgs(argc, argv, 2, {"-o", "--landmarks", "--rig", "--targets", "--table"}, {"--calibrate"}),
                 {"-o"});
    throw UsageError("unknown command '" + cmd + "'");
  } catch (const Error& e) {
    // the input, an argument, kouxing's data or a limit: 2; the voice: 4; kouxing's own fault: 3
    if (e.kind() == ErrorKind::Internal) {
      std::cerr << "kouxing: internal error: " << shown(e.what()) << "\n";
      return exitStatusOf(e.kind());
    }
    std::cerr << "kouxing: " << shown(e.what()) << "\n";
    if (e.kind() == ErrorKind::Argument) std::cerr << "(kouxing --help lists the commands)\n";
    return exitStatusOf(e.kind());
  } catch (const std::bad_alloc&) {
    // the system's limit, not a fault of kouxing's: what was asked for needs more memory than
    // it gives (a 4096x4096 picture over four views, a limit set with ulimit or a cgroup)
    std::cerr << "kouxing: out of memory: this run needs more than the system gives it (a large --size, several "
                 "views or a long input: ask for less, or give it more memory)\n";
    return 2;
  } catch (const std::exception& e) {
    // a fault of kouxing's, not of the input: 3, so that check's 1 (a case failed) stays apart
    std::cerr << "kouxing: internal error: " << shown(e.what()) << "\n";
    return exitStatusOf(ErrorKind::Internal);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  media::removeTemporariesOnSignals();
  const int status = runCommand(argc, argv);
  outputs().abandonAll();  // what was not committed (a failed run): its temporary files
  return status;
}
