// Full humanoid pose evaluation: one sampled primitive, the ten-layer throw-like expression of
// thesis figure 5-3 (fixtures/example_throw.h) and a rough-cut composite of twenty of them with
// layered mixes. Times sweep each clip's interval.
#include <benchmark/benchmark.h>

#include <vector>

#include "clip/composite.h"
#include "clip/keyframed_primitive.h"
#include "clip/mix.h"
#include "core/spherical_curve.h"
#include "fixtures/example_throw.h"
#include "skeleton/humanoid.h"

namespace {

void evaluate_poses(benchmark::State& state, const shaker::Clip& clip) {
  shaker::Pose pose;
  const shaker::TimeInterval iv = clip.interval();
  int i = 0;
  for (auto _ : state) {
    const double t = iv.start + iv.duration() * ((i++ % 997) / 996.0);
    clip.pose(t, pose);
    benchmark::DoNotOptimize(pose);
  }
  state.SetItemsProcessed(state.iterations());
}

const std::array<shaker::ClipPtr, 4>& bases() {
  static const auto b = shaker::make_example_throw_bases(shaker::humanoid());
  return b;
}

void BM_SampledPose(benchmark::State& state) { evaluate_poses(state, *bases()[0]); }
BENCHMARK(BM_SampledPose);

void BM_Expression10Pose(benchmark::State& state) {
  static const shaker::ClipPtr expr = shaker::make_example_throw(bases());
  evaluate_poses(state, *expr);
}
BENCHMARK(BM_Expression10Pose);

// Keys every 0.1 s on every bodypart over 1.6 s.
shaker::KeyframedCurves keyframes(std::vector<double>& times) {
  const shaker::CharacterModel& h = shaker::humanoid();
  shaker::KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  for (int i = 0; i <= 16; ++i) times.push_back(0.1 * i);
  for (int b = 0; b < h.bodypart_count(); ++b) {
    c.rotations[b].times = times;
    for (double t : times)
      c.rotations[b].values.push_back(shaker::quat_exp(
          shaker::Vec3(0.5 * std::sin(3 * t + b), 0.3 * std::cos(2 * t), 0.2 * std::sin(b * t))));
  }
  return c;
}

void BM_KeyframedPose(benchmark::State& state) {
  std::vector<double> times;
  const shaker::KeyframedPrimitive clip(shaker::humanoid(), keyframes(times));
  evaluate_poses(state, clip);
}
BENCHMARK(BM_KeyframedPose);

// The de Casteljau spherical Bezier the keyframed primitive used before (six slerps a joint),
// on the same keys, for comparison.
void BM_KeyframedPoseBezier(benchmark::State& state) {
  std::vector<double> times;
  const shaker::KeyframedCurves c = keyframes(times);
  const int n = shaker::humanoid().bodypart_count();
  std::vector<std::vector<shaker::SphericalSegment>> ctl(n);
  std::vector<std::vector<shaker::Quat>> keys(n);
  for (int b = 0; b < n; ++b)
    ctl[b] = shaker::spherical_controls(times, c.rotations[b].values, keys[b]);
  shaker::Pose pose;
  int i = 0;
  for (auto _ : state) {
    const double t = 1.6 * ((i++ % 997) / 996.0);
    const size_t s = std::min<size_t>(size_t(t / 0.1), 15);
    const double u = (t - times[s]) / 0.1;
    for (int b = 0; b < n; ++b)
      pose.rotations[b] =
          shaker::spherical_bezier(keys[b][s], ctl[b][s].a, ctl[b][s].b, keys[b][s + 1], u);
    benchmark::DoNotOptimize(pose);
  }
}
BENCHMARK(BM_KeyframedPoseBezier);

void BM_BuildExpression10(benchmark::State& state) {
  for (auto _ : state) {
    const shaker::ClipPtr expr = shaker::make_example_throw(bases());
    benchmark::DoNotOptimize(expr.get());
  }
}
BENCHMARK(BM_BuildExpression10);

// A rough-cut as a director builds it, one with_segment per action: 20 throw expressions one
// after another on the base, and every fourth a mix of the arms with the rough-cut beneath it
// layered on top (thesis 7.1.2).
shaker::CompositePtr rough_cut() {
  const shaker::CharacterModel& h = shaker::humanoid();
  const shaker::ClipPtr expr = shaker::make_example_throw(bases());
  const double d = expr->interval().duration();
  const shaker::GroupSet arms =
      shaker::group_bit(shaker::kGroupLeftArm) | shaker::group_bit(shaker::kGroupRightArm);
  shaker::CompositePtr c = shaker::make_composite(h);
  for (int i = 0; i < 20; ++i) {
    c = c->with_segment({expr, h.all_groups(), 0, std::nullopt, i * d});
    if (i % 4 != 3) continue;
    shaker::MixOptions o;
    o.below_first = c->top_levels();
    const shaker::ClipPtr mix = shaker::make_mix(c, bases()[1], shaker::uniform_weights(h, 0.5), o);
    c = c->with_segment(
        {mix, arms, c->next_free_level(arms), shaker::TimeInterval{(i - 0.5) * d, (i + 0.5) * d}});
  }
  return c;
}

void BM_CompositePose(benchmark::State& state) {
  static const shaker::CompositePtr c = rough_cut();
  evaluate_poses(state, *c);
}
BENCHMARK(BM_CompositePose);

void BM_BuildComposite(benchmark::State& state) {
  for (auto _ : state) {
    const shaker::CompositePtr c = rough_cut();
    benchmark::DoNotOptimize(c.get());
  }
}
BENCHMARK(BM_BuildComposite);

}  // namespace

BENCHMARK_MAIN();
