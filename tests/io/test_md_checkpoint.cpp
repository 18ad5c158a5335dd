// MD checkpoints: a round trip is exact, and a damaged file is refused before anything of it is
// used: any flipped bit (checksum), a wrong magic number, format version, layout tag or length,
// a cut or an extra byte.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "ScratchDir.hpp"
#include "io/ConfigFile.hpp"
#include "io/MdCheckpoint.hpp"
#include "md/MdSystem.hpp"

namespace granclock {
namespace {

namespace fs = std::filesystem;

MdCheckpoint sample_checkpoint() {
  Config cfg;
  cfg.gas.N0 = 50;
  const md::Simulation sim(md::make_setup(cfg), md::initial_state(cfg));  // at its start: a re-basing
  MdCheckpoint ck;
  ck.config_toml = resolved_toml(cfg);
  ck.wall_seconds = 1.25;
  ck.engine = sim.state();
  ck.counts.K = 3;
  ck.counts.push(0.0, {40, 0, 0}, {10, 0, 0}, {1.0, 0.0, 0.0});
  ck.crossings = md::CrossingTally(3);
  ck.crossings.n[5] = 7;
  ck.crossings.rows = 7;
  ck.crossings_bytes = 321;
  ck.profiles = md::ProfileAccumulator(3, 0.5);
  ck.profiles.count.assign(12, 2.0);
  ck.profiles.mv2.assign(12, 3.0);
  ck.profiles.samples = 4;
  return ck;
}

std::string read_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_bytes(const fs::path& f, const std::string& b) {
  std::ofstream(f, std::ios::binary | std::ios::trunc) << b;
}

class MdCheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_path("md_checkpoint_test");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ / "checkpoint.bin";
    write_md_checkpoint(file_, sample_checkpoint());
    good_ = read_bytes(file_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The message of the refusal of these bytes ("" if they were accepted).
  std::string refusal(const std::string& bytes) {
    write_bytes(file_, bytes);
    try {
      (void)read_md_checkpoint(file_);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_, file_;
  std::string good_;
};

TEST_F(MdCheckpointFile, RoundTripIsExact) {
  const MdCheckpoint a = sample_checkpoint();
  const MdCheckpoint b = read_md_checkpoint(file_);
  EXPECT_EQ(b.config_toml, a.config_toml);
  EXPECT_EQ(b.wall_seconds, a.wall_seconds);
  ASSERT_EQ(b.engine.spheres.size(), a.engine.spheres.size());
  for (std::size_t i = 0; i < a.engine.spheres.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a.engine.spheres[i], &b.engine.spheres[i], sizeof(md::SphereInit)), 0) << i;
  }
  EXPECT_EQ(b.engine.id, a.engine.id);
  EXPECT_EQ(b.counts.t, a.counts.t);
  EXPECT_EQ(b.counts.Nl, a.counts.Nl);
  EXPECT_EQ(b.crossings.n, a.crossings.n);
  EXPECT_EQ(b.crossings.rows, a.crossings.rows);
  EXPECT_EQ(b.crossings_bytes, a.crossings_bytes);
  EXPECT_EQ(b.profiles.count, a.profiles.count);
  EXPECT_EQ(b.profiles.mv2, a.profiles.mv2);
  EXPECT_EQ(b.profiles.samples, a.profiles.samples);
  EXPECT_EQ(b.profiles.dz, a.profiles.dz);
}

TEST_F(MdCheckpointFile, EveryFlippedBitIsRefused) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<std::size_t> offset(0, good_.size() - 1);
  std::uniform_int_distribution<int> bit(0, 7);
  int refused = 0;
  const int flips = 300;
  for (int k = 0; k < flips; ++k) {
    std::string bad = good_;
    const std::size_t at = k < 64 ? static_cast<std::size_t>(k) : offset(rng);  // the header, then anywhere
    bad[at] = static_cast<char>(bad[at] ^ (1 << bit(rng)));
    const std::string msg = refusal(bad);
    EXPECT_FALSE(msg.empty()) << "a flipped bit at byte " << at << " was accepted";
    refused += msg.empty() ? 0 : 1;
  }
  EXPECT_EQ(refused, flips);
}

TEST_F(MdCheckpointFile, EachHeaderFieldIsChecked) {
  const auto with = [&](std::size_t at, const void* value, std::size_t n) {
    std::string bad = good_;
    std::memcpy(bad.data() + at, value, n);
    return refusal(bad);
  };
  EXPECT_NE(with(0, "NOTACKPT", 8).find("magic"), std::string::npos);
  const std::uint32_t version = 1;
  EXPECT_NE(with(8, &version, 4).find("format version 1"), std::string::npos);
  const std::uint64_t layout = 12345;
  EXPECT_NE(with(16, &layout, 8).find("layout"), std::string::npos);
  const std::uint64_t length = 10;
  EXPECT_NE(with(24, &length, 8).find("bytes of content"), std::string::npos);
  EXPECT_NE(refusal(good_.substr(0, good_.size() / 2)).find("bytes of content"), std::string::npos);  // cut
  EXPECT_NE(refusal(good_ + "x").find("bytes of content"), std::string::npos);                        // extra byte
  EXPECT_NE(refusal(good_.substr(0, 20)).find("shorter than a header"), std::string::npos);
  EXPECT_EQ(refusal(good_), "");  // and the good file still reads
}

}  // namespace
}  // namespace granclock
