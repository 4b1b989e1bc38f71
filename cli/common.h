// What the kouxing commands share: arguments, reading inputs and tables by path (bad input
// named by its place), writing outputs whole or not at all, and the loaders of the stages.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "coart/blend.h"
#include "frontend/track.h"
#include "frontend/utterance.h"
#include "kouxing/error.h"
#include "media/output.h"
#include "muscle/calibrate.h"
#include "muscle/face_model.h"
#include "muscle/rig.h"
#include "pipeline/pipeline.h"
#include "speech/voice.h"
#include "support/numbers.h"
#include "visemes/table.h"

namespace kouxing::cli {

using media::outputs;
using media::writeStdout;

// The CLI's own kouxing::Errors. A usage error (exit 2 and a pointer to --help); bad input (exit
// 2 with "kouxing: PLACE: message"). (The voice's failures are the speech library's, exit 4.)
struct UsageError : Error {
  explicit UsageError(const std::string& message) : Error(ErrorKind::Argument, message) {}
};
struct BadInput : Error {
  explicit BadInput(const std::string& message) : Error(ErrorKind::Input, message) {}
  explicit BadInput(const Error& e) : Error(e) {}
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool help = false;
};

// Options in `valued` take a value (--key VALUE or --key=VALUE); --help, --update and those in
// `flags` take none.
Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& valued,
               const std::vector<std::string>& flags = {});
std::optional<std::string> option(const Args& a, const std::string& key);

std::string readPath(const std::string& path);  // "-" is standard input; at most 16 MiB (support/files.h)
// The asset files the options name (--durations, --table, --head, --rig, --targets), the rest
// from the data folder (pipeline::defaultDataDir: $KOUXING_DATA, assets/ beside the program, or
// PREFIX/share/kouxing).
pipeline::AssetPaths assetPaths(const Args& a);
// Writes an output (media/output.h): "-" or none is standard output; a path gets its bytes when the
// command succeeds, whole. main() prepares the outputs a command names before it starts.
void emit(const std::optional<std::string>& path, const std::string& text);

// A UsageError unless `path` ends in .png (any case) or is "-": pose and keyframes write PNG only.
void requirePng(const std::string& path);

// The text argument, or standard input for "-"; `name` becomes "<text>" or "<stdin>".
std::string inputText(const Args& a, std::string& name);
// The frontend's warnings, each at NAME:LINE:COLUMN.
void printWarnings(const std::string& name, const frontend::Utterance& u);
// The pipeline's notes, one a line on standard error.
void printNotes(const pipeline::Notes& notes);
frontend::Frontend makeFrontend();
// With --latin skip|spell from the command line.
frontend::Frontend makeFrontend(const Args& a);
frontend::DurationModel loadDurations(const Args& a);
using pipeline::withinLimits;
// A number as the user writes one: decimal, with a fraction and an exponent if need be, finite;
// "0x10", "0x1p-1", "inf", " 3" and "" are not.
std::optional<double> decimalNumber(std::string_view text);
// A whole number from `least` to `most` for `key`, or nothing when it is not given (UsageError
// when it is not one).
std::optional<int> wholeOption(const Args& a, const char* key, int least, int most);
// --rate: syllables a second (default 4.5), checked (UsageError).
double rateOption(const Args& a);
// The timed phones of the input: TEXT or -, or --syllables / --textgrid; --rate, --durations.
// Text goes through `frontend` when given (one made for --latin once, for many sentences; its
// start-up is about 25 ms), else through one made for this call.
frontend::PhoneTrack phoneTrack(const Args& a, const frontend::Frontend* frontend = nullptr);
// phoneTrack, timed as the voice speaks it with --voice espeak[+VARIANT] (--pitch, --rate): what
// say shows, for curves, visemes, measure and keyframes. The voice is asked for, so a missing
// helper is an error (exit 2).
frontend::PhoneTrack voicedTrack(const Args& a);
// The same with the voice's speech kept (none without --voice), placed as say places it.
pipeline::Spoken voicedSpeech(const Args& a);
// The name messages give the text: "<text>", or "<stdin>" for -.
std::string inputName(const Args& a);

// The voice from --voice espeak[+VARIANT]|none (`fallback` when not given), --pitch 0-100 and
// --rate (the voice's pace, when given); nothing for none.
std::optional<speech::VoiceOptions> voiceOptions(const Args& a, const std::string& fallback);
// speech::speakTrack with the voice's failures (kind Voice) naming the place in the input, and
// an unknown variant as a UsageError. Nothing, with `notInstalled`, as speakTrack.
std::optional<speech::Speech> speakInput(const Args& a, frontend::PhoneTrack& track,
                                         const speech::VoiceOptions& options, std::string& notInstalled);

