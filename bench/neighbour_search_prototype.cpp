// A design experiment for issue 20 (docs/PERFORMANCE.md): in a dilute gas, is it cheaper to register
// each sphere in every cell its path will visit (a "corridor" per flight, renewed at a horizon) than
// to move it from cell to cell at every face crossing (cell transits, what src/md does)? And in a
// dense one, do neighbour lists with a skin (no transits, fewer candidates) beat the cells?
//
// Three small event-driven engines in one code base, at the same optimisation level and with the same
// event queue, pair prediction and cells, for elastic hard spheres (r = 1) in a periodic cube with
// no gravity:
//   transits  each sphere in one cell; an event at every face crossing, which scans only the 9 cells
//             that come into range and keeps the pair found so far (as src/md does);
//   corridor  each sphere registered in the cells its centre visits from its last prediction until
//             a horizon (a path of H radii) or its next collision; a prediction scans the cells next
//             to any of them; one renewal event at the horizon instead of the transits.
//   lists     neighbour lists (Donev, Torquato & Stillinger 2005): a sphere predicts against the
//             spheres whose skins of `s` overlap its own, and an exit from its skin renews them.
// Exactness of the corridor: two spheres touch with centres in adjacent cells, and at the later of
// their two registrations the earlier one's corridor already covers that moment, so the later scan
// finds the pair (the one thing to get right: after a collision both spheres forget every pair they
// had found, whoever's event it was). The program checks it: every engine must give the first 2000
// collisions of an engine that predicts against all spheres in all nearby periodic images.
//
//   granclock_neighbour_search_prototype [N] [phi] [collisions] [cell side] [horizon H ...] [/ skin ...]
// prints, per engine, collisions per second and events per collision (PROTOTYPE_DEBUG=1: also the
// closest pair at the end and the first collision that differs). Not a test: a measurement.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <queue>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr double kNever = 1e300;
constexpr double kSigma2 = 4.0;  // contact distance squared (r = 1)

struct Sphere {
  std::array<double, 3> x{}, v{};
  double t = 0;             // time of x (lazy updates)
  std::uint32_t count = 0;  // bumps when the velocity changes
};

struct Event {
  double t;
  std::uint32_t i;
  std::uint32_t stamp;
  bool operator>(const Event& o) const { return t > o.t || (t == o.t && i > o.i); }
};

struct Collision {
  double t;
  std::uint32_t i, j;
};

std::vector<Sphere> random_gas(int n, double phi, double& box, unsigned seed) {
  box = std::cbrt(n * 4.0 / 3.0 * M_PI / phi);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, box);
  std::normal_distribution<double> g(0, 1);
  std::vector<Sphere> s;
  while (static_cast<int>(s.size()) < n) {
    Sphere a;
    a.x = {u(rng), u(rng), u(rng)};
    bool ok = true;
    for (const auto& b : s) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = a.x[k] - b.x[k];
        d -= box * std::round(d / box);
        d2 += d * d;
      }
      if (d2 < kSigma2 * 1.0001) {
        ok = false;
        break;
      }
    }
    if (!ok) continue;
    a.v = {g(rng), g(rng), g(rng)};
    s.push_back(a);
  }
  return s;
}

