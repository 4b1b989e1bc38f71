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
#include "muscle/calibrate.h"
#include "muscle/face_model.h"
#include "muscle/rig.h"
#include "render/renderer.h"
#include "speech/voice.h"
#include "visemes/table.h"

namespace kouxing::cli {

// Bad input: exit 2 with "kouxing: PLACE: message".
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The voice was asked for and could not speak (exit 4): neither the user's input nor a fault of
// kouxing's own, and no output is written.
struct VoiceFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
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

std::string readPath(const std::string& path);  // "-" is standard input; at most 16 MiB
std::filesystem::path dataDir();                // $KOUXING_DATA, else assets/ beside the executable
std::string readData(const std::string& name);
// Writes an output (cli/output.h): "-" or none is standard output; a path gets its bytes when the
// command succeeds, whole. main() prepares the outputs a command names before it starts.
void emit(const std::optional<std::string>& path, const std::string& text);

// A UsageError unless `path` ends in .png (any case) or is "-": pose and keyframes write PNG only.
void requirePng(const std::string& path);

// The text argument, or standard input for "-"; `name` becomes "<text>" or "<stdin>".
std::string inputText(const Args& a, std::string& name);
// The frontend's warnings, each at NAME:LINE:COLUMN.
void printWarnings(const std::string& name, const frontend::Utterance& u);
frontend::Frontend makeFrontend();
// With --latin skip|spell from the command line.
frontend::Frontend makeFrontend(const Args& a);
frontend::DurationModel loadDurations(const Args& a);
// `track` unless it is more than one run takes (an hour of speech, 360,000 frames at `fps`):
// BadInput naming `name`, found before any frame is made.
frontend::PhoneTrack withinLimits(frontend::PhoneTrack track, const std::string& name, int fps);
// A number as the user writes one: decimal, with a fraction and an exponent if need be, finite;
// "0x10", "0x1p-1", "inf", " 3" and "" are not.
std::optional<double> decimalNumber(std::string_view text);
// --rate: syllables a second (default 4.5), checked (UsageError).
double rateOption(const Args& a);
// The timed phones of the input: TEXT or -, or --syllables / --textgrid; --rate, --durations.
frontend::PhoneTrack phoneTrack(const Args& a);
// phoneTrack, timed as the voice speaks it with --voice espeak[+VARIANT] (--pitch, --rate): what
// say shows, for curves, visemes, measure and keyframes. The voice is asked for, so a missing
// helper is an error (exit 2).
frontend::PhoneTrack voicedTrack(const Args& a);
// The name messages give the text: "<text>", or "<stdin>" for -.
std::string inputName(const Args& a);

// The voice from --voice espeak[+VARIANT]|none (`fallback` when not given), --pitch 0-100 and
// --rate (the voice's pace, when given); nothing for none.
std::optional<speech::VoiceOptions> voiceOptions(const Args& a, const std::string& fallback);
// speech::speakTrack with the voice's failures as VoiceFailed naming the place in the input, and
// an unknown variant as a UsageError. Nothing, with `notInstalled`, as speakTrack.
std::optional<speech::Speech> speakInput(const Args& a, frontend::PhoneTrack& track,
                                         const speech::VoiceOptions& options, std::string& notInstalled);

// A head in glTF binary; a file that is not one is bad input named by its path.
muscle::Head loadHead(const std::string& path);
// "rig: 1:17: message" from the rig loaders → "FILE:1:17: message" (or "FILE: message").
BadInput rigInputError(const std::string& path, const muscle::RigError& e);
// The head and its rig: --head/--rig, or the default head built at set-up.
muscle::FaceModel loadFaceModel(const Args& a);
// CONTROL=VALUE arguments into a control vector.
muscle::Controls parseControls(const std::vector<std::string>& assignments);

// The picture of pose and say: --size, --background, --view front|side|three-quarter|both
// (front and side, side by side), --frame head|face|mouth (the whole head with room around it,
// the head filling the frame, or a close-up of the lips; `defaultFrame` when not given).
struct Picture {
  render::RenderOptions options;
  // The views drawn side by side: one, front and side (`both`, the paper's figure 7), or front,
  // three-quarter and side (`all`).
  std::vector<render::View> views{render::View::Front};
  std::string frame = "head";
  int subdivisionLevels = render::Renderer::kDefaultSubdivisionLevels;  // --subdivision
  int width() const { return options.size.width * static_cast<int>(views.size()); }
};
Picture pictureOptions(const Args& a, const std::string& defaultFrame = "head");
// Fixes the camera's target for `model` (its rest pose), once before drawing many frames.
void frameModel(Picture& picture, const muscle::FaceModel& model);
render::Image drawPicture(render::Renderer& renderer, Picture picture);

// The viseme table at `path`, or the default one; --table.
visemes::VisemeTable loadVisemeTableAt(const std::optional<std::string>& path);
visemes::VisemeTable loadVisemeTable(const Args& a);
// The coarticulation options; `method` names the method instead of --coart.
coart::Options coartOptions(const Args& a, const std::optional<std::string>& method = std::nullopt);

// A message made safe for a terminal: controls and ill-formed bytes escaped, long runs cut.
std::string shown(std::string_view message);

std::string fixed3(float v);    // "%.3f", never "-0.000"
std::string shortest(float v);  // the shortest form that reads back

// Commands in their own files: the scripted regression (check.cpp), video (say.cpp).
int cmdCheck(const Args& a);
int cmdSay(const Args& a);
int cmdKeyframes(const Args& a);  // keyframes.cpp

// Calibration (calibrate.cpp): the lip targets of --targets (default assets/lip_targets.yaml),
// each target's pose through the viseme table as a sustained syllable, and the rig fitted to
// them (the residual table on stderr; a target out of reach is BadInput naming it).
muscle::LipTargets loadLipTargets(const Args& a);
// The targets' poses; `name` (the targets file) places a syllable or phone it cannot pose.
std::vector<muscle::TargetPose> targetPoses(const muscle::LipTargets& targets, const visemes::VisemeTable& table,
                                            const std::string& name);
muscle::FaceRig calibrateRig(const Args& a, const muscle::Head& head, const muscle::FaceRig& rig);

}  // namespace kouxing::cli
