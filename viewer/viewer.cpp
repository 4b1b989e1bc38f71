// The live viewer's window, loop and panels (viewer/viewer.h). GLFW gives the window and its
// OpenGL 3.3 core context, the renderer draws the head into its own framebuffer, which is copied
// into the window, and Dear ImGui draws the panels over the rest.
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "media/output.h"
#include "render/png.h"
#include "render/renderer.h"
#include "render/text.h"
#include "support/files.h"
#include "support/json.h"
#include "viewer/audio.h"
#include "viewer/script.h"
#include "viewer/timeline.h"

namespace kouxing::viewer {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using support::Json;

std::atomic<bool> stopRequested{false};

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
std::int64_t steadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count();
}
std::int64_t epochMillis() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The log of a run (--log): one JSON object a line, flushed as written, so a test can follow it.
class EventLog {
 public:
  explicit EventLog(const std::optional<std::string>& path) {
    if (path) file_.open(*path, std::ios::trunc);
    if (path && !file_) throw Error(ErrorKind::Input, *path + ": cannot write the log");
  }
  bool on() const { return file_.is_open(); }
  void write(Json event) {
    if (!on()) return;
    event["epoch_ms"] = epochMillis();
    file_ << event.dump(-1, ' ', false, Json::error_handler_t::replace) << '\n';
    file_.flush();
  }

 private:
  std::ofstream file_;
};

// A sentence ready to show: the performance, its timeline and audio, the comparison's curves.
struct Sentence {
  std::string text;
  pipeline::Performance performance;
  std::vector<TimelineItem> timeline;
  std::optional<coart::ControlCurves> compare;
  std::shared_ptr<const std::vector<std::int16_t>> audio;  // as long as the curves, from time 0
  int sampleRate = 0;
};

// The timeline and the comparison of a sentence's track, with the tables as they are now.
void describe(const Hooks& hooks, Sentence& s) {
  s.timeline = timelineOf(s.performance.spoken.track, hooks.table());
  s.compare.reset();
  if (hooks.compare) s.compare = hooks.compare(s.performance.spoken.track, s.performance.curves.timesMs);
}

// The same sentence, spoken as it was, with the curves of the viseme table as it is now.
Sentence recurve(const Hooks& hooks, Sentence s) {
  s.performance.curves = hooks.curves(s.performance.spoken);
  describe(hooks, s);
  return s;
}

Sentence prepare(const Hooks& hooks, const std::string& text) {
  Sentence s;
  s.text = text;
  s.performance = hooks.perform(text);
  describe(hooks, s);
  if (s.performance.spoken.speech) {
    const std::string bytes = s.performance.videoAudio();
    auto samples = std::make_shared<std::vector<std::int16_t>>(bytes.size() / 2);
    for (std::size_t i = 0; i < samples->size(); ++i)
      (*samples)[i] = static_cast<std::int16_t>(static_cast<unsigned char>(bytes[2 * i]) |
                                                (static_cast<unsigned char>(bytes[2 * i + 1]) << 8));
    s.audio = std::move(samples);
    s.sampleRate = s.performance.spoken.speech->sampleRate;
  }
  return s;
}

// What a file watch sees: each file's last change, polled (four stat calls every 50 ms cost
// nothing, and need no inotify, which copies of files edited by renaming would escape).
class FileWatch {
 public:
  explicit FileWatch(std::vector<std::string> files) : files_(std::move(files)) {
    for (const auto& f : files_) stamps_[f] = stamp(f);
  }
  // The files changed since the last call.
  std::vector<std::string> changed() {
    std::vector<std::string> out;
    for (const auto& f : files_) {
      const auto now = stamp(f);
      if (now != stamps_[f]) out.push_back(f), stamps_[f] = now;
    }
    return out;
  }

 private:
  static std::pair<fs::file_time_type, std::uintmax_t> stamp(const std::string& path) {
    std::error_code ec;
    const auto time = fs::last_write_time(path, ec);
    const auto size = fs::file_size(path, ec);
    return {ec ? fs::file_time_type{} : time, ec ? 0 : size};
  }
  std::vector<std::string> files_;
  std::map<std::string, std::pair<fs::file_time_type, std::uintmax_t>> stamps_;
};

// The glyphs the panels can show: DejaVu Sans (Latin, pinyin's tone marks, IPA) and, merged into
// it, a CJK font (WenQuanYi Micro Hei or Noto Sans CJK) with only the Han characters the texts
// have used, since all of CJK would make a 4096² atlas and take seconds.
class Fonts {
 public:
  Fonts() {
    latin_ = fontFile("DejaVu Sans");
    for (const char* family : {"WenQuanYi Micro Hei", "Noto Sans CJK SC", "Noto Sans SC"}) {
      cjk_ = fontFile(family);
      if (!cjk_.empty() && cjk_.find("DejaVu") == std::string::npos) break;
      cjk_.clear();
    }
    // CJK punctuation and full-width forms, always
    for (char32_t c = 0x3000; c < 0x3040; ++c) han_.insert(c);
    for (char32_t c = 0xff00; c < 0xfff0; ++c) han_.insert(c);
  }
  bool hasCjk() const { return !cjk_.empty(); }
  // Adds the characters of `utf8` the atlas lacks; true when it must be built again.
  bool need(std::string_view utf8) {
    bool added = false;
    for (char32_t c : codePointsOf(utf8))
      if (c >= 0x2e80 && c <= 0xffff && han_.insert(c).second) added = true;
    return added && hasCjk();
  }
  // Builds the atlas (between frames: the old texture goes, the new one is uploaded).
  void build(float pixels, bool uploaded) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    static const ImWchar latinRanges[] = {0x0020, 0x024f, 0x0250, 0x02ff, 0x0300, 0x036f, 0x0370,
                                          0x03ff, 0x1e00, 0x1eff, 0x2000, 0x206f, 0x2190, 0x21ff,
                                          0x2212, 0x2212, 0x25a0, 0x25ff, 0};
    ImFontConfig config;
    config.OversampleH = 1;  // sharp enough at 1×, and a quarter of the atlas
    if (!latin_.empty())
      io.Fonts->AddFontFromFileTTF(latin_.c_str(), pixels, &config, latinRanges);
    else
      io.Fonts->AddFontDefault();
    if (hasCjk()) {
      ranges_.clear();
      ImFontGlyphRangesBuilder builder;
      for (char32_t c : han_) builder.AddChar(static_cast<ImWchar>(c));
      builder.BuildRanges(&ranges_);
      config.MergeMode = true;
      io.Fonts->AddFontFromFileTTF(cjk_.c_str(), pixels, &config, ranges_.Data);
    }
    io.Fonts->Build();
    if (uploaded) {
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ImGui_ImplOpenGL3_CreateFontsTexture();
    }
  }

 private:
  static std::string fontFile(const std::string& family) {
    try {
      return render::fontFileFor(family);
    } catch (const render::NoFont&) {
      return {};
    }
  }
  std::string latin_, cjk_;
  std::set<char32_t> han_;
  ImVector<ImWchar> ranges_;
};

