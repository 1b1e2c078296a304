// The client library of `cslc submit|state|watch|history` (client/): its parts that need
// no server. The commands themselves run against real servers in client_blackbox.sh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/prepatch_render.h"
#include "client/connection.h"
#include "client/event_stream.h"
#include "client/server_diagnostics.h"
#include "client/state_text.h"
#include "client/token.h"
#include "support/diagnostic_printer.h"
#include "tests/common/temp_dir.h"

namespace csl::client {
namespace {

namespace fs = std::filesystem;

TEST(EventStreamParser, CutsEventsAcrossChunksAndSkipsComments) {
  EventStreamParser parser;
  EXPECT_TRUE(parser.feed("id: 4\nevent: cy").empty());
  EXPECT_TRUE(parser.feed("cle\ndata: {\"a\":1}\n").empty());
  std::vector<StreamEvent> events = parser.feed("\n: keep-alive\n\nid: 5\r\ndata: x\r\ndata: y\r\n\r\n");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].id, "4");
  EXPECT_EQ(events[0].type, "cycle");
  EXPECT_EQ(events[0].data, "{\"a\":1}");
  EXPECT_EQ(events[1].id, "5");
  EXPECT_EQ(events[1].type, "message");
  EXPECT_EQ(events[1].data, "x\ny");
  EXPECT_FALSE(parser.failed());
}

TEST(EventStreamParser, FailsOnAnEventLargerThanItsBound) {
  EventStreamParser parser;
  parser.feed("data: " + std::string(kMaxStreamEventBytes + 1, 'x'));
  EXPECT_TRUE(parser.failed());
}

TEST(EventLines, GiveOneLinePerPatchFiringAndTaskChangeWithTimeWhatAndWho) {
  StreamEvent event{"9", "cycle",
                    R"({"cycle":3,"time":12.5,"patch":{"number":2,"status":"applied","author":"ann"},)"
                    R"("firings":["T1"],"tasks":[{"task":"p1","mission":"P","from":null,"to":"todo",)"
                    R"("agent":"","cause":"patch"},{"task":"p0","mission":"7","from":"todo",)"
                    R"("to":"assigned","agent":"uav1","cause":"ccs"}]})"};
  std::vector<std::string> lines = event_lines(event);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[0].find("12.50  patch 2 applied"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("ann"), std::string::npos);
  EXPECT_NE(lines[1].find("transition T1 fired"), std::string::npos);
  EXPECT_NE(lines[2].find("task p1 (P) created todo"), std::string::npos) << lines[2];
  EXPECT_NE(lines[3].find("task p0 (7) todo -> assigned"), std::string::npos);
  EXPECT_NE(lines[3].find("uav1 (ccs)"), std::string::npos);
  EXPECT_TRUE(event_lines({"1", "vehicles", "{}"}).empty());
  EXPECT_EQ(event_lines({"1", "resync", "{}"}).size(), 1u);
}

TEST(HistoryText, OrdersTheJournalByCycleAndSaysWhenItIsTruncated) {
  std::string error;
  auto text = history_text(
      R"({"patches":[{"number":1,"author":"ann","status":"applied","cycle":2,"time":0.5}],)"
      R"("firings":[{"cycle":1,"time":0.25,"transition":"T"}],"task_events":[],"truncated":true})",
      error);
  ASSERT_TRUE(text) << error;
  EXPECT_LT(text->find("transition T fired"), text->find("patch 1 applied"));
  EXPECT_NE(text->find("truncated"), std::string::npos);
  EXPECT_FALSE(history_text("[]", error));
}

TEST(ServerDiagnostics, AreLocatedInTheLocalFileAndPrintedWithItsLineAndCaret) {
  SourceManager sources;
  const SourceId id = sources.add("local/patch.csl", "rpl {\n  add token q1 in Q\n}\n");
  Diagnostics diagnostics;
  const std::size_t added = add_server_diagnostics(
      R"({"error":"the patch does not parse or check","diagnostics":[{"line":2,"column":20,)"
      R"("severity":"error","message":"expected ';'","code":"","notes":[]}]})",
      id, "fallback", diagnostics);
  ASSERT_EQ(added, 1u);
  std::ostringstream printed;
  print_diagnostics(printed, sources, diagnostics);
  EXPECT_NE(printed.str().find("local/patch.csl:2:20: error: expected ';'"), std::string::npos) << printed.str();
  EXPECT_NE(printed.str().find("  add token q1 in Q\n"), std::string::npos);
  EXPECT_NE(printed.str().find("^"), std::string::npos);
}