// What both engines share: the spheres, the box, the cells' geometry, the queue, pair times.
class EngineBase {
 public:
  EngineBase(std::vector<Sphere> s, double box, double cell_side) : s_(std::move(s)), box_(box) {
    nc_ = std::max(3, static_cast<int>(std::floor(box / cell_side)));
    a_ = box / nc_;
    cells_.resize(static_cast<std::size_t>(nc_) * nc_ * nc_);
    stamp_.assign(s_.size(), 0);
    slot_.assign(s_.size(), 0);
  }
  std::vector<Collision> collisions;
  // The closest pair now (brute force): below 2 means a collision was missed.
  [[nodiscard]] double closest() const {
    double best = 1e300;
    for (std::uint32_t i = 0; i < s_.size(); ++i)
      for (std::uint32_t j = i + 1; j < s_.size(); ++j) {
        const auto p = at(i, now_), q = at(j, now_);
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
          double d = q[k] - p[k];
          d -= box_ * std::round(d / box_);
          d2 += d * d;
        }
        best = std::min(best, d2);
      }
    return std::sqrt(best);
  }
  std::uint64_t events = 0, pairs = 0, stale = 0, bookkeeping = 0;

 protected:
  [[nodiscard]] std::array<double, 3> at(std::uint32_t i, double t) const {
    const Sphere& a = s_[i];
    return {a.x[0] + a.v[0] * (t - a.t), a.x[1] + a.v[1] * (t - a.t), a.x[2] + a.v[2] * (t - a.t)};
  }
  // Time from now until i and j touch, or kNever: in the minimum image (what the cell engines need:
  // they re-examine a pair long before it could meet through another image), or, with `shift`, in
  // the image that many boxes further along each axis.
  [[nodiscard]] double pair_time(std::uint32_t i, std::uint32_t j, const std::array<int, 3>& shift = {}) const {
    const auto p = at(i, now_), q = at(j, now_);
    double r[3], w[3];
    for (int k = 0; k < 3; ++k) {
      r[k] = q[k] - p[k];
      r[k] -= box_ * (std::round(r[k] / box_) - shift[k]);
      w[k] = s_[j].v[k] - s_[i].v[k];
    }
    const double b = r[0] * w[0] + r[1] * w[1] + r[2] * w[2];
    if (b >= 0) return kNever;
    const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    const double c = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - kSigma2;
    const double disc = b * b - w2 * c;
    if (disc < 0) return kNever;
    return std::max(0.0, c / (-b + std::sqrt(disc)));
  }
  void collide(std::uint32_t i, std::uint32_t j) {
    for (auto k : {i, j}) {
      s_[k].x = at(k, now_);
      s_[k].t = now_;
    }
    double r[3], d2 = 0;
    for (int k = 0; k < 3; ++k) {
      r[k] = s_[j].x[k] - s_[i].x[k];
      r[k] -= box_ * std::round(r[k] / box_);
      d2 += r[k] * r[k];
    }
    if (std::abs(d2 - kSigma2) > 1e-6 && std::getenv("PROTOTYPE_DEBUG"))
      std::printf("  [collision of %u and %u at %.10g at distance %.9f]\n", i, j, now_, std::sqrt(d2));
    double dv = 0;
    for (int k = 0; k < 3; ++k) dv += (s_[j].v[k] - s_[i].v[k]) * r[k];
    dv /= d2;
    for (int k = 0; k < 3; ++k) {
      s_[i].v[k] += dv * r[k];
      s_[j].v[k] -= dv * r[k];
    }
    ++s_[i].count;
    ++s_[j].count;
    ++pairs;
    if (collisions.size() < 2000) collisions.push_back({now_, std::min(i, j), std::max(i, j)});
  }
  [[nodiscard]] std::size_t cell_index(std::array<int, 3> c) const {
    for (auto& k : c) k = ((k % nc_) + nc_) % nc_;
    return (static_cast<std::size_t>(c[2]) * nc_ + c[1]) * nc_ + c[0];
  }
  // Cell indices of a neighbourhood (27) or of the layer a face crossing brings into range (9).
  struct CellList {
    std::array<std::size_t, 27> cell{};
    int n = 0;
    [[nodiscard]] const std::size_t* begin() const { return cell.data(); }
    [[nodiscard]] const std::size_t* end() const { return cell.data() + n; }
  };
  [[nodiscard]] CellList neighbourhood(const std::array<int, 3>& c) const {
    CellList out;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) out.cell[out.n++] = cell_index({c[0] + dx, c[1] + dy, c[2] + dz});
    return out;
  }
  // Entering cell c across a face along `axis` in direction `dir`: the 9 cells one beyond it.
  [[nodiscard]] CellList entering(const std::array<int, 3>& c, int axis, int dir) const {
    CellList out;
    for (int p = -1; p <= 1; ++p)
      for (int q = -1; q <= 1; ++q) {
        std::array<int, 3> d = c;
        d[axis] += dir;
        d[(axis + 1) % 3] += p;
        d[(axis + 2) % 3] += q;
        out.cell[out.n++] = cell_index(d);
      }
    return out;
  }
  // The event loop: each valid event's sphere to `handle`, until max_pairs collisions.
  template <class Handle>
  void run_events(std::uint64_t max_pairs, Handle&& handle) {
    Event e{};
    while (pairs < max_pairs && pop(e)) {
      ++events;
      handle(e.i);
    }
  }
  // One sphere per cell slot (transits: its centre's cell; lists: its neighbour cell's centre).
  void file_in_cell(std::uint32_t i, const std::array<int, 3>& coord) {
    auto& c = cells_[cell_index(coord)];
    slot_[i] = static_cast<std::uint32_t>(c.size());
    c.push_back(i);
  }
  void unfile_from_cell(std::uint32_t i, const std::array<int, 3>& coord) {
    auto& c = cells_[cell_index(coord)];
    const std::uint32_t last = c.back();
    c[slot_[i]] = last;
    slot_[last] = slot_[i];
    c.pop_back();
  }
  void push(std::uint32_t i, double t) { queue_.push({t, i, ++stamp_[i]}); }
  // The next valid event (its sphere's latest), with now_ moved to it.
  bool pop(Event& e) {
    while (!queue_.empty()) {
      e = queue_.top();
      queue_.pop();
      if (e.stamp == stamp_[e.i]) {
        now_ = e.t;
        return true;
      }
    }
    return false;
  }

  std::vector<Sphere> s_;
  double box_, a_ = 1, now_ = 0;
  int nc_ = 3;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> slot_;  // each sphere's place in its cell (file_in_cell)
  std::vector<std::uint32_t> stamp_;
  std::priority_queue<Event, std::vector<Event>, std::greater<>> queue_;
};

