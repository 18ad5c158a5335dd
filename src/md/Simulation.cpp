#include "md/Simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "md/PairScan.hpp"
#include "md/cells/GridPlan.hpp"

namespace granclock::md {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::None:
      return "none";
    case EventKind::Pair:
      return "pair";
    case EventKind::Boundary:
      return "boundary";
    case EventKind::CellTransit:
      return "cell_transit";
    case EventKind::Stale:
      return "stale";
    case EventKind::System:
      return "system";
    case EventKind::Count:
      break;
  }
  return "?";
}

std::uint64_t EventStats::total() const {
  std::uint64_t s = 0;
  for (int k = 0; k < static_cast<int>(EventKind::Count); ++k)
    if (k != static_cast<int>(EventKind::System)) s += events[k];
  return s;
}

namespace {
inline double& coord_ref(Kinematics& k, int a) {
  return a == 0 ? k.x : a == 1 ? k.y : k.z;
}
inline double coord_of(const Kinematics& k, int a) {
  return a == 0 ? k.x : a == 1 ? k.y : k.z;
}
inline double vel_of(const Kinematics& k, int a) {
  return a == 0 ? k.vx : a == 1 ? k.vy : k.vz;
}
}  // namespace

Simulation::Simulation(SimulationSetup setup, const std::vector<SphereInit>& spheres) : setup_(std::move(setup)) {
  allocate(spheres);
  for (std::uint32_t i = 0; i < spheres.size(); ++i) id_[i] = i;
  start();
  push_system(setup_.rebase_interval, SystemEventKind::Rebase);
  queue_.tune_from_keys(now_);  // bucket width from the first predictions; re-tuned at each re-basing
}

Simulation::Simulation(SimulationSetup setup, const EngineState& state) : setup_(std::move(setup)) {
  const std::size_t n = state.spheres.size();
  if (state.id.size() != n || state.count.size() != n || state.last_contact.size() != n)
    throw std::invalid_argument("MD: inconsistent engine state (array sizes differ)");
  allocate(state.spheres);
  id_ = state.id;
  count_ = state.count;
  last_contact_ = state.last_contact;
  if (!(state.now >= 0.0 && state.now <= setup_.rebase_interval))
    throw std::invalid_argument("MD: engine state with a local time outside [0, md.rebase_interval]");
  epoch_ = state.epoch;
  now_ = state.now;
  for (auto& k : kin_) k.t = now_;
  processed_ = state.processed;
  processed_at_rebase_ = state.processed_at_rebase;
  processed_at_sync_ = state.processed_at_sync;
  stats_ = state.stats;
  start();
  push_system(setup_.rebase_interval, SystemEventKind::Rebase);  // the origin's re-basing (local time)
  queue_.tune_from_keys(now_);
}

void Simulation::allocate(const std::vector<SphereInit>& spheres) {
  const std::size_t n = spheres.size();
  if (n == 0) throw std::invalid_argument("MD: no spheres");
  if (n >= (std::size_t{1} << 31)) throw std::invalid_argument("MD: too many spheres");
  const double sigma = 2.0 * setup_.radius;
  sigma2_ = sigma * sigma;
  if (setup_.compartments < 1 || setup_.compartments > 65535)
    throw std::invalid_argument("MD: the number of compartments must lie in [1, 65535]");
  grid_ = CellGrid(setup_.extent, setup_.periodic, std::max(sigma, setup_.min_cell), n, {}, setup_.compartments);
  compartment_.assign(n, 0);
  compartment_count_.assign(2 * static_cast<std::size_t>(setup_.compartments), 0);
  self_window_ = setup_.compartments == 1 && setup_.periodic[0] && !setup_.container.partitions().empty();
  tabulate_compartments();
  kin_.resize(n);
  mass_.resize(n);
  species_.resize(n);
  id_.resize(n);
  count_.assign(n, 0);
  last_contact_.assign(n, -kNever);
  pred_.assign(n, Prediction{});
  filing_ = BoundaryFiling(grid_, setup_.container, setup_.radius);
  scan_kernel_ = std::min(setup_.scan_kernel, widest_scan_kernel());
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = spheres[i];
    kin_[i] = Kinematics{s.x, s.y, s.z, 0.0, s.vx, s.vy, s.vz, 0.0};
    mass_[i] = s.mass;
    species_[i] = static_cast<std::uint8_t>(s.species);
  }
  system_leaf_ = static_cast<std::uint32_t>(n);
}

