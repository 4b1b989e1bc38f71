// kouxing say: the main job. Text (or a syllable table or TextGrid) → timed phones → visemes →
// control curves → the head posed by the muscle core and rendered headless, frame by frame →
// an MP4 through ffmpeg (cli/video_writer.h), or a folder of PNG frames.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "cli/audio_file.h"
#include "cli/common.h"
#include "cli/output.h"
#include "cli/video_writer.h"
#include "frontend/track_io.h"
#include "render/gl_context.h"
#include "render/png.h"
#include "speech/voice.h"
#include "visemes/assign.h"

namespace kouxing::cli {

namespace fs = std::filesystem;

namespace {

const char* kSayHelp =
    "usage: kouxing say TEXT|- -o OUT.mp4|OUT_DIR/ [--fps N] [--size WxH] [--view V] [--frame F]\n"
    "                  [--subdivision N] [--background RRGGBB] [--coart METHOD] [--table F.yaml]\n"
    "                  [--jaw A] [--lips A] [--voice espeak[+VARIANT]|none] [--pitch P]\n"
    "                  [--audio REC.wav] [--wav OUT.wav] [--textgrid-out OUT.TextGrid]\n"
    "                  [--head HEAD.glb] [--rig RIG.yaml] [--timings]\n"
    "       (or --syllables FILE / --textgrid FILE instead of TEXT; --rate S as for phones)\n"
    "\n"
    "The talking head: the sentence's control curves drive the muscle core, and each frame is\n"
    "rendered headless. OUT.mp4 is H.264 video made by ffmpeg (even sizes only); OUT_DIR/ gets\n"
    "frame_00000.png, frame_00001.png, … (made if missing). Views (--view all: front,\n"
    "three-quarter and side), framing and subdivision as for pose, but framed on the face by\n"
    "default (--frame face); coarticulation options as for curves.\n"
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
    "  --wav F     the audio alone, as a 16-bit WAV as long as the video\n"
    "  --textgrid-out F  the phones and syllables as spoken (the timing the face follows), as a\n"
    "              Praat TextGrid\n"
    "  --timings   where the time went (per stage, per frame)\n";

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Where the time of one `say` went, for --timings.
struct SayTimings {
  double speechMs = 0, curvesMs = 0, setupMs = 0, deformMs = 0, composeMs = 0, encodeMs = 0, finishMs = 0, totalMs = 0;
  void print(const render::RenderTimings& r, std::size_t frames, double utteranceMs) const {
    const auto line = [&](const char* name, double ms) {
      std::fprintf(stderr, "  %-34s %9.1f ms %7.2f ms/frame %5.1f %%\n", name, ms, ms / static_cast<double>(frames),
                   100 * ms / totalMs);
    };
    std::fprintf(stderr, "kouxing: timings: %zu frames in %.2f s for %.2f s of speech (%.2f x real time)\n", frames,
                 totalMs / 1000, utteranceMs / 1000, totalMs / utteranceMs);
    line("speech (the helper, or the recording)", speechMs);
    line("text to control curves", curvesMs - speechMs);
    line("set-up (head, rig, GL, ffmpeg)", setupMs);
    line("deform (muscle core)", deformMs);
    line("subdivide (skin surface, normals)", r.subdivideMs);
    line("draw (upload, render, resolve)", r.drawMs);
    line("read back", r.readbackMs);
    line("compose (views side by side)", composeMs);
    line("encode (waiting on ffmpeg's pipe)", encodeMs);
    line("finish (ffmpeg's last frames)", finishMs);
  }
};

}  // namespace

int cmdSay(const Args& a) {
  if (a.help) return std::cout << kSayHelp, 0;
  const auto started = Clock::now();
  SayTimings timings;
  const auto out = option(a, "-o");
  if (!out) throw UsageError("say needs -o OUT.mp4 or -o OUT_DIR/");
  const bool frames = out->ends_with('/'), video = out->ends_with(".mp4") || out->ends_with(".MP4");
  if (!frames && !video) throw UsageError("-o must name an .mp4 file or a folder ending in /");
  Picture picture = pictureOptions(a, "face");
  const int width = picture.width(), height = picture.options.size.height;
  if (video && (width % 2 || height % 2)) throw UsageError("video needs an even width and height (--size)");
  const auto options = coartOptions(a);
  const auto table = loadVisemeTable(a);
  const auto recording = option(a, "--audio"), wavPath = option(a, "--wav");
  if (recording && (option(a, "--voice") || option(a, "--pitch")))
    throw UsageError("--audio is the voice: leave out --voice and --pitch");
  const auto voice = voiceOptions(a, recording ? "none" : "espeak");
  frontend::PhoneTrack track = phoneTrack(a);
  const bool fromText = !option(a, "--syllables") && !option(a, "--textgrid");
  // The audio to put with the face, and where in the video it starts.
  std::optional<speech::Speech> speech;
  int audioStartMs = 0;
  const auto speechStart = Clock::now();
  if (recording) {
    // A speaker's recording: its alignment (a TextGrid or syllable table) must last as long;
    // text alone is stretched to it, approximately.
    speech = readAudioFile(*recording);
    const int recordingMs = speech->durationMs();
    if (!fromText) {
      const std::string timing = *option(a, option(a, "--textgrid") ? "--textgrid" : "--syllables");
      // With the text too, the alignment must be of that text: the same syllables (tones aside,
      // as aligners' dictionaries differ on them).
      if (!a.positional.empty()) {
        std::string name;
        const frontend::Utterance u = makeFrontend(a).analyse(inputText(a, name));
        bool same = u.syllables.size() == track.syllables.size();
        for (std::size_t i = 0; same && i < u.syllables.size(); ++i) {
          const auto& x = u.syllables[i].syllable;
          const auto& y = track.syllables[i].spoken.syllable;
          same = x.initial == y.initial && x.final == y.final;
        }
        if (!same) {
          auto spelled = [](auto begin, auto end, auto syllableOf) {
            std::string text;
            int n = 0;
            for (auto it = begin; it != end; ++it, ++n) {
              if (n == 12) return text + " …";
              const frontend::Syllable& x = syllableOf(*it);
              text += (text.empty() ? "" : " ") + frontend::spell(x.initial, x.final);
            }
            return text;
          };
          throw BadInput(
              timing + ": its syllables (" +
              spelled(track.syllables.begin(), track.syllables.end(),
                      [](const frontend::TimedSyllable& t) -> const frontend::Syllable& { return t.spoken.syllable; }) +
              ") are not those of the text (" +
              spelled(u.syllables.begin(), u.syllables.end(),
                      [](const frontend::Spoken& t) -> const frontend::Syllable& { return t.syllable; }) +
              ")");
        }
      }
      if (std::abs(track.durationMs() - recordingMs) > 100)  // an aligner's TextGrid ends with its audio
        throw BadInput(timing + ": lasts " + std::to_string(track.durationMs()) + " ms, but " + *recording + " lasts " +
                       std::to_string(recordingMs) + " ms: not its alignment");
    } else {
      // The voice reads the text and its syllables are warped onto the recording (MFCCs and
      // dynamic time warping); without the voice, the duration model is stretched to it.
      std::string notInstalled;
      const frontend::DurationModel durations = loadDurations(a);
      bool warped = false;
      try {
        warped = speech::followRecording(track, durations, *speech, notInstalled);
      } catch (const speech::VoiceError& e) {
        throw VoiceFailed("the voice failed (it reads the text to align the recording to): " + std::string(e.what()));
      } catch (const speech::SpeechError& e) {
        throw BadInput(*recording + ": " + e.what() + " (give its alignment with --textgrid)");
      }
      if (warped) {
        audioStartMs = durations.leadMs;
        std::cerr << "kouxing: note: " << shown(*recording)
                  << ": aligned to the text by warping the voice's reading onto it (MFCCs, dynamic time warping);"
                     " the timing is approximate (a forced aligner's --textgrid makes it exact)\n";
      } else {
        track = speech::stretchTrack(track, recordingMs);
        std::cerr << "kouxing: note: " << shown(*recording) << ": the duration model stretched to the recording's "
                  << recordingMs << " ms (" << shown(notInstalled)
                  << "); the timing is approximate (a forced aligner's --textgrid makes it exact)\n";
      }
    }
  } else if (voice && fromText) {
    // The voice speaks kouxing's own reading (tone-numbered pinyin, sandhi applied), and the
    // phones are retimed to its phoneme events: the face follows the audio. Only for text: a
    // syllable table or a TextGrid already says when each phone is.
    std::string notInstalled;
    speech = speakInput(a, track, *voice, notInstalled);
    audioStartMs = loadDurations(a).leadMs;
    if (!speech) std::cerr << "kouxing: warning: no speech (" << shown(notInstalled) << "); the video is silent\n";
  }
  timings.speechMs = msSince(speechStart);
  if (auto grid = option(a, "--textgrid-out")) {
    std::ostringstream text;
    frontend::writeTextGrid(text, track);
    emit(grid, text.str());
  }
  // Who speaks, for the video's metadata.
  std::string voiceName = recording ? "a recording" : "";
  if (speech && voice) {
    voiceName = "espeak-ng cmn-latn-pinyin" + (voice->variant.empty() ? "" : "+" + voice->variant);
    if (voice->pitch >= 0) voiceName += ", pitch " + std::to_string(voice->pitch);
    if (voice->rate > 0) voiceName += ", rate " + std::to_string(speech::espeakRate(voice->rate)) + " words a minute";
  }
  if (wavPath && !speech) throw BadInput(*wavPath + ": no speech to write (--voice none, or no speech helper)");
  const auto curves = coart::sampleCurves(visemes::assignVisemes(track, table), table, options);
  timings.curvesMs = msSince(started);
  const auto setup = Clock::now();
  const muscle::FaceModel model = loadFaceModel(a);
  frameModel(picture, model);

  const int videoMs = static_cast<int>(static_cast<long long>(curves.frames.size()) * 1000 / options.fps);
  if (wavPath)
    writeWav(outputs().prepare(*wavPath), speech->sampleRate, speech::pcmBytes(*speech, audioStartMs, videoMs));
  std::optional<VideoWriter> writer;
  std::optional<OutputFolder> frameFolder;
  if (video) {
    std::optional<VideoWriter::Audio> audio;
    if (speech)
      audio = VideoWriter::Audio{speech->sampleRate, speech::pcmBytes(*speech, audioStartMs, videoMs), voiceName};
    // before the GL context starts its threads
    writer.emplace(outputs().prepare(*out), width, height, options.fps, audio ? &*audio : nullptr);
  } else {
    frameFolder.emplace(*out);
  }
  render::EglHeadlessContext context;
  render::Renderer renderer(model.rest(), &model.rig(), picture.subdivisionLevels);  // painted and framed at rest
  timings.setupMs = msSince(setup);
  for (std::size_t i = 0; i < curves.frames.size(); ++i) {
    auto t = Clock::now();
    const muscle::Head posed = model.deform(curves.frames[i]);
    timings.deformMs += msSince(t);
    renderer.update(posed);
    const render::RenderTimings before = renderer.timings();
    t = Clock::now();
    const render::Image image = drawPicture(renderer, picture);
    const render::RenderTimings& after = renderer.timings();
    timings.composeMs += msSince(t) - (after.drawMs - before.drawMs) - (after.readbackMs - before.readbackMs);
    if (writer) {
      t = Clock::now();
      writer->write(image);
      timings.encodeMs += msSince(t);
    } else {
      frameFolder->write(i, render::encodePng(image));
    }
  }
  if (writer) {
    const auto t = Clock::now();
    writer->finish();
    timings.finishMs = msSince(t);
  } else {
    frameFolder->commit();
  }
  timings.totalMs = msSince(started);
  if (option(a, "--timings")) timings.print(renderer.timings(), curves.frames.size(), curves.timesMs.back());
  std::cerr << "kouxing: " << shown(*out) << ": " << curves.frames.size() << " frames at " << options.fps << " fps ("
            << curves.timesMs.back() << " ms)\n";
  return 0;
}

}  // namespace kouxing::cli