// Per sphere: the earliest pair contact found since its last full prediction.
struct PairCache {
  double t = kNever;
  std::uint32_t partner = 0, partner_count = 0;
};

class TransitEngine : public EngineBase {
 public:
  TransitEngine(std::vector<Sphere> s, double box, double cell) : EngineBase(std::move(s), box, cell) {
    const auto n = static_cast<std::uint32_t>(s_.size());
    coord_.resize(n);
    pc_.resize(n);
    face_.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) coord_[i][k] = std::min(nc_ - 1, static_cast<int>(s_[i].x[k] / a_));
      insert(i);
    }
    for (std::uint32_t i = 0; i < n; ++i) predict(i);
  }
  void run(std::uint64_t max_pairs) {
    run_events(max_pairs, [&](std::uint32_t i) {
      PairCache& p = pc_[i];
      if (p.t <= face_[i].t) {
        if (s_[p.partner].count != p.partner_count) {
          ++stale;
          p = {};
          scan(i, neighbourhood(coord_[i]));
          schedule(i);
        } else {
          const std::uint32_t j = p.partner;
          collide(i, j);
          predict(i);
          predict(j);
        }
      } else {
        ++bookkeeping;
        transit(i);
      }
    });
  }

 private:
  struct Face {
    double t = kNever;
    int axis = 0, dir = 0;
  };
  void insert(std::uint32_t i) { file_in_cell(i, coord_[i]); }
  void remove(std::uint32_t i) { unfile_from_cell(i, coord_[i]); }
  void scan(std::uint32_t i, const CellList& cells) {
    PairCache& p = pc_[i];
    for (const std::size_t c : cells)
      for (const std::uint32_t j : cells_[c]) {
        if (j == i) continue;
        const double dt = pair_time(i, j);
        if (now_ + dt < p.t) p = {now_ + dt, j, s_[j].count};
      }
  }
  // The next face crossing of i's cell (the position is kept inside its cell's unwrapped frame).
  void find_face(std::uint32_t i) {
    Face f;
    const auto x = at(i, now_);
    for (int k = 0; k < 3; ++k) {
      const double u = s_[i].v[k];
      if (u == 0) continue;
      const double face = (coord_[i][k] + (u > 0 ? 1 : 0)) * a_;
      const double dt = std::max(0.0, (face - x[k]) / u);
      if (now_ + dt < f.t) f = {now_ + dt, k, u > 0 ? 1 : -1};
    }
    face_[i] = f;
  }
  void schedule(std::uint32_t i) { push(i, std::min(pc_[i].t, face_[i].t)); }
  void predict(std::uint32_t i) {
    pc_[i] = {};
    find_face(i);
    scan(i, neighbourhood(coord_[i]));
    schedule(i);
  }
  void transit(std::uint32_t i) {
    const Face f = face_[i];
    s_[i].x = at(i, now_);
    s_[i].t = now_;
    remove(i);
    std::array<int, 3> c = coord_[i];
    c[f.axis] += f.dir;
    if (c[f.axis] == nc_) {
      c[f.axis] = 0;
      s_[i].x[f.axis] -= box_;
    } else if (c[f.axis] < 0) {
      c[f.axis] = nc_ - 1;
      s_[i].x[f.axis] += box_;
    }
    coord_[i] = c;
    insert(i);
    find_face(i);
    if (pc_[i].t != kNever && s_[pc_[i].partner].count != pc_[i].partner_count) {
      pc_[i] = {};
      scan(i, neighbourhood(c));
    } else {
      scan(i, entering(c, f.axis, f.dir));  // only the layer that has come into range
    }
    schedule(i);
  }

  std::vector<std::array<int, 3>> coord_;
  std::vector<PairCache> pc_;
  std::vector<Face> face_;
};

