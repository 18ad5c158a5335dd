// The snapshot reader against the real writer (write_md_snapshot): every field back bit for bit;
// and malformed files, each refused with the file and the 1-based line in the message.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ScratchDir.hpp"
#include "SmallMdRun.hpp"
#include "core/Config.hpp"
#include "io/ConfigFile.hpp"
#include "io/MdOutputs.hpp"
#include "io/OutputLayout.hpp"
#include "md/MdSystem.hpp"
#include "render/XyzSnapshot.hpp"

using namespace granclock;

namespace {

namespace fs = std::filesystem;

::testing::AssertionResult same_bits(double expected, double actual) {
  if (std::bit_cast<std::uint64_t>(expected) == std::bit_cast<std::uint64_t>(actual))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected " << expected << ", read " << actual << " (bits differ)";
}

TEST(XyzSnapshotReader, ReadsTheWritersSnapshotBitForBit) {
  const md::Simulation sim = test::small_snapshot_run();
  const fs::path dir = test::fresh_scratch_dir("xyz_reader");
  const fs::path file = dir / layout::snapshot_name(5);
  write_md_snapshot(file, sim);

  const render::XyzSnapshot snap = render::read_xyz_snapshot(file);
  EXPECT_TRUE(same_bits(sim.time(), snap.time));
  for (int a = 0; a < 3; ++a) {
    EXPECT_TRUE(same_bits(sim.grid().extent(a), snap.box[static_cast<std::size_t>(a)])) << "axis " << a;
    EXPECT_EQ(sim.grid().periodic(a), snap.pbc[static_cast<std::size_t>(a)]) << "axis " << a;
  }
  ASSERT_EQ(snap.spheres.size(), sim.size());
  std::vector<std::uint32_t> by_id(sim.size());
  for (std::uint32_t i = 0; i < sim.size(); ++i) by_id[sim.original_index(i)] = i;
  int heavy = 0;
  for (std::size_t n = 0; n < snap.spheres.size(); ++n) {
    const auto& s = snap.spheres[n];
    ASSERT_EQ(s.id, static_cast<std::int64_t>(n));
    const std::uint32_t i = by_id[n];
    const md::Kinematics k = sim.state(i);
    EXPECT_EQ(s.species, sim.species(i)) << "id " << n;
    heavy += s.species;
    const double expected[] = {k.x, k.y, k.z, k.vx, k.vy, k.vz, sim.setup().radius, sim.mass(i)};
    const double actual[] = {s.position[0], s.position[1], s.position[2], s.velocity[0],
                             s.velocity[1], s.velocity[2], s.radius,      s.mass};
    const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "radius", "mass"};
    for (int c = 0; c < 8; ++c) EXPECT_TRUE(same_bits(expected[c], actual[c])) << names[c] << " of id " << n;
  }
  EXPECT_EQ(heavy, 40);  // round(phi_h N0) = 0.2 * 200
  fs::remove_all(dir);
}

// The columns are found by name: another order (and an extra column) reads the same.
TEST(XyzSnapshotReader, FindsTheColumnsByName) {
  const std::string text =
      "2\n"
      "pbc=\"T F F\" Time=2.5 Properties=id:I:1:mass:R:1:extra:R:2:pos:R:3:species:S:1:radius:R:1:velo:R:3 "
      "Lattice=\"120 0 0 0 60 0 0 0 80\"\n"
      "7 8 0 0 1.5 2.5 3.5 Pb 1 -1 -2 -3\n"
      "3 1 0 0 4 5 6 Li 1 0.25 0.5 -0\n";
  const render::XyzSnapshot snap = render::parse_xyz_snapshot(text, "memory");
  EXPECT_EQ(snap.time, 2.5);
  EXPECT_EQ(snap.box, (std::array<double, 3>{120, 60, 80}));
  EXPECT_EQ(snap.pbc, (std::array<bool, 3>{true, false, false}));
  ASSERT_EQ(snap.spheres.size(), 2U);
  const auto& a = snap.spheres[0];
  EXPECT_EQ(a.id, 7);
  EXPECT_EQ(a.species, 1);
  EXPECT_EQ(a.mass, 8);
  EXPECT_EQ(a.position, (std::array<double, 3>{1.5, 2.5, 3.5}));
  EXPECT_EQ(a.velocity, (std::array<double, 3>{-1, -2, -3}));
  const auto& b = snap.spheres[1];
  EXPECT_EQ(b.species, 0);
  EXPECT_EQ(b.id, 3);
  EXPECT_TRUE(std::signbit(b.velocity[2]));
}