// A head in glTF binary; a file that is not one is bad input named by its path.
muscle::Head loadHead(const std::string& path);
// A rig loader's error in the file at `path`: "FILE:1:17: message" (or "FILE: message").
BadInput rigInputError(const std::string& path, const muscle::RigError& e);
// The head and its rig: --head/--rig, or the default head built at set-up.
muscle::FaceModel loadFaceModel(const Args& a);
// CONTROL=VALUE arguments into a control vector.
muscle::Controls parseControls(const std::vector<std::string>& assignments);

// The picture of pose and say: --size, --background, --view front|side|three-quarter|both
// (front and side, side by side)|all, --frame head|face|mouth (the whole head with room around
// it, the head filling the frame, or a close-up of the lips; `defaultFrame` when not given),
// --subdivision.
pipeline::Picture pictureOptions(const Args& a, const std::string& defaultFrame = "head");
using pipeline::drawPicture;
using pipeline::framedOn;

// The viseme table at `path`, or the default one; --table.
visemes::VisemeTable loadVisemeTableAt(const std::optional<std::string>& path);
visemes::VisemeTable loadVisemeTable(const Args& a);
// The coarticulation options; `method` names the method instead of --coart.
coart::Options coartOptions(const Args& a, const std::optional<std::string>& method = std::nullopt);

// The alive layer's parts and seed: --still (none of them), --no-blink, --no-gaze, --no-head,
// --no-brows, --seed N (0 … 2^53); and its table (--alive F, or assets/alive.yaml).
alive::Options aliveOptions(const Args& a);
alive::AliveTable loadAliveTable(const Args& a);
// The options every command that plays a sentence takes for the alive layer.
inline const std::vector<std::string> kAliveValued = {"--seed", "--alive"};
inline const std::vector<std::string> kAliveFlags = {"--still", "--no-blink", "--no-gaze", "--no-head", "--no-brows"};

// The options every command that draws the head takes for its looks (render/look.h): --hair,
// --hair-colour, --eye-colour, --skin-tone, --shirt (names in assets/looks.yaml, or --looks F),
// --look full|fast, and --face F (the face table, assets/face.yaml).
inline const std::vector<std::string> kLookValued = {"--hair",  "--hair-colour", "--eye-colour", "--skin-tone",
                                                     "--shirt", "--look",        "--looks",      "--face"};
render::Look lookOptions(const Args& a);

// "assets/visemes.yaml, Cohen-Massaro": which table and method a run used.
std::string describeRun(const std::optional<std::string>& tablePath, coart::Method method);
// The same phones through the table of --compare-table and/or the method of --compare-coart, at
// the same times: what an edit changes. Nothing when neither is given.
struct Comparison {
  coart::ControlCurves curves;
  std::string label;
};
std::optional<Comparison> compareCurves(const Args& a, const frontend::PhoneTrack& phones,
                                        const std::vector<int>& timesMs);

// Control curves as `kouxing curves` prints them (CSV): time_ms and the first `columns` controls.
std::string curvesCsv(const coart::ControlCurves& curves, int columns);

// A message made safe for a terminal: controls and ill-formed bytes escaped, long runs cut.
std::string shown(std::string_view message);

using support::fixed3;    // "%.3f", never "-0.000"
using support::shortest;  // the shortest form that reads back

// Commands in their own files: the scripted regression (check.cpp), video (say.cpp).
int cmdCheck(const Args& a);
int cmdSay(const Args& a);
int cmdExport(const Args& a);  // export.cpp
int cmdBatch(const Args& a);   // batch.cpp: a manifest of sentences into a folder
// The performance `say` plays for these options (the track, the voice or the recording, the
// curves): every command that exports a sentence uses it, so that all of them agree with the
// video. `speechMs`, when given, gets the time the voice took; `frontend` as for phoneTrack.
pipeline::Performance performanceOf(const Args& a, double* speechMs = nullptr,
                                    const frontend::Frontend* frontend = nullptr);
int cmdKeyframes(const Args& a);  // keyframes.cpp
int cmdView(const Args& a);       // view.cpp: the live viewer
int cmdServe(const Args& a);      // serve.cpp: the live service

// Calibration (calibrate.cpp): the lip targets of --targets (default lip_targets.yaml) and the
// viseme table of --table fitted (pipeline/calibration.h), the residual table on stderr.
muscle::FaceRig calibrateRig(const Args& a, const muscle::Head& head, const muscle::FaceRig& rig);

}  // namespace kouxing::cli
