#include <gtest/gtest.h>

#include "ScratchDir.hpp"

#include <cmath>
#include <filesystem>

#include "io/ConfigFile.hpp"
#include "io/CountsCsv.hpp"

using namespace granclock;

TEST(CountsCsv, RoundTripsExactlyIncludingNaN) {
  CountSeries c;
  c.K = 2;
  c.push(0, {1.0 / 3, 2}, {0.1, 0.2}, {NAN, 5});
  c.push(0.5, {3, 4e-300}, {0, 1e10}, {1, 2});
  const auto dir = test::fresh_scratch_dir("counts");
  write_counts_csv(c, dir / "counts.csv");
  const auto d = read_counts_csv(dir / "counts.csv");
  EXPECT_EQ(counts_csv_text(d), counts_csv_text(c));
  EXPECT_EQ(d.Nl[0][0], 1.0 / 3);
  EXPECT_TRUE(std::isnan(d.T[0][0]));
  EXPECT_EQ(counts_csv_text(c).substr(0, 30), "t,Nl_1,Nl_2,Nh_1,Nh_2,T_1,T_2\n");
  std::filesystem::remove_all(dir);
}

TEST(CountsCsv, MalformedTablesAreReportedWithLine) {
  const auto dir = test::fresh_scratch_dir("counts_bad");
  write_file_atomic(dir / "a.csv", "t,Nl_1,Nh_1,T_1\n0,1,2\n");
  EXPECT_THROW((void)read_counts_csv(dir / "a.csv"), std::runtime_error);
  write_file_atomic(dir / "b.csv", "t,Nl_1,Nh_1,T_1\n0,1,x,3\n");
  try {
    (void)read_counts_csv(dir / "b.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}
