// Where a performance goes, frame by frame: the small interface between the pipeline (which
// makes frames and audio) and the encoders (an MP4 through ffmpeg, a folder of PNGs) or a
// program's own callback (a window, a network stream).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "media/output.h"
#include "media/video_writer.h"
#include "render/renderer.h"

namespace kouxing::media {

// What a stream holds, said once before its first frame.
struct StreamFormat {
  int width = 0, height = 0, fps = 0;
  std::size_t frames = 0;
  int sampleRate = 0;  // 0: no audio
  std::string voice;   // who speaks ("espeak-ng cmn-latn-pinyin+f2", "a recording"); empty when silent
};

// Audio is 16-bit little-endian mono PCM at the format's sample rate. Frame i's audio is the
// samples from i·rate/fps to (i+1)·rate/fps (the last frame's runs to the end): the chunks, in
// order, are the whole audio that begin() is given.
class Sink {
 public:
  virtual ~Sink() = default;
  virtual void begin(const StreamFormat& format, std::string_view wholeAudio) = 0;
  // false: stop here (a live consumer that has seen enough); the stream ends without end().
  virtual bool frame(std::size_t index, const render::Image& image, std::string_view audio) = 0;
  virtual void end() = 0;
};

// An MP4 (H.264 and AAC) through the ffmpeg program, into `output` (committed by its owner).
class Mp4Sink final : public Sink {
 public:
  explicit Mp4Sink(Output& output) : output_(output) {}
  void begin(const StreamFormat& format, std::string_view wholeAudio) override;
  bool frame(std::size_t index, const render::Image& image, std::string_view audio) override;
  void end() override;

 private:
  Output& output_;
  std::unique_ptr<VideoWriter> writer_;
};

// frame_00000.png, frame_00001.png, … into `folder` (committed by its owner); no audio.
class PngFolderSink final : public Sink {
 public:
  explicit PngFolderSink(OutputFolder& folder) : folder_(folder) {}
  void begin(const StreamFormat&, std::string_view) override {}
  bool frame(std::size_t index, const render::Image& image, std::string_view audio) override;
  void end() override {}

 private:
  OutputFolder& folder_;
};

}  // namespace kouxing::media