// Everything that follows from the spheres' state alone, so that a run continued from a
// checkpoint (EngineState) and the run that went on are the same bit for bit: cells from the
// positions, renumbering by cell, every event predicted from scratch, the next re-basing.
void Simulation::start() {
  const std::size_t n = kin_.size();
  plan_grid();
  grid_.clear();
  for (std::uint32_t i = 0; i < n; ++i) grid_.insert(i, grid_.locate(kin_[i].x, kin_[i].y, kin_[i].z));
  for (auto& p : pred_) p = Prediction{};
  queue_.reset(n + 1);
  reorder_by_cell();
  count_compartments();
  for (std::uint32_t i = 0; i < n; ++i) predict(i);
  queue_.set(system_leaf_, system_.empty() ? kNever : system_.top().t);  // pending system events stay
  at_rebase_ = true;
}

EngineState Simulation::state() const {
  if (!at_rebase_)
    throw std::logic_error("MD: the engine state is defined at a re-basing only (see Simulation::state)");
  EngineState st;
  st.epoch = epoch_;
  st.now = now_;
  st.processed = processed_;
  st.processed_at_rebase = processed_at_rebase_;
  st.processed_at_sync = processed_at_sync_;
  st.stats = stats_;
  const std::size_t n = kin_.size();
  st.spheres.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Kinematics& k = kin_[i];
    st.spheres[i] = SphereInit{k.x, k.y, k.z, k.vx, k.vy, k.vz, mass_[i], species_[i]};
  }
  st.id = id_;
  st.count = count_;
  st.last_contact = last_contact_;
  return st;
}

void Simulation::tabulate_compartments() {
  const std::size_t planes = grid_.planes();
  plane_offset_.assign(planes, 0);
  std::vector<int> width(planes, 0);  // x cells of each plane
  for (int l = 0; l < grid_.cells(2); ++l) width[static_cast<std::size_t>(grid_.plane_of(l))] = grid_.cells_in(0, l);
  compartment_of_x_.clear();
  for (std::size_t p = 0; p < planes; ++p) {
    plane_offset_[p] = compartment_of_x_.size();
    const int per = width[p] / setup_.compartments;  // whole cells per compartment (the grid is aligned)
    for (int c = 0; c < width[p]; ++c) compartment_of_x_.push_back(static_cast<std::uint16_t>(c / per));
  }
}

// From the cells (derived state, so a run continued from a re-basing counts as the one that went on).
void Simulation::count_compartments() {
  std::fill(compartment_count_.begin(), compartment_count_.end(), 0U);
  for (std::uint32_t i = 0; i < kin_.size(); ++i) {
    const int c = compartment_of_cell(grid_.coord(i));
    compartment_[i] = static_cast<std::uint16_t>(c);
    ++compartment_count_[2 * static_cast<std::size_t>(c) + species_[i]];
  }
}

void Simulation::move_compartment(std::uint32_t i, int to) {
  const int from = compartment_[i];
  --compartment_count_[2 * static_cast<std::size_t>(from) + species_[i]];
  ++compartment_count_[2 * static_cast<std::size_t>(to) + species_[i]];
  compartment_[i] = static_cast<std::uint16_t>(to);
  if (crossing_observer_) {
    const Kinematics& k = kin_[i];  // at now_: the transit has just advanced it
    crossing_observer_(Crossing{time(), i, species_[i], from, to, k.x, k.y, k.z});
  }
}

void Simulation::push_system(double t, SystemEventKind kind) {
  system_.push(SystemEvent{t, system_seq_++, kind});
  queue_.set(system_leaf_, system_.top().t);
}

void Simulation::advance(std::uint32_t i) {
  Kinematics& k = kin_[i];
  const double dt = now_ - k.t;
  if (dt != 0.0) free_flight(k, dt, setup_.g);
  k.t = now_;
}

Kinematics Simulation::state(std::uint32_t i) const {
  Kinematics k = kin_[i];
  const double dt = now_ - k.t;
  if (dt != 0.0) free_flight(k, dt, setup_.g);
  k.t = now_;
  return k;
}

// Earliest contact of sphere i (at now_) with the spheres of the given cells, folded into its pair
// cache. Contacts are computed without any time limit, so the cache is the minimum over every
// pair examined since i's last full prediction (what transit() relies on). Minimum images are
// needed only along a periodic axis on which the cells named wrap (or which has so few cells that
// any two are close, CellGrid::CellSet): otherwise the neighbours lie within a few cells, less
// than half the box.
void Simulation::scan_cells(std::uint32_t i, const std::uint32_t* cells, CellGrid::CellSet set) {
  const std::size_t m = gather_candidates(cells, set.n);
  with_scan_images(set.images, [&]<int kImages>() { scan_candidates<kImages>(i, m); });
}

