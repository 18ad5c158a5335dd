// MD snapshots (extended XYZ) read back by ASE: every position, velocity, mass and the time bit for
// bit, the species labels, the box and its periodic axes. ASE 3.22 keeps `pos` as the positions
// and `species` as the symbols; `velo`, `mass`, `radius` and `id` stay as atoms.arrays[name]
// (get_velocities() would be momenta / element masses, get_masses() the element masses of Li and
// Pb), so those arrays are what is compared.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ScratchDir.hpp"
#include "SmallMdRun.hpp"
#include "core/Config.hpp"
#include "io/ConfigFile.hpp"
#include "io/MdOutputs.hpp"
#include "io/OutputLayout.hpp"
#include "md/MdSystem.hpp"

using namespace granclock;

namespace {

namespace fs = std::filesystem;

// Prints what ASE read, every real as float.hex() (exact), one record a line.
constexpr const char* kReader = R"(import sys
import ase.io
a = ase.io.read(sys.argv[1], format="extxyz")
h = lambda v: float(v).hex()
print("arrays", " ".join(sorted(a.arrays.keys())))
print("natoms", len(a))
print("time", h(a.info["Time"]))
print("cell", " ".join(h(v) for v in a.cell.array.flatten()))
print("pbc", " ".join("T" if p else "F" for p in a.pbc))
pos, velo, mass = a.get_positions(), a.arrays["velo"], a.arrays["mass"]
for i, s in enumerate(a.get_chemical_symbols()):
    print("atom", s, " ".join(h(v) for v in list(pos[i]) + list(velo[i])), h(mass[i]), h(a.arrays["radius"][i]), int(a.arrays["id"][i]))
)";

double from_hex(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  EXPECT_TRUE(end != s.c_str() && *end == '\0') << "not a number: " << s;
  return v;
}

// Equal to the last bit (-0 differs from 0).
::testing::AssertionResult same_bits(double expected, double actual) {
  if (std::bit_cast<std::uint64_t>(expected) == std::bit_cast<std::uint64_t>(actual))
    return ::testing::AssertionSuccess();
  std::ostringstream o;
  o.precision(17);
  o << "expected " << expected << ", ASE read " << actual;
  return ::testing::AssertionFailure() << o.str();
}

TEST(XyzSnapshot, AseReadsEverySphereBitForBit) {
  const md::Simulation sim = test::small_snapshot_run();
  const fs::path dir = test::fresh_scratch_dir("xyz_snapshot");
  const fs::path file = dir / layout::snapshot_name(3);
  ASSERT_EQ(file.filename(), "snapshot_3.xyz");
  write_md_snapshot(file, sim);
  write_file_atomic(dir / "read.py", kReader);

  const std::string command = std::string(GRANCLOCK_PYTHON3) + " " + (dir / "read.py").string() + " " + file.string() +
                              " > " + (dir / "ase.txt").string() + " 2> " + (dir / "ase.err").string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command << ": did not exit (status " << status << ")";
  ASSERT_EQ(WEXITSTATUS(status), 0) << command << " failed (is python3-ase installed? scripts/install-deps):\n"
                                    << read_file(dir / "ase.err");

  std::vector<std::uint32_t> by_id(sim.size());
  for (std::uint32_t i = 0; i < sim.size(); ++i) by_id[sim.original_index(i)] = i;
  std::ifstream in(dir / "ase.txt");
  std::string line, tag;
  std::size_t atoms = 0;
  int heavy = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    row >> tag;
    if (tag == "arrays") {  // how ASE mapped the columns
      EXPECT_EQ(line, "arrays id mass numbers positions radius velo");
    } else if (tag == "natoms") {
      std::size_t n = 0;
      row >> n;
      EXPECT_EQ(n, sim.size());
    } else if (tag == "time") {
      std::string t;
      row >> t;
      EXPECT_TRUE(same_bits(sim.time(), from_hex(t)));
    } else if (tag == "cell") {  // diagonal: the engine's box
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          std::string v;
          row >> v;
          EXPECT_TRUE(same_bits(r == c ? sim.grid().extent(r) : 0.0, from_hex(v))) << r << "," << c;
        }
      }
    } else if (tag == "pbc") {
      for (int a = 0; a < 3; ++a) {
        std::string p;
        row >> p;
        EXPECT_EQ(p, sim.grid().periodic(a) ? "T" : "F") << "axis " << a;
      }
    } else if (tag == "atom") {
      ASSERT_LT(atoms, sim.size());
      const std::uint32_t i = by_id[atoms];
      const md::Kinematics k = sim.state(i);
      std::string symbol, v[8];
      long long id = -1;
      row >> symbol;
      for (auto& s : v) row >> s;
      row >> id;
      ASSERT_FALSE(row.fail()) << line;
      EXPECT_EQ(symbol, layout::kSpeciesLabels.at(static_cast<std::size_t>(sim.species(i)))) << "id " << atoms;
      heavy += symbol == "Pb" ? 1 : 0;
      const double expected[] = {k.x, k.y, k.z, k.vx, k.vy, k.vz, sim.mass(i), sim.setup().radius};
      const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "mass", "radius"};
      for (int c = 0; c < 8; ++c) EXPECT_TRUE(same_bits(expected[c], from_hex(v[c]))) << names[c] << " of id " << atoms;
      EXPECT_EQ(id, static_cast<long long>(atoms));
      ++atoms;
    } else {
      ADD_FAILURE() << "unexpected line from the reader: " << line;
    }
  }
  EXPECT_EQ(atoms, sim.size());
  EXPECT_EQ(heavy, 40);  // round(phi_h N0) = 0.2 * 200
  fs::remove_all(dir);
}

TEST(XyzSnapshot, LayoutIsDeclaredInOnePlace) {
  EXPECT_EQ(layout::snapshot_properties(), "species:S:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1:id:I:1");
  EXPECT_STREQ(layout::kSpeciesLabels[0], "Li");
  EXPECT_STREQ(layout::kSpeciesLabels[1], "Pb");
  EXPECT_EQ(layout::snapshot_name(12), "snapshot_12.xyz");
}

}  // namespace