// The reference: every sphere predicts against every other (no cells), for the exactness check.
class BruteEngine : public EngineBase {
 public:
  BruteEngine(std::vector<Sphere> s, double box) : EngineBase(std::move(s), box, box) {
    pc_.resize(s_.size());
    for (std::uint32_t i = 0; i < s_.size(); ++i) predict(i);
  }
  void run(std::uint64_t max_pairs) {
    run_events(max_pairs, [&](std::uint32_t i) {
      const PairCache p = pc_[i];
      if (s_[p.partner].count != p.partner_count) {
        ++stale;
        predict(i);
        return;
      }
      collide(i, p.partner);
      predict(i);
      predict(p.partner);
    });
  }

 private:
  void predict(std::uint32_t i) {
    PairCache& p = pc_[i];
    p = {};
    for (std::uint32_t j = 0; j < s_.size(); ++j) {
      if (j == i) continue;
      // Every nearby image: with no other event to re-examine the pair, a pair more than half a box
      // apart now may meet through an image that is not the nearest one now.
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c) {
            const double dt = pair_time(i, j, {a, b, c});
            if (now_ + dt < p.t) p = {now_ + dt, j, s_[j].count};
          }
    }
    push(i, p.t);
  }
  std::vector<PairCache> pc_;
};

class CorridorEngine : public EngineBase {
 public:
  CorridorEngine(std::vector<Sphere> s, double box, double cell, double horizon)
      : EngineBase(std::move(s), box, cell), horizon_(horizon) {
    const auto n = static_cast<std::uint32_t>(s_.size());
    reg_.resize(n);
    pc_.resize(n);
    end_.assign(n, 0);
    seen_.assign(n, 0);
    cell_seen_.assign(cells_.size(), 0);
    for (std::uint32_t i = 0; i < n; ++i) lay(i);
    for (std::uint32_t i = 0; i < n; ++i) {
      scan(i);
      schedule(i);
    }
  }
  void run(std::uint64_t max_pairs) {
    run_events(max_pairs, [&](std::uint32_t i) {
      PairCache& p = pc_[i];
      if (p.t <= end_[i]) {
        if (s_[p.partner].count != p.partner_count) {
          ++stale;
          p = {};
          scan(i);
          schedule(i);
        } else {
          const std::uint32_t j = p.partner;
          collide(i, j);
          pc_[i] = pc_[j] = {};  // their own trajectories have changed: nothing found before holds
          renew(i);
          renew(j);
        }
      } else {
        ++bookkeeping;
        renew(i);  // the pair found so far stays valid: the trajectory is unchanged
      }
    });
  }
  std::uint64_t registrations = 0;

