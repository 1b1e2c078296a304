// The event stream's ids (server/event_id.h): this process's epoch, then its number.
#include <gtest/gtest.h>

#include "server/event_id.h"

namespace csl::server {
namespace {

TEST(EventId, IsTheEpochAndTheNumber) { EXPECT_EQ(format_event_id("0a1b2c3d", 17), "0a1b2c3d-17"); }

TEST(EventId, ReadsBackTheNumberOfAnIdOfThisEpochOnly) {
  EXPECT_EQ(parse_event_id("0a1b2c3d", "0a1b2c3d-17"), 17);
  EXPECT_EQ(parse_event_id("0a1b2c3d", "0a1b2c3d-0"), 0);
  EXPECT_EQ(parse_event_id("0a1b2c3d", "ffffffff-17"), std::nullopt) << "another process's";
  EXPECT_EQ(parse_event_id("0a1b2c3d", "17"), std::nullopt) << "a number alone";
}

TEST(EventId, RefusesWhatIsNotAnId) {
  for (const char* text : {"", "0a1b2c3d", "0a1b2c3d-", "0a1b2c3d--1", "0a1b2c3d-1x", "0a1b2c3d-+1",
                           "0a1b2c3d-99999999999999999999", "0a1b2c3d 1", "0a1b2c3-1"}) {
    EXPECT_EQ(parse_event_id("0a1b2c3d", text), std::nullopt) << text;
  }
}

TEST(EventId, EpochsAreEightHexDigitsDrawnAfresh) {
  const std::string a = new_event_epoch();
  const std::string b = new_event_epoch();
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos) << a;
  EXPECT_NE(a, b);  // 1 in 4 billion
}

}  // namespace
}  // namespace csl::server
