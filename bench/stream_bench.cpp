// How soon the streaming API (include/kouxing/kouxing.h, Engine::stream) hands over a
// 30-syllable sentence's first frame, with the engine already made (assets loaded, GL context
// up): the voice speaks the whole sentence first (its timing drives the face), then the first
// frame is posed and drawn. Beside it: the same without the voice, and the cold start (loading
// the assets, making the engine, and the first frame). Manual time, median of the repetitions:
//   build/bench/stream_bench --benchmark_repetitions=9 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>
#include <kouxing/kouxing.h>

#include <algorithm>
#include <chrono>
#include <optional>

namespace {

// 30 syllables: 14 + 10 + 6.
constexpr const char* kSentence = "我们是中国科学技术大学的学生，今天一起去北京看长城，然后回家吃饭。";

using Clock = std::chrono::steady_clock;

double secondsToFirstFrame(kouxing::Engine& engine, const kouxing::Options& options) {
  const auto start = Clock::now();
  std::optional<Clock::time_point> first;
  engine.stream(kSentence, options, {}, [&](std::size_t, const kouxing::Image&, const std::int16_t*, std::size_t) {
    first = Clock::now();
    return false;  // the first frame is what is measured
  });
  return std::chrono::duration<double>(first.value_or(Clock::now()) - start).count();
}

struct Made {
  kouxing::Assets assets;
  kouxing::Engine engine{assets};
};
Made& made() {
  static Made m;
  return m;
}

void BM_StreamFirstFrame(benchmark::State& state, std::optional<std::string> voice) {
  Made& m = made();
  kouxing::Options options;
  options.voice = voice;
  int syllables = 0;
  for (const auto& p : kouxing::phones(m.assets, kSentence)) syllables = std::max(syllables, p.syllable + 1);
  if (syllables != 30) state.SkipWithError("not 30 syllables");
  secondsToFirstFrame(m.engine, options);  // warm: shaders compiled, the helper's pages cached
  for (auto _ : state) state.SetIterationTime(secondsToFirstFrame(m.engine, options));
}
BENCHMARK_CAPTURE(BM_StreamFirstFrame, with_the_voice, std::optional<std::string>("espeak"))
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StreamFirstFrame, without_a_voice, std::optional<std::string>("none"))
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void BM_ColdStartToFirstFrame(benchmark::State& state) {
  for (auto _ : state) {
    const auto start = Clock::now();
    const kouxing::Assets assets;
    kouxing::Engine engine(assets);
    const double stream = secondsToFirstFrame(engine, {});
    (void)stream;
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
  }
}
BENCHMARK(BM_ColdStartToFirstFrame)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