std::vector<ScriptStep> readScript(const std::string& path) { return parseScript(support::readFile(path), path); }

// What a picture of the head shows: when nothing of it changed, the one drawn last is shown again.
struct PictureKey {
  muscle::Controls controls{};
  int width = 0, height = 0;
  render::View view = render::View::Front;
  bool mouth = false;
  glm::vec3 direction{0};
  float zoom = 0;
  long model = -1;
  friend bool operator==(const PictureKey&, const PictureKey&) = default;
};

// The camera: one of say's views (framed as say frames them), or anywhere around the head.
struct CameraState {
  render::View view = render::View::Front;
  bool mouth = false;
  bool orbiting = false;
  float yaw = 0, pitch = 0, zoom = 1;  // radians; zoom > 1 nearer
  void preset(render::View v, bool closeUp) {
    view = v;
    mouth = closeUp;
    orbiting = false;
    zoom = 1;
    const glm::vec3 d = render::viewDirection(v);
    yaw = std::atan2(d.x, d.z);
    pitch = std::asin(d.y);
  }
  glm::vec3 direction() const {
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
  }
};

// The colours of the curves' plot, one a control drawn (0xRRGGBB).
const std::uint32_t kPlotColours[] = {0xeb785a, 0x6ebef0, 0xf0d25a, 0x96dc82, 0xd28ce6, 0x5adcc8, 0xf0a0c8, 0xc8c8c8};

void writeWhole(const std::string& path, const std::string& bytes) {
  media::Output out(path);
  out.write(bytes);
  out.commit();
}

