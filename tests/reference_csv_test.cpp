// reference.csv: the strict format (one message naming line and column per problem), and
// the spline through its points (known values, C2).
#include "skidpad/app/reference_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "skidpad/core/profile.hpp"

namespace skidpad {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_reference_csv(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ReferenceCsv, ReadsRowsWithOrWithoutAFinalNewlineOrCr) {
  for (const char* text : {"t,v_yr,v_thetar\n0,1,0\n1,1.5,-0.25\n",
                           "t,v_yr,v_thetar\n0,1,0\n1,1.5,-0.25",
                           "t,v_yr,v_thetar\r\n0,1,0\r\n1,1.5,-0.25\r\n"}) {
    const ReferenceSamples r = parse_reference_csv(text);
    EXPECT_EQ(r.t, (std::vector<double>{0.0, 1.0})) << text;
    EXPECT_EQ(r.v_yr, (std::vector<double>{1.0, 1.5}));
    EXPECT_EQ(r.v_thetar, (std::vector<double>{0.0, -0.25}));
  }
  EXPECT_EQ(parse_reference_csv("t,v_yr,v_thetar\n0,1e-3,2E2\n0.5,-0,3\n").v_thetar[0], 200.0);
}

TEST(ReferenceCsv, EveryBadFileGetsOneMessageNamingLineAndColumn) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "line 1: empty file"},
      {"t,v_yr\n0,1\n1,1\n", "line 1: the header must be exactly t,v_yr,v_thetar, got 't,v_yr'"},
      {"t,v_yr,v_thetar,x\n", "line 1: the header must be exactly"},
      {"t, v_yr, v_thetar\n", "line 1: the header must be exactly"},
      {"t,v_yr,v_thetar\n0,1,0\n", "line 2: at least 2 rows are needed, got 1"},
      {"t,v_yr,v_thetar\n", "at least 2 rows are needed, got 0"},
      {"t,v_yr,v_thetar\n0,1,0\n1,1,0,7\n", "line 3: more than 3 columns"},
      {"t,v_yr,v_thetar\n0,1,0\n1,1\n", "line 3, column 3 (v_thetar): missing"},
      {"t,v_yr,v_thetar\n0,1,0\n1,abc,0\n", "line 3, column 2 (v_yr): expected a number, got 'abc'"},
      {"t,v_yr,v_thetar\n0,1,0\n1,1,0.1x\n", "line 3, column 3 (v_thetar): expected a number, got '0.1x'"},
      {"t,v_yr,v_thetar\n0,1,0\n1, 1,0\n", "line 3, column 2 (v_yr): expected a number, got ' 1'"},
      {"t,v_yr,v_thetar\n0,1,0\n1,1,\n", "line 3, column 3 (v_thetar): expected a number, got ''"},
      {"t,v_yr,v_thetar\n0,1,0\n1,inf,0\n", "line 3, column 2 (v_yr): must be finite, got 'inf'"},
      {"t,v_yr,v_thetar\n0,1,0\n0,1,0\n", "line 3, column 1 (t): must increase strictly (0 after 0)"},
      {"t,v_yr,v_thetar\n1,1,0\n0.5,1,0\n", "line 3, column 1 (t): must increase strictly"},
      {"t,v_yr,v_thetar\n0,1,0\n\n1,1,0\n", "line 3: blank line"},
      {"t,v_yr,v_thetar\n0,1,0\n1,1,0\njunk\n", "line 4, column 1 (t): expected a number, got 'junk'"},
  };
  for (const auto& [text, what] : cases) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(what), std::string::npos) << "input:\n" << text << "\nmessage: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(ReferenceCsv, TheSplineInterpolatesThePointsAndIsC2) {
  const ReferenceSamples r = parse_reference_csv(
      "t,v_yr,v_thetar\n0,1,0\n1,1.5,0.2\n2.5,1.2,0.1\n4,0.8,-0.3\n");
  const SplineProfile p = make_spline(r.t, r.v_yr);
  for (std::size_t k = 0; k < r.t.size(); ++k)
    EXPECT_NEAR(evaluate(p, r.t[k]).v, r.v_yr[k], 1e-12) << "at t = " << r.t[k];
  // Natural ends: v'' = 0 at the first and last point.
  EXPECT_NEAR(evaluate(p, 1e-9).ddv, 0.0, 1e-6);
  EXPECT_NEAR(evaluate(p, 4.0 - 1e-9).ddv, 0.0, 1e-6);
  // C2 at the interior knots: v, v', v'' agree from both sides.
  for (double knot : {1.0, 2.5}) {
    const ProfileValue a = evaluate(p, knot - 1e-9), b = evaluate(p, knot + 1e-9);
    EXPECT_NEAR(a.v, b.v, 1e-8) << knot;
    EXPECT_NEAR(a.dv, b.dv, 1e-7) << knot;
    EXPECT_NEAR(a.ddv, b.ddv, 1e-6) << knot;
  }
  // A straight line through the points is reproduced exactly between them.
  const SplineProfile line = make_spline({0.0, 1.0, 3.0}, {1.0, 2.0, 4.0});
  EXPECT_NEAR(evaluate(line, 2.2).v, 3.2, 1e-12);
  EXPECT_NEAR(evaluate(line, 2.2).dv, 1.0, 1e-12);
}

}  // namespace
}  // namespace skidpad
