// frame-sync: the lips' sync with the voice measured on the video as a viewer gets it. It reads
// an MP4 made by `kouxing say … --frame mouth --view front` (decoded by the ffmpeg program, picture
// and sound alike) and the phones it was made from (`--textgrid-out`), and for every b and p:
//   - the burst: in the decoded audio, the first sharp rise of energy after the stop's silence
//     (tests/bursts.h);
//   - the release: in the decoded frames, the drawn gap between the lips at the midline, in
//     pixels, passing its seal's level plus a threshold; the time interpolated between frames.
// The gap of a frame is the longest run of "between the lips" pixels (dark: luma below 100 of
// 255, the mouth's cavity and the shaded line where the lips meet; or grey: teeth) down the
// middle columns (the median over the middle 1/40 of the width). A sealed mouth still draws the
// line where the lips meet (about 5 px at 640×480), so each stop's seal is its own reference:
// the smallest gap in the 100 ms before its burst. The lips have parted when the gap exceeds
// that by the threshold (default 3 px at 480 rows high, about 0.6 mm on the mouth close-up,
// scaled with the height).
//   frame-sync VIDEO.mp4 PHONES.TextGrid DURATIONS.yaml [--limits LO HI] [--open-px N]
// Prints one line per stop (its burst, its release, the offset release − burst) and exits 1
// when a stop has no burst or no release, or its offset lies outside [LO, HI] ms (default −20,
// +30); 2 on bad input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bursts.h"
#include "frontend/track_io.h"
#include "read_file.h"

namespace {

using namespace kouxing;

constexpr int kAudioRate = 16000;

// The quoted path for a shell command (single quotes, a quote inside closed and reopened).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Everything a command writes on its standard output.
std::string commandOutput(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  if (::pclose(pipe) != 0) throw std::runtime_error("failed: " + command);
  return out;
}

struct VideoInfo {
  int width = 0, height = 0;
  double fps = 0;
};

VideoInfo probe(const std::string& video) {
  const std::string out = commandOutput(
      "ffprobe -v error -select_streams v:0 -show_entries "
      "stream=width,height,r_frame_rate -of csv=p=0 " +
      quoted(video));
  VideoInfo info;
  int num = 0, den = 1;
  if (std::sscanf(out.c_str(), "%d,%d,%d/%d", &info.width, &info.height, &num, &den) != 4 || den == 0 ||
      info.width <= 0 || info.height <= 0)
    throw std::runtime_error(video + ": no video stream (ffprobe said '" + out + "')");
  info.fps = double(num) / den;
  return info;
}

// The gap between the lips at the midline of one RGB frame, in pixels.
int midlineGap(const unsigned char* rgb, int width, int height) {
  const int half = std::max(1, width / 80);
  std::vector<int> runs;
  for (int x = width / 2 - half; x <= width / 2 + half; ++x) {
    int best = 0, run = 0;
    for (int y = height / 5; y < height * 4 / 5; ++y) {
      const unsigned char* p = rgb + (static_cast<std::size_t>(y) * width + x) * 3;
      const int r = p[0], g = p[1], b = p[2];
      const double luma = 0.299 * r + 0.587 * g + 0.114 * b;
      const int chroma = std::max({r, g, b}) - std::min({r, g, b});
      const bool between = luma < 100 || chroma < 30;
      run = between ? run + 1 : 0;
      best = std::max(best, run);
    }
    runs.push_back(best);
  }
  std::nth_element(runs.begin(), runs.begin() + runs.size() / 2, runs.end());
  return runs[runs.size() / 2];
}

std::vector<int> frameGaps(const std::string& video, const VideoInfo& info) {
  const std::string command = "ffmpeg -v error -i " + quoted(video) + " -f rawvideo -pix_fmt rgb24 -";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run ffmpeg");
  std::vector<unsigned char> frame(static_cast<std::size_t>(info.width) * info.height * 3);
  std::vector<int> gaps;
  while (std::fread(frame.data(), 1, frame.size(), pipe) == frame.size())
    gaps.push_back(midlineGap(frame.data(), info.width, info.height));
  if (::pclose(pipe) != 0) throw std::runtime_error(video + ": ffmpeg could not decode its frames");
  return gaps;
}

std::vector<std::int16_t> audioSamples(const std::string& video) {
  const std::string bytes = commandOutput("ffmpeg -v error -i " + quoted(video) + " -vn -f s16le -ac 1 -ar " +
                                          std::to_string(kAudioRate) + " -");
  std::vector<std::int16_t> samples(bytes.size() / 2);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i] = static_cast<std::int16_t>(static_cast<unsigned char>(bytes[2 * i]) |
                                           (static_cast<unsigned char>(bytes[2 * i + 1]) << 8));
  return samples;
}

