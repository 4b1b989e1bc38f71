// The encoders behind media::Sink (media/sink.h).
#include "media/sink.h"

#include <optional>

#include "render/png.h"

namespace kouxing::media {

void Mp4Sink::begin(const StreamFormat& format, std::string_view wholeAudio) {
  std::optional<VideoWriter::Audio> audio;
  if (format.sampleRate > 0) audio = VideoWriter::Audio{format.sampleRate, std::string(wholeAudio), format.voice};
  writer_ = std::make_unique<VideoWriter>(output_, format.width, format.height, format.fps, audio ? &*audio : nullptr);
}

bool Mp4Sink::frame(std::size_t, const render::Image& image, std::string_view) {
  writer_->write(image);
  return true;
}

void Mp4Sink::end() { writer_->finish(); }

bool PngFolderSink::frame(std::size_t index, const render::Image& image, std::string_view) {
  folder_.write(index, render::encodePng(image));
  return true;
}

}  // namespace kouxing::media
