// The shared value checks: their messages and the divides-within-rounding rule.
#include "skidpad/core/checks.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace skidpad {
namespace {

std::string message_of(void (*check)(const std::string&, double), double value) {
  try {
    check("a.b", value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Checks, NumbersAreWrittenInShortestRoundTripForm) {
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(30.0), "30");
  EXPECT_EQ(number_text(1e-300), "1e-300");
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(Checks, EachCheckNamesKeyProblemAndValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of(require_finite, nan), "a.b: must be finite (nan)");
  EXPECT_EQ(message_of(require_finite, 1.0), "");
  EXPECT_EQ(message_of(require_positive, 0.0), "a.b: must be finite and > 0 (0)");
  EXPECT_EQ(message_of(require_positive, 1e-300), "");
  EXPECT_EQ(message_of(require_non_negative, -1.0), "a.b: must be finite and >= 0 (-1)");
  EXPECT_EQ(message_of(require_non_negative, 0.0), "");
  EXPECT_THROW(require_in("a.b", nan, 0.0, 1.0), std::invalid_argument);
  try {
    require_in("a.b", 2.0, 0.0, 1.0, "s");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a.b: must be in [0, 1] s (2)");
  }
}

TEST(Checks, DividesAllowsRoundingOnlyAndNeedsAWholeNumberOfSteps) {
  EXPECT_TRUE(divides(1e-3, 0.01));
  EXPECT_TRUE(divides(0.1, 0.3));   // 0.3 / 0.1 = 2.9999999999999996
  EXPECT_FALSE(divides(0.003, 0.01));
  EXPECT_FALSE(divides(0.02, 0.01));  // less than one step
  EXPECT_FALSE(divides(0.0, 0.01));
  try {
    require_divides("mujoco.timestep", 0.003, "controller.te", 0.01);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "mujoco.timestep: must divide controller.te (timestep = 0.003, te = 0.01)");
  }
}

}  // namespace
}  // namespace skidpad