int usage() {
  std::cerr << "usage: frame-sync VIDEO.mp4 PHONES.TextGrid DURATIONS.yaml [--limits LO HI] [--open-px N]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  double low = -20, high = 30, openPx = -1;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--limits" && i + 2 < argc) {
      low = std::atof(argv[++i]);
      high = std::atof(argv[++i]);
    } else if (a == "--open-px" && i + 1 < argc) {
      openPx = std::atof(argv[++i]);
    } else {
      return usage();
    }
  }
  try {
    const std::string video = argv[1];
    const auto model = frontend::parseDurationModel(test::readFile(argv[3]));
    const auto track = frontend::readTextGrid(test::readFile(argv[2]), model);
    const VideoInfo info = probe(video);
    if (openPx < 0) openPx = 6.0 * info.height / 480;
    const auto gaps = frameGaps(video, info);
    const auto samples = audioSamples(video);
    if (gaps.size() < 2 || samples.empty()) throw std::runtime_error(video + ": no frames or no sound");
    const double frameMs = 1000.0 / info.fps;
    std::printf("# %s: %zu frames at %.3g fps, %dx%d, release when the gap exceeds the seal's by %.1f px\n",
                video.c_str(), gaps.size(), info.fps, info.width, info.height, openPx);
    std::printf("# phone  start_ms  burst_ms  release_ms  offset_ms  seal_px  open_px\n");
    int stops = 0, failures = 0;
    for (const auto& p : track.phones) {
      if (p.phone != frontend::Phone::P && p.phone != frontend::Phone::Ph) continue;
      ++stops;
      const double burst = test::burstMs(samples, kAudioRate, 0, p.startMs, p.endMs);
      const char* name = p.phone == frontend::Phone::P ? "p" : "pʰ";
      if (std::isnan(burst)) {
        std::printf("%-5s %8d  no burst found\n", name, p.startMs);
        ++failures;
        continue;
      }
      // the seal: the smallest gap in the 100 ms before the burst (its last frame)
      std::size_t seal = 0;
      int sealGap = 1 << 30;
      for (std::size_t f = 0; f < gaps.size(); ++f) {
        const double t = static_cast<double>(f) * frameMs;
        if (t >= burst - 100 && t <= burst && gaps[f] <= sealGap) {
          sealGap = gaps[f];
          seal = f;
        }
      }
      const double level = sealGap + openPx;
      double release = NAN;
      int openGap = 0;
      for (std::size_t f = seal + 1; f < gaps.size() && sealGap != (1 << 30); ++f)
        if (gaps[f] > level) {
          const double t = (level - gaps[f - 1]) / double(gaps[f] - gaps[f - 1]);
          release = (static_cast<double>(f - 1) + t) * frameMs;
          openGap = gaps[f];
          break;
        }
      if (std::isnan(release)) {
        std::printf("%-5s %8d  %8.1f  the lips never part\n", name, p.startMs, burst);
        ++failures;
        continue;
      }
      const double offset = release - burst;
      const bool ok = offset >= low && offset <= high;
      failures += ok ? 0 : 1;
      std::printf("%-5s %8d  %8.1f  %10.1f  %+9.1f  %7d  %7d%s\n", name, p.startMs, burst, release, offset, sealGap,
                  openGap, ok ? "" : "  outside the limits");
    }
    std::printf("# %d stops, %d outside [%+g, %+g] ms\n", stops, failures, low, high);
    return failures ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "frame-sync: " << e.what() << "\n";
    return 2;
  }
}
