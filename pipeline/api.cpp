// The public API (include/kouxing/kouxing.h) over the pipeline: options checked and turned into
// the pipeline's values, the results turned into the public value types.
#include <algorithm>
#include <cmath>

#include "frontend/syllable.h"
#include "frontend/utterance.h"
#include "kouxing/kouxing.h"
#include "media/output.h"
#include "media/sink.h"
#include "muscle/controls.h"
#include "muscle/measure.h"
#include "pipeline/pipeline.h"
#include "render/image_size.h"
#include "render/png.h"

namespace kouxing {

struct Assets::Data {
  pipeline::Assets assets;
  frontend::LatinWords latin = frontend::LatinWords::Skip;
};

std::string version() { return KOUXING_VERSION_STRING; }

namespace {

std::optional<std::string> given(const std::string& path) {
  return path.empty() ? std::nullopt : std::optional<std::string>(path);
}

[[noreturn]] void badOption(const std::string& message) { throw Error(ErrorKind::Argument, message); }

struct Checked {
  double rate = 4.5;
  std::optional<speech::VoiceOptions> voice;
  coart::Options coart;
};

// The options checked, with the voice they name (`speakByDefault` when none is named).
Checked check(const Options& o, bool speakByDefault) {
  Checked c;
  if (o.rate) {
    if (!(*o.rate >= frontend::kMinRate && *o.rate <= frontend::kMaxRate))
      badOption("the rate must be from 0.5 to 20 syllables a second");
    c.rate = *o.rate;
  }
  if (o.fps < 1 || o.fps > 1000) badOption("the frame rate must be a whole number from 1 to 1000");
  c.coart.fps = o.fps;
  c.coart.method = coart::methodFromName(o.coarticulation);
  if (!(o.jaw >= 0 && o.jaw <= 1.5f) || !(o.lips >= 0 && o.lips <= 1.5f))
    badOption("the jaw and lip strengths must be from 0 to 1.5");
  c.coart.jawStrength = o.jaw, c.coart.lipStrength = o.lips;
  const std::string voice = o.voice.value_or(speakByDefault ? "espeak" : "none");
  if (voice != "none") {
    speech::VoiceOptions v;
    const auto variant = speech::espeakVariant(voice);
    if (!variant) badOption("the voice must be espeak, espeak+VARIANT (one of espeak-ng's variants) or none");
    v.variant = *variant;
    if (o.pitch != -1 && (o.pitch < 0 || o.pitch > 100)) badOption("the pitch must be from 0 to 100 (or -1)");
    v.pitch = o.pitch;
    if (o.rate) v.rate = *o.rate;
    c.voice = v;
  }
  return c;
}

// Text → a performance: phones, the voice (when asked for) and the curves.
pipeline::Performance perform(const Assets::Data& d, const frontend::Frontend& fe, std::string_view text,
                              const Options& options, bool speakByDefault) {
  const Checked c = check(options, speakByDefault);
  pipeline::Source source;
  source.content = std::string(text);
  pipeline::Notes notes;  // warnings (skipped characters): the result shows what was said
  pipeline::Performance p;
  p.fps = c.coart.fps;
  frontend::PhoneTrack track = pipeline::timedPhones(fe, d.assets.durations, source, c.rate, c.coart.fps, notes);
  if (c.voice)
    p.spoken = pipeline::speakTrack(d.assets.durations, std::move(track), *c.voice, source.name, notes);
  else
    p.spoken.track = std::move(track);
  p.curves = pipeline::controlCurves(p.spoken.track, d.assets.table, c.coart);
  alive::Options life;
  life.blink = !options.still && options.blink, life.gaze = !options.still && options.gaze;
  life.head = !options.still && options.head, life.brows = !options.still && options.brows;
  life.seed = options.seed;
  if (life.any()) p.curves = pipeline::withLife(p.curves, p.spoken, d.assets.alive, life, &p.motion);
  return p;
}

frontend::Frontend frontendOf(const Assets::Data& d) { return frontend::Frontend(d.assets.lexicon, d.latin); }

Image toPublic(const render::Image& image) { return Image{image.width, image.height, image.rgba}; }

pipeline::Picture pictureOf(const PictureOptions& o, const pipeline::AssetPaths& paths) {
  pipeline::Picture p;
  const auto size = render::parseImageSize(std::to_string(o.width) + "x" + std::to_string(o.height));
  if (!size) badOption("a picture's width and height must be from 16 to " + std::to_string(render::kMaxImageSide));
  p.options.size = *size;
  const auto views = pipeline::viewsNamed(o.view);
  if (!views) badOption("the view must be front, side, three-quarter, both or all");
  p.views = *views;
  p.options.view = p.views.front();
  const auto frame = pipeline::frameNamed(o.frame);
  if (!frame) badOption("the frame must be head, portrait, face, mouth or eyes");
  p.frame = *frame;
  if (o.subdivision < 0 || o.subdivision > 3) badOption("the subdivision must be 0, 1, 2 or 3");
  p.subdivisionLevels = o.subdivision;
  if (o.background > 0xffffff) badOption("the background must be an RGB colour, 0x000000 to 0xffffff");
  p.options.background = {((o.background >> 16) & 255) / 255.0f, ((o.background >> 8) & 255) / 255.0f,
                          (o.background & 255) / 255.0f};
  p.options.backdrop = o.backdrop;
  if (o.look != "full" && o.look != "fast") badOption("the look must be full or fast");
  render::LookChoice choice;
  choice.hairStyle = o.hair, choice.hairColour = o.hairColour, choice.eyeColour = o.eyeColour;
  choice.skinTone = o.skinTone, choice.shirtColour = o.shirt, choice.fast = o.look == "fast";
  p.look = pipeline::lookOf(paths, choice);  // an unknown name: an Argument error, with the names
  return p;
}

}  // namespace

Assets::Assets(const AssetOptions& o) {
  pipeline::AssetPaths paths;
  if (!o.dataDir.empty()) paths.dataDir = o.dataDir;
  paths.table = given(o.table), paths.durations = given(o.durations), paths.head = given(o.head);
  paths.rig = given(o.rig);
  if (paths.rig && !paths.head) badOption("a rig is for a head: give the head with it (AssetOptions::head)");
  data_ = std::make_shared<const Data>(
      Data{pipeline::loadAssets(paths, true), o.spellLatin ? frontend::LatinWords::Spell : frontend::LatinWords::Skip});
}

std::vector<std::string> Assets::controlNames() {
  std::vector<std::string> names;
  for (int i = 0; i < muscle::kControlCount; ++i)
    names.emplace_back(muscle::controlName(static_cast<muscle::Control>(i)));
  return names;
}

std::vector<Phone> phones(const Assets& assets, std::string_view text, const Options& options) {
  const pipeline::Performance p = perform(assets.data(), frontendOf(assets.data()), text, options, false);
  std::vector<Phone> out;
  const auto& track = p.spoken.track;
  for (const auto& ph : track.phones) {
    Phone phone{std::string(frontend::ipa(ph.phone)), ph.startMs, ph.endMs, ph.syllable, ""};
    if (ph.syllable < 0) phone.ipa.clear();
    if (ph.syllable >= 0 && static_cast<std::size_t>(ph.syllable) < track.syllables.size())
      phone.pinyin = frontend::spokenPinyin(track.syllables[static_cast<std::size_t>(ph.syllable)].spoken);
    out.push_back(std::move(phone));
  }
  return out;
}

Curves curves(const Assets& assets, std::string_view text, const Options& options) {
  const pipeline::Performance p = perform(assets.data(), frontendOf(assets.data()), text, options, false);
  Curves c;
  c.fps = p.fps;
  c.controls = Assets::controlNames();
  c.timesMs = p.curves.timesMs;
  c.values.reserve(p.curves.frames.size() * c.controls.size());
  for (const auto& frame : p.curves.frames) c.values.insert(c.values.end(), frame.begin(), frame.end());
  return c;
}

Measures measure(const Assets& assets, std::string_view text, const Options& options) {
  const pipeline::Performance p = perform(assets.data(), frontendOf(assets.data()), text, options, false);
  const muscle::FaceModel& model = *assets.data().assets.face;
  const muscle::LipMeter meter(model);
  Measures m;
  m.names = {"aperture_mm", "width_mm", "protrusion_upper_mm", "protrusion_lower_mm", "jaw_mm"};
  m.timesMs = p.curves.timesMs;
  for (const auto& controls : p.curves.frames) {
    const auto lips = meter.measure(model.deform(controls));
    m.values.insert(m.values.end(),
                    {lips.apertureMm, lips.widthMm, lips.protrusionUpperMm, lips.protrusionLowerMm, lips.jawMm});
  }
  return m;
}

void writePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    badOption("an image's pixels must be width × height × 4 bytes");
  media::Output out(path);
  out.write(render::encodePng(render::Image{image.width, image.height, image.rgba}));
  out.commit();
}