 private:
  struct Entry {
    std::uint32_t sphere, reg;  // the registration's index in reg_[sphere]
  };
  struct Registration {
    std::uint32_t cell, slot;
    std::array<int, 3> coord;  // unwrapped along the path
    int axis;                  // the face crossed into it (-1: the first cell), along dir
    int dir;
  };
  // A new corridor from i's state now (the old one removed), and the pairs along it.
  void renew(std::uint32_t i) {
    unlay(i);
    lay(i);
    if (pc_[i].t != kNever && s_[pc_[i].partner].count != pc_[i].partner_count) pc_[i] = {};
    if (pc_[i].t < now_) pc_[i] = {};
    scan(i);
    schedule(i);
  }
  void unlay(std::uint32_t i) {
    for (const auto& r : reg_[i]) {
      auto& c = lists_[r.cell];
      const Entry last = c.back();
      c[r.slot] = last;
      reg_[last.sphere][last.reg].slot = r.slot;
      c.pop_back();
    }
    reg_[i].clear();
  }
  // Registers i in every cell its centre visits from now until the horizon (a straight line).
  void lay(std::uint32_t i) {
    if (lists_.empty()) lists_.resize(cells_.size());
    s_[i].x = at(i, now_);
    s_[i].t = now_;
    for (int k = 0; k < 3; ++k) s_[i].x[k] -= box_ * std::floor(s_[i].x[k] / box_);  // into the box
    const auto& x = s_[i].x;
    const auto& v = s_[i].v;
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double t_end = speed > 0 ? horizon_ / speed : kNever;
    std::array<int, 3> c{};
    std::array<double, 3> next{}, step{};
    for (int k = 0; k < 3; ++k) {
      c[k] = std::min(nc_ - 1, static_cast<int>(x[k] / a_));
      if (v[k] > 0) {
        next[k] = ((c[k] + 1) * a_ - x[k]) / v[k];
        step[k] = a_ / v[k];
      } else if (v[k] < 0) {
        next[k] = (c[k] * a_ - x[k]) / v[k];
        step[k] = -a_ / v[k];
      } else {
        next[k] = step[k] = kNever;
      }
    }
    int axis = -1, dir = 0;
    for (;;) {
      add(i, c, axis, dir);
      const int k = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
      if (next[k] > t_end) break;
      axis = k;
      dir = v[k] > 0 ? 1 : -1;
      c[k] += dir;
      next[k] += step[k];
    }
    end_[i] = now_ + t_end;
  }
  void add(std::uint32_t i, const std::array<int, 3>& c, int axis, int dir) {
    const std::size_t cell = cell_index(c);
    auto& l = lists_[cell];
    reg_[i].push_back({static_cast<std::uint32_t>(cell), static_cast<std::uint32_t>(l.size()), c, axis, dir});
    l.push_back({i, static_cast<std::uint32_t>(reg_[i].size() - 1)});
    ++registrations;
  }
  // The pairs of i with every sphere registered next to any cell of i's corridor: the first cell's
  // 27 neighbours, then the 9 that each face crossing brings into range (a cell met twice, on a
  // path longer than the box, is scanned once; a sphere met twice is examined once).
  void scan(std::uint32_t i) {
    ++generation_;
    seen_[i] = generation_;
    for (const auto& r : reg_[i])
      for (const std::size_t c : r.axis < 0 ? neighbourhood(r.coord) : entering(r.coord, r.axis, r.dir))
        scan_cell(i, c);
  }
  void scan_cell(std::uint32_t i, std::size_t n) {
    if (cell_seen_[n] == generation_) return;
    cell_seen_[n] = generation_;
    PairCache& p = pc_[i];
    for (const Entry& e : lists_[n]) {
      if (seen_[e.sphere] == generation_) continue;
      seen_[e.sphere] = generation_;
      const double dt = pair_time(i, e.sphere);
      if (now_ + dt < p.t) p = {now_ + dt, e.sphere, s_[e.sphere].count};
    }
  }
  void schedule(std::uint32_t i) { push(i, std::min(pc_[i].t, end_[i])); }

  double horizon_;
  std::vector<std::vector<Entry>> lists_;
  std::vector<std::vector<Registration>> reg_;
  std::vector<PairCache> pc_;
  std::vector<double> end_;
  std::vector<std::uint32_t> seen_, cell_seen_;
  std::uint32_t generation_ = 0;
};

