// md::Run (md/Run.hpp): the MD run loop as a library unit. Its samples, its observers' calls, and
// that a stop, a continuation and a resume from a checkpoint give the uninterrupted run bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "md/Run.hpp"

namespace granclock::md {
namespace {

Config small_run() {
  Config cfg;
  cfg.gas.N0 = 300;
  cfg.drive.v_prime = 0.8;  // hot enough that spheres cross the windows from the start
  cfg.run.t_end = 300;
  cfg.run.t_skip = 100;
  cfg.run.dt_sample = 10;
  cfg.run.seed = 11;
  cfg.md.rebase_interval = 16;
  cfg.md.checkpoint_every = 2;
  return cfg;
}

// Counts every hook, and keeps the state and record of one checkpoint.
struct Recorder final : RunObserver {
  int samples = 0, crossings = 0, checkpoints = 0, stops = 0, finishes = 0;
  std::int64_t last_k = -1;
  int keep_checkpoint = 0;  // which checkpoint to keep (1-based; 0: none)
  std::optional<EngineState> state;
  std::optional<RunRecord> record;

  void on_sample(const Run& run, std::int64_t k) override {
    EXPECT_EQ(k, last_k + 1);
    last_k = k;
    ++samples;
    EXPECT_EQ(static_cast<std::int64_t>(run.record().counts.size()), k + 1);
  }
  void on_crossing(const Run& /*run*/, const Crossing& /*c*/) override { ++crossings; }
  void on_checkpoint(const Run& run) override {
    if (++checkpoints == keep_checkpoint) {
      state = run.simulation().state();  // throws where the state is not complete
      record = run.record();
    }
  }
  void on_stop_requested(const Run& /*run*/) override { ++stops; }
  void on_finish(const Run& /*run*/) override { ++finishes; }
};

void expect_same_record(const RunRecord& a, const RunRecord& b) {
  ASSERT_EQ(a.counts.size(), b.counts.size());
  EXPECT_EQ(a.counts.t, b.counts.t);
  EXPECT_EQ(a.counts.Nl, b.counts.Nl);
  EXPECT_EQ(a.counts.Nh, b.counts.Nh);
  for (std::size_t i = 0; i < a.counts.size(); ++i)
    for (std::size_t c = 0; c < a.counts.T[i].size(); ++c)
      EXPECT_TRUE(a.counts.T[i][c] == b.counts.T[i][c] ||
                  (std::isnan(a.counts.T[i][c]) && std::isnan(b.counts.T[i][c])));
  EXPECT_EQ(a.crossings.n, b.crossings.n);
  EXPECT_EQ(a.profiles.count, b.profiles.count);
  EXPECT_EQ(a.profiles.mv2, b.profiles.mv2);
  EXPECT_EQ(a.profiles.samples, b.profiles.samples);
}

TEST(MdRun, SamplesEveryDtAndCallsEachObserverHook) {
  const Config cfg = small_run();
  md::Run run(cfg);
  Recorder rec;
  run.add_observer(rec);
  ASSERT_EQ(run.run(), RunEnd::Finished);
  EXPECT_TRUE(run.finished());
  const auto& counts = run.record().counts;
  ASSERT_EQ(counts.size(), 31U);  // k = 0 .. 30
  for (std::size_t k = 0; k < counts.size(); ++k) {
    EXPECT_DOUBLE_EQ(counts.t[k], 10.0 * static_cast<double>(k));
    EXPECT_DOUBLE_EQ(counts.total(k), 300.0);  // spheres are neither made nor lost
  }
  EXPECT_EQ(rec.samples, 31);
  EXPECT_EQ(rec.finishes, 1);
  EXPECT_EQ(rec.stops, 0);
  EXPECT_GT(rec.crossings, 10);
  EXPECT_EQ(static_cast<std::uint64_t>(rec.crossings),
            run.record().crossings.total(0) + run.record().crossings.total(1));
  // 300 / 16 = 18 re-basings of the origin, a checkpoint every second one.
  EXPECT_EQ(rec.checkpoints, static_cast<int>(run.simulation().stats().rebases / 2));
  EXPECT_EQ(run.record().profiles.samples, 21U);  // t = 100 .. 300
}

TEST(MdRun, AStoppedRunContinuedIsTheUninterruptedRun) {
  const Config cfg = small_run();
  md::Run whole(cfg);
  ASSERT_EQ(whole.run(), RunEnd::Finished);

  md::Run parts(cfg);
  Recorder rec;
  parts.add_observer(rec);
  int polls = 0;
  parts.set_stop_request([&] { return ++polls > 3; });  // asked for early, from then on
  ASSERT_EQ(parts.run(), RunEnd::Stopped);
  EXPECT_EQ(rec.stops, 1);
  EXPECT_GE(rec.checkpoints, 1);
  EXPECT_FALSE(parts.finished());
  EXPECT_NO_THROW((void)parts.simulation().state());  // stopped at a re-basing
  const double t_stop = parts.simulation().time();
  EXPECT_LT(t_stop, cfg.run.t_end);
  parts.set_stop_request({});
  ASSERT_EQ(parts.run(), RunEnd::Finished);
  EXPECT_GT(parts.simulation().time(), t_stop);
  expect_same_record(whole.record(), parts.record());
  EXPECT_EQ(whole.simulation().stats().pairs(), parts.simulation().stats().pairs());
}

TEST(MdRun, AResumeFromACheckpointIsTheUninterruptedRun) {
  const Config cfg = small_run();
  md::Run whole(cfg);
  Recorder rec;
  rec.keep_checkpoint = 3;
  whole.add_observer(rec);
  ASSERT_EQ(whole.run(), RunEnd::Finished);
  ASSERT_TRUE(rec.state.has_value());
  EXPECT_LT(rec.record->counts.size(), whole.record().counts.size());

  md::Run resumed(cfg, *rec.state, *rec.record, 0.0);
  ASSERT_EQ(resumed.run(), RunEnd::Finished);
  expect_same_record(whole.record(), resumed.record());
  EXPECT_EQ(whole.simulation().stats().pairs(), resumed.simulation().stats().pairs());
  EXPECT_EQ(whole.simulation().stats().total(), resumed.simulation().stats().total());
}

TEST(MdRun, RefusesAConfigurationTheMdCannotRun) {
  Config cfg = small_run();
  cfg.cell.window_H = 1.0;  // a slot narrower than a sphere
  EXPECT_THROW(md::Run{cfg}, std::invalid_argument);
}

}  // namespace
}  // namespace granclock::md