std::size_t Simulation::gather_candidates(const std::uint32_t* cells, int nc) {
  const std::size_t bound = grid_.gather_bound(nc);
  if (scan_buffer_.size() < bound) scan_buffer_.resize(bound);
  return grid_.gather(cells, nc, scan_buffer_.data());
}

// kImages: bit a set = minimum-image correction along axis a (periodic axes); the corrections
// of the other axes are left out (on a bounded axis they add 0). Without images the vector loops
// run where the CPU has them: the same result as the scalar loop, bit for bit (PairScan.hpp).
template <int kImages>
void Simulation::scan_candidates(std::uint32_t i, std::size_t m) {
  PairScan scan{kin_[i], now_, setup_.g, sigma2_};
  if constexpr (kImages != 0) {
    scan.Lx = grid_.extent(0), scan.Ly = grid_.extent(1), scan.Lz = grid_.extent(2);
    scan.hx = 0.5 * scan.Lx, scan.hy = 0.5 * scan.Ly, scan.hz = 0.5 * scan.Lz;
  }
  Prediction& pc = pred_[i];
  scan.best_dt = pc.pair_t - now_;
  scan.inv_best = 1.0 / scan.best_dt;  // 0 when there is no contact yet
  const std::uint32_t* const candidates = scan_buffer_.data();
  if (scan_kernel_ == ScanKernel::Avx512 && m > 0) {
    const PairBest best = scan_pairs_avx512(scan, kin_.data(), candidates, m, i, kImages);
    scan.best_dt = best.dt, scan.inv_best = best.inv, scan.best_j = best.j;
  } else if (kImages == 0 && scan_kernel_ == ScanKernel::Avx2 && m >= 4) {  // at least one group of four
    const PairBest best = scan_pairs_avx2(scan, kin_.data(), candidates, m, i);
    scan.best_dt = best.dt, scan.inv_best = best.inv, scan.best_j = best.j;
  } else {
    scan_pairs_scalar<kImages>(scan, kin_.data(), candidates, m, i);
  }
  if (scan.best_j >= 0) {
    pc.pair_t = now_ + scan.best_dt;
    pc.partner = static_cast<std::uint32_t>(scan.best_j);
    pc.partner_count = count_[pc.partner];
  }
}

void Simulation::predict(std::uint32_t i) {
  predict_boundaries_and_faces(i);
  std::uint32_t cells[CellGrid::kMaxCells];
  scan_cells(i, cells, grid_.neighbourhood(grid_.coord(i), cells));
  schedule(i);
}

// predict() up to its pair scan: the state at now_, the boundary cache and the face crossings;
// the pair cache emptied.
void Simulation::predict_boundaries_and_faces(std::uint32_t i) {
  advance(i);
  pred_[i].wall_t = kNever;
  find_boundaries(i, 0);
  find_boundaries(i, 1);
  find_boundaries(i, 2);
  find_face<0>(i);
  find_face<1>(i);
  find_face<2>(i);
  pred_[i].pair_t = kNever;
}

// predict(i), then predict(j). Two spheres that have just collided mostly share a cell, and then
// their neighbourhoods are the same cells: one gather serves both scans (the same candidates in
// the same order, so the same predictions).
void Simulation::predict_pair(std::uint32_t i, std::uint32_t j) {
  if (grid_.cell_of(i) != grid_.cell_of(j)) {
    predict(i);
    predict(j);
    return;
  }
  predict_boundaries_and_faces(i);
  predict_boundaries_and_faces(j);
  std::uint32_t cells[CellGrid::kMaxCells];
  const CellGrid::CellSet set = grid_.neighbourhood(grid_.coord(i), cells);
  const std::size_t m = gather_candidates(cells, set.n);
  with_scan_images(set.images, [&]<int kImages>() {
    scan_candidates<kImages>(i, m);
    scan_candidates<kImages>(j, m);
  });
  schedule(i);
  schedule(j);
}