// The window's back buffer as an image (top row first).
render::Image readWindow(int width, int height) {
  render::Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  render::flipRows(image);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

// Where a frame's time goes (--timings): each stage ended by glFinish, so that the GPU's (or
// llvmpipe's) work is counted where it was asked for; without --timings nothing waits.
enum class FrameStage { Deform, Update, Draw, Copy, Panels, Swap, Count };
const char* kStageNames[] = {"deform (muscle core)", "subdivide and upload", "draw the head",
                             "copy into the window", "panels (ImGui)",       "swap (to the display)"};

class StageTimer {
 public:
  explicit StageTimer(bool on) : on_(on) {}
  void begin() {
    if (on_) last_ = Clock::now();
  }
  void end(FrameStage stage) {
    if (!on_) return;
    glFinish();
    const auto now = Clock::now();
    totals_[static_cast<std::size_t>(stage)] += std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    if (stage == FrameStage::Swap) ++frames_;
  }
  bool on() const { return on_; }
  // Milliseconds a frame in each stage.
  Json perFrame() const {
    Json out = Json::object();
    for (std::size_t i = 0; i < totals_.size(); ++i) out[kStageNames[i]] = frames_ ? totals_[i] / frames_ : 0.0;
    return out;
  }

 private:
  bool on_;
  Clock::time_point last_;
  std::array<double, static_cast<std::size_t>(FrameStage::Count)> totals_{};
  long frames_ = 0;
};

// A worker's result, with the window's loop woken to take it (glfwPostEmptyEvent may be called
// from any thread).
template <typename T>
T wake(T result) {
  glfwPostEmptyEvent();
  return result;
}

class Viewer {
 public:
  Viewer(const ViewOptions& options, const Hooks& hooks, GLFWwindow* window)
      : o_(options), hooks_(hooks), window_(window), log_(options.log), watch_(watchedFiles(hooks)) {
    speed_ = std::clamp(options.speed, 0.25, 2.0);
    loop_ = options.loop;
    if (options.script) script_ = readScript(*options.script);
    camera_.preset(options.picture.views.front(), options.picture.frame == pipeline::Picture::Frame::Mouth);
    loadModel(hooks_.model());
    fonts_.need(options.text);
    fonts_.need("口型 你好");
    fonts_.build(16, false);
    Json start = {{"event", "start"}, {"renderer", reinterpret_cast<const char*>(glGetString(GL_RENDERER))}};
    log_.write(start);
    if (!fonts_.hasCjk()) note("no CJK font found (fonts-wqy-microhei): Han characters show as '?'");
    input_ = o_.text;
    if (!o_.text.empty()) submit(o_.text, /*wait=*/true);
  }

  ~Viewer() {
    if (plotTexture_) glDeleteTextures(1, &plotTexture_);
  }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  int loop() {
    const auto started = Clock::now();
    auto lastPoll = Clock::now();
    auto lastFrame = Clock::now();
    for (frame_ = 0; !glfwWindowShouldClose(window_) && !stopRequested; ++frame_) {
      if (o_.frames && frame_ >= *o_.frames) break;
      runScript();
      if (quit_) break;
      // Idle (nothing plays, no stepped run, no script to feed): wait for input, a worker's
      // result (it posts an empty event) or the next poll of the files, instead of drawing the
      // same picture as fast as the machine can, which would also slow the worker down.
      const bool scripted = nextStep_ < script_.size() || !typing_.empty() || releaseEnter_;
      if (!playing_ && !o_.frames && !scripted)
        glfwWaitEventsTimeout(0.05);
      else
        glfwPollEvents();
      collectWork(o_.frames.has_value());
      if (secondsSince(lastPoll) > 0.05) {
        lastPoll = Clock::now();
        reloadChanged();
      }
      const double wallDelta = secondsSince(lastFrame);
      lastFrame = Clock::now();
      advance(wallDelta);
      if (fontsDirty_) fonts_.build(16, true), fontsDirty_ = false;
      drawFrame();
      if (audioAfterFrame_) {
        audioAfterFrame_ = false;
        startAudio();
      }
      if (!playing_ && audio_ && audio_->drained()) audio_.reset();
      // --once: the last sentence asked for has played through, and nothing more is to come
      if (o_.once && sentence_ && finishedOnce_ && !audio_ && !work_.valid() && nextStep_ >= script_.size() &&
          typing_.empty())
        break;
      // --once with a script that asked for no sentence (or one that failed): nothing will play, so
      // it quits a few frames after the script's last step instead of waiting for ever
      if (o_.once && !script_.empty() && nextStep_ >= script_.size() && typing_.empty() && !releaseEnter_ &&
          !work_.valid() && !audio_ && (!sentence_ || (finishedOnce_ && !playing_))) {
        if (++framesAfterScript_ > 5) break;
      } else {
        framesAfterScript_ = 0;
      }
    }
    const double seconds = secondsSince(started);
    if (stage_.on()) {
      std::fprintf(stderr, "kouxing: view: %ld frames in %.2f s (%.1f a second); a frame's stages:\n", frame_, seconds,
                   seconds > 0 ? frame_ / seconds : 0.0);
      const Json perFrame = stage_.perFrame();
      for (const auto& [name, ms] : perFrame.items())
        std::fprintf(stderr, "  %-24s %7.2f ms\n", name.c_str(), ms.get<double>());
      log_.write({{"event", "timings"}, {"ms_per_frame", perFrame}});
    }
    log_.write(
        {{"event", "quit"}, {"frames", frame_}, {"seconds", seconds}, {"fps", seconds > 0 ? frame_ / seconds : 0.0}});
    if (work_.valid()) work_.wait();
    return 0;
  }

 private:
  static std::vector<std::string> watchedFiles(const Hooks& hooks) {
    std::vector<std::string> all = hooks.curveFiles;
    for (const auto* more : {&hooks.timingFiles, &hooks.modelFiles}) all.insert(all.end(), more->begin(), more->end());
    return all;
  }

  void note(const std::string& message) {
    std::cerr << "kouxing: view: " << message << "\n";
    notes_.push_back(message);
    log_.write({{"event", "note"}, {"message", message}});
  }

  void showError(const std::string& message) {
    error_ = message;
    std::cerr << "kouxing: view: " << message << "\n";
    log_.write({{"event", "error"}, {"message", message}});
  }

  void loadModel(std::shared_ptr<const muscle::FaceModel> model) {
    model_ = std::move(model);
    ++modelGeneration_;
    renderer_ = std::make_unique<render::Renderer>(model_->rest(), &model_->rig(), o_.picture.subdivisionLevels,
                                                   o_.picture.look ? &*o_.picture.look : nullptr);
    // Played live, a frame must keep the voice's pace: where this machine draws the full look
    // slower than 0.4 of a frame's time (the window, its panels and the sound need the rest), the
    // fast look is drawn instead, and the log says so. Stepped runs (--frames) keep the look they
    // were given, as does a look asked for by name (--look).
    if (!o_.frames && !o_.picture.lookAsked && o_.picture.look && o_.picture.look->detailed) {
      const render::RenderOptions probe = pipeline::framedOn(o_.picture, *model_).options;
      const muscle::Head rest = model_->pose({});
      std::vector<double> ms;
      for (int k = 0; k < 3; ++k) {
        const auto start = std::chrono::steady_clock::now();
        renderer_->update(rest);
        renderer_->drawOffscreen(probe);
        glFinish();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
      std::sort(ms.begin(), ms.end());
      if (ms[1] > 0.4 * 1000.0 / o_.fps) {
        render::Look fast = *o_.picture.look;
        fast.detailed = false;
        renderer_ =
            std::make_unique<render::Renderer>(model_->rest(), &model_->rig(), o_.picture.subdivisionLevels, &fast);
        log_.write({{"event", "look"}, {"look", "fast"}, {"full_ms_per_frame", ms[1]}});
      }
    }
    pipeline::Picture face = o_.picture, mouth = o_.picture;
    if (face.frame == pipeline::Picture::Frame::Mouth) face.frame = pipeline::Picture::Frame::Face;
    mouth.frame = pipeline::Picture::Frame::Mouth;
    faceFraming_ = pipeline::framedOn(face, *model_).options;
    mouthFraming_ = pipeline::framedOn(mouth, *model_).options;
  }

  // A sentence to make: now (a scripted or stepped run, so that frame N is the same every time)
  // or on a worker thread while the window goes on drawing.
  void submit(const std::string& text, bool wait) {
    enterMicros_ = steadyMicros();
    log_.write({{"event", "enter"}, {"text", text}});
    if (work_.valid()) work_.wait();
    const Hooks hooks = hooks_;
    work_ = std::async(std::launch::async, [hooks, text] { return wake(prepare(hooks, text)); });
    if (wait) collectWork(true);
  }

  void collectWork(bool wait) {
    if (modelWork_.valid() && (wait || modelWork_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)) {
      try {
        loadModel(modelWork_.get());
        error_.clear();
        log_.write({{"event", "model"}, {"ok", true}});
      } catch (const Error& e) {
        showError(e.what());
      }
    }
    if (!work_.valid()) return;
    if (!wait && work_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    try {
      Sentence next = work_.get();
      const bool sameText = sentence_ && sentence_->text == next.text;
      install(std::move(next), sameText);
      error_.clear();
    } catch (const Error& e) {
      showError(e.what());
    }
  }

  void install(Sentence next, bool keepTime) {
    const auto& c = next.performance.curves;
    Json timeline = Json::array();
    for (const auto& item : next.timeline) timeline.push_back({item.startMs, item.endMs, item.phone, item.viseme});
    char digest[32];
    std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(curvesDigest(c)));
    log_.write(
        {{"event", "sentence"},
         {"text", next.text},
         {"frames", c.frames.size()},
         {"duration_ms", durationMs(c)},
         {"audio", next.audio ? next.sampleRate : 0},
         {"curves", digest},
         {"start_ms", o_.frames ? 0.0 : playbackStartMs(next.performance.curves, next.audio.get(), next.sampleRate)},
         {"ready_after_enter_ms", (steadyMicros() - enterMicros_) / 1000.0},
         {"timeline", timeline}});
    fontsDirty_ |= fonts_.need(next.text);
    sentence_ = std::make_unique<Sentence>(std::move(next));
    // the first frame, movement and sound from here on are the new sentence's
    firstFrameLogged_ = firstMovingLogged_ = firstSoundLogged_ = firstAudibleLogged_ = false;
    ++generation_;
    curvesShownLogged_ = false;
    shownDigest_ = digest;
    // a new sentence starts where it starts to move or sound (a stepped run: at frame 0, as say)
    startMs_ =
        o_.frames ? 0.0 : playbackStartMs(sentence_->performance.curves, sentence_->audio.get(), sentence_->sampleRate);
    if (!keepTime) timeMs_ = startMs_;
    timeMs_ = std::min(timeMs_, durationMs(sentence_->performance.curves));
    if (!keepTime) playing_ = true;  // a new sentence plays; the same one, made again, goes on as it was
    steppedFrame_ = 0;
    finishedOnce_ = false;
    // The sound starts once the sentence's first frame is on screen: that frame can take a while
    // (its plot, the fonts, the first draw's shaders), and the picture must not start behind it.
    audio_.reset();
    audioAfterFrame_ = true;
  }

  // The audio from the current time: at 0.5–2× (as tape), silent at slower speeds and in
  // stepped runs.
  void startAudio() {
    audio_.reset();
    if (!sentence_ || !sentence_->audio || o_.mute || o_.frames || !playing_) return;
    if (speed_ < 0.5) {
      if (!saidSlowSilent_) note("audio plays at 0.5-2x; slower is silent"), saidSlowSilent_ = true;
      return;
    }
    std::string whyNot;
    audio_ = AudioOut::open(sentence_->sampleRate, speed_, whyNot);
    if (!audio_) {
      if (!saidNoAudio_) note(whyNot + ": playing silently"), saidNoAudio_ = true;
      return;
    }
    if (!saidDriver_) {
      log_.write({{"event", "audio"}, {"driver", audio_->driverName()}, {"sample_rate", sentence_->sampleRate}});
      saidDriver_ = true;
    }
    audio_->play(sentence_->audio, static_cast<std::size_t>(timeMs_ * sentence_->sampleRate / 1000.0));
  }

  void setPlaying(bool playing) {
    if (playing && sentence_ && timeMs_ >= durationMs(sentence_->performance.curves)) timeMs_ = startMs_;
    playing_ = playing;
    if (playing)
      startAudio();
    else
      audio_.reset();
  }

  void seek(double ms) {
    timeMs_ = std::clamp(ms, 0.0, sentence_ ? durationMs(sentence_->performance.curves) : 0.0);
    steppedFrame_ = static_cast<long>(std::lround(timeMs_ * o_.fps / 1000.0));
    if (playing_) startAudio();
  }

  void setSpeed(double speed) {
    speed_ = std::clamp(speed, 0.25, 2.0);
    if (playing_) startAudio();
  }

  // Moves the clock: the audio's when it plays (the picture follows the sound), else the wall
  // clock times the speed, or one frame of the sentence a loop in a stepped run.
  void advance(double wallSeconds) {
    if (!sentence_ || !playing_ || posing_) return;
    if (audioAfterFrame_ && !o_.frames) return;  // the sentence starts once its first frame is shown
    const double end = durationMs(sentence_->performance.curves);
    const auto& curves = sentence_->performance.curves;
    if (o_.frames)  // the curves' own frame times, so that frame k is say's frame k
      timeMs_ = curves.timesMs[std::min(static_cast<std::size_t>(steppedFrame_++), curves.frames.size() - 1)];
    else if (audio_)
      timeMs_ = audio_->heardSamples() * 1000.0 / audio_->sampleRate();
    else
      timeMs_ += wallSeconds * 1000.0 * speed_;
    if (timeMs_ >= end) {
      timeMs_ = end;
      finishedOnce_ = true;
      if (loop_ && !o_.frames) {
        timeMs_ = startMs_;
        startAudio();
      } else if (!o_.frames) {
        playing_ = false;  // the device plays out what it has (the loop closes it when drained)
      }
    }
  }

  void reloadChanged() {
    const auto changed = watch_.changed();
    if (changed.empty()) return;
    const auto among = [](const std::vector<std::string>& files, const std::string& f) {
      return std::find(files.begin(), files.end(), f) != files.end();
    };
    bool curves = false, timing = false, model = false;
    for (const auto& f : changed) {
      model |= among(hooks_.modelFiles, f);
      timing |= among(hooks_.timingFiles, f);
      curves |= among(hooks_.curveFiles, f);
      log_.write({{"event", "changed"}, {"file", f}});
    }
    if (model && !modelWork_.valid()) {
      const Hooks hooks = hooks_;
      modelWork_ = std::async(std::launch::async, [hooks] { return wake(hooks.model()); });
    }
    if ((curves || timing) && sentence_) {
      if (work_.valid()) work_.wait();
      const Hooks hooks = hooks_;
      if (timing) {
        const std::string text = sentence_->text;
        work_ = std::async(std::launch::async, [hooks, text] { return wake(prepare(hooks, text)); });
      } else {
        work_ = std::async(std::launch::async, [hooks, old = *sentence_] { return wake(recurve(hooks, old)); });
      }
      collectWork(o_.frames.has_value());
    }
  }

  void runScript() {
    ImGuiIO& io = ImGui::GetIO();
    if (releaseEnter_) io.KeysDown[GLFW_KEY_ENTER] = false, releaseEnter_ = false;
    // typed once the box has the focus (two frames after the command at the soonest); the commands
    // after a `type` wait for it, so that an `enter` does not come before the text
    if (!typing_.empty() && frame_ >= typeAt_ && textFocused_ && !focusText_)
      io.AddInputCharactersUTF8(typing_.c_str()), typing_.clear();
    while (typing_.empty() && nextStep_ < script_.size() && script_[nextStep_].frame <= frame_) {
      const ScriptStep& step = script_[nextStep_++];
      const std::string& arg = step.argument;
      if (step.command == "type") {
        focusText_ = true;  // the box takes the focus with all selected: what is typed replaces it
        typing_ = arg;
        typeAt_ = frame_ + 2;
        fontsDirty_ |= fonts_.need(arg);
      } else if (step.command == "enter") {
        io.KeysDown[GLFW_KEY_ENTER] = true;
        releaseEnter_ = true;
      } else if (step.command == "play") {
        setPlaying(true);
      } else if (step.command == "pause") {
        setPlaying(false);
      } else if (step.command == "seek") {
        seek(std::atof(arg.c_str()));
      } else if (step.command == "speed") {
        setSpeed(std::atof(arg.c_str()));
      } else if (step.command == "loop") {
        loop_ = arg != "off";
      } else if (step.command == "view") {
        for (int v = 0; v < 4; ++v)
          if (arg == kViewNames[v]) camera_.preset(v == 3 ? render::View::Front : static_cast<render::View>(v), v == 3);
      } else if (step.command == "orbit") {
        float dx = 0, dy = 0;
        std::sscanf(arg.c_str(), "%f %f", &dx, &dy);
        orbit(dx, dy);
      } else if (step.command == "zoom") {
        camera_.zoom = std::clamp(static_cast<float>(std::atof(arg.c_str())), 0.3f, 8.0f);
      } else if (step.command == "pose") {
        // CONTROL=VALUE …: the sliders set, the face posed
        posing_ = true;
        std::istringstream words(arg);
        for (std::string w; words >> w;) {
          const auto eq = w.find('=');
          if (eq == std::string::npos) continue;
          if (auto c = muscle::controlFromName(w.substr(0, eq)))
            pose_[static_cast<std::size_t>(*c)] = static_cast<float>(std::atof(w.c_str() + eq + 1));
        }
      } else if (step.command == "pose-command") {
        printPose();
      } else if (step.command == "screenshot") {
        pendingScreenshot_ = arg;
      } else if (step.command == "window-shot") {
        pendingWindowShot_ = arg;
      } else if (step.command == "quit") {
        quit_ = true;
      }
    }
  }

  void orbit(float dxPixels, float dyPixels) {
    camera_.orbiting = true;
    camera_.yaw -= dxPixels * 0.01f;
    camera_.pitch = std::clamp(camera_.pitch + dyPixels * 0.01f, -1.3f, 1.3f);
  }

  void printPose() {
    poseText_ = poseCommand(controls_);
    std::cout << poseText_ << std::endl;
    glfwSetClipboardString(window_, poseText_.c_str());
    log_.write({{"event", "pose_command"}, {"command", poseText_}});
  }

  render::RenderOptions renderOptions(int width, int height) const {
    render::RenderOptions r = camera_.mouth ? mouthFraming_ : faceFraming_;
    r.size = o_.size ? *o_.size : render::ImageSize{std::max(16, width & ~1), std::max(16, height & ~1)};
    r.view = camera_.view;
    if (camera_.orbiting) r.direction = camera_.direction();
    r.zoom = camera_.zoom;
    return r;
  }

  void drawFrame() {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    const float side = std::clamp(width * 0.28f, 250.0f, 360.0f);
    const float bottom = std::clamp(height * 0.36f, 200.0f, 300.0f);
    const int viewWidth = std::max(16, width - static_cast<int>(side));
    const int viewHeight = std::max(16, height - static_cast<int>(bottom));

    // the face: a sentence's controls at the clock's time, or the sliders' pose
    const muscle::Controls previous = controls_;
    if (posing_)
      controls_ = pose_;
    else
      controls_ = sentence_ ? controlsAt(sentence_->performance.curves, timeMs_) : muscle::Controls{};
    const render::RenderOptions view = renderOptions(viewWidth, viewHeight);
    const bool shootNow = (o_.frames && frame_ + 1 == *o_.frames && o_.screenshot) || pendingScreenshot_;
    // the same face from the same camera is the picture already in the renderer's framebuffer
    const PictureKey key{controls_,    view.size.width, view.size.height,
                         camera_.view, camera_.mouth,   camera_.orbiting ? camera_.direction() : glm::vec3(0),
                         camera_.zoom, modelGeneration_};
    const bool redraw = shootNow || key != drawnPicture_;
    stage_.begin();
    if (redraw) {
      const muscle::Head posed = model_->pose(controls_);
      stage_.end(FrameStage::Deform);
      renderer_->update(posed);
      stage_.end(FrameStage::Update);
      drawnPicture_ = key;
    }
    if (!redraw) {
    } else if (shootNow) {
      const render::Image image = renderer_->draw(view);
      writeWhole(pendingScreenshot_ ? *pendingScreenshot_ : *o_.screenshot, render::encodePng(image));
      log_.write({{"event", "screenshot"}, {"frame", frame_}, {"time_ms", timeMs_}});
      pendingScreenshot_.reset();
    } else {
      renderer_->drawOffscreen(view);
    }
    stage_.end(FrameStage::Draw);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.11f, 0.12f, 0.13f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // the picture keeps its aspect in the room it has, centred
    const float scale = std::min(static_cast<float>(viewWidth) / static_cast<float>(view.size.width),
                                 static_cast<float>(viewHeight) / static_cast<float>(view.size.height));
    const int shownWidth = static_cast<int>(static_cast<float>(view.size.width) * scale);
    const int shownHeight = static_cast<int>(static_cast<float>(view.size.height) * scale);
    const int x = (viewWidth - shownWidth) / 2, yTop = (viewHeight - shownHeight) / 2;
    renderer_->blitTo(0, x, height - yTop - shownHeight, shownWidth, shownHeight);

    stage_.end(FrameStage::Copy);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handleMouse(viewWidth, viewHeight);
    sentencePanel(0, static_cast<float>(viewHeight), static_cast<float>(width), bottom);
    controlPanel(static_cast<float>(viewWidth), 0, side, static_cast<float>(viewHeight));
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    stage_.end(FrameStage::Panels);
    if ((o_.frames && frame_ + 1 == *o_.frames && o_.windowShot) || pendingWindowShot_) {
      writeWhole(pendingWindowShot_ ? *pendingWindowShot_ : *o_.windowShot,
                 render::encodePng(readWindow(width, height)));
      pendingWindowShot_.reset();
    }
    glfwSwapBuffers(window_);
    stage_.end(FrameStage::Swap);
    logFrame(previous);
  }

  void logFrame(const muscle::Controls& previous) {
    const double afterEnter = (steadyMicros() - enterMicros_) / 1000.0;
    if (sentence_ && !firstFrameLogged_) {
      log_.write({{"event", "first_frame"}, {"after_enter_ms", afterEnter}});
      firstFrameLogged_ = true;
    }
    if (sentence_ && !firstMovingLogged_ && previous != controls_ && timeMs_ > 0) {
      log_.write({{"event", "first_moving_frame"}, {"after_enter_ms", afterEnter}, {"time_ms", timeMs_}});
      firstMovingLogged_ = true;
    }
    if (audio_ && !firstSoundLogged_ && audio_->firstSoundMicros() > 0) {
      log_.write({{"event", "first_sound"}, {"after_enter_ms", (audio_->firstSoundMicros() - enterMicros_) / 1000.0}});
      firstSoundLogged_ = true;
    }
    if (audio_ && !firstAudibleLogged_ && audio_->firstAudibleMicros() > 0) {
      log_.write(
          {{"event", "first_audible"}, {"after_enter_ms", (audio_->firstAudibleMicros() - enterMicros_) / 1000.0}});
      firstAudibleLogged_ = true;
    }
    if (sentence_ && !curvesShownLogged_) {
      log_.write({{"event", "curves_shown"}, {"curves", shownDigest_}});
      curvesShownLogged_ = true;
    }
    if (!log_.on()) return;
    Json frame = {{"event", "frame"}, {"frame", frame_}, {"time_ms", timeMs_}, {"playing", playing_}};
    // the clock the picture was meant for, read again now that the frame is on screen
    if (audio_) frame["audio_ms"] = audio_->heardSamples() * 1000.0 / audio_->sampleRate();
    log_.write(frame);
  }

  void handleMouse(int viewWidth, int viewHeight) {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse) return;
    const ImVec2 m = io.MousePos;
    if (m.x < 0 || m.y < 0 || m.x >= static_cast<float>(viewWidth) || m.y >= static_cast<float>(viewHeight)) return;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0)) orbit(io.MouseDelta.x, io.MouseDelta.y);
    if (io.MouseWheel != 0) camera_.zoom = std::clamp(camera_.zoom * std::pow(1.12f, io.MouseWheel), 0.3f, 8.0f);
  }

  static void fixedWindow(const char* name, float x, float y, float w, float h) {
    ImGui::SetNextWindowPos(ImVec2(x, y));
    ImGui::SetNextWindowSize(ImVec2(w, h));
    ImGui::Begin(name, nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
  }

  void sentencePanel(float x, float y, float w, float h) {
    fixedWindow("Sentence", x, y, w, h);
    // asked again every frame until the box has it: on the window's first frames ImGui lays the
    // window out without its items, and a request then was lost (a script's `type` at frame 0)
    if (focusText_) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-90);
    const bool entered =
        ImGui::InputTextWithHint("##text", "type a sentence (Han or pinyin), then Enter", &input_,
                                 ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    textFocused_ = ImGui::IsItemActive();
    if (textFocused_) focusText_ = false;
    if (ImGui::IsItemEdited()) fontsDirty_ |= fonts_.need(input_);
    ImGui::SameLine();
    if ((ImGui::Button("Speak") || entered) && !input_.empty()) submit(input_, o_.frames.has_value());
    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", error_.c_str());
    if (work_.valid()) ImGui::TextDisabled("making the sentence…");
    if (!sentence_) {
      ImGui::End();
      return;
    }
    const double end = durationMs(sentence_->performance.curves);
    if (ImGui::Button(playing_ ? "Pause" : "Play")) setPlaying(!playing_);
    ImGui::SameLine();
    float t = static_cast<float>(timeMs_);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderFloat("##time", &t, 0, static_cast<float>(end), "%.0f ms")) seek(t);
    timelineAndCurves(static_cast<float>(end));
    ImGui::End();
  }

  // Three rows of boxes (syllables, phones, visemes) over the sentence's time, the current one lit, and the
  // curves under them; clicking or dragging in either scrubs.
  void timelineAndCurves(float end) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x;
    const float rowHeight = ImGui::GetTextLineHeight() + 6;
    const float legendHeight = ImGui::GetTextLineHeight() + 2;
    const float plotHeight = std::max(40.0f, ImGui::GetContentRegionAvail().y - 3 * rowHeight - legendHeight - 8);
    const auto xOf = [&](double ms) { return origin.x + static_cast<float>(ms / std::max(1.0f, end)) * width; };
    const int current = itemAt(sentence_->timeline, timeMs_);
    const auto& items = sentence_->timeline;
    const int currentSyllable = current >= 0 ? items[static_cast<std::size_t>(current)].syllableIndex : -1;
    const auto box = [&](float x0, float x1, float y0, bool pause, bool lit, const std::string& label) {
      const ImU32 fill = pause ? IM_COL32(50, 52, 58, 255)
                         : lit ? IM_COL32(230, 150, 60, 255)
                               : IM_COL32(70, 90, 120, 255);
      draw->AddRectFilled(ImVec2(x0, y0), ImVec2(x1 - 1, y0 + rowHeight - 2), fill);
      const ImVec2 size = ImGui::CalcTextSize(label.c_str());
      if (!pause && !label.empty() && size.x < x1 - x0 - 2)
        draw->AddText(ImVec2(x0 + (x1 - x0 - size.x) / 2, y0 + 2),
                      lit ? IM_COL32(20, 20, 20, 255) : IM_COL32(230, 230, 230, 255), label.c_str());
    };
    // row 0: the syllables (as written, and in pinyin where there is room); 1: phones; 2: visemes
    for (std::size_t i = 0; i < items.size();) {
      std::size_t j = i + 1;
      while (j < items.size() && items[j].syllableIndex == items[i].syllableIndex) ++j;
      const float x0 = xOf(items[i].startMs), x1 = std::max(xOf(items[j - 1].endMs), x0 + 1);
      const std::string both = items[i].written + " " + items[i].syllable;
      const std::string& label = ImGui::CalcTextSize(both.c_str()).x < x1 - x0 - 2 ? both : items[i].written;
      box(x0, x1, origin.y, items[i].syllableIndex < 0,
          items[i].syllableIndex >= 0 && items[i].syllableIndex == currentSyllable, label);
      i = j;
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      const TimelineItem& item = items[i];
      const float x0 = xOf(item.startMs), x1 = std::max(xOf(item.endMs), x0 + 1);
      const bool lit = static_cast<int>(i) == current;
      box(x0, x1, origin.y + rowHeight, item.phone.empty(), lit, item.phone);
      box(x0, x1, origin.y + 2 * rowHeight, item.phone.empty(), lit, item.viseme);
    }
    const float legendTop = origin.y + 3 * rowHeight + 2, plotTop = legendTop + legendHeight;
    // the curves: a picture made once a sentence (viewer/timeline.h says why), the legend over it
    const coart::ControlCurves* compare = sentence_->compare ? &*sentence_->compare : nullptr;
    const std::vector<int> drawn = movingControls(sentence_->performance.curves, compare, std::size(kPlotColours));
    const int plotWidth = std::max(1, static_cast<int>(width)), plotPixels = std::max(1, static_cast<int>(plotHeight));
    if (plotFor_ != std::make_tuple(generation_, plotWidth, plotPixels)) {
      const std::vector<std::uint32_t> colours(std::begin(kPlotColours), std::end(kPlotColours));
      const PlotImage plot = plotCurves(sentence_->performance.curves, compare, drawn, colours, plotWidth, plotPixels);
      if (!plotTexture_) glGenTextures(1, &plotTexture_);
      glBindTexture(GL_TEXTURE_2D, plotTexture_);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, plot.width, plot.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, plot.rgba.data());
      plotFor_ = {generation_, plotWidth, plotPixels};
    }
    draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(plotTexture_)), ImVec2(origin.x, plotTop),
                   ImVec2(origin.x + static_cast<float>(plotWidth), plotTop + static_cast<float>(plotPixels)));
    float legendX = origin.x + 4;
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      const std::uint32_t rgb = kPlotColours[k];
      const std::string name(muscle::controlName(static_cast<muscle::Control>(drawn[k])));
      draw->AddText(ImVec2(legendX, legendTop), IM_COL32(rgb >> 16, (rgb >> 8) & 255, rgb & 255, 255), name.c_str());
      legendX += ImGui::CalcTextSize(name.c_str()).x + 10;
    }
    if (compare) draw->AddText(ImVec2(legendX, legendTop), IM_COL32(160, 160, 160, 255), "(dashed: --compare-table)");
    const float cursor = xOf(timeMs_);
    draw->AddLine(ImVec2(cursor, origin.y), ImVec2(cursor, plotTop + plotHeight), IM_COL32(255, 255, 255, 200), 1.0f);
    ImGui::InvisibleButton("##timeline", ImVec2(width, plotTop + plotHeight - origin.y));
    if (ImGui::IsItemActive()) seek((ImGui::GetIO().MousePos.x - origin.x) / width * end);
  }

  void controlPanel(float x, float y, float w, float h) {
    fixedWindow("Controls", x, y, w, h);
    ImGui::Checkbox("Loop", &loop_);
    ImGui::SameLine();
    float speed = static_cast<float>(speed_);
    ImGui::SetNextItemWidth(-40);
    if (ImGui::SliderFloat("speed", &speed, 0.25f, 2.0f, "%.2fx")) setSpeed(speed);
    for (int v = 0; v < 4; ++v) {
      if (v) ImGui::SameLine();
      if (ImGui::Button(kViewNames[v]))
        camera_.preset(v == 3 ? render::View::Front : static_cast<render::View>(v), v == 3);
    }
    ImGui::TextDisabled("drag to orbit, wheel to zoom");
    if (ImGui::Checkbox("Pose the face", &posing_) && posing_) pose_ = controls_;
    ImGui::SameLine();
    if (ImGui::Button("Print pose")) printPose();
    if (!poseText_.empty()) ImGui::TextWrapped("%s", poseText_.c_str());
    ImGui::Separator();
    ImGui::BeginChild("sliders", ImVec2(0, std::max(60.0f, ImGui::GetContentRegionAvail().y - 70)));
    for (int i = 0; i < muscle::kControlCount; ++i) {
      const auto c = static_cast<muscle::Control>(i);
      const std::string name(muscle::controlName(c));
      float& value = posing_ ? pose_[static_cast<std::size_t>(i)] : controls_[static_cast<std::size_t>(i)];
      ImGui::SetNextItemWidth(w * 0.45f);
      if (ImGui::SliderFloat(name.c_str(), &value, muscle::controlMinimum(c), 1.0f, "%.3f") && !posing_) {
        posing_ = true;
        pose_ = controls_;
      }
    }
    ImGui::EndChild();
    ImGui::Separator();
    ImGui::TextDisabled("audio: %s", audio_      ? audio_->driverName().c_str()
                                     : o_.frames ? "off (--frames steps the time)"
                                     : o_.mute   ? "muted"
                                                 : "silent");
    for (const auto& n : notes_) ImGui::TextWrapped("%s", n.c_str());
    ImGui::End();
  }

  ViewOptions o_;
  Hooks hooks_;
  GLFWwindow* window_;
  EventLog log_;
  FileWatch watch_;
  StageTimer stage_{o_.timings};
  Fonts fonts_;
  bool fontsDirty_ = false;
  std::shared_ptr<const muscle::FaceModel> model_;
  std::unique_ptr<render::Renderer> renderer_;
  long modelGeneration_ = 0;
  PictureKey drawnPicture_;
  render::RenderOptions faceFraming_, mouthFraming_;
  CameraState camera_;
  std::unique_ptr<Sentence> sentence_;
  long generation_ = 0;  // of sentence_, for the plot's texture
  GLuint plotTexture_ = 0;
  std::tuple<long, int, int> plotFor_{-1, 0, 0};
  std::future<Sentence> work_;
  std::future<std::shared_ptr<const muscle::FaceModel>> modelWork_;
  std::unique_ptr<AudioOut> audio_;
  bool audioAfterFrame_ = false;
  double timeMs_ = 0, startMs_ = 0, speed_ = 1;
  long steppedFrame_ = 0;
  bool playing_ = false, loop_ = false, posing_ = false, finishedOnce_ = false, quit_ = false;
  muscle::Controls controls_{}, pose_{};
  std::string input_, error_, poseText_, shownDigest_;
  std::vector<std::string> notes_;
  bool saidNoAudio_ = false, saidSlowSilent_ = false, saidDriver_ = false;
  std::int64_t enterMicros_ = 0;
  bool firstFrameLogged_ = false, firstMovingLogged_ = false, firstSoundLogged_ = false, firstAudibleLogged_ = false,
       curvesShownLogged_ = false;
  std::vector<ScriptStep> script_;
  std::size_t nextStep_ = 0;
  long frame_ = 0;
  std::string typing_;
  long typeAt_ = 0;
  bool focusText_ = false, textFocused_ = false, releaseEnter_ = false;
  int framesAfterScript_ = 0;
  std::optional<std::string> pendingScreenshot_, pendingWindowShot_;
};

}  // namespace