struct Engine::Impl {
  std::shared_ptr<const Assets::Data> data;
  frontend::Frontend frontend;
  pipeline::Painter painter;
};

Engine::Engine(const Assets& assets, const PictureOptions& picture)
    : impl_(new Impl{assets.data_, frontendOf(assets.data()),
                     pipeline::Painter(assets.data().assets.face, pictureOf(picture, assets.data().assets.paths))}) {}

Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

Image Engine::pose(const std::vector<std::pair<std::string, float>>& controls) {
  muscle::Controls values{};
  for (const auto& [name, value] : controls) {
    const auto control = muscle::controlFromName(name);
    if (!control) badOption("'" + name + "' is not one of the face's controls");
    if (!std::isfinite(value)) badOption("the value of '" + name + "' must be a finite number");
    values[static_cast<std::size_t>(*control)] = value;
  }
  muscle::clampControls(values);
  return toPublic(impl_->painter.paint(values));
}

Image Engine::render(const Curves& curves, std::size_t frame) {
  if (curves.controls.size() != static_cast<std::size_t>(muscle::kControlCount) ||
      curves.values.size() != curves.frames() * curves.controls.size())
    badOption("the curves are not kouxing's (one value for each control in each frame)");
  if (frame >= curves.frames())
    badOption("frame " + std::to_string(frame) + " of a sentence of " + std::to_string(curves.frames()) + " frames");
  muscle::Controls values{};
  std::copy_n(curves.values.begin() + static_cast<std::ptrdiff_t>(frame * curves.controls.size()), values.size(),
              values.begin());
  muscle::clampControls(values);
  return toPublic(impl_->painter.paint(values));
}