// The next crossing of a face of sphere i's cell along one axis, from its state now, into its
// Prediction (face_t, face_dir). Between two changes of velocity a crossing along one axis leaves the crossing
// times of the other two unchanged (the motions along the axes are independent and the cell
// coordinates of the other axes stay), so a transit recomputes only its own axis.
template <int axis>
void Simulation::find_face(std::uint32_t i) {
  const Kinematics& k = kin_[i];
  const double g = setup_.g;
  const double q = axis == 0 ? k.x : axis == 1 ? k.y : k.z;
  const double u = axis == 0 ? k.vx : axis == 1 ? k.vy : k.vz;
  const CellGrid::Faces f = grid_.faces_of(axis, i);
  const double lo = f.lo, hi = f.hi;
  double dt = kNever;
  int dir = 0;
  if (axis < 2 || g == 0.0) {
    // Uniform motion: only the face ahead can be reached, at gap / |u|; a face that cannot be
    // crossed (the outer cell of a bounded axis: a wall is there) gives no transit.
    dir = u > 0.0 ? 1 : -1;
    if (u != 0.0 && (u > 0.0 ? f.up : f.down)) {
      dt = ((u > 0.0 ? hi : lo) - q) / u;  // >= 0 up to round-off
      dt = dt > 0.0 ? dt : 0.0;            // round-off past the face: cross now
    }
  } else {
    // z under gravity: a sphere moving up reaches the upper face, if at all, before its apex,
    // hence before it could fall back through the lower one: the lower face is solved for only
    // when the upper one is not reached (same result as the minimum of both, one square root less).
    if (f.up && (u > 0.0 || g < 0.0)) {
      dt = gap_closing_time(hi - q, -u, g);
      dir = +1;
    }
    if ((dt == kNever || g < 0.0) && f.down) {  // g < 0: both faces, the earlier wins
      const double dt_down = gap_closing_time(q - lo, u, -g);
      if (dt_down < dt) {
        dt = dt_down;
        dir = -1;
      }
    }
  }
  Prediction& p = pred_[i];
  p.face_t[axis] = now_ + dt;  // dt >= 0: never in the past
  p.face_dir[axis] = static_cast<std::int8_t>(dir);
}

// The sphere's next event: the earliest of its cached face crossings, boundary and pair contacts.
void Simulation::schedule(std::uint32_t i) {
  Prediction& p = pred_[i];
  int axis = p.face_t[1] < p.face_t[0] ? 1 : 0;
  axis = p.face_t[2] < p.face_t[axis] ? 2 : axis;
  double best_t = p.face_t[axis];
  EventKind kind = best_t == kNever ? EventKind::None : EventKind::CellTransit;
  if (p.wall_t < best_t) {
    best_t = p.wall_t;
    kind = EventKind::Boundary;
  }
  if (p.pair_t < best_t) {
    best_t = p.pair_t;
    kind = EventKind::Pair;
  }
  p.next = kind;
  p.next_axis = static_cast<std::uint8_t>(axis);
  queue_.set(i, best_t);
}

// Contacts of sphere i (at now_) with the boundaries filed under its layer along one axis, folded
// into its boundary cache (the minimum over every boundary examined since its last full
// prediction, as for pairs). A boundary can only be touched from the layers of its contact range,
// so after a transit along an axis only the new layer of that axis needs examining.
void Simulation::find_boundaries(std::uint32_t i, int axis) {
  const auto layer = static_cast<std::size_t>(grid_.coord(i)[axis]);
  for (const std::uint16_t b : filing_.at(axis, static_cast<std::size_t>(grid_.plane_of_sphere(i)), layer)) {
    const double dt = setup_.container.contact_time(b, kin_[i], setup_.radius, setup_.g);
    if (now_ + dt < pred_[i].wall_t) {
      pred_[i].wall_t = now_ + dt;
      pred_[i].wall_id = b;
    }
  }
}