TEST(ServerDiagnostics, WithoutAnyGiveTheAnswersErrorOrTheFallback) {
  Diagnostics diagnostics;
  add_server_diagnostics(R"({"error":"the token is not valid","diagnostics":[]})", SourceId{}, "x", diagnostics);
  add_server_diagnostics("<html>", SourceId{}, "HTTP 502", diagnostics);
  ASSERT_EQ(diagnostics.all().size(), 2u);
  EXPECT_EQ(diagnostics.all()[0].message, "the token is not valid");
  EXPECT_EQ(diagnostics.all()[1].message, "HTTP 502");
}

TEST(TokenFile, IsReadWithoutItsNewlineAndRefusedWhenEmptyOrASymlink) {
  test::TempDir dir("csl-client-test");
  std::string error;
  EXPECT_EQ(read_token_file(dir.write("t", "abc123\n"), error), "abc123");
  EXPECT_FALSE(read_token_file(dir.write("empty", "\n"), error));
  EXPECT_NE(error.find("empty"), std::string::npos);
  EXPECT_FALSE(read_token_file(dir.write("two", "a\nb\n"), error));
  fs::create_symlink(dir.path() / "t", dir.path() / "link");
  EXPECT_FALSE(read_token_file((dir.path() / "link").string(), error));
  EXPECT_NE(error.find("symbolic link"), std::string::npos) << error;
  EXPECT_FALSE(read_token_file(dir.write("big", std::string(kMaxTokenFileBytes + 1, 'a')), error));
}

TEST(Connection, RefusesAUrlThatIsNotHttpHostPort) {
  std::string error;
  EXPECT_FALSE(Connection::open({"ftp://x", "", 5, 30}, error));
  EXPECT_NE(error.find("not a server URL"), std::string::npos);
  EXPECT_FALSE(Connection::open({"http://host:80/api/v1", "", 5, 30}, error));
  EXPECT_TRUE(Connection::open({"http://127.0.0.1:8080/", "", 5, 30}, error));
  EXPECT_TRUE(Connection::open({"http://[::1]:8080", "", 5, 30}, error));
}

TEST(Connection, ToAPortNobodyListensOnIsOneSentenceNamingTheUrl) {
  std::string error;
  auto connection = Connection::open({"http://127.0.0.1:1", "", 2, 2}, error);
  ASSERT_TRUE(connection);
  EXPECT_FALSE(connection->get("/api/v1/state", error));
  EXPECT_EQ(error.find("cannot reach the server at http://127.0.0.1:1: "), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(PrePatchText, FromJsonRefusesADocumentThatIsNotAReport) {
  std::string error;
  EXPECT_FALSE(analysis::render_text_from_json("{\"applies\": true}", error));
  EXPECT_NE(error.find("lacks a field"), std::string::npos) << error;
  EXPECT_FALSE(analysis::render_text_from_json("nope", error));
}

TEST(StateText, PrintsSummaryTxtsTaskTableWithTheLiveStatuses) {
  const std::string state =
      R"({"time":3.0,"cycle":12,"next_rpl":2,"tasks":[{"id":"p1","mission":"P","status":"assigned",)"
      R"("agent":"uav1","created":1.0,"status_time":2.0,"step":0,"cost":0}],"resources":[{"id":"uav1",)"
      R"("task":"p1","status":"assigned","status_time":2.0,"lat":35.7,"lon":-120.7,"alt":100,)"
      R"("heading":90,"velocity":null,"fuel_level":null,"battery_level":null,"error":null}],)"
      R"("tokens":[{"mission":"P","task":"p1"}],"controller":{"missions":[{"id":"P","name":null,)"
      R"("parent":null,"primitive":"TRAVEL"}],"transitions":[]}})";
  const std::string history =
      R"({"task_events":[{"cycle":4,"time":1.0,"task":"p1","mission":"P","from":null,"to":"todo",)"
      R"("agent":"","cause":"patch"},{"cycle":8,"time":2.0,"task":"p1","mission":"P","from":"todo",)"
      R"("to":"assigned","agent":"uav1","cause":"ccs"}]})";
  std::string error;
  auto text = state_text(state, history, {}, error);
  ASSERT_TRUE(text) << error;
  EXPECT_NE(text->find("cycle 12 at t=3.00 s"), std::string::npos);
  EXPECT_NE(text->find("tasks\ntask     mission          created  assigned agent"), std::string::npos) << *text;
  EXPECT_NE(text->find("p1       P                   1.00      2.00 uav1"), std::string::npos) << *text;
  EXPECT_NE(text->find("vehicles\n"), std::string::npos);
  EXPECT_NE(text->find("missions\n"), std::string::npos);
  auto only_tasks = state_text(state, history, {true, false, false}, error);
  ASSERT_TRUE(only_tasks);
  EXPECT_EQ(only_tasks->find("vehicles"), std::string::npos);
}

}  // namespace
}  // namespace csl::client