class MalformedSnapshot : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_scratch_dir("xyz_reader_bad"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `text` to `name` and expects the reader to refuse it, naming the file, "line <line>:"
  // and `what`.
  void expect_refused(const std::string& name, const std::string& text, int line, const std::string& what) {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    try {
      (void)render::read_xyz_snapshot(file);
      ADD_FAILURE() << name << ": read without an error";
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(file.string()), std::string::npos) << name << ": " << message;
      EXPECT_NE(message.find("line " + std::to_string(line) + ":"), std::string::npos) << name << ": " << message;
      EXPECT_NE(message.find(what), std::string::npos) << name << ": " << message;
    }
  }

  static std::string frame_line() {
    return "Lattice=\"180 0 0 0 60 0 0 0 128\" Properties=" + layout::snapshot_properties() + " Time=1 pbc=\"T F F\"\n";
  }
  static constexpr const char* kLight = "Li 1 2 3 0.5 0.5 0.5 1 1 0\n";
  static constexpr const char* kHeavy = "Pb 4 5 6 -0.5 0 0.5 1 8 1\n";

  fs::path dir_;
};

TEST_F(MalformedSnapshot, AWellFormedFileReads) {
  const fs::path file = dir_ / "good.xyz";
  std::ofstream(file, std::ios::binary) << "2\n" << frame_line() << kLight << kHeavy;
  const auto snap = render::read_xyz_snapshot(file);
  ASSERT_EQ(snap.spheres.size(), 2U);
  EXPECT_EQ(snap.spheres[1].species, 1);
  EXPECT_EQ(snap.spheres[1].mass, 8);
}

TEST_F(MalformedSnapshot, EmptyFile) {
  expect_refused("empty.xyz", "", 1, "no sphere count");
}

TEST_F(MalformedSnapshot, CountNotANumber) {
  expect_refused("count.xyz", "two\n" + frame_line() + kLight, 1, "not a sphere count");
}

TEST_F(MalformedSnapshot, MissingFrameLine) {
  expect_refused("frame.xyz", "1\n", 2, "missing");
}

TEST_F(MalformedSnapshot, FrameLineWithoutProperties) {
  expect_refused("props.xyz", "1\nLattice=\"1 0 0 0 1 0 0 0 1\" Time=1 pbc=\"T F F\"\n" + std::string(kLight), 2,
                 "no Properties");
}

TEST_F(MalformedSnapshot, PropertiesWithoutAColumnOfTheLayout) {
  expect_refused("velo.xyz",
                 "1\nLattice=\"1 0 0 0 1 0 0 0 1\" Properties=species:S:1:pos:R:3:radius:R:1:mass:R:1:id:I:1 "
                 "Time=1 pbc=\"T F F\"\nLi 1 2 3 1 1 0\n",
                 2, "no column 'velo'");
}

TEST_F(MalformedSnapshot, TimeNotANumber) {
  expect_refused("time.xyz",
                 "1\nLattice=\"1 0 0 0 1 0 0 0 1\" Properties=" + layout::snapshot_properties() +
                     " Time=soon pbc=\"T F F\"\n" + kLight,
                 2, "Time is not a number");
}

TEST_F(MalformedSnapshot, ShortSphereLine) {
  expect_refused("short.xyz", "2\n" + frame_line() + kLight + "Pb 4 5 6 -0.5 0 0.5 1 8\n", 4, "9 fields");
}

TEST_F(MalformedSnapshot, NonNumericField) {
  expect_refused("nan.xyz", "2\n" + frame_line() + "Li 1 2x 3 0.5 0.5 0.5 1 1 0\n" + kHeavy, 3,
                 "pos is not a number: '2x'");
}

TEST_F(MalformedSnapshot, NonIntegerId) {
  expect_refused("id.xyz", "1\n" + frame_line() + "Li 1 2 3 0.5 0.5 0.5 1 1 0.5\n", 3, "id is not an integer");
}

TEST_F(MalformedSnapshot, FewerSphereLinesThanTheCount) {
  expect_refused("fewer.xyz", "3\n" + frame_line() + kLight + kHeavy, 5, "the count says 3 spheres");
}

TEST_F(MalformedSnapshot, MoreSphereLinesThanTheCount) {
  expect_refused("more.xyz", "1\n" + frame_line() + kLight + kHeavy, 4, "more sphere lines than the count");
}

TEST_F(MalformedSnapshot, UnknownSpeciesLabel) {
  expect_refused("species.xyz", "2\n" + frame_line() + kLight + "Xe 4 5 6 -0.5 0 0.5 1 8 1\n", 4,
                 "unknown species label 'Xe'");
}

TEST_F(MalformedSnapshot, MissingFileIsNamed) {
  const fs::path file = dir_ / "absent.xyz";
  try {
    (void)render::read_xyz_snapshot(file);
    ADD_FAILURE() << "read a file that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

}  // namespace
