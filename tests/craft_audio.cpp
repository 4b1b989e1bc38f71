// craft-audio DIR: crafted recordings for tests/hostile_speech_test.sh, as 16-bit mono PCM WAV
// files whose header says what the case needs (the samples are silence; long ones are sparse
// files, so an hour costs no disk):
//   empty.wav        0 frames at 22050 Hz          one-ms.wav       22 frames (1 ms)
//   rate-zero.wav    a sample rate of 0            hour-and-a-second.wav  3601 s at 8000 Hz
//   two-hours.wav    7200 s at 8000 Hz             second.wav       1 s at 16000 Hz (good)
#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace {

void put32(unsigned char* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}
void put16(unsigned char* p, std::uint16_t v) {
  p[0] = static_cast<unsigned char>(v), p[1] = static_cast<unsigned char>(v >> 8);
}

bool wav(const std::string& path, std::uint32_t rate, std::uint64_t frames) {
  const std::uint64_t bytes = frames * 2;
  unsigned char h[44] = {'R', 'I', 'F', 'F', 0,  0, 0, 0, 'W', 'A', 'V', 'E',
                         'f', 'm', 't', ' ', 16, 0, 0, 0, 1,   0,   1,   0};
  put32(h + 4, static_cast<std::uint32_t>(36 + bytes));
  put32(h + 24, rate);
  put32(h + 28, rate * 2);
  put16(h + 32, 2);
  put16(h + 34, 16);
  h[36] = 'd', h[37] = 'a', h[38] = 't', h[39] = 'a';
  put32(h + 40, static_cast<std::uint32_t>(bytes));
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return false;
  const bool ok = ::write(fd, h, sizeof h) == sizeof h && ::ftruncate(fd, static_cast<off_t>(sizeof h + bytes)) == 0;
  return ::close(fd) == 0 && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: craft-audio DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const bool ok = wav(dir + "/empty.wav", 22050, 0) && wav(dir + "/one-ms.wav", 22050, 22) &&
                  wav(dir + "/rate-zero.wav", 0, 22050) && wav(dir + "/hour-and-a-second.wav", 8000, 8000ULL * 3601) &&
                  wav(dir + "/two-hours.wav", 8000, 8000ULL * 7200) && wav(dir + "/second.wav", 16000, 16000);
  if (!ok) std::perror(argv[1]);
  return ok ? 0 : 1;
}