// The grid for the spheres' current heights: on a non-periodic z with grading on, the layer plan
// of GridPlan.hpp (a deterministic function of the state, so a run continued from a re-basing
// gets the same grid); a uniform grid otherwise. Rebuilt only when the plan or the covered height
// changes.
void Simulation::plan_grid() {
  if (setup_.periodic[2]) return;
  const double cell = std::max(2.0 * setup_.radius, setup_.min_cell);
  std::array<double, 3> extent = setup_.extent;
  extent[2] = covered_height(cell);
  std::vector<int> plan;
  if (setup_.graded_grid) {
    GridPlanShape shape;
    shape.area = extent[0] * extent[1];
    const double layers = std::max(1.0, std::floor(extent[2] / cell));  // CellGrid's base layers
    shape.base_height = std::max(cell, extent[2] / layers);
    shape.base_layers = static_cast<int>(layers);
    shape.sigma = 2.0 * setup_.radius;
    shape.max_factor = setup_.max_cell_factor;
    shape.compartments = setup_.compartments;
    const double width = extent[0] / setup_.compartments;
    std::vector<double> heights(kin_.size());
    std::vector<int> compartment(kin_.size());
    for (std::size_t i = 0; i < kin_.size(); ++i) {
      heights[i] = kin_[i].z;
      compartment[i] = std::clamp(static_cast<int>(std::floor(kin_[i].x / width)), 0, setup_.compartments - 1);
    }
    plan = plan_layers(heights, shape, compartment);
  }
  if (plan == grid_plan_ && extent[2] == grid_.extent(2)) return;
  grid_ = CellGrid(extent, setup_.periodic, cell, kin_.size(), plan, setup_.compartments);
  grid_plan_ = std::move(plan);
  filing_ = BoundaryFiling(grid_, setup_.container, setup_.radius);
  tabulate_compartments();
}

// setup_.extent[2], or (grid_covers_gas) up to the highest sphere, in steps of the thickest layer.
double Simulation::covered_height(double cell) const {
  const double fixed = setup_.extent[2];
  if (!setup_.grid_covers_gas) return fixed;
  double top = 0.0;
  for (const Kinematics& k : kin_) top = std::max(top, k.z);
  const double step = 16.0 * cell;
  // At most 16384 base layers: a sphere flung higher shares the top block's wrapped cells (exact,
  // only slower), and the plan's tables stay small.
  const double most = std::max(fixed, 16384.0 * cell);
  return std::min(most, std::max(fixed, step * std::ceil((top + cell) / step)));
}

// Pairs only, from scratch (the sphere's trajectory is unchanged; it is at now_).
void Simulation::rescan_pairs(std::uint32_t i) {
  pred_[i].pair_t = kNever;
  std::uint32_t cells[CellGrid::kMaxCells];
  scan_cells(i, cells, grid_.neighbourhood(grid_.coord(i), cells));
  schedule(i);
}

void Simulation::collide_pair(std::uint32_t i, std::uint32_t j) {
  advance(i);
  advance(j);
  Kinematics& a = kin_[i];
  Kinematics& b = kin_[j];
  double r[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic(d)) {
      const double L = grid_.extent(d);
      if (r[d] > 0.5 * L) {
        r[d] -= L;
      } else if (r[d] < -0.5 * L) {
        r[d] += L;
      }
    }
  }
  const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double n[3] = {r[0] / dist, r[1] / dist, r[2] / dist};
  const bool tc = setup_.pair_rule.tc_fires(now_, last_contact_[i], last_contact_[j]);
  double vi[3] = {a.vx, a.vy, a.vz}, vj[3] = {b.vx, b.vy, b.vz};
  const PairImpulse p = collide_spheres(setup_.pair_rule.restitution(tc), mass_[i], mass_[j], n, vi, vj);
  a.vx = vi[0], a.vy = vi[1], a.vz = vi[2];
  b.vx = vj[0], b.vy = vj[1], b.vz = vj[2];
  ++count_[i];
  ++count_[j];
  last_contact_[i] = last_contact_[j] = now_;
  ++stats_.events[static_cast<int>(EventKind::Pair)];
  if (tc) ++stats_.tc_fired;
  stats_.virial += -p.impulse * dist;
  stats_.pair_energy_loss += p.energy_loss;
  predict_pair(i, j);
  notify({EventKind::Pair, time(), i, j, BoundaryCategory::Floor, tc});
}