// Neighbour lists (Donev, Torquato & Stillinger, J. Comput. Phys. 202, 737 (2005)): each sphere's
// centre stays within a distance `skin` of a fixed point, its neighbour-cell centre; two spheres
// are neighbours when those points are closer than 2 r + 2 skin, and a sphere predicts against its
// neighbours only. When its centre reaches the edge it gets a new neighbour cell at its position,
// and new neighbours, from cells of those fixed points (no transits at all).
class NeighbourListEngine : public EngineBase {
 public:
  NeighbourListEngine(std::vector<Sphere> s, double box, double skin)
      : EngineBase(std::move(s), box, 2.0 + 2.0 * skin), skin_(skin) {
    const auto n = static_cast<std::uint32_t>(s_.size());
    centre_.resize(n);
    coord_.resize(n);
    nbr_.resize(n);
    pc_.resize(n);
    exit_.assign(n, kNever);
    for (std::uint32_t i = 0; i < n; ++i) place(i);
    for (std::uint32_t i = 0; i < n; ++i) find_neighbours(i, false);
    for (std::uint32_t i = 0; i < n; ++i) predict(i);
  }
  void run(std::uint64_t max_pairs) {
    run_events(max_pairs, [&](std::uint32_t i) {
      const PairCache p = pc_[i];
      if (p.t <= exit_[i]) {
        if (s_[p.partner].count != p.partner_count) {
          ++stale;
          predict(i);
        } else {
          collide(i, p.partner);
          predict(i);
          predict(p.partner);
        }
      } else {
        ++bookkeeping;
        rebuild(i);
        predict(i);
      }
    });
  }
  std::uint64_t list_entries() const {
    std::uint64_t k = 0;
    for (const auto& l : nbr_) k += l.size();
    return k;
  }

