// Micro-benchmarks of the MD engine's hot paths: the pair contact-time equation, the floor/cell
// gap equation, and the event queue (tournament tree) in the pop-and-reschedule pattern of EDMD.
// Whole-engine throughput: `granclock bench` (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <random>
#include <type_traits>
#include <vector>

#include "md/Kinematics.hpp"
#include "md/PairScan.hpp"
#include "md/events/EventCalendar.hpp"
#include "md/events/EventTree.hpp"

namespace {

using namespace granclock::md;

struct RelativeStates {
  std::vector<double> r[3], v[3];
  explicit RelativeStates(std::size_t n) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> pos(-4.2, 4.2);  // neighbours in the 27 cells of side 2.1
    std::normal_distribution<double> vel(0.0, 1.4);
    for (int a = 0; a < 3; ++a) {
      r[a].resize(n);
      v[a].resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      double d2 = 0;
      do {
        for (int a = 0; a < 3; ++a) r[a][i] = pos(rng);
        d2 = r[0][i] * r[0][i] + r[1][i] * r[1][i] + r[2][i] * r[2][i];
      } while (d2 < 4.0);  // no overlaps
      for (int a = 0; a < 3; ++a) v[a][i] = vel(rng);
    }
  }
};

void BM_PairContactTime(benchmark::State& state) {
  const std::size_t n = 4096;
  RelativeStates s(n);
  std::size_t hits = 0;
  for (auto _ : state) {
    double best = kNever;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = pair_contact_time(s.r[0][i], s.r[1][i], s.r[2][i], s.v[0][i], s.v[1][i], s.v[2][i], 4.0);
      hits += t < kNever;
      best = t < best ? t : best;
    }
    benchmark::DoNotOptimize(best);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations() * n);
}
BENCHMARK(BM_PairContactTime);

// The engine's neighbour scan kernel on lists of `range(0)` candidates (a full prediction in the
// dense periodic case has about 20): the scalar loop and the AVX2 loop (same results).
struct CandidateLists {
  std::vector<Kinematics> kin;
  std::vector<std::uint32_t> cand;
  std::size_t lists, per_list;
  CandidateLists(std::size_t lists_, std::size_t per_list_) : lists(lists_), per_list(per_list_) {
    std::mt19937_64 rng(5);
    // Neighbours within the 27 cells of side sigma = 2 around the scanning sphere at the origin,
    // none overlapping it.
    std::uniform_real_distribution<double> pos(-4.0, 4.0), vel(-1.0, 1.0), age(0.0, 0.2);
    kin.resize(lists * (per_list + 1));
    for (std::size_t i = 0; i < kin.size(); ++i) {
      double x, y, z;
      do {
        x = pos(rng), y = pos(rng), z = pos(rng);
      } while (x * x + y * y + z * z < 4.0);
      const bool self = i % (per_list + 1) == per_list;
      kin[i] = self ? Kinematics{0, 0, 0, 1.0, vel(rng), vel(rng), vel(rng), 0.0}
                    : Kinematics{x, y, z, 1.0 - age(rng), vel(rng), vel(rng), vel(rng), 0.0};
    }
    cand.resize(kin.size());
    for (std::uint32_t j = 0; j < cand.size(); ++j) cand[j] = j;
  }
};

template <ScanKernel kKernel>
void BM_PairScan(benchmark::State& state) {
  if (kKernel > widest_scan_kernel()) {
    state.SkipWithError("this CPU lacks the instructions");
    return;
  }
  const auto per_list = static_cast<std::size_t>(state.range(0));
  const CandidateLists c(256, per_list);
  std::int64_t found = 0;
  for (auto _ : state) {
    for (std::size_t l = 0; l < c.lists; ++l) {
      const std::size_t first = l * (per_list + 1);
      const auto self = static_cast<std::uint32_t>(first + per_list);  // the last of each list scans the others
      PairScan s{c.kin[self], 1.0, 1.0, 4.0};
      if constexpr (kKernel == ScanKernel::Avx512) {
        s.best_j = scan_pairs_avx512(s, c.kin.data(), &c.cand[first], per_list, self).j;
      } else if constexpr (kKernel == ScanKernel::Avx2) {
        s.best_j = scan_pairs_avx2(s, c.kin.data(), &c.cand[first], per_list, self).j;
      } else {
        scan_pairs_scalar<0>(s, c.kin.data(), &c.cand[first], per_list, self);
      }
      found += s.best_j;
    }
  }
  benchmark::DoNotOptimize(found);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.lists * per_list));
}
BENCHMARK(BM_PairScan<ScanKernel::Scalar>)->Arg(4)->Arg(20)->Arg(60);
BENCHMARK(BM_PairScan<ScanKernel::Avx2>)->Arg(4)->Arg(20)->Arg(60);
BENCHMARK(BM_PairScan<ScanKernel::Avx512>)->Arg(4)->Arg(20)->Arg(60);

void BM_GapClosingTimeUnderGravity(benchmark::State& state) {
  const std::size_t n = 4096;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> gap(0.0, 2.0);
  std::normal_distribution<double> vel(0.0, 3.0);
  std::vector<double> d(n), u(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = gap(rng), u[i] = vel(rng);
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += gap_closing_time(d[i], u[i], -1.0);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_GapClosingTimeUnderGravity);

// EDMD's queue pattern: take the earliest event, schedule that leaf's next event a little later
// (exponential waiting times, one leaf per sphere). Both queues: the engine's calendar queue and
// the tournament tree it replaced.
template <class Queue>
void prepare(Queue& q, std::size_t n, std::mt19937_64& rng, std::exponential_distribution<double>& wait) {
  for (std::size_t i = 0; i < n; ++i) q.set(i, wait(rng));
  if constexpr (std::is_same_v<Queue, EventCalendar>) q.tune_from_keys(0.0);
}

template <class Queue>
void BM_QueuePopReschedule(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Queue q(n);
  std::mt19937_64 rng(3);
  std::exponential_distribution<double> wait(1.0);
  prepare(q, n, rng, wait);
  for (auto _ : state) {
    const std::uint32_t leaf = q.top();
    q.set(leaf, q.top_time() + wait(rng));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_QueuePopReschedule<EventCalendar>)->Arg(1600)->Arg(32000)->Arg(1 << 20);
BENCHMARK(BM_QueuePopReschedule<EventTree>)->Arg(1600)->Arg(32000)->Arg(1 << 20);

// A random leaf (a collision partner) rescheduled: the update does not start at the winner.
template <class Queue>
void BM_QueueRandomUpdate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Queue q(n);
  std::mt19937_64 rng(5);
  std::exponential_distribution<double> wait(1.0);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  double now = 0;
  prepare(q, n, rng, wait);
  for (auto _ : state) {
    now = q.top_time();
    q.set(pick(rng), now + wait(rng));
  }
  benchmark::DoNotOptimize(now);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_QueueRandomUpdate<EventCalendar>)->Arg(1600)->Arg(32000);
BENCHMARK(BM_QueueRandomUpdate<EventTree>)->Arg(1600)->Arg(32000);

}  // namespace

namespace {
// The random-number cost included in the queue benchmarks above (subtract it).
void BM_TreeBenchmarkRngBaseline(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::exponential_distribution<double> wait(1.0);
  std::uniform_int_distribution<std::size_t> pick(0, 1599);
  double s = 0;
  for (auto _ : state) s += wait(rng) + static_cast<double>(pick(rng));
  benchmark::DoNotOptimize(s);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TreeBenchmarkRngBaseline);
}  // namespace
