// `bulkshift rules list` and `bulkshift rules show ID` run as subprocesses.
#include <gtest/gtest.h>

#include "exe_util.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using exe::kExe;
using exe::kSource;
using exe::Outcome;
using exe::slurp;

/// A fresh folder per test (exe_util.hpp).
class Sandbox : public exe::Sandbox {
 public:
  Sandbox() : exe::Sandbox("rules") {}
};

}  // namespace

TEST(ExeRules, ListShowsEveryRule) {
  Sandbox s;
  const Outcome r = s.run({"rules", "list"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* id : {"imsbc.5.3.3.trim_30_35", "is2008.a2.2.1.area_0_30", "grain.a7.heel", "solas.xii.14.hold_10pct",
                         "bulkshift.m1_residual"})
    EXPECT_NE(r.out.find(id), std::string::npos) << id;
  EXPECT_NE(r.out.find("32 rules in 5 rule sets"), std::string::npos) << r.out;
}

TEST(ExeRules, ShowOneAndUnknown) {
  Sandbox s;
  Outcome r = s.run({"rules", "show", "is2008.a2.2.4.gm0"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2.2.4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.15"), std::string::npos) << r.out;
  r = s.run({"rules", "show", "no.such.rule"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no rule with the id \"no.such.rule\""), std::string::npos) << r.err;
  r = s.run({"rules", "frobnicate"});
  EXPECT_EQ(r.code, 2);
  r = s.run({"rules", "show"});
  EXPECT_EQ(r.code, 2);
}