void Engine::say(std::string_view text, const std::string& path, const Options& options) {
  const bool folder = path.ends_with('/');
  if (!folder && !path.ends_with(".mp4") && !path.ends_with(".MP4"))
    badOption("say writes an .mp4 file or a folder whose name ends in '/': not '" + path + "'");
  const pipeline::Picture& picture = impl_->painter.picture();
  if (!folder && (picture.width() % 2 || picture.height() % 2)) badOption("a video needs an even width and height");
  const pipeline::Performance p = perform(*impl_->data, impl_->frontend, text, options, true);
  if (folder) {
    media::OutputFolder frames(path.substr(0, path.size() - 1));
    media::PngFolderSink sink(frames);
    pipeline::play(p, impl_->painter, sink);
    frames.commit();
  } else {
    media::Output out(path);
    media::Mp4Sink sink(out);
    pipeline::play(p, impl_->painter, sink);
    out.commit();
  }
}

namespace {

// A program's callbacks as a sink.
class CallbackSink final : public media::Sink {
 public:
  CallbackSink(const StartCallback& onStart, const FrameCallback& onFrame) : onStart_(onStart), onFrame_(onFrame) {}
  void begin(const media::StreamFormat& f, std::string_view) override {
    if (onStart_) onStart_(StreamInfo{f.width, f.height, f.fps, f.frames, f.sampleRate});
  }
  bool frame(std::size_t index, const render::Image& image, std::string_view audio) override {
    samples_ = speech::pcmSamples(audio);
    return !onFrame_ || onFrame_(index, toPublic(image), samples_.data(), samples_.size());
  }
  void end() override {}

 private:
  const StartCallback& onStart_;
  const FrameCallback& onFrame_;
  std::vector<std::int16_t> samples_;
};

}  // namespace

void Engine::stream(std::string_view text, const Options& options, const StartCallback& onStart,
                    const FrameCallback& onFrame) {
  const pipeline::Performance p = perform(*impl_->data, impl_->frontend, text, options, true);
  CallbackSink sink(onStart, onFrame);
  pipeline::play(p, impl_->painter, sink);
}

}  // namespace kouxing
