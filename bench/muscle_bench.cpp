// The muscle core's cost per frame (deformSkin of the default head, one core), beside the
// usual alternative in the same run: a dense evaluation of 52 blendshapes (an ARKit-style
// rig) on the same mesh. And the scaling with mesh size: the head subdivided to about 17k,
// 68k and 270k vertices (each triangle split in four), rigged the same way.
// Run: build/bench/muscle_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "bench_data.h"
#include "gltf/gltf_io.h"
#include "muscle/face_model.h"

namespace {

using namespace kouxing;

// Midpoint subdivision: each triangle becomes four; edge midpoints are shared.
muscle::Mesh subdivide(const muscle::Mesh& m) {
  muscle::Mesh out;
  out.positions = m.positions;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    auto key = std::make_pair(std::min(a, b), std::max(a, b));
    if (auto it = mid.find(key); it != mid.end()) return it->second;
    out.positions.push_back((m.positions[a] + m.positions[b]) * 0.5f);
    return mid[key] = static_cast<std::uint32_t>(out.positions.size() - 1);
  };
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const auto a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const auto ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.indices.insert(out.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  muscle::computeNormals(out);
  return out;
}

const muscle::Head& defaultHead() {
  static const muscle::Head h = gltf::readHeadGltf(bench::readData("head.glb"));
  return h;
}

// The default head subdivided `levels` times, with its rig derived again.
const muscle::FaceModel& model(int levels) {
  static std::map<int, std::unique_ptr<muscle::FaceModel>> cache;
  auto& slot = cache[levels];
  if (!slot) {
    muscle::Head head = defaultHead();
    for (int i = 0; i < levels; ++i) head.skin = subdivide(head.skin);
    auto rig = muscle::deriveRig(head.skin, muscle::findMouthLandmarks(head.skin));
    slot = std::make_unique<muscle::FaceModel>(std::move(head), std::move(rig));
  }
  return *slot;
}

// A speech-like frame: jaw, closure, protrusion, two lip muscles per side, the sphincter.
muscle::Controls frame() {
  muscle::Controls c{};
  using muscle::Control;
  c[static_cast<int>(Control::JawOpen)] = 0.35f;
  c[static_cast<int>(Control::LipClose)] = 0.2f;
  c[static_cast<int>(Control::LipProtrude)] = 0.6f;
  c[static_cast<int>(Control::LipRadial)] = 0.3f;
  c[static_cast<int>(Control::RisoriusL)] = 0.2f;
  c[static_cast<int>(Control::RisoriusR)] = 0.2f;
  c[static_cast<int>(Control::ZygomaticMajorL)] = 0.1f;
  c[static_cast<int>(Control::ZygomaticMajorR)] = 0.1f;
  return c;
}

void BM_MuscleDeform(benchmark::State& state) {
  const auto& m = model(static_cast<int>(state.range(0)));
  const auto controls = frame();
  std::vector<glm::vec3> out;
  for (auto _ : state) {
    m.deformSkin(controls, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["vertices"] = static_cast<double>(m.rest().skin.positions.size());
}
BENCHMARK(BM_MuscleDeform)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

// 52 dense blendshape deltas (random, as dense as a captured rig), all weights non-zero.
void BM_Blendshapes52(benchmark::State& state) {
  const auto& rest = model(static_cast<int>(state.range(0))).rest().skin.positions;
  const std::size_t n = rest.size();
  std::mt19937 random(1);
  std::normal_distribution<float> noise(0, 0.001f);
  std::vector<std::vector<glm::vec3>> deltas(52, std::vector<glm::vec3>(n));
  for (auto& d : deltas)
    for (auto& v : d) v = glm::vec3(noise(random), noise(random), noise(random));
  std::vector<float> weights(52, 0.3f);
  std::vector<glm::vec3> out(n);
  for (auto _ : state) {
    out = rest;
    for (std::size_t s = 0; s < deltas.size(); ++s) {
      const float w = weights[s];
      const glm::vec3* d = deltas[s].data();
      for (std::size_t i = 0; i < n; ++i) out[i] += w * d[i];
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["vertices"] = static_cast<double>(n);
}
BENCHMARK(BM_Blendshapes52)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
