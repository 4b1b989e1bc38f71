// Coarticulation speed: control frames per second (one frame = every control at one time)
// from viseme segments, for texts of growing length, to show it is linear in the text.
// Run: build/bench/coart_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "bench_data.h"
#include "coart/blend.h"
#include "frontend/utterance.h"
#include "visemes/assign.h"

namespace {

using namespace kouxing;

void BM_Curves(benchmark::State& state) {
  static const frontend::Frontend fe(frontend::Lexicon::fromBytes(bench::readData("lexicon.bin")));
  static const auto durations = frontend::parseDurationModel(bench::readData("durations.yaml"));
  static const auto table = visemes::parseVisemeTable(bench::readData("visemes.yaml"));
  std::string text;
  while (static_cast<int>(text.size()) < state.range(0) * 3) text += "我们在银行门口等了一会儿，然后一起去长城。";
  const auto track = visemes::assignVisemes(frontend::timePhones(fe.analyse(text), durations, 4.5), table);
  coart::Options options;
  std::size_t frames = 0;
  for (auto _ : state) {
    const auto curves = coart::sampleCurves(track, table, options);
    benchmark::DoNotOptimize(curves.frames.data());
    frames += curves.frames.size();
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["values/s"] =
      benchmark::Counter(static_cast<double>(frames) * muscle::kControlCount, benchmark::Counter::kIsRate);
  state.counters["frames"] = static_cast<double>(frames / state.iterations());
}
BENCHMARK(BM_Curves)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
