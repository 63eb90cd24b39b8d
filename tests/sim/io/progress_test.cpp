// The progress display of `magsim run` and `magsim mc` (sim/io/progress.hpp). Truth: the rules in its
// header — plain lines at every 10 % when stderr is not a terminal (it is a file while captured),
// nothing at all during the quiet period, a final line only when asked or once started.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "sim/io/progress.hpp"

namespace magsim {
namespace {

using testing::internal::CaptureStderr;
using testing::internal::GetCapturedStderr;

TEST(Progress, PlainLinesAtEveryTenthAndAFinalLine) {
  CaptureStderr();
  {
    Progress p("mc", "runs", 20, true);
    for (int i = 0; i < 20; ++i) p.Tick();
    p.Finish();
  }
  const std::string err = GetCapturedStderr();
  EXPECT_NE(err.find("mc: 2/20 runs (10%)"), std::string::npos) << err;
  EXPECT_NE(err.find("mc: 20/20 runs (100%)"), std::string::npos) << err;
  EXPECT_EQ(err.find("mc: 1/20"), std::string::npos) << "printed before the first tenth:\n" << err;
  EXPECT_NE(err.find("mc: 20 runs in "), std::string::npos) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos) << "no bar redraws in a file:\n" << err;
}

TEST(Progress, SilentDuringTheQuietPeriod) {
  CaptureStderr();
  {
    Progress p("run", "steps", 1000, true, /*quiet_for_s=*/3600.0);
    for (int k = 0; k <= 1000; k += 10) p.Advance(k);
    p.Finish(/*always=*/false, 1000);
  }
  EXPECT_EQ(GetCapturedStderr(), "");
}

TEST(Progress, StartsAtOnceAfterTheQuietPeriodAndEndsWithTheFinalCount) {
  CaptureStderr();
  {
    Progress p("run", "steps", 1000, true, /*quiet_for_s=*/0.01);
    p.Advance(10);  // inside the quiet period
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    p.Advance(50);
    p.Finish(/*always=*/false, 1000);
  }
  const std::string err = GetCapturedStderr();
  EXPECT_EQ(err.find("10/1000"), std::string::npos) << err;
  EXPECT_NE(err.find("run: 50/1000 steps (5%)"), std::string::npos) << err;
  EXPECT_NE(err.find("run: 1000 steps in "), std::string::npos) << err;
}

TEST(Progress, DisabledPrintsNothing) {
  CaptureStderr();
  {
    Progress p("mc", "runs", 5, false);
    for (int i = 0; i < 5; ++i) p.Tick();
    p.Finish();
  }
  EXPECT_EQ(GetCapturedStderr(), "");
}

}  // namespace
}  // namespace magsim
