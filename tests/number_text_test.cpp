// Numbers as text: shortest round trip, and the shortest decimal near a value.
#include "skidpad/app/number_text.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

namespace skidpad {
namespace {

TEST(NumberText, ShortestRoundTrip) {
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(30.0), "30");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng);
    EXPECT_EQ(std::strtod(number_text(x).c_str(), nullptr), x);
  }
}

TEST(NumberText, DecimalIsTheShortestWithinTheTolerance) {
  EXPECT_EQ(decimal_text(0.30000000000000004, 1e-12), "0.3");
  EXPECT_EQ(decimal_text(-0.8999999999999999, 1e-12), "-0.9");
  EXPECT_EQ(decimal_text(-1e-17, 1e-12), "0");  // not "-0"
  EXPECT_EQ(decimal_text(2.5e20, 1e-12), "2.5e+20");
  EXPECT_EQ(decimal_text(1.0 / 3.0, 1e-12), "0.333333333333");
  EXPECT_EQ(decimal_text(1.0 / 3.0, 0.0), number_text(1.0 / 3.0));  // none closer: as is
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng);
    EXPECT_LE(std::abs(std::strtod(decimal_text(x, 1e-9).c_str(), nullptr) - x), 1e-9);
  }
}

}  // namespace
}  // namespace skidpad
