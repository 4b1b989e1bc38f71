// kouxing say: the main job. Text (or a syllable table or TextGrid) → timed phones → visemes →
// control curves → the head posed by the muscle core and rendered headless, frame by frame →
// an MP4 through ffmpeg, or a folder of PNG frames. The work is the pipeline's (pipeline/pipeline.h,
// media/sink.h); here are the options and what is printed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "cli/common.h"
#include "cli/frame_workers.h"
#include "frontend/track_io.h"
#include "media/audio_file.h"
#include "media/output.h"
#include "media/sink.h"
#include "pipeline/pipeline.h"

namespace kouxing::cli {

namespace fs = std::filesystem;

namespace {

const char* kSayHelp =
    "usage: kouxing say TEXT|- -o OUT.mp4|OUT_DIR/ [--fps N] [--size WxH] [--view V] [--frame F]\n"
    "                  [--subdivision N] [--background RRGGBB] [--coart METHOD] [--table F.yaml]\n"
    "                  [--jaw A] [--lips A] [--voice espeak[+VARIANT]|none] [--pitch P]\n"
    "                  [--audio REC.wav] [--wav OUT.wav] [--textgrid-out OUT.TextGrid]\n"
    "                  [--head HEAD.glb] [--rig RIG.yaml] [--jobs N] [--timings]\n"
    "                  [--hair H] [--hair-colour C] [--eye-colour C] [--skin-tone T] [--shirt C]\n"
    "                  [--look full|fast] [--looks F.yaml] [--face F.yaml]\n"
    "       (or --syllables FILE / --textgrid FILE instead of TEXT; --rate S as for phones)\n"
    "\n"
    "The talking head: the sentence's control curves drive the muscle core, and each frame is\n"
    "rendered headless. OUT.mp4 is H.264 video made by ffmpeg (even sizes only); OUT_DIR/ gets\n"
    "frame_00000.png, frame_00001.png, … (made if missing). Views (--view all: front,\n"
    "three-quarter and side), framing, subdivision and looks as for pose, but framed on the\n"
    "head and shoulders by default (--frame portrait); coarticulation options as for curves.\n"
    "  --voice espeak[+VARIANT]|none  speech in the video (default espeak: espeak-ng's Mandarin\n"
    "              voice, through the helper kouxing-speak, reading kouxing's pinyin; its phonemes\n"
    "              are aligned to the syllables and the phones follow its timing; VARIANT is one\n"
    "              of espeak-ng's voice variants, e.g. f2, m3). With --rate S the voice speaks about\n"
    "              S syllables a second; --pitch P sets its pitch (0-100, 50 its own). When the\n"
    "              voice fails, or what it spoke does not align to the text, say fails (exit 4);\n"
    "              the video is silent only with --voice none or when kouxing was installed\n"
    "              without the helper (one warning). Text input only (a syllable table or\n"
    "              TextGrid keeps its timing).\n"
    "  --audio F   a speaker's recording (WAV, FLAC, … as libsndfile reads them) as the voice:\n"
    "              with --textgrid (e.g. the Montreal Forced Aligner's) or --syllables its timing\n"
    "              drives the face and must last as long; with text alone the voice speaks the\n"
    "              text and dynamic time warping of the two signals' MFCCs maps its syllables onto\n"
    "              the recording. Approximate: measured voice against voice (median 3 ms, 95th\n"
    "              percentile 40 ms, bench/recording-align), which overstates its accuracy on a\n"
    "              human speaker; without the helper the duration model is stretched instead\n"
    "  --wav F     the audio alone, as a 16-bit WAV as long as the video; without -o only the\n"
    "              WAV (and --textgrid-out) is written, nothing drawn\n"
    "  --textgrid-out F  the phones and syllables as spoken (the timing the face follows), as a\n"
    "              Praat TextGrid\n"
    "  --jobs N    draw the frames in N worker processes (1-64; default one a core, at most 4;\n"
    "              1: in this process), each drawing every N-th frame. The same bytes either\n"
    "              way; on two cores --jobs 2 made say 1.3 times as fast (docs/corpus.md)\n"
    "  --timings   where the time went (per stage, per frame)\n";

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Where the time of one `say` went, for --timings.
struct SayTimings {
  double speechMs = 0, curvesMs = 0, setupMs = 0, sinkMs = 0, totalMs = 0;
  int workers = 0;  // frame worker processes (0: the frames were drawn here)
  void print(const pipeline::PaintTimings& paint, std::size_t frames, double utteranceMs) const {
    const render::RenderTimings& r = paint.render;
    const auto line = [&](const char* name, double ms, double of) {
      std::fprintf(stderr, "  %-38s %9.1f ms %7.2f ms/frame %5.1f %%\n", name, ms, ms / static_cast<double>(frames),
                   100 * ms / of);
    };
    std::fprintf(stderr, "kouxing: timings: %zu frames in %.2f s for %.2f s of speech (%.2f x real time)\n", frames,
                 totalMs / 1000, utteranceMs / 1000, totalMs / utteranceMs);
    line("speech (the helper, or the recording)", speechMs, totalMs);
    line("text to control curves", curvesMs - speechMs, totalMs);
    line("set-up (head, rig, GL)", setupMs, totalMs);
    // the frames' stages: in the workers, their times summed (% of the workers' whole time)
    const double drawing = workers > 0 ? totalMs * workers : totalMs;
    if (workers > 0)
      std::fprintf(stderr, "  in %d frame workers at once (their times summed; %% of %d x the whole time):\n", workers,
                   workers);
    const auto stage = [&](const char* name, double ms) { line(name, ms, drawing); };
    stage("deform (muscle core)", paint.deformMs);
    stage("subdivide (skin surface, normals)", r.subdivideMs);
    stage("draw (upload, render, resolve)", r.drawMs);
    stage("read back", r.readbackMs);
    stage("compose (views side by side)", paint.composeMs);
    line("encode (ffmpeg: start, pipe, finish)", sinkMs, totalMs);
  }
};

}  // namespace

pipeline::Performance performanceOf(const Args& a, double* speechMs, const frontend::Frontend* frontend) {
  const auto options = coartOptions(a);
  const auto table = loadVisemeTable(a);
  const auto recording = option(a, "--audio");
  if (recording && (option(a, "--voice") || option(a, "--pitch")))
    throw UsageError("--audio is the voice: leave out --voice and --pitch");
  const auto voice = voiceOptions(a, recording ? "none" : "espeak");
  frontend::PhoneTrack track = phoneTrack(a, frontend);
  const bool fromText = !option(a, "--syllables") && !option(a, "--textgrid");
  // The audio to put with the face, and where in the video it starts.
  pipeline::Performance performance;
  performance.fps = options.fps;
  const auto speechStart = Clock::now();
  if (recording) {
    // A speaker's recording: its alignment (a TextGrid or syllable table) must last as long;
    // text alone is warped or stretched to it, approximately.
    std::optional<std::string> text;
    std::string name;
    if (!fromText && !a.positional.empty()) text = inputText(a, name);
    const std::string timing = fromText ? "" : *option(a, option(a, "--textgrid") ? "--textgrid" : "--syllables");
    pipeline::Notes notes;
    performance.spoken = pipeline::followRecording(makeFrontend(a), loadDurations(a), std::move(track), !fromText,
                                                   timing, text, media::readAudioFile(*recording), *recording, notes);
    printNotes(notes);
  } else if (voice && fromText) {
    // The voice speaks kouxing's own reading (tone-numbered pinyin, sandhi applied), and the
    // phones are retimed to its phoneme events: the face follows the audio. Only for text: a
    // syllable table or a TextGrid already says when each phone is.
    pipeline::Notes notes;
    try {
      performance.spoken = pipeline::speakTrack(loadDurations(a), std::move(track), *voice, inputName(a), notes);
    } catch (const speech::UnknownVoice& e) {
      throw UsageError(std::string("--voice: ") + e.what());
    }
    printNotes(notes);
    if (!performance.spoken.speech)
      std::cerr << "kouxing: warning: no speech (" << shown(performance.spoken.notInstalled)
                << "); the video is silent\n";
  } else {
    performance.spoken.track = std::move(track);
  }
  if (speechMs) *speechMs = msSince(speechStart);
  performance.curves = pipeline::controlCurves(performance.spoken.track, table, options);
  if (const alive::Options life = aliveOptions(a); life.any())
    performance.curves =
        pipeline::withLife(performance.curves, performance.spoken, loadAliveTable(a), life, &performance.motion);
  return performance;
}

int cmdSay(const Args& a) {
  if (a.help) return std::cout << kSayHelp, 0;
  const auto started = Clock::now();
  SayTimings timings;
  const auto out = option(a, "-o");
  const auto wavPath = option(a, "--wav");
  // without -o, only the speech and its timing (--wav, --textgrid-out): nothing is drawn
  if (!out && !wavPath && !option(a, "--textgrid-out"))
    throw UsageError("say needs -o OUT.mp4 or -o OUT_DIR/ (or only --wav F.wav, --textgrid-out F.TextGrid)");
  const bool frames = out && out->ends_with('/'), video = out && (out->ends_with(".mp4") || out->ends_with(".MP4"));
  if (out && !frames && !video) throw UsageError("-o must name an .mp4 file or a folder ending in /");
  const pipeline::Picture picture = pictureOptions(a, "portrait");
  if (video && (picture.width() % 2 || picture.height() % 2))
    throw UsageError("video needs an even width and height (--size)");
  pipeline::Performance performance = performanceOf(a, &timings.speechMs);
  if (auto grid = option(a, "--textgrid-out")) {
    std::ostringstream text;
    frontend::writeTextGrid(text, performance.spoken.track);
    emit(grid, text.str());
  }
  if (wavPath && !performance.spoken.speech)
    throw BadInput(*wavPath + ": no speech to write (--voice none, or no speech helper)");
  timings.curvesMs = msSince(started);
  const auto setup = Clock::now();
  if (wavPath)
    media::writeWav(outputs().prepare(*wavPath), performance.spoken.speech->sampleRate, performance.videoAudio());
  if (!out) {
    std::cerr << "kouxing: " << shown(wavPath ? *wavPath : *option(a, "--textgrid-out")) << ": "
              << performance.spoken.track.syllables.size() << " syllables, no picture (no -o)\n";
    return 0;
  }
  std::optional<media::Mp4Sink> mp4;
  std::optional<media::OutputFolder> frameFolder;
  std::optional<media::PngFolderSink> pngs;
  if (video) {
    mp4.emplace(outputs().prepare(*out));
  } else {
    frameFolder.emplace(*out);
    pngs.emplace(*frameFolder);
  }
  media::Sink& sink = mp4 ? static_cast<media::Sink&>(*mp4) : *pngs;
  auto model = std::make_shared<const muscle::FaceModel>(loadFaceModel(a));
  // One worker a core by default (measured faster than drawing in this process from two cores
  // up: docs/corpus.md), at most four: past that the encoder, not the drawing, sets the pace.
  const int cores = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
  const int jobs = std::min<int>(wholeOption(a, "--jobs", 1, 64).value_or(cores),
                                 static_cast<int>(performance.curves.frames.size()));
  pipeline::PaintTimings paintTimings;
  if (jobs > 1) {
    FrameWorkers workers(performance, std::move(model), picture, jobs);
    timings.setupMs = msSince(setup);
    timings.workers = workers.count();
    pipeline::play(
        performance, picture.width(), picture.height(), [&](std::size_t i) { return workers.frame(i); }, sink,
        &timings.sinkMs);
    paintTimings = workers.timings();
  } else {
    pipeline::Painter painter(std::move(model), picture);
    timings.setupMs = msSince(setup);
    pipeline::play(performance, painter, sink, &timings.sinkMs);
    paintTimings = painter.timings();
  }
  if (frameFolder) frameFolder->commit();
  timings.totalMs = msSince(started);
  const auto& curves = performance.curves;
  if (option(a, "--timings")) timings.print(paintTimings, curves.frames.size(), curves.timesMs.back());
  std::cerr << "kouxing: " << shown(*out) << ": " << curves.frames.size() << " frames at " << curves.fps << " fps ("
            << curves.timesMs.back() << " ms)\n";
  return 0;
}

}  // namespace kouxing::cli