 private:
  // The neighbour cell at i's position now, filed in the grid of neighbour-cell centres.
  void place(std::uint32_t i) {
    s_[i].x = at(i, now_);
    s_[i].t = now_;
    for (int k = 0; k < 3; ++k) s_[i].x[k] -= box_ * std::floor(s_[i].x[k] / box_);
    centre_[i] = s_[i].x;
    for (int k = 0; k < 3; ++k) coord_[i][k] = std::min(nc_ - 1, static_cast<int>(centre_[i][k] / a_));
    file_in_cell(i, coord_[i]);
  }
  void unplace(std::uint32_t i) { unfile_from_cell(i, coord_[i]); }
  // Every sphere whose neighbour cell overlaps i's (both lists get the pair when `both`).
  void find_neighbours(std::uint32_t i, bool both) {
    const double reach2 = (2.0 + 2.0 * skin_) * (2.0 + 2.0 * skin_);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          for (const std::uint32_t j : cells_[cell_index({coord_[i][0] + dx, coord_[i][1] + dy, coord_[i][2] + dz})]) {
            if (j == i) continue;
            double d2 = 0;
            for (int k = 0; k < 3; ++k) {
              double d = centre_[j][k] - centre_[i][k];
              d -= box_ * std::round(d / box_);
              d2 += d * d;
            }
            if (d2 >= reach2) continue;
            nbr_[i].push_back(j);
            if (both) nbr_[j].push_back(i);
          }
  }
  void rebuild(std::uint32_t i) {
    for (const std::uint32_t j : nbr_[i]) {
      auto& l = nbr_[j];
      l.erase(std::find(l.begin(), l.end(), i));
    }
    nbr_[i].clear();
    unplace(i);
    place(i);
    find_neighbours(i, true);
  }
  void predict(std::uint32_t i) {
    PairCache& p = pc_[i];
    p = {};
    for (const std::uint32_t j : nbr_[i]) {
      const double dt = pair_time(i, j);
      if (now_ + dt < p.t) p = {now_ + dt, j, s_[j].count};
    }
    // When the centre reaches distance `skin` from its neighbour cell's centre.
    const auto x = at(i, now_);
    const auto& v = s_[i].v;
    double d[3], a = 0, b = 0, c = -skin_ * skin_;
    for (int k = 0; k < 3; ++k) {
      d[k] = x[k] - centre_[i][k];
      d[k] -= box_ * std::round(d[k] / box_);
      a += v[k] * v[k];
      b += d[k] * v[k];
      c += d[k] * d[k];
    }
    exit_[i] = a > 0 ? now_ + std::max(0.0, (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a) : kNever;
    push(i, std::min(p.t, exit_[i]));
  }

  double skin_;
  std::vector<std::array<double, 3>> centre_;
  std::vector<std::array<int, 3>> coord_;
  std::vector<std::vector<std::uint32_t>> nbr_;
  std::vector<PairCache> pc_;
  std::vector<double> exit_;
};

template <class Engine>
void report(const char* name, Engine& e, std::uint64_t n_pairs, const std::vector<Collision>* ref) {
  const auto t0 = std::chrono::steady_clock::now();
  e.run(n_pairs);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t same = 0;
  if (ref) {
    while (same < std::min(ref->size(), e.collisions.size()) && (*ref)[same].i == e.collisions[same].i &&
           (*ref)[same].j == e.collisions[same].j &&
           std::abs((*ref)[same].t - e.collisions[same].t) < 1e-9 * (1 + (*ref)[same].t))
      ++same;
  }
  const auto pairs = static_cast<double>(e.pairs);
  std::printf("%-22s %.3g collisions/s  %.2f events per collision (%.2f bookkeeping, %.2f stale)", name, pairs / s,
              static_cast<double>(e.events) / pairs, static_cast<double>(e.bookkeeping) / pairs,
              static_cast<double>(e.stale) / pairs);
  if (ref) std::printf("  first %zu collisions as the all-pairs engine's", same);
  if (std::getenv("PROTOTYPE_DEBUG")) std::printf("  closest pair at the end %.6f", e.closest());
  if (ref && same < std::min(ref->size(), e.collisions.size()) && std::getenv("PROTOTYPE_DEBUG"))
    std::printf("\n  then (%u, %u) at %.17g against (%u, %u) at %.17g", e.collisions[same].i, e.collisions[same].j,
                e.collisions[same].t, (*ref)[same].i, (*ref)[same].j, (*ref)[same].t);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1600;
  const double phi = argc > 2 ? std::atof(argv[2]) : 0.0155;
  const auto pairs = static_cast<std::uint64_t>(argc > 3 ? std::atof(argv[3]) : 2e5);
  const double cell = argc > 4 ? std::atof(argv[4]) : 2.0;
  // Then corridor horizons H (radii of path), and after a "/" the neighbour lists' skins.
  std::vector<double> horizons, skins;
  bool after_slash = false;
  for (int k = 5; k < argc; ++k) {
    if (std::string(argv[k]) == "/") {
      after_slash = true;
      continue;
    }
    (after_slash ? skins : horizons).push_back(std::atof(argv[k]));
  }
  if (horizons.empty() && skins.empty()) horizons = {10, 20, 40, 80};
  double box = 0;
  const auto gas = random_gas(n, phi, box, 1);
  std::printf("N = %d, phi = %g (n = %.3g per r^3), box %.1f, %g collisions timed, cell side >= %g\n", n, phi,
              phi / (4.0 / 3.0 * M_PI), box, double(pairs), cell);
  BruteEngine ref(gas, box);
  ref.run(2000);
  for (const double c : {cell, 2 * cell, 4 * cell}) {
    TransitEngine t(gas, box, c);
    report(("transits, cell " + std::to_string(c).substr(0, 4)).c_str(), t, pairs, &ref.collisions);
  }
  for (const double h : horizons) {
    // Two spheres found by a corridor scan are at most 2 H + 4 cells apart: within half a box the
    // minimum image is the one they meet in.
    if (2 * h + 4 * (box / std::floor(box / cell)) > box / 2) {
      std::printf("corridor, H %-8g skipped: 2 H + 4 cells exceeds half the box (use more spheres)\n", h);
      continue;
    }
    CorridorEngine e(gas, box, cell, h);
    report(("corridor, H " + std::to_string(h).substr(0, 4)).c_str(), e, pairs, &ref.collisions);
  }
  for (const double skin : skins) {
    NeighbourListEngine e(gas, box, skin);
    const double per = static_cast<double>(e.list_entries()) / n;
    report(("neighbour lists, s " + std::to_string(skin).substr(0, 4)).c_str(), e, pairs, &ref.collisions);
    std::printf("  (%.1f neighbours per sphere at the start)\n", per);
  }
  return 0;
}
