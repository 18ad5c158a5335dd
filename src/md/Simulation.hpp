#pragma once
// The event-driven MD engine: exact dynamics of smooth inelastic hard spheres under uniform gravity,
// one pending event per sphere in a calendar queue, a cell grid for the neighbour search, lazy
// (time-stamped) particle updates, and periodic re-basing of the time origin.
#include <array>
#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <vector>

#include "md/Kinematics.hpp"
#include "md/PairScan.hpp"
#include "md/cells/BoundaryFiling.hpp"
#include "md/cells/CellGrid.hpp"
#include "md/events/Event.hpp"
#include "md/events/EventCalendar.hpp"
#include "md/geometry/Container.hpp"
#include "md/rules/PairCollision.hpp"

namespace granclock::md {

struct SimulationSetup {
  std::array<double, 3> extent{10, 10, 10};  // box lengths; z: periodic length or covered grid height
  std::array<bool, 3> periodic{true, true, true};
  double g = 0.0;       // gravity along -z
  double radius = 1.0;  // all spheres have this radius
  InelasticSpheres pair_rule;
  Container container;
  // How far clear a sphere that gravity presses onto a wall is lifted (WallRules.hpp, WallContact):
  // far above the round-off of positions (1e-14), far below any length of the gas.
  double min_lift = 1e-10;
  std::int64_t check_every = 0;  // invariant checks every this many events (0: never)
  double rebase_interval = 64.0;
  // Also re-base (synchronise every sphere and predict afresh, without moving the time origin)
  // every this many events: a deterministic moment, reached within about a second of wall time
  // however slowly simulated time runs, where the state is complete (a stop, a checkpoint). 0 = never.
  std::uint64_t sync_events = std::uint64_t{1} << 18;
  // Non-periodic z: the grid covers at least extent[2] and, when this is set, the highest sphere at
  // each re-basing (in steps of the coarsest layer), so that no sphere shares wrapped cells.
  bool grid_covers_gas = false;
  double min_cell = 0.0;     // smallest cell side; 0 (or anything below sigma) means sigma
  bool graded_grid = true;   // non-periodic z: cells coarsen where the gas is dilute (GridPlan.hpp)
  int max_cell_factor = 16;  // graded grid: the coarsest cells, in base cells (GridPlanShape::max_factor)
  // The widest pair-scan loop to use, where the CPU has it (all give the same results, bit for bit).
  ScanKernel scan_kernel = ScanKernel::Avx512;
  // x is cut into this many equal compartments (the cell's, or the periodic box's slabs): the grid's
  // cells along x are aligned with their boundaries, so a change of compartment is a cell transit,
  // and the engine keeps the number of spheres of each species per compartment as they move.
  int compartments = 1;
};

struct SphereInit {
  double x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0;
  double mass = 1.0;
  int species = 0;  // 0 = light, 1 = heavy
};

struct EventStats {
  std::array<std::uint64_t, static_cast<int>(EventKind::Count)> events{};  // processed, by kind
  std::array<std::uint64_t, static_cast<int>(BoundaryCategory::Count)> boundary{};
  std::uint64_t tc_fired = 0;       // pair collisions made elastic by the TC model
  std::uint64_t tc_wall_fired = 0;  // wall collisions made elastic by the TC model
  std::uint64_t lifts = 0;          // spheres lifted off a wall that gravity pressed them onto
  std::uint64_t checks = 0;         // invariant checks run
  std::uint64_t rebases = 0;
  std::uint64_t syncs = 0;        // re-basings at an event count (SimulationSetup::sync_events)
  double virial = 0.0;            // sum over pair collisions of r_ij . Delta p_j (pressure)
  double pair_energy_loss = 0.0;  // kinetic energy removed by pair collisions
  [[nodiscard]] std::uint64_t pairs() const { return events[static_cast<int>(EventKind::Pair)]; }
  [[nodiscard]] std::uint64_t total() const;  // every processed event except system ones
};

// Everything a run needs to continue, bit for bit, from a re-basing (see Simulation::state()): the
// engine re-predicts every event from scratch at each re-basing, so the spheres, their counters and
// the statistics are the whole state there.
struct EngineState {
  double epoch = 0.0;  // absolute time of the last re-basing of the time origin
  double now = 0.0;    // local time of this state (0 at a re-basing of the origin, > 0 at a sync)
  std::uint64_t processed = 0, processed_at_rebase = 0, processed_at_sync = 0;
  EventStats stats;
  std::vector<SphereInit> spheres;  // at time epoch + now, in the engine's (cell) order
  std::vector<std::uint32_t> id;    // original index of each
  std::vector<std::uint32_t> count;
  std::vector<double> last_contact;  // relative to epoch (TC model)
};

// A sphere's centre crossing from one compartment into another (at a cell transit along x); on a
// ring of one compartment, from the compartment into itself (from = to = 0, at the wrap of x).
struct Crossing {
  double t = 0;                // absolute time
  std::uint32_t i = 0;         // engine index (see Simulation::original_index)
  int species = 0;             // 0 light, 1 heavy
  int from = 0, to = 0;        // compartments, 0-based
  double x = 0, y = 0, z = 0;  // the centre, on the compartment boundary
};

// What an observer sees after each processed event (tests, event logs).
struct EventInfo {
  EventKind kind = EventKind::None;
  double t = 0;  // absolute time
  std::uint32_t i = 0, j = 0;
  BoundaryCategory category = BoundaryCategory::Floor;
  bool tc = false;
};

class Simulation {
  // Test hook: tests/md/test_invariant_checker.cpp corrupts the state to see check_invariants() fire.
  friend struct SimulationTestAccess;

