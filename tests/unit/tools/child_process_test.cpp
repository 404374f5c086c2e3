// The peak memory that `fleetmap sim` reports per process (tools/fleetmap/child_process.hpp):
// the child's own, not the launcher's. wait4's ru_maxrss alone gave the launcher's high-water
// mark for every small child (docs/benchmark.md, "The other 13 KTH floors, K = 1, 2, 8").
#include "tools/fleetmap/child_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace fleetmap::cli {
namespace {

using namespace std::chrono_literals;

std::string LogPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fleetmap_" + name + ".log")).string();
}

// Touches `mib` MiB so that this process's VmHWM is at least that.
std::vector<char> Ballast(std::size_t mib) {
  std::vector<char> v(mib << 20);
  for (std::size_t i = 0; i < v.size(); i += 4096) v[i] = 1;
  return v;
}

TEST(ChildProcess, ASmallChildOfALargeLauncherReportsItsOwnPeak) {
  const std::vector<char> ballast = Ballast(200);
  ChildProcess child("sleep", {"/bin/sleep", "0.5"}, LogPath("sleep"));
  ASSERT_EQ(child.WaitFor(10s), 0);
  ASSERT_TRUE(child.MaxRssMiB());
  EXPECT_GT(*child.MaxRssMiB(), 0.0);
  EXPECT_LT(*child.MaxRssMiB(), 50.0)
      << "the launcher holds " << ballast.size() / (1 << 20) << " MiB; sleep needs a few";
}

TEST(ChildProcess, AChildLargerThanItsLauncherReportsItsPeak) {
  // perl-base is essential in Debian: a 300 MiB string, held for half a second.
  ChildProcess child(
      "perl",
      {"/usr/bin/perl", "-e", "my $x = 'a' x (300 << 20); select(undef, undef, undef, 0.5);"},
      LogPath("perl"));
  ASSERT_EQ(child.WaitFor(20s), 0);
  ASSERT_TRUE(child.MaxRssMiB());
  EXPECT_GT(*child.MaxRssMiB(), 290.0);
  EXPECT_LT(*child.MaxRssMiB(), 700.0);
}

}  // namespace
}  // namespace fleetmap::cli
