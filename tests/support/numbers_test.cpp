// The one number parser of both syntaxes (support/numbers.h).
#include <gtest/gtest.h>

#include "support/numbers.h"

namespace csl {
namespace {

TEST(Numbers, ANumberTooSmallForADoubleIsRoundedToZero) {
  EXPECT_EQ(parse_number("1e-400"), 0.0);
  EXPECT_EQ(parse_number("-1e-400"), 0.0);
  EXPECT_EQ(format_number(*parse_number("-1e-400")), "0");
}

TEST(Numbers, ASubnormalIsKept) {
  std::optional<double> tiny = parse_number("4e-320");
  ASSERT_TRUE(tiny);
  EXPECT_GT(*tiny, 0.0);
  EXPECT_EQ(parse_number(format_number(*tiny)), tiny);
}

TEST(Numbers, ANumberTooLargeForADoubleIsNotANumber) {
  EXPECT_FALSE(parse_number("1e400"));
  EXPECT_FALSE(parse_number("-1e400"));
  EXPECT_FALSE(parse_number("1e-400x"));
  EXPECT_FALSE(parse_number("nan"));
  EXPECT_FALSE(parse_number("inf"));
}

}  // namespace
}  // namespace csl