int run(const ViewOptions& options, const Hooks& hooks) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const std::string advice =
      ": run it on a virtual display (xvfb-run -a kouxing view …), or make files instead: kouxing say TEXT -o "
      "OUT.mp4 (video with speech), kouxing pose CONTROL=VALUE … -o OUT.png (one pose)";
  if ((!display || !*display) && (!wayland || !*wayland))
    throw NoDisplay("view needs a display and DISPLAY is not set" + advice);
  glfwSetErrorCallback([](int, const char* message) { std::cerr << "kouxing: view: GLFW: " << message << "\n"; });
  if (!glfwInit()) throw NoDisplay("view could not open the display" + advice);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // the renderer multisamples its own framebuffer
  GLFWwindow* window = glfwCreateWindow(options.windowWidth, options.windowHeight, "kouxing view", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw NoDisplay("view could not make an OpenGL 3.3 window" + advice);
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(options.vsync ? 1 : 0);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini: a run writes only what it is asked to
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  stopRequested = false;
  const auto onSignal = [](int) { stopRequested = true; };
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  int status = 0;
  {
    struct Teardown {
      GLFWwindow* window;
      ~Teardown() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(window);
        glfwTerminate();
      }
    } teardown{window};
    Viewer viewer(options, hooks, window);
    status = viewer.loop();
  }
  return status;
}

}  // namespace kouxing::viewer