void Simulation::transit(std::uint32_t i, int axis, int dir) {
  advance(i);
  const std::array<int, 3> from = grid_.coord(i);
  std::array<int, 3> c = from;
  c[axis] += dir;
  bool wrapped = false;
  if (grid_.periodic(axis)) {
    const int n = axis == 2 ? grid_.cells(2) : grid_.cells_in(axis, c[2]);
    const double L = grid_.extent(axis);
    if (c[axis] >= n) {
      c[axis] = 0;
      coord_ref(kin_[i], axis) -= L;
      wrapped = true;
    } else if (c[axis] < 0) {
      c[axis] = n - 1;
      coord_ref(kin_[i], axis) += L;
      wrapped = true;
    }
  }
  // Into a layer of another plane (graded grid): x and y are cut differently there.
  const bool new_plane = axis == 2 && grid_.plane_of(c[2]) != grid_.plane_of_sphere(i);
  if (new_plane) {
    c[0] = grid_.coordinate(0, kin_[i].x, c[2]);
    c[1] = grid_.coordinate(1, kin_[i].y, c[2]);
  }
  grid_.remove(i);
  grid_.insert(i, c);
  ++stats_.events[static_cast<int>(EventKind::CellTransit)];
  if (setup_.compartments > 1 && (axis == 0 || new_plane)) {  // compartment boundaries are x faces of every plane
    const int comp = compartment_of_cell(c);
    if (comp != compartment_[i]) move_compartment(i, comp);
  } else if (wrapped && axis == 0 && self_window_) [[unlikely]] {
    move_compartment(i, 0);  // a ring of one: the window opens onto the compartment itself
  }
  find_boundaries(i, axis);
  // The trajectory is unchanged: events of others that name i stay valid, and so do i's wall and
  // pair caches if its cached partner has not moved on. Then only the cells that have just come
  // into range need scanning (9 cells instead of 27 in a regular stretch of the grid).
  if (axis == 0) {
    find_face<0>(i);
  } else if (axis == 1) {
    find_face<1>(i);
  } else {
    find_face<2>(i);
  }
  if (new_plane) {
    find_boundaries(i, 0);
    find_boundaries(i, 1);
    find_face<0>(i);
    find_face<1>(i);
  }
  const Prediction& pc = pred_[i];
  if (pc.pair_t != kNever && count_[pc.partner] != pc.partner_count) {
    rescan_pairs(i);
    return;
  }
  std::uint32_t cells[CellGrid::kMaxCells];
  scan_cells(i, cells, grid_.entering(from, c, axis, dir, cells));
  schedule(i);
}

void Simulation::process(std::uint32_t i) {
  const Prediction& p = pred_[i];  // as schedule() left it: only i's own events change it
  switch (p.next) {
    case EventKind::Pair:
      if (count_[p.partner] != p.partner_count) {  // the partner moved on: re-predict only
        ++stats_.events[static_cast<int>(EventKind::Stale)];
        // i's own trajectory is unchanged, so its boundary and transit caches hold.
        advance(i);
        rescan_pairs(i);
        return;
      }
      collide_pair(i, p.partner);
      return;
    case EventKind::Boundary: {
      advance(i);
      const bool tc =
          setup_.pair_rule.tc_fires_at_wall(now_, last_contact_[i], setup_.container.restitution(p.wall_id));
      WallContact contact{tc, setup_.g, setup_.radius, setup_.min_lift};
      const BoundaryCategory cat = setup_.container.collide(p.wall_id, kin_[i], contact);
      if (tc) ++stats_.tc_wall_fired;
      if (contact.lifted) ++stats_.lifts;
      ++count_[i];
      last_contact_[i] = now_;
      ++stats_.events[static_cast<int>(EventKind::Boundary)];
      ++stats_.boundary[static_cast<int>(cat)];
      predict(i);
      notify({EventKind::Boundary, time(), i, i, cat, tc});
      return;
    }
    case EventKind::CellTransit:
      transit(i, p.next_axis, p.face_dir[p.next_axis]);
      return;
    default:
      throw std::logic_error(fmt::format("MD: sphere {} popped with no event at t = {}", i, time()));
  }
}

void Simulation::rebase() {
  // Shift the time origin to now so local times stay small: a run of 1e6 time units keeps the
  // resolution of its start. Spheres are synchronised, then everything is predicted afresh
  // (start()), which makes this moment a checkpoint from which a continued run is bit-identical.
  const double shift = now_;
  for (std::uint32_t i = 0; i < kin_.size(); ++i) {
    advance(i);
    kin_[i].t = 0.0;
    last_contact_[i] -= shift;
  }
  std::vector<SystemEvent> pending;  // stops asked for by run_until; the re-basing timer restarts
  while (!system_.empty()) {
    SystemEvent e = system_.top();
    system_.pop();
    if (e.kind == SystemEventKind::Rebase) continue;
    e.t -= shift;
    pending.push_back(e);
  }
  epoch_ += shift;
  now_ = 0.0;
  ++stats_.rebases;
  system_ = {};
  system_seq_ = 0;
  start();
  push_system(setup_.rebase_interval, SystemEventKind::Rebase);
  for (const auto& e : pending) push_system(e.t, e.kind);
  // The queue's bucket width follows the event rate of the last interval (speed only: the queue
  // is exact whatever the width, so this does not touch the trajectory).
  if (shift > 0.0) queue_.tune(static_cast<double>(processed_ - processed_at_rebase_) / shift);
  processed_at_rebase_ = processed_at_sync_ = processed_;
  if (rebase_hook_) rebase_hook_(*this);
}

