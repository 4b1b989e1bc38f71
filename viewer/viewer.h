// kouxing view: a window (GLFW) with controls (Dear ImGui) where a sentence is typed and the head
// speaks it at once with its voice (SDL2 audio), drawn by the renderer `say` uses (render/
// renderer.h, here in the window's GL context instead of a headless one). The picture follows the
// audio clock; tables and the rig reload when their files change. What it says and computes comes
// through Hooks, so that this module opens no table itself: the CLI (cli/view.cpp) gives it the
// same functions `say` runs.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coart/blend.h"
#include "kouxing/error.h"
#include "muscle/face_model.h"
#include "pipeline/pipeline.h"
#include "render/image_size.h"
#include "visemes/table.h"

namespace kouxing::viewer {

// No display to open a window on (DISPLAY unset, or GLFW could not start): said with what to do.
struct NoDisplay : Error {
  explicit NoDisplay(const std::string& message) : Error(ErrorKind::Input, message) {}
};

// What the viewer asks of its caller. Each may throw a kouxing::Error, which the window shows
// (with its file:line:column) and goes on; each may run on a worker thread.
struct Hooks {
  // A sentence's performance (phones, voice, curves), with the tables as they are on disk now.
  std::function<pipeline::Performance(const std::string& text)> perform;
  // The viseme table in use (its classes name the timeline's visemes).
  std::function<visemes::VisemeTable()> table;
  // The same phones through the comparison table (--compare-table), or nothing.
  std::function<std::optional<coart::ControlCurves>(const frontend::PhoneTrack&, const std::vector<int>& timesMs)>
      compare;
  // The control curves of phones already timed, through the viseme table as it is on disk now:
  // what a table's edit changes (the voice need not speak again).
  std::function<coart::ControlCurves(const pipeline::Spoken&)> curves;  // with the alive layer, as perform's
  std::function<std::shared_ptr<const muscle::FaceModel>()> model;
  // Files whose change makes the curves again (the viseme tables), the whole sentence again (the
  // duration model), or reloads the head (the head, its rig).
  std::vector<std::string> curveFiles, timingFiles, modelFiles;
};

struct ViewOptions {
  std::string text;  // the first sentence (may be empty)
  int windowWidth = 1280, windowHeight = 800;
  pipeline::Picture picture;              // framing, view, background, subdivision (as say's)
  std::optional<render::ImageSize> size;  // the 3D view drawn at this size (else the window's room for it)
  int fps = 30;
  bool loop = false, vsync = true, mute = false;
  double speed = 1;
  // Deterministic runs: draw `frames` frames with time stepped by 1/fps (not the audio clock),
  // then write the last one's 3D view to `screenshot` and the whole window to `windowShot`.
  std::optional<int> frames;
  std::optional<std::string> screenshot, windowShot;
  std::optional<std::string> script;  // scripted input (docs/viewer.md): "FRAME type TEXT", …
  std::optional<std::string> log;     // JSON lines: sentences, reloads, errors, each frame's clocks
  bool once = false;                  // quit when the sentences asked for have played through
  bool timings = false;               // where a frame's time goes, said at the end (each stage waits for the GPU)
};

// Runs the window until it is closed (or `frames`, `once`, a script's quit, SIGINT, SIGTERM).
// Throws NoDisplay before any window when there is no display.
int run(const ViewOptions& options, const Hooks& hooks);

}  // namespace kouxing::viewer
