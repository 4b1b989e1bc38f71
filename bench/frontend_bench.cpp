// Frontend throughput (syllables per second, text → timed phones) and the start-up time of
// `kouxing phones`. Run: build/bench/frontend_bench [--benchmark_repetitions=5
// --benchmark_report_aggregates_only=true] and read the medians.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>

#include "bench_data.h"
#include "frontend/track.h"
#include "frontend/utterance.h"

extern char** environ;

namespace {

using namespace kouxing::frontend;

const Frontend& frontend() {
  static const Frontend fe(Lexicon::fromBytes(kouxing::bench::readData("lexicon.bin")));
  return fe;
}
const DurationModel& model() {
  static const DurationModel m = parseDurationModel(kouxing::bench::readData("durations.yaml"));
  return m;
}

// Sentences of ordinary text, repeated to the wanted number of syllables.
const char* kHan = "我们在银行门口等了一会儿，然后一起去长城。今天天气很好，你觉得怎么样？";
// The same in traditional characters: each run is simplified by OpenCC before it is read.
const char* kTraditional = "我們在銀行門口等了一會兒，然後一起去長城。今天天氣很好，你覺得怎麼樣？";
const char* kPinyin =
    "wo3men5 zai4 yin2hang2 men2kou3 deng3le5 yi2hui4r, ran2hou4 yi4qi3 qu4 chang2cheng2. "
    "jin1tian1 tian1qi4 hen3 hao3, ni3 jue2de5 zen3me5yang4? ";

std::string repeated(const char* piece, int syllablesPerPiece, int syllables) {
  std::string s;
  for (int n = 0; n < syllables; n += syllablesPerPiece) s += piece;
  return s;
}

void run(benchmark::State& state, const std::string& text) {
  std::size_t syllables = 0;
  frontend().analyse(text);  // build ICU and OpenCC services before timing
  for (auto _ : state) {
    Utterance u = frontend().analyse(text);
    PhoneTrack t = timePhones(u, model(), 4.5);
    benchmark::DoNotOptimize(t.phones.data());
    syllables += u.syllables.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(syllables));
  state.counters["syllables/s"] = benchmark::Counter(static_cast<double>(syllables), benchmark::Counter::kIsRate);
}

void BM_PinyinToTimedPhones(benchmark::State& state) {
  run(state, repeated(kPinyin, 30, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_PinyinToTimedPhones)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_HanToTimedPhones(benchmark::State& state) { run(state, repeated(kHan, 30, static_cast<int>(state.range(0)))); }
BENCHMARK(BM_HanToTimedPhones)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_TraditionalToTimedPhones(benchmark::State& state) {
  run(state, repeated(kTraditional, 30, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_TraditionalToTimedPhones)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// Start-up: the whole process, lexicon load included, for a short sentence.
void startup(benchmark::State& state, const char* text) {
  for (auto _ : state) {
    pid_t pid;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    char* argv[] = {const_cast<char*>(KOUXING_EXE), const_cast<char*>("phones"), const_cast<char*>(text), nullptr};
    if (posix_spawn(&pid, KOUXING_EXE, &actions, nullptr, argv, environ) != 0) state.SkipWithError("spawn failed");
    int status = 0;
    waitpid(pid, &status, 0);
    posix_spawn_file_actions_destroy(&actions);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) state.SkipWithError("kouxing failed");
  }
}
void BM_StartupHan(benchmark::State& state) { startup(state, "中国科大"); }
void BM_StartupPinyin(benchmark::State& state) { startup(state, "zhong1guo2ke1da4"); }
void BM_StartupTraditional(benchmark::State& state) { startup(state, "中國科大"); }  // OpenCC opened
BENCHMARK(BM_StartupHan)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartupPinyin)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartupTraditional)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