// A re-basing at an event count (setup_.sync_events since the last one): the state becomes complete
// (EngineState, with its local time) without waiting for simulated time, which a dense or large
// gas may take minutes to cover. The time origin and the pending system events stay.
void Simulation::sync() {
  for (std::uint32_t i = 0; i < kin_.size(); ++i) advance(i);
  ++stats_.syncs;
  start();
  processed_at_sync_ = processed_;
  if (rebase_hook_) rebase_hook_(*this);
}

void Simulation::reorder_by_cell() {
  // Renumber the spheres in cell order (counting sort, stable), so that neighbours are close in
  // memory: spheres diffuse away from their initial numbering and large systems lose locality.
  const std::size_t n = kin_.size();
  std::vector<std::uint32_t> start(grid_.cell_count() + 1, 0);
  for (std::uint32_t i = 0; i < n; ++i) ++start[grid_.cell_of(i) + 1];
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> old_of(n), new_of(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t k = start[grid_.cell_of(i)]++;
    old_of[k] = i;
    new_of[i] = k;
  }
  auto permute = [&](auto& v) {
    auto w = v;
    for (std::size_t k = 0; k < n; ++k) w[k] = v[old_of[k]];
    v.swap(w);
  };
  permute(kin_);
  permute(mass_);
  permute(species_);
  permute(id_);
  permute(count_);
  permute(last_contact_);
  permute(pred_);
  std::vector<double> keys(n);
  for (std::size_t k = 0; k < n; ++k) keys[k] = queue_.time(old_of[k]);
  std::vector<std::array<int, 3>> coords(n);
  for (std::size_t k = 0; k < n; ++k) coords[k] = grid_.coord(old_of[k]);
  for (std::size_t k = 0; k < n; ++k) {
    pred_[k].partner = new_of[pred_[k].partner];
  }
  grid_.clear();
  for (std::uint32_t k = 0; k < n; ++k) grid_.insert(k, coords[k]);
  queue_.reset(n + 1);
  for (std::uint32_t k = 0; k < n; ++k) queue_.set(k, keys[k]);
  queue_.set(system_leaf_, system_.empty() ? kNever : system_.top().t);
}

bool Simulation::run_until(double t_abs, std::uint64_t max_events) {
  const double t_stop = std::max(t_abs - epoch_, now_);
  push_system(t_stop, SystemEventKind::Stop);
  const std::uint64_t budget_end = max_events > UINT64_MAX - processed_ ? UINT64_MAX : processed_ + max_events;
  for (;;) {
    if (processed_ >= budget_end) {
      drop_stop_events();
      return false;
    }
    const std::uint32_t leaf = queue_.top();
    now_ = queue_.top_time();
    if (leaf == system_leaf_) {
      const SystemEvent e = system_.top();
      system_.pop();
      queue_.set(system_leaf_, system_.empty() ? kNever : system_.top().t);
      if (e.kind == SystemEventKind::Stop) {  // not counted: how often the clock is stopped is the caller's
        now_ = e.t;
        return true;
      }
      ++stats_.events[static_cast<int>(EventKind::System)];
      rebase();
      if (pause_requested_) return pause();
      continue;
    }
    process(leaf);
    at_rebase_ = false;
    ++processed_;
    if (setup_.check_every > 0 && processed_ % static_cast<std::uint64_t>(setup_.check_every) == 0) {
      ++stats_.checks;
      const std::string err = check_invariants();
      if (!err.empty())
        throw std::logic_error(fmt::format("MD invariant violated after {} events: {}", processed_, err));
    }
    if (setup_.sync_events != 0 && processed_ - processed_at_sync_ >= setup_.sync_events) {
      sync();
      if (pause_requested_) return pause();
    }
  }
}

bool Simulation::pause() {
  pause_requested_ = false;
  drop_stop_events();
  return false;
}

void Simulation::drop_stop_events() {
  std::vector<SystemEvent> keep;
  while (!system_.empty()) {
    if (system_.top().kind != SystemEventKind::Stop) keep.push_back(system_.top());
    system_.pop();
  }
  for (const auto& e : keep) system_.push(e);
  queue_.set(system_leaf_, system_.empty() ? kNever : system_.top().t);
}

