// Diagnostics and their printer: bounded in what they keep and in what they print.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>

#include "support/diagnostic_printer.h"
#include "support/diagnostics.h"

namespace csl {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

TEST(Diagnostics, KeepsTheFirstHundredErrorsAndCountsTheRest) {
  Diagnostics ds;
  for (int i = 0; i < 16'000; ++i) ds.error(Location{}, "e" + std::to_string(i));
  EXPECT_EQ(ds.error_count(), 16'000u);
  EXPECT_EQ(ds.all().size(), kDefaultDiagnosticLimit);
  EXPECT_EQ(ds.dropped_errors(), 16'000u - kDefaultDiagnosticLimit);
  EXPECT_EQ(summary_line(ds), "16000 errors generated. 15900 more errors not shown.");
}

TEST(Diagnostics, CapsWarningsApartFromErrors) {
  Diagnostics ds(2);
  for (int i = 0; i < 5; ++i) ds.warning(Location{}, "w");
  ds.error(Location{}, "e");
  EXPECT_TRUE(ds.has_errors());
  EXPECT_EQ(ds.all().size(), 3u);
  EXPECT_EQ(ds.dropped_warnings(), 3u);
  EXPECT_THAT(summary_line(ds), HasSubstr("3 more warnings not shown."));
}

TEST(Diagnostics, AppendingKeepsTheCountsOfWhatTheOtherDropped) {
  Diagnostics part(1);
  for (int i = 0; i < 3; ++i) part.error(Location{}, "e");
  Diagnostics all;
  all.append(part);
  EXPECT_EQ(all.error_count(), 3u);
  EXPECT_EQ(all.dropped_errors(), 2u);
}

TEST(DiagnosticPrinter, ShowsAWindowOfALongLineAroundTheColumn) {
  SourceManager sources;
  std::string line(100'000, 'x');
  line.replace(50'000, 3, "BAD");
  SourceId id = sources.add("long.xml", line + "\n");
  std::ostringstream out;
  Diagnostic d;
  d.location = Location{id, 1, 50'001};
  d.message = "bad";
  print_diagnostic(out, sources, d);
  std::istringstream lines(out.str());
  std::string head, excerpt, caret;
  std::getline(lines, head);
  std::getline(lines, excerpt);
  std::getline(lines, caret);
  EXPECT_EQ(head, "long.xml:1:50001: error: bad");
  EXPECT_LE(excerpt.size(), 206u);
  EXPECT_EQ(excerpt.substr(0, 3), "...");
  EXPECT_EQ(excerpt.substr(excerpt.size() - 3), "...");
  ASSERT_EQ(caret.back(), '^');
  EXPECT_EQ(excerpt.substr(caret.size() - 1, 3), "BAD");
}

TEST(DiagnosticPrinter, SixteenThousandErrorsOnOneLongLineAreQuick) {
  // Printing each must not cost the length of the line (it was 105 s for this).
  SourceManager sources;
  SourceId id = sources.add("one-line.xml", std::string(2'000'000, 'x') + "\n");
  Diagnostics ds(0);
  for (std::uint32_t i = 0; i < 16'000; ++i) ds.error(Location{id, 1, 1 + i * 100}, "e");
  std::ostringstream out;
  auto start = std::chrono::steady_clock::now();
  print_diagnostics(out, sources, ds);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0);
  EXPECT_LT(out.str().size(), 16'000u * 450u);
}

TEST(DiagnosticPrinter, ShortLinesArePrintedWholeWithTheirCaret) {
  SourceManager sources;
  SourceId id = sources.add("a.csl", "mission 1 = visit\tpoint;\n");
  std::ostringstream out;
  Diagnostic d;
  d.location = Location{id, 1, 20};
  d.message = "m";
  print_diagnostic(out, sources, d);
  EXPECT_EQ(out.str(), "a.csl:1:20: error: m\nmission 1 = visit\tpoint;\n                 \t ^\n");
  EXPECT_THAT(out.str(), Not(HasSubstr("...")));
}

TEST(DiagnosticPrinter, DiagnosticsTextIsWhatPrintDiagnosticsPrints) {
  SourceManager sources;
  SourceId id = sources.add("a.csl", "mission 1 = visit point;\n");
  Diagnostics ds;
  ds.error(Location{id, 1, 9}, "first");
  ds.warning(Location{id, 1, 1}, "second");
  std::ostringstream out;
  print_diagnostics(out, sources, ds);
  EXPECT_EQ(diagnostics_text(sources, ds), out.str());
  EXPECT_THAT(diagnostics_text(sources, ds), HasSubstr("1 error and 1 warning"));
  EXPECT_EQ(diagnostics_text(sources, Diagnostics{}), "");
}

}  // namespace
}  // namespace csl