 public:
  Simulation(SimulationSetup setup, const std::vector<SphereInit>& spheres);
  // Continues a run from the state it had at a re-basing (same setup): the result is bit for bit
  // the run that was never interrupted.
  Simulation(SimulationSetup setup, const EngineState& state);

  // At a re-basing (inside the hook below, or right after a run_until that stopped there), the
  // state from which Simulation(setup, state) continues; throws std::logic_error elsewhere.
  [[nodiscard]] EngineState state() const;
  // Called at the end of every re-basing (every setup.rebase_interval of simulated time, and every
  // setup.sync_events events), when state() is available: checkpoints and stops hook in here. The
  // engine does no I/O itself.
  void set_rebase_hook(std::function<void(const Simulation&)> f) { rebase_hook_ = std::move(f); }
  // Called from the re-basing hook: the run_until in progress returns false right after the hook,
  // at the re-basing (state() available), so that a caller can stop there without an exit.
  void pause_after_rebase() { pause_requested_ = true; }

  // Processes every event up to absolute time t, then stops the clock at t (spheres stay lazy).
  // With an event budget, returns false (clock at the last event) when it runs out first.
  bool run_until(double t, std::uint64_t max_events = UINT64_MAX);
  [[nodiscard]] double time() const { return epoch_ + now_; }

  [[nodiscard]] std::size_t size() const { return kin_.size(); }
  // State of sphere i at the current time (computed, the stored lazy state is not touched).
  [[nodiscard]] Kinematics state(std::uint32_t i) const;
  [[nodiscard]] double mass(std::uint32_t i) const { return mass_[i]; }
  [[nodiscard]] int species(std::uint32_t i) const { return species_[i]; }
  // Spheres are renumbered by cell at every time re-basing (memory locality); this is the index
  // sphere i had in the initial state.
  [[nodiscard]] std::uint32_t original_index(std::uint32_t i) const { return id_[i]; }
  [[nodiscard]] const SimulationSetup& setup() const { return setup_; }
  [[nodiscard]] const CellGrid& grid() const { return grid_; }

  [[nodiscard]] const EventStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }
  [[nodiscard]] std::uint64_t events_processed() const { return processed_; }

  [[nodiscard]] double kinetic_energy() const;
  [[nodiscard]] double potential_energy() const;  // sum m g z
  [[nodiscard]] std::array<double, 3> momentum() const;

  // Empty when every invariant holds; else a description of the first violation. Brute force: all
  // pairs overlap-free (tolerance), no centre through a wall, every sphere in the cell its position
  // says and in that cell's list, the queue's winners consistent, no event in the past.
  [[nodiscard]] std::string check_invariants() const;

  void set_observer(std::function<void(const EventInfo&)> f) { observer_ = std::move(f); }
  // Called at every change of compartment of a sphere's centre (window crossings).
  void set_crossing_observer(std::function<void(const Crossing&)> f) { crossing_observer_ = std::move(f); }

  // Spheres of a species (0 light, 1 heavy) whose centre is in compartment c (0-based), kept
  // incrementally at cell transits.
  [[nodiscard]] std::uint32_t compartment_count(int c, int species) const {
    return compartment_count_[2 * static_cast<std::size_t>(c) + static_cast<std::size_t>(species)];
  }
  [[nodiscard]] int compartment(std::uint32_t i) const { return compartment_[i]; }

 private:
  struct SystemEvent {
    double t;
    std::uint64_t seq;
    SystemEventKind kind;
    // At equal times a re-basing comes before a stop, so that whoever stops the clock there
    // (sampling, checkpoints) sees the re-based state, whatever the order the events were pushed in.
    bool operator>(const SystemEvent& o) const {
      if (t != o.t) return t > o.t;
      if (kind != o.kind) return kind == SystemEventKind::Stop;
      return seq > o.seq;
    }
  };

