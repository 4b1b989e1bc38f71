// Headless rendering speed of the default head (frames per second, readback included).
// Run: build/bench/render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "bench_data.h"
#include "render/gl_context.h"
#include "render/gltf_io.h"
#include "render/renderer.h"

namespace {

using namespace kouxing;

void BM_RenderFrame(benchmark::State& state) {
  static render::EglHeadlessContext context;
  const muscle::Head head = render::readHeadGlb(bench::readData("head.glb"));
  render::Renderer renderer(head);
  render::RenderOptions options;
  options.size = {static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  renderer.draw(options);  // allocate the framebuffers outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(renderer.draw(options).rgba.data());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(context.rendererName());
}
BENCHMARK(BM_RenderFrame)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
