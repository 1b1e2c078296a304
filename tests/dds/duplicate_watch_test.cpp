// Two vehicle processes with one id (dds/duplicate_watch.h; docs/DDS.md, "One process per
// vehicle id"): which one stops, when, and what late samples of a dead former self do.
#include <gtest/gtest.h>

#include "dds/duplicate_watch.h"

namespace csl::dds {
namespace {

constexpr double kConfirm = 0.5, kLease = 1.5;
const Incarnation kEarlier{1'000, 7}, kSelf{2'000, 3}, kLater{3'000, 1};

// Messages of `other` every `every` seconds from `from` to `to` (the rounds of a live process).
void hear(DuplicateWatch& watch, const Incarnation& other, double from, double to,
          double every = 0.25) {
  for (double t = from; t <= to + 1e-9; t += every) watch.heard(other, t);
}

TEST(DdsDuplicateWatch, AnEarlierProcessHeardOverTheConfirmTimeMakesThisOneStop) {
  DuplicateWatch watch(kSelf, kConfirm, kLease);
  hear(watch, kEarlier, 10.0, 10.25);
  EXPECT_FALSE(watch.earlier_alive(10.25)) << "heard over 0.25 s only";
  hear(watch, kEarlier, 10.75, 10.75);
  EXPECT_EQ(watch.earlier_alive(10.75), kEarlier);
  EXPECT_FALSE(watch.later_heard(10.75));
}

// A former self killed just before this process started sent its last samples before it
// died: however many arrive late, they arrive at once and span no time.
TEST(DdsDuplicateWatch, ABurstOfLateSamplesOfAnEarlierProcessDoesNotMakeThisOneStop) {
  DuplicateWatch watch(kSelf, kConfirm, kLease);
  for (int i = 0; i < 10; ++i) watch.heard(kEarlier, 0.1 + 0.001 * i);
  EXPECT_FALSE(watch.earlier_alive(0.2));
  EXPECT_FALSE(watch.earlier_alive(5.0));
}

// Heard, silent for more than the lease, heard again: the confirm time counts again from
// the first message after the silence (two bursts a lease apart are not a live process).
TEST(DdsDuplicateWatch, AnEarlierProcessSilentForTheLeaseIsForgottenAndCountsAgain) {
  DuplicateWatch watch(kSelf, kConfirm, kLease);
  watch.heard(kEarlier, 1.0);
  watch.heard(kEarlier, 2.6);  // 1.6 s later
  EXPECT_FALSE(watch.earlier_alive(2.6));
  hear(watch, kEarlier, 2.85, 3.0);
  EXPECT_FALSE(watch.earlier_alive(3.0)) << "heard over 0.4 s since the silence";
  hear(watch, kEarlier, 3.25, 3.25);
  EXPECT_EQ(watch.earlier_alive(3.25), kEarlier);
  // Heard over the confirm time, then silent for the lease: not alive any more.
  EXPECT_FALSE(watch.earlier_alive(3.25 + kLease + 0.01));
}

TEST(DdsDuplicateWatch, ALaterProcessNeverMakesThisOneStopAndIsHeardForALease) {
  DuplicateWatch watch(kSelf, kConfirm, kLease);
  hear(watch, kLater, 1.0, 5.0);
  EXPECT_FALSE(watch.earlier_alive(5.0));
  EXPECT_TRUE(watch.later_heard(5.0));
  EXPECT_TRUE(watch.later_heard(5.0 + kLease));
  EXPECT_FALSE(watch.later_heard(5.0 + kLease + 0.01));
}

TEST(DdsDuplicateWatch, ItsOwnIncarnationCountsForNothingAndATieOfStartsGoesByTheRandomPart) {
  DuplicateWatch watch(kSelf, kConfirm, kLease);
  hear(watch, kSelf, 0, 2);
  EXPECT_FALSE(watch.earlier_alive(2));
  EXPECT_FALSE(watch.later_heard(2));
  const Incarnation same_start_lesser{kSelf.start_ns, kSelf.random - 1};
  hear(watch, same_start_lesser, 0, 2);
  EXPECT_EQ(watch.earlier_alive(2), same_start_lesser);
}

TEST(DdsDuplicateWatch, TwoProcessesDrawDifferentIncarnationsInTheOrderOfTheirStarts) {
  const Incarnation a = start_incarnation(), b = start_incarnation();
  EXPECT_NE(a, b);
  EXPECT_LE(a.start_ns, b.start_ns);
  EXPECT_GT(a.start_ns, 1'700'000'000'000'000'000) << "ns since 1970 (2023 or later)";
}

}  // namespace
}  // namespace csl::dds
