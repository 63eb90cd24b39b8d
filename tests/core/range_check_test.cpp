// CheckRange / CheckRule messages of core/range_check.hpp. Truth values: the message format the
// schema layer expects ("<field>: <rule>"), written out by hand, and the IEEE rule that NaN compares
// false (so NaN is outside every range).
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/input_error.hpp"
#include "core/range_check.hpp"
#include "input_error_message.hpp"

namespace magsim {
namespace {

using magsim_test::InputErrorMessage;

TEST(core_range_check, InsideTheRangePassesAtBothClosedEnds) {
  EXPECT_NO_THROW(CheckRange(0.0, 0.0, 1.0, "x", "s"));
  EXPECT_NO_THROW(CheckRange(1.0, 0.0, 1.0, "x", "s"));
  EXPECT_NO_THROW(CheckRange(std::numeric_limits<double>::infinity(), 0.0, std::numeric_limits<double>::infinity(),
                             "x", "s", LowerBound::kOpen));
}

TEST(core_range_check, MessageNamesTheFieldTheRangeTheUnitAndTheShortestValue) {
  EXPECT_EQ(InputErrorMessage([] { CheckRange(10.0000001, 0.0, 10.0, "sample_period_s", "s"); }),
            "sample_period_s: must be in [0, 10] s, got 10.0000001");
  EXPECT_EQ(InputErrorMessage([] { CheckRange(0.0, 0.0, 0.2, "initial_bias_sigma_rad_s", "rad/s", LowerBound::kOpen); }),
            "initial_bias_sigma_rad_s: must be in (0, 0.2] rad/s, got 0");
  EXPECT_EQ(InputErrorMessage([] { CheckRange(-1.0, 0.0, 1.0, "scale_factor[2]", ""); }),
            "scale_factor[2]: must be in [0, 1], got -1");
}

TEST(core_range_check, NanIsOutsideEveryRange) {
  EXPECT_EQ(InputErrorMessage([] { CheckRange(std::numeric_limits<double>::quiet_NaN(), -1.0, 1.0, "noise", "rad"); }),
            "noise: must be in [-1, 1] rad, got nan");
}

TEST(core_range_check, RuleMessageIsFieldColonRule) {
  EXPECT_NO_THROW(CheckRule(true, "a", "b"));
  EXPECT_EQ(InputErrorMessage([] { CheckRule(false, "head_normals_B", "must list 3 to 16 heads, got 2"); }),
            "head_normals_B: must list 3 to 16 heads, got 2");
}

}  // namespace
}  // namespace magsim
