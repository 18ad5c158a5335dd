// io/MdOutputs: crossings.csv as CrossingLog writes it reads back exactly; a malformed file is
// refused with its name and the line.
#include <gtest/gtest.h>

#include "ScratchDir.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include "io/ConfigFile.hpp"
#include "io/MdOutputs.hpp"

using namespace granclock;

namespace {

const std::string kHeader = "t,id,species,from,to,y,z\n";

// The message of the std::runtime_error that reading `file` throws ("" when none is thrown).
std::string read_error(const std::filesystem::path& file) {
  try {
    (void)read_crossings_csv(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CrossingsCsv, RoundTripsThroughTheWriterBitForBit) {
  const auto dir = test::fresh_scratch_dir("crossings_rt");
  const auto file = dir / "crossings.csv";
  // Reals that need all 17 digits, both species, both directions, a wrap-around crossing (3 -> 1).
  const std::vector<md::Crossing> written{
      {1.0 / 3.0, 5, 0, 0, 1, 60.0, 0.1 + 0.2, 66.123456789012345},
      {2.5e4, 7, 1, 2, 0, 0.0, 59.0, 69.99999999999999},
      {2.5e4 + 1e-9, 7, 1, 0, 2, 180.0, 1.0 / 7.0, 68.0},
  };
  const std::vector<std::uint32_t> ids{12, 0, 4'000'000'000U};
  {
    CrossingLog log(file, false, 0);
    for (std::size_t k = 0; k < written.size(); ++k) log.add(written[k], ids[k]);
    (void)log.flush();
  }
  const auto read = read_crossings_csv(file);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t k = 0; k < written.size(); ++k) {
    EXPECT_EQ(read[k].t, written[k].t) << k;
    EXPECT_EQ(read[k].id, ids[k]) << k;
    EXPECT_EQ(read[k].species, written[k].species) << k;
    EXPECT_EQ(read[k].from, written[k].from + 1) << k;  // 1-based in the file and in the record
    EXPECT_EQ(read[k].to, written[k].to + 1) << k;
    EXPECT_EQ(read[k].y, written[k].y) << k;
    EXPECT_EQ(read[k].z, written[k].z) << k;
  }
  std::filesystem::remove_all(dir);
}

TEST(CrossingsCsv, HeaderOnlyIsAnEmptyLog) {
  const auto dir = test::fresh_scratch_dir("crossings_empty");
  {
    CrossingLog log(dir / "c.csv", false, 0);
    (void)log.flush();
  }
  EXPECT_TRUE(read_crossings_csv(dir / "c.csv").empty());
  std::filesystem::remove_all(dir);
}

TEST(CrossingsCsv, MalformedFilesNameTheFileAndLine) {
  const auto dir = test::fresh_scratch_dir("crossings_bad");
  const std::string good = "1.5,3,light,1,2,4,67\n";
  struct Case {
    const char* name;
    std::string text;
    std::string where;  // ":line:" expected in the message
    std::string what;   // and this
  };
  const std::vector<Case> cases{
      {"empty", "", ":1:", "empty"},
      {"wrong_header", "t,id,species,from,to,y\n" + good, ":1:", "header"},
      {"short_row", kHeader + good + "2.5,3,light,1,2,4\n", ":3:", "6 fields"},
      {"long_row", kHeader + "2.5,3,light,1,2,4,67,8\n", ":2:", "8 fields"},
      {"non_numeric_t", kHeader + good + good + "x,3,light,1,2,4,67\n", ":4:", "'t'"},
      {"trailing_junk", kHeader + "2.5,3,light,1,2,4,67abc\n", ":2:", "'z'"},
      {"empty_field", kHeader + "2.5,,light,1,2,4,67\n", ":2:", "'id'"},
      {"negative_id", kHeader + "2.5,-3,light,1,2,4,67\n", ":2:", "'id'"},
      {"fractional_compartment", kHeader + "2.5,3,light,1.5,2,4,67\n", ":2:", "'from'"},
      {"not_finite", kHeader + "nan,3,light,1,2,4,67\n", ":2:", "finite"},
      {"unknown_species", kHeader + good + "2.5,3,medium,1,2,4,67\n", ":3:", "medium"},
      {"zero_based", kHeader + "2.5,3,heavy,0,1,4,67\n", ":2:", "compartments"},
      {"from_is_to", kHeader + "2.5,3,heavy,2,2,4,67\n", ":2:", "compartments"},
      {"cut_last_row", kHeader + good + "2.5,3,li", ":3:", "newline"},
  };
  for (const auto& c : cases) {
    const auto file = dir / (std::string(c.name) + ".csv");
    write_file_atomic(file, c.text);
    const std::string msg = read_error(file);
    ASSERT_FALSE(msg.empty()) << c.name << ": accepted";
    EXPECT_NE(msg.find(file.string() + c.where), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << c.name << ": " << msg;
  }
  EXPECT_NE(read_error(dir / "missing.csv").find("missing.csv"), std::string::npos);
  std::filesystem::remove_all(dir);
}