double Simulation::kinetic_energy() const {
  double e = 0;
  for (std::uint32_t i = 0; i < kin_.size(); ++i) {
    const Kinematics k = state(i);
    e += 0.5 * mass_[i] * (k.vx * k.vx + k.vy * k.vy + k.vz * k.vz);
  }
  return e;
}

double Simulation::potential_energy() const {
  double e = 0;
  for (std::uint32_t i = 0; i < kin_.size(); ++i) e += mass_[i] * setup_.g * state(i).z;
  return e;
}

std::array<double, 3> Simulation::momentum() const {
  std::array<double, 3> p{0, 0, 0};
  for (std::uint32_t i = 0; i < kin_.size(); ++i) {
    const Kinematics k = state(i);
    p[0] += mass_[i] * k.vx;
    p[1] += mass_[i] * k.vy;
    p[2] += mass_[i] * k.vz;
  }
  return p;
}

std::string Simulation::check_invariants() const {
  const std::size_t n = kin_.size();
  std::vector<Kinematics> s(n);
  for (std::uint32_t i = 0; i < n; ++i) s[i] = state(i);
  const double tol = 1e-9;
  // Overlaps, all pairs, minimum image on periodic axes.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      double r[3] = {s[j].x - s[i].x, s[j].y - s[i].y, s[j].z - s[i].z};
      for (int d = 0; d < 3; ++d)
        if (grid_.periodic(d)) r[d] -= grid_.extent(d) * std::round(r[d] / grid_.extent(d));
      const double d2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      if (d2 < sigma2_ * (1.0 - tol))
        return fmt::format("spheres {} and {} overlap: distance {} < sigma at t = {}", i, j, std::sqrt(d2), time());
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::size_t bb = 0; bb < setup_.container.size(); ++bb) {
      const auto b = static_cast<std::uint16_t>(bb);  // boundary ids are 16-bit (Event.hpp)
      if (setup_.container.clearance(b, s[i], setup_.radius) < -tol) {
        return fmt::format("sphere {} is through boundary {} ({}) at t = {}", i, b,
                           to_string(setup_.container.category(b)), time());
      }
    }
    const auto& c = grid_.coord(i);
    for (int a = 0; a < 3; ++a) {
      const double q = coord_of(s[i], a);
      const double lo = grid_.cell_lo(a, c), hi = grid_.cell_hi(a, c);
      const bool bounded = a < 2 || grid_.periodic(a);
      const bool at_lo_edge = !grid_.periodic(a) && c[a] == 0;
      const int nc = a == 2 ? grid_.cells(2) : grid_.cells_in(a, c[2]);
      const bool at_hi_edge = bounded && !grid_.periodic(a) && c[a] == nc - 1;
      if ((q < lo - tol && !at_lo_edge) || (q > hi + tol && !at_hi_edge)) {
        return fmt::format("sphere {} at {} = {} is outside its cell [{}, {}] at t = {}", i, "xyz"[a], q, lo, hi,
                           time());
      }
    }
    if (grid_.cell_of(i) != grid_.linear(c)) return fmt::format("sphere {}: stale cell index", i);
    const Prediction& p = pred_[i];
    const double t_next = std::min({p.face_t[0], p.face_t[1], p.face_t[2], p.wall_t, p.pair_t});
    if (queue_.time(i) < now_) return fmt::format("sphere {} has an event in the past", i);
    if (queue_.time(i) != t_next) return fmt::format("sphere {}: queue key differs from its event", i);
  }
  if (!grid_.lists_consistent(n)) return "cell lists inconsistent";
  // Compartments: each sphere's is that of its position (a centre on a boundary may be on either
  // side), and the counts are those of the spheres.
  std::vector<std::uint32_t> recount(compartment_count_.size(), 0);
  const double width = grid_.extent(0) / setup_.compartments;
  for (std::uint32_t i = 0; i < n; ++i) {
    const int c = compartment_[i];
    const double x = s[i].x;
    if (x < c * width - tol || x > (c + 1) * width + tol)
      return fmt::format("sphere {} at x = {} is counted in compartment {} at t = {}", i, x, c + 1, time());
    ++recount[2 * static_cast<std::size_t>(c) + species_[i]];
  }
  if (recount != compartment_count_) return "compartment counts differ from the spheres'";
  if (!queue_.consistent()) return "event queue inconsistent";
  return {};
}

}  // namespace granclock::md