  void advance(std::uint32_t i);
  void predict(std::uint32_t i);
  void process(std::uint32_t i);
  void collide_pair(std::uint32_t i, std::uint32_t j);
  void transit(std::uint32_t i, int axis, int dir);
  void push_system(double t, SystemEventKind kind);
  void allocate(const std::vector<SphereInit>& spheres);  // arrays and per-sphere constants
  void rebase();
  void sync();   // a re-basing at an event count: every sphere synchronised, every event predicted afresh
  void start();  // from the spheres' state at now_: grid, renumbering, every prediction
  void drop_stop_events();
  bool pause();  // the end of a run_until after a re-basing whose hook called pause_after_rebase()
  void reorder_by_cell();
  void predict_boundaries_and_faces(std::uint32_t i);
  void predict_pair(std::uint32_t i, std::uint32_t j);
  void scan_cells(std::uint32_t i, const std::uint32_t* cells, CellGrid::CellSet set);
  std::size_t gather_candidates(const std::uint32_t* cells, int nc);  // into scan_buffer_; how many
  template <int kImages>
  void scan_candidates(std::uint32_t i, std::size_t m);  // scan_buffer_[0 .. m)
  void schedule(std::uint32_t i);
  template <int axis>
  void find_face(std::uint32_t i);
  void rescan_pairs(std::uint32_t i);
  void find_boundaries(std::uint32_t i, int axis);
  // The compartment of a cell: a table per plane of the grid (a transit pays one load, no division).
  [[nodiscard]] int compartment_of_cell(const std::array<int, 3>& c) const {
    return compartment_of_x_[plane_offset_[static_cast<std::size_t>(grid_.plane_of(c[2]))] +
                             static_cast<std::size_t>(c[0])];
  }
  void tabulate_compartments();  // compartment_of_x_ for the current grid
  void count_compartments();     // compartment_ and compartment_count_ from the cells
  void move_compartment(std::uint32_t i, int to);
  void plan_grid();
  [[nodiscard]] double covered_height(double cell) const;  // the grid's height for the spheres now
  void notify(const EventInfo& e) {
    if (observer_) observer_(e);
  }

  SimulationSetup setup_;
  double sigma2_ = 4.0;
  std::vector<Kinematics> kin_;
  std::vector<double> mass_;
  std::vector<std::uint8_t> species_;
  std::vector<std::uint32_t> id_;     // index in the initial state
  std::vector<std::uint32_t> count_;  // event counter: bumps when the trajectory changes
  std::vector<double> last_contact_;  // local time of the latest collision (TC model)
  CellGrid grid_;
  EventCalendar queue_;
  std::uint32_t system_leaf_ = 0;
  std::priority_queue<SystemEvent, std::vector<SystemEvent>, std::greater<>> system_;
  std::uint64_t system_seq_ = 0;
  double now_ = 0.0, epoch_ = 0.0;
  std::uint64_t processed_ = 0;
  std::uint64_t processed_at_rebase_ = 0;
  std::uint64_t processed_at_sync_ = 0;  // events processed at the last re-basing or sync
  EventStats stats_;
  std::function<void(const EventInfo&)> observer_;
  std::function<void(const Simulation&)> rebase_hook_;
  std::function<void(const Crossing&)> crossing_observer_;
  std::vector<std::uint16_t> compartment_;        // per sphere: the compartment of its cell
  std::vector<std::uint32_t> compartment_count_;  // [2 compartment + species]
  std::vector<std::uint16_t> compartment_of_x_;   // per plane, per x cell: its compartment
  std::vector<std::size_t> plane_offset_;         // where each plane's row starts
  bool pause_requested_ = false;                  // pause_after_rebase() was called in the hook
  bool at_rebase_ = false;                        // no event since the last re-basing: state() is available
  // One compartment on a ring (cell.K = 1): its partition joins it to itself, so a wrap along x is
  // a window crossing (from and to compartment 0): how the flux out of a fixed content is measured.
  bool self_window_ = false;
  // Per sphere, since its last full prediction: the earliest pair contact found (any partner,
  // with the partner's event counter for validity), the earliest boundary contact, and per axis
  // the next crossing of a face of its cell (absolute local times). A cell transit keeps them and
  // examines only what has come into range. `next` says which of them is the sphere's pending
  // event (its time is the queue key). One cache line: an event touches it as a whole.
  struct alignas(64) Prediction {
    double pair_t = kNever;
    double wall_t = kNever;
    std::array<double, 3> face_t{kNever, kNever, kNever};
    std::uint32_t partner = 0;
    std::uint32_t partner_count = 0;
    std::uint16_t wall_id = 0;
    std::array<std::int8_t, 3> face_dir{0, 0, 0};
    EventKind next = EventKind::None;
    std::uint8_t next_axis = 0;  // CellTransit: the axis
  };
  std::vector<Prediction> pred_;
  BoundaryFiling filing_;                        // the boundaries under each cell layer, rebuilt with the grid
  std::vector<int> grid_plan_;                   // the layer factors of the current grid (empty: uniform)
  std::vector<std::uint32_t> scan_buffer_;       // the gathered candidates of one neighbour scan
  ScanKernel scan_kernel_ = ScanKernel::Scalar;  // setup_.scan_kernel, or narrower where the CPU lacks it
};

}  // namespace granclock::md
