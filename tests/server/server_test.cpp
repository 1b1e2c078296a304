// The operator server's library (server/): users and tokens, scopes, the snapshot store,
// the engine's observer hook and the journal's author column, and the HTTP API served
// in-process to an httplib::Client.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <thread>

#include "frontend/load.h"
#include "runtime/core/state_editor.h"
#include "runtime/engine/engine.h"
#include "runtime/engine/sqlite_db.h"
#include "server/inbox.h"
#include "server/patch_scope.h"
#include "server/server.h"
#include "server/snapshot_store.h"
#include "server/users.h"
#include "tests/runtime_engine/engine_fixture.h"
#include "tests/server/observed_engine.h"
// After the project's headers: <resolv.h>, which it pulls in, defines a macro `_res`.
#include <httplib.h>
#include <nlohmann/json.hpp>

namespace csl::server {
namespace {

using runtime::testing::TempDir;
using testing::ObservedEngine;

std::optional<ast::Document> parse_text(SourceManager& sources, const std::string& text) {
  Diagnostics diags;
  const SourceId id = sources.add("test.csl", text);
  return frontend::parse(sources, id, diags, frontend::Syntax::Text);
}

runtime::CslState zones_state() {
  SourceManager sources;
  auto doc = parse_text(sources,
                        "mcl {\n  mission 7 = visit point (35.7, -120.7);\n"
                        "  mission Z { mission Z1 = visit point (35.72, -120.77); }\n"
                        "  token 352 in 7;\n  token 353 in Z1;\n}\n");
  Diagnostics diags;
  auto state = runtime::CslState::load(std::get<ast::MclDocument>(doc->body), 0, diags);
  EXPECT_TRUE(state) << "the test controller does not load";
  return std::move(*state);
}

std::optional<ScopeViolation> violation_of(const std::string& patch) {
  SourceManager sources;
  auto doc = parse_text(sources, patch);
  EXPECT_TRUE(doc && !doc->is_mcl()) << patch;
  return scope_violation(zones_state(), std::get<ast::RplProgram>(doc->body), {"Z"});
}

TEST(Users, HashesTokensWithSha256) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Users, MakesFreshRandomTokensOf64HexDigits) {
  const std::string a = random_token(), b = random_token();
  EXPECT_EQ(a.size(), 64u);
  EXPECT_NE(a, b);
}

TEST(Users, AuthenticatesATokenByItsHashAndNothingElse) {
  Users users = Users::single_admin("secret");
  ASSERT_TRUE(users.authenticate("secret"));
  EXPECT_EQ(users.authenticate("secret")->role, Role::Admin);
  EXPECT_FALSE(users.authenticate("Secret"));
  EXPECT_FALSE(users.authenticate(""));
  EXPECT_FALSE(users.authenticate(sha256_hex("secret")));
}

TEST(Users, AddsUsersToAFileThatKeepsOnlyTheHashes) {
  TempDir tmp;
  const std::string file = tmp / "users.json";
  std::string error;
  auto ann = add_user(file, "ann", Role::Operator, {"Z"}, error);
  ASSERT_TRUE(ann) << error;
  auto bob = add_user(file, "bob", Role::Viewer, {}, error);
  ASSERT_TRUE(bob) << error;
  EXPECT_FALSE(add_user(file, "ann", Role::Admin, {}, error));
  EXPECT_NE(error.find("already"), std::string::npos) << error;
  const std::string text = runtime::testing::read_file(file);
  EXPECT_EQ(text.find(*ann), std::string::npos) << "a token is stored in clear";
  auto users = Users::load(file, error);
  ASSERT_TRUE(users) << error;
  auto user = users->authenticate(*ann);
  ASSERT_TRUE(user);
  EXPECT_EQ(user->name, "ann");
  EXPECT_EQ(user->scope, std::vector<std::string>{"Z"});
  EXPECT_EQ(users->authenticate(*bob)->role, Role::Viewer);
}

TEST(Users, RefusesAUsersFileWithAnUnknownRoleNamingTheUser) {
  TempDir tmp;
  runtime::testing::write_file(
      tmp / "u.json", R"({"users":[{"name":"x","role":"boss","token_sha256":")" +
                          sha256_hex("t") + R"("}]})");
  std::string error;
  EXPECT_FALSE(Users::load(tmp / "u.json", error));
  EXPECT_NE(error.find("user 1: \"role\""), std::string::npos) << error;
}

TEST(Users, RefusesAHashThatIsNot64HexDigits) {
  TempDir tmp;
  runtime::testing::write_file(tmp / "u.json",
                               R"({"users":[{"name":"x","role":"viewer","token_sha256":"abc"}]})");
  std::string error;
  EXPECT_FALSE(Users::load(tmp / "u.json", error));
  EXPECT_NE(error.find("token_sha256"), std::string::npos) << error;
}

TEST(PatchScope, AllowsAddsIntoTheScopeAndItsNewComposites) {
  EXPECT_FALSE(violation_of("rpl {\n  add into Z: mission Z2 = visit point (1, 2);\n}\n"));
  EXPECT_FALSE(violation_of("rpl {\n  add into Z: mission Y {}\n"
                            "  add into Y: mission Y1 = visit point (1, 2);\n"
                            "  add token t in Y1;\n}\n"));
}

TEST(PatchScope, AllowsDeletesAndUpdatesOfElementsInsideTheScope) {
  EXPECT_FALSE(violation_of("rpl {\n  update mission Z1 = visit point (1, 2);\n"
                            "  delete token 353;\n  delete Z1;\n}\n"));
}

TEST(PatchScope, RefusesATopLevelAddNamingTheCommandAndElement) {
  auto v = violation_of("rpl {\n  add into Z: mission Z2 = visit point (1, 2);\n"
                        "  add mission P = visit point (1, 2);\n}\n");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->command, 2u);
  EXPECT_EQ(v->element, "P");
  EXPECT_EQ(v->location.line, 3u);
  EXPECT_NE(v->message.find("command 2 (ADD MISSION 'P')"), std::string::npos) << v->message;
}

TEST(PatchScope, RefusesDeletingTheScopeItselfOrAnythingOutside) {
  EXPECT_TRUE(violation_of("rpl {\n  delete Z;\n}\n"));
  EXPECT_TRUE(violation_of("rpl {\n  delete 7;\n}\n"));
  EXPECT_TRUE(violation_of("rpl {\n  delete token 352;\n}\n"));
  EXPECT_TRUE(violation_of("rpl {\n  add token t in 7;\n}\n"));
}

TEST(SnapshotStore, HasASnapshotFromStartUpAndOneEveryCycle) {
  ObservedEngine e;
  auto first = e.store.latest();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->cycle, -1);
  e.cycle();
  e.cycle();
  auto later = e.store.latest();
  EXPECT_EQ(later->cycle, 1);
  EXPECT_EQ(later->time, 0.25);
  EXPECT_EQ(later->state, first->state) << "an idle cycle copied the state";
  EXPECT_EQ(first->cycle, -1) << "a published snapshot changed";
}

TEST(SnapshotStore, ACycleThatChangedTheStateLeavesTheSnapshotsBeforeItAsTheyWere) {
  ObservedEngine e;
  auto before = e.store.latest();
  runtime::testing::publish_rpl(e.tmp / "rpl", 1, runtime::testing::rpl({runtime::testing::add_visit("M")}));
  e.cycle();
  auto after = e.store.latest();
  EXPECT_NE(after->state, before->state) << "the cycle changed the state: a new copy";
  EXPECT_TRUE(after->state->net().find_mission("M").valid());
  EXPECT_FALSE(before->state->net().find_mission("M").valid()) << "an old snapshot changed";
  EXPECT_NE(after->documents.controller, before->documents.controller);
  EXPECT_EQ(before->documents.controller->find("mid=\"M\""), std::string::npos)
      << "an old snapshot's controller.xml changed";
  EXPECT_NE(after->documents.controller->find("mid=\"M\""), std::string::npos);
}

TEST(SnapshotStore, SharesTheEnginesDocumentsInsteadOfCopyingThem) {
  ObservedEngine e;
  auto first = e.store.latest();
  ASSERT_TRUE(first->documents.controller);
  runtime::testing::publish_rpl(e.tmp / "rpl", 1, runtime::testing::rpl({runtime::testing::add_visit("M")}));
  e.cycle();
  e.cycle();  // idle
  auto a = e.store.latest();
  e.cycle();  // idle
  auto b = e.store.latest();
  EXPECT_EQ(a->documents.controller.get(), b->documents.controller.get())
      << "an idle cycle made a new controller text";
  EXPECT_EQ(a->documents.tasks.get(), b->documents.tasks.get());
  EXPECT_EQ(a->state, b->state);
}

TEST(SnapshotStore, ACycleThatOnlyMovedTheVehiclesSharesTheStateAndCopiesTheResources) {
  SnapshotStore store{StoreLimits{16, 8, 0}};
  runtime::CslState state;
  const auto publish = [&](double time, bool state_changed, double lat) {
    ir::ResourceRecord r;
    r.agent_id = "uav1";
    r.lat = lat;
    runtime::StateEditor(state, nullptr).set_resources(ir::ResourceState{"fleet", time, {r}});
    runtime::CycleView view{static_cast<std::int64_t>(time * 4), time, state, state_changed, true,
                            nullptr, runtime::DocumentTexts{}, 1, {}, {}};
    store.published(view);
    return store.latest();
  };
  auto first = publish(0, true, 1);
  auto moved = publish(0.25, false, 2);
  EXPECT_EQ(moved->state, first->state) << "the state was copied for a Resource_State alone";
  EXPECT_NE(moved->resources, first->resources);
  EXPECT_EQ(moved->resources->resources.at(0).lat, 2);
  EXPECT_EQ(first->resources->resources.at(0).lat, 1) << "an old snapshot's resources changed";
  auto changed = publish(0.5, true, 3);
  EXPECT_NE(changed->state, moved->state);
}

TEST(SnapshotStore, AStreamWaitingForAnEventWakesWhenTheEnginePublishesOne) {
  SnapshotStore store{StoreLimits{16, 8, 0}};
  runtime::CslState state;
  const std::int64_t last = store.last_event_id();
  auto waiter = std::async(std::launch::async, [&] {
    const auto start = std::chrono::steady_clock::now();
    while (store.last_event_id() == last) store.wait_for_event(last, 20000);
    return std::chrono::steady_clock::now() - start;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // most likely waiting by now
  ir::ResourceRecord r;
  r.agent_id = "uav1";
  runtime::StateEditor(state, nullptr).set_resources(ir::ResourceState{"fleet", 0, {r}});
  store.published(runtime::CycleView{0, 0, state, false, true, nullptr, runtime::DocumentTexts{}, 1,
                                     {}, {}});
  ASSERT_EQ(waiter.wait_for(std::chrono::seconds(10)), std::future_status::ready)
      << "the stream was not woken";
  EXPECT_LT(waiter.get(), std::chrono::seconds(10));
  EXPECT_EQ(store.last_event_id(), last + 1);
}

TEST(Published, HandsReadersTheNewestValueAndDropsOneNoReaderTook) {
  Published<int> box;
  EXPECT_FALSE(box.latest()) << "nothing published yet";
  auto one = std::make_shared<const int>(1);
  std::weak_ptr<const int> unread = one;
  box.publish(std::move(one));
  box.publish(std::make_shared<const int>(2));
  EXPECT_TRUE(unread.expired()) << "a value replaced before any reader took it was kept";
  EXPECT_EQ(*box.latest(), 2);
  EXPECT_EQ(*box.latest(), 2) << "a reader after the first saw nothing";
  box.publish(std::make_shared<const int>(3));
  EXPECT_EQ(*box.latest(), 3);
}

TEST(ChangeSignal, AWaitReturnsAtOnceWhenTheValueItReadHasChangedAndTimesOutOtherwise) {
  ChangeSignal signal;
  const std::uint32_t seen = signal.value();
  signal.notify_all();
  const auto start = std::chrono::steady_clock::now();
  signal.wait(seen, std::chrono::milliseconds(20000));  // a missed change would wait 20 s
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  const auto quiet = std::chrono::steady_clock::now();
  signal.wait(signal.value(), std::chrono::milliseconds(30));
  EXPECT_GE(std::chrono::steady_clock::now() - quiet, std::chrono::milliseconds(25))
      << "returned before its timeout with nothing changed";
}

TEST(SnapshotStore, JournalsThePatchAuthorAndReportsTheOutcome) {
  ObservedEngine e;
  runtime::RplFolder folder(e.tmp / "rpl");
  std::string error;
  auto number = e.store.submit("ann", 0, folder,
                               runtime::testing::rpl({runtime::testing::add_visit("M")}),
                               runtime::SyncMode::None, error);
  ASSERT_TRUE(number) << error;
  EXPECT_EQ(e.store.patch(*number)->status, "pending");
  e.cycle();
  auto entry = e.store.patch(*number);
  EXPECT_EQ(entry->status, "applied");
  EXPECT_EQ(entry->author, "ann");
  auto stmt = runtime::sql::Statement::prepare(e.engine->journal().database(),
                                               "SELECT author FROM patches WHERE number = 1");
  ASSERT_TRUE(stmt);
  ASSERT_EQ(stmt->step(), runtime::sql::Statement::Step::Row);
  EXPECT_EQ(stmt->column_text(0), "ann");
  EXPECT_TRUE(e.store.latest()->state->net().find_mission("M").valid());
}

// The engine asks for the author of each patch it reads (EngineConfig::patch_author) on
// its own thread: the submission hands it over before the file exists, so the lookup
// never waits, and it is given only for the text that was submitted under that number.
TEST(SnapshotStore, KnowsASubmittedPatchsAuthorOnlyForTheTextSubmitted) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "rpl");
  runtime::RplFolder folder(tmp / "rpl");
  SnapshotStore store;
  std::string error;
  const std::string text = runtime::testing::rpl({runtime::testing::add_visit("M")});
  ASSERT_EQ(store.submit("ann", 0, folder, text, runtime::SyncMode::None, error), 1) << error;
  EXPECT_EQ(store.author_of(1, text), "ann");
  EXPECT_EQ(store.author_of(1, "<RPL/>"), "") << "another writer's file at that number";
  EXPECT_EQ(store.author_of(2, text), "");
  EXPECT_EQ(store.patch(1)->author, "ann");
  EXPECT_EQ(store.patch(1)->status, "pending");
}

TEST(SnapshotStore, ASubmissionSkipsANumberAnotherWriterTookAndCreditsOnlyItsOwnFile) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "rpl");
  runtime::RplFolder folder(tmp / "rpl");
  runtime::testing::publish_rpl(tmp / "rpl", 3, "<RPL/>");  // another writer's 3.xml
  SnapshotStore store;
  std::string error;
  const std::string text = runtime::testing::rpl({runtime::testing::add_visit("M")});
  // Asked to start at 3 (the number its snapshot expected): 3 is taken, 4 is its own.
  ASSERT_EQ(store.submit("ann", 0, folder, text, runtime::SyncMode::None, error, 3), 4) << error;
  EXPECT_EQ(store.author_of(3, "<RPL/>"), "");
  EXPECT_EQ(store.author_of(4, text), "ann");
  EXPECT_FALSE(store.patch(3)) << "not a submission of the server's";
}

TEST(SnapshotStore, TheEnginesOutcomesReachTheLedgerWithTheSubmittersAuthors) {
  ObservedEngine e;
  runtime::RplFolder folder(e.tmp / "rpl");
  std::string error;
  const std::string good = runtime::testing::rpl({runtime::testing::add_visit("M")});
  ASSERT_EQ(e.store.submit("ann", 0, folder, good, runtime::SyncMode::None, error), 1) << error;
  ASSERT_EQ(e.store.submit("bob", 0, folder, "<RPL><BAD/></RPL>", runtime::SyncMode::None, error), 2)
      << error;
  e.cycle();
  e.cycle();
  const std::vector<PatchEntry> all = e.store.patches();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].status, "applied");
  EXPECT_EQ(all[0].author, "ann");
  EXPECT_EQ(all[0].cycle, 0);
  EXPECT_EQ(all[1].status, "rejected");
  EXPECT_EQ(all[1].author, "bob");
  EXPECT_FALSE(all[1].diagnostics.empty());
}

TEST(Inbox, TakesWhatEveryThreadPushedOnceInEachThreadsOrder) {
  Inbox<std::pair<int, int>> inbox;
  std::vector<std::thread> pushers;
  for (int t = 0; t < 4; ++t) {
    pushers.emplace_back([&inbox, t] {
      for (int i = 0; i < 5000; ++i) inbox.push({t, i});
    });
  }
  std::vector<std::pair<int, int>> taken;
  for (int spins = 0; spins < 100 && taken.size() < 20000; ++spins) {
    for (auto& v : inbox.take()) taken.push_back(v);
  }
  for (std::thread& p : pushers) p.join();
  for (auto& v : inbox.take()) taken.push_back(v);
  ASSERT_EQ(taken.size(), 20000u);
  std::vector<int> next(4, 0);
  for (const auto& [t, i] : taken) {
    ASSERT_EQ(i, next[static_cast<std::size_t>(t)]) << "thread " << t;
    ++next[static_cast<std::size_t>(t)];
  }
  EXPECT_TRUE(inbox.take().empty());
}

TEST(SnapshotStore, KnowsTheAuthorsOfAnEarlierRunAndSkipsALineCutByACrash) {
  TempDir tmp;
  runtime::testing::write_file(tmp / "authors.jsonl",
                               "{\"number\":3,\"author\":\"ann\"}\n{\"number\":4,\"au");
  SnapshotStore store;
  std::string error;
  ASSERT_TRUE(store.keep_authors_in(tmp / "authors.jsonl", error)) << error;
  EXPECT_EQ(store.author_of(3, "<RPL/>"), "ann") << "an earlier run's: by number";
  EXPECT_EQ(store.author_of(4, "<RPL/>"), "");
  std::filesystem::create_directories(tmp / "rpl");
  runtime::RplFolder folder(tmp / "rpl");
  auto number = store.submit("bob", 0, folder, "<RPL/>", runtime::SyncMode::None, error, 5);
  ASSERT_EQ(number, 5) << error;
  SnapshotStore restarted;
  ASSERT_TRUE(restarted.keep_authors_in(tmp / "authors.jsonl", error)) << error;
  EXPECT_EQ(restarted.author_of(5, "<RPL/>"), "bob");
}

TEST(SnapshotStore, RefusesAnAuthorsFileWithABadLineInTheMiddle) {
  TempDir tmp;
  runtime::testing::write_file(tmp / "authors.jsonl",
                               "garbage\n{\"number\":3,\"author\":\"ann\"}\n");
  SnapshotStore store;
  std::string error;
  EXPECT_FALSE(store.keep_authors_in(tmp / "authors.jsonl", error));
  EXPECT_NE(error.find("authors.jsonl:1"), std::string::npos) << error;
}

TEST(JournalAuthor, AnOlderJournalWithoutTheColumnGetsItWhenOpened) {
  TempDir tmp;
  const std::string path = tmp / "journal.sqlite";
  std::string error;
  {
    auto journal = runtime::Journal::open(path, false, error);
    ASSERT_TRUE(journal) << error;
    ASSERT_TRUE(journal->database().exec("ALTER TABLE patches DROP COLUMN author"));
  }
  auto journal = runtime::Journal::open(path, false, error);
  ASSERT_TRUE(journal) << error;
  auto stmt = runtime::sql::Statement::prepare(
      journal->database(), "SELECT COUNT(*) FROM pragma_table_info('patches') WHERE name = 'author'");
  ASSERT_TRUE(stmt);
  ASSERT_EQ(stmt->step(), runtime::sql::Statement::Step::Row);
  EXPECT_EQ(stmt->column_int(0), 1);
}

TEST(SnapshotStore, ReplaysEventsAfterAnIdAndAsksForAResyncOnceTheyAreGone) {
  ObservedEngine e;  // a ring of 4 events
  for (int i = 0; i < 6; ++i) {
    runtime::testing::publish_rpl(e.tmp / "rpl", i + 1,
                                  runtime::testing::rpl({runtime::testing::add_visit(
                                      "M" + std::to_string(i))}));
    e.cycle();
  }
  EXPECT_EQ(e.store.last_event_id(), 6);
  auto recent = e.store.events_after(4);
  ASSERT_TRUE(recent);
  ASSERT_EQ(recent->size(), 2u);
  EXPECT_EQ(recent->front().id, 5);
  EXPECT_NE(recent->front().data.find("\"applied\""), std::string::npos);
  EXPECT_TRUE(e.store.events_after(6)->empty());
  EXPECT_FALSE(e.store.events_after(1)) << "events 2 left the ring: the client must resync";
  EXPECT_FALSE(e.store.events_after(500)) << "an id from before a restart: resync";
}

// What a vehicles event says of each vehicle: the page's distance flown and report age.
void publish_positions(SnapshotStore& store, runtime::CslState& state, double time,
                       std::vector<ir::ResourceRecord> records) {
  runtime::StateEditor(state, nullptr).set_resources(ir::ResourceState{"fleet", time, std::move(records)});
  runtime::CycleView view{static_cast<std::int64_t>(time * 4), time, state, false, true, nullptr,
                          runtime::DocumentTexts{}, 1, {}, {}};
  store.published(view);
}

ir::ResourceRecord at(double lat, double lon) {
  ir::ResourceRecord r;
  r.agent_id = "uav1";
  r.lat = lat;
  r.lon = lon;
  r.alt = 100;
  return r;
}

TEST(SnapshotStore, AddsUpTheDistanceEachVehicleFlewAndWhenItLastReportedSomethingNew) {
  SnapshotStore store{StoreLimits{16, 2, 0}};  // two track points kept, every report an event
  runtime::CslState state;
  publish_positions(store, state, 0, {at(35.7, -120.8)});
  publish_positions(store, state, 1, {at(35.701, -120.8)});   // 111.2 m north
  publish_positions(store, state, 2, {at(35.701, -120.799)}); // 90.3 m east at 35.7 degrees
  publish_positions(store, state, 3, {at(35.701, -120.799)}); // the same report again
  auto tracks = store.tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].distance, 111.2 + 90.3, 0.5) << "every report counts, not only the kept points";
  EXPECT_EQ(tracks[0].points.size(), 2u);
  EXPECT_EQ(tracks[0].reported, 2) << "a report that changed nothing is no news";
  EXPECT_EQ(tracks[0].points.back().time, 3);
  auto events = store.events_after(0);
  ASSERT_TRUE(events);
  const auto last = nlohmann::json::parse(events->back().data);
  EXPECT_EQ(last["time"], 3);
  EXPECT_NEAR(last["vehicles"][0]["distance"].get<double>(), 201.5, 0.5);
  EXPECT_EQ(last["vehicles"][0]["reported"], 2);
}

// The API in-process, over the engine above.
struct LiveServer {
  ObservedEngine e;
  std::unique_ptr<Server> server;
  std::string token = random_token();
  LiveServer() {
    ServerOptions options;
    options.rpl_dir = e.tmp / "rpl";
    options.journal_path = e.tmp / "out/journal.sqlite";
    options.threads = 4;
    options.sync = runtime::SyncMode::None;
    server = std::make_unique<Server>(options, Users::single_admin(token), e.store);
    std::string error;
    EXPECT_TRUE(server->start(error)) << error;
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", server->port());
    c.set_connection_timeout(5);
    c.set_read_timeout(5);
    return c;
  }
  httplib::Headers auth() const { return {{"Authorization", "Bearer " + token}}; }
};

TEST(Server, AnswersStateToABearerTokenOnly) {
  LiveServer s;
  auto c = s.client();
  auto none = c.Get("/api/v1/state");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  auto ok = c.Get("/api/v1/state", s.auth());
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  EXPECT_NE(ok->body.find("\"cycle\":-1"), std::string::npos) << ok->body;
}

// The first event of a stream opened with `headers` (read until its blank line).
std::string first_event(const LiveServer& s, httplib::Headers headers) {
  auto c = s.client();
  std::string text;
  c.Get("/api/v1/events", headers, [&](const char* data, std::size_t size) {
    text.append(data, size);
    return text.find("\n\n") == std::string::npos;
  });
  return text;
}

TEST(Server, AStreamResumedWithAnIdOfAnotherProcessResyncsThoughItsNumberIsOneOfThisOne) {
  LiveServer s;
  const std::string hello = first_event(s, s.auth());
  ASSERT_TRUE(hello.starts_with("id: ")) << hello;
  const std::string id = hello.substr(4, hello.find('\n') - 4);  // EPOCH-N
  const auto dash = id.find('-');
  ASSERT_NE(dash, std::string::npos) << id;
  std::string other = id;  // the same number, another epoch: a process before a restart
  other[0] = other[0] == '0' ? '1' : '0';
  auto headers = s.auth();
  headers.emplace("Last-Event-ID", other);
  const std::string resumed = first_event(s, headers);
  EXPECT_NE(resumed.find("event: resync"), std::string::npos) << resumed;
  EXPECT_TRUE(resumed.starts_with("id: " + id.substr(0, dash + 1))) << resumed;
}

TEST(Server, ServesTheEnginesCycleTimes) {
  LiveServer s;
  s.e.cycle();
  s.e.cycle();
  s.e.cycle();
  auto c = s.client();
  auto r = c.Get("/api/v1/metrics", s.auth());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const nlohmann::json body = nlohmann::json::parse(r->body);
  EXPECT_EQ(body["cycle"], 2);
  EXPECT_EQ(body["cycle_seconds"]["count"], 3) << "read from the timer: every cycle that ran";
  EXPECT_GT(body["cycle_seconds"]["max"].get<double>(), 0);
  EXPECT_LE(body["cycle_seconds"]["p99"].get<double>(), body["cycle_seconds"]["max"].get<double>());
  EXPECT_EQ(body["cycle_cpu_seconds"]["count"], 3) << "the CPU time of the same cycles";
  EXPECT_LE(body["cycle_cpu_seconds"]["total"].get<double>(),
            body["cycle_seconds"]["total"].get<double>() + 1e-3);
  EXPECT_DOUBLE_EQ(body["quantile_relative_width"].get<double>(), 1.0 / 128);
  EXPECT_FALSE(body["cycle_seconds"].contains("buckets_ns")) << "only when asked for";
  auto with_buckets = c.Get("/api/v1/metrics?buckets=1", s.auth());
  ASSERT_TRUE(with_buckets);
  const nlohmann::json buckets = nlohmann::json::parse(with_buckets->body)["cycle_seconds"]["buckets_ns"];
  std::int64_t counted = 0;
  for (const auto& bucket : buckets) counted += bucket[1].get<std::int64_t>();
  EXPECT_EQ(counted, 3) << buckets.dump();
  EXPECT_EQ(c.Get("/api/v1/metrics")->status, 401);
}

TEST(Server, SubmitsAPatchThatTheNextCycleApplies) {
  LiveServer s;
  auto c = s.client();
  auto r = c.Post("/api/v1/patches", s.auth(), "rpl {\n  add mission M = visit point (1, 2);\n}\n",
                  "text/plain");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 202) << r->body;
  EXPECT_EQ(r->body, R"({"number":1,"status":"pending"})");
  s.e.cycle();
  auto p = c.Get("/api/v1/patches/1", s.auth());
  ASSERT_TRUE(p);
  EXPECT_NE(p->body.find("\"status\":\"applied\""), std::string::npos) << p->body;
}

TEST(Server, ListsPatchesFromTheJournalToo) {
  LiveServer s;
  runtime::testing::publish_rpl(s.e.tmp / "rpl", 1,
                                runtime::testing::rpl({runtime::testing::add_visit("M")}));
  s.e.cycle();
  auto r = s.client().Get("/api/v1/patches", s.auth());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find(R"("number":1,"status":"applied")"), std::string::npos) << r->body;
  auto missing = s.client().Get("/api/v1/patches/7", s.auth());
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST(Server, RefusesAPatchWhenReadOnlyAfterTheRun) {
  LiveServer s;
  s.server->set_read_only();
  auto r = s.client().Post("/api/v1/patches", s.auth(),
                           "rpl {\n  add mission M = visit point (1, 2);\n}\n", "text/plain");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
}

TEST(Server, ReportsParseErrorsAtLinesOfTheSubmittedText) {
  LiveServer s;
  auto r = s.client().Post("/api/v1/patches", s.auth(), "rpl {\n\n  add mission M = visit point (1 2);\n}\n",
                           "text/x-csl");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422);
  EXPECT_NE(r->body.find("\"line\":3"), std::string::npos) << r->body;
}

// cslc submit prints the server's diagnostics against its local file (docs/CLIENT.md).
TEST(Server, GivesEachDiagnosticItsCodeAndNotesAndNamesADryRunsSourceAsAsked) {
  LiveServer s;
  auto bad = s.client().Post("/api/v1/patches", s.auth(), "rpl {\n  add token t in Nowhere;\n}\n", "text/x-csl");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 422);
  EXPECT_NE(bad->body.find("\"code\":"), std::string::npos) << bad->body;
  EXPECT_NE(bad->body.find("\"notes\":["), std::string::npos) << bad->body;
  auto dry = s.client().Post("/api/v1/patches?dry_run=1&name=my%2Fpatch.csl", s.auth(),
                             "rpl {\n  add transition TW;\n}\n", "text/x-csl");
  ASSERT_TRUE(dry);
  EXPECT_EQ(dry->status, 200);
  EXPECT_NE(dry->body.find("my/patch.csl:2:"), std::string::npos) << dry->body;
}

TEST(Server, SendsALocationInTheEnginesOwnFilesAsLineZeroNotAsALineOfThePatch) {
  LiveServer s;
  const std::string patch = "rpl {\n  add mission M = visit point (1, 2);\n}\n";
  auto first = s.client().Post("/api/v1/patches", s.auth(), patch, "text/x-csl");
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 202);
  s.e.cycle();  // the engine reads 1.xml: M is declared in a file of its own
  auto r = s.client().Post("/api/v1/patches", s.auth(), patch, "text/x-csl");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422);
  EXPECT_NE(r->body.find("\"line\":2"), std::string::npos) << r->body;  // the command
  EXPECT_NE(r->body.find(R"("notes":[{"column":0,"line":0,"message")"), std::string::npos) << r->body;
}

TEST(Server, KnowsLoopbackAddresses) {
  EXPECT_TRUE(is_loopback("127.0.0.1"));
  EXPECT_TRUE(is_loopback("127.1.2.3"));
  EXPECT_TRUE(is_loopback("localhost"));
  EXPECT_FALSE(is_loopback("0.0.0.0"));
  EXPECT_FALSE(is_loopback("192.168.1.4"));
}

}  // namespace
}  // namespace csl::server

namespace csl::server {
namespace {

TEST(Server, ServesTheOperatorPageAndItsLibrariesFromTheBinaryWithoutAToken) {
  LiveServer s;
  auto c = s.client();
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(page->body.find("id=\"patch-editor\""), std::string::npos);
  for (const char* path : {"/page/js/main.js", "/page/js/map.js", "/page/page.css",
                           "/page/lib/d3.min.js", "/page/lib/viz-global.js"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
    EXPECT_FALSE(r->body.empty()) << path;
  }
  for (const char* path : {"/page/js/nope.js", "/page/../server.cpp", "/page/%2e%2e/server.h",
                           "/page/index.html"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
  }
}

TEST(Server, TellsAUserItsNameRoleAndScope) {
  LiveServer s;
  auto none = s.client().Get("/api/v1/me");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  auto me = s.client().Get("/api/v1/me", s.auth());
  ASSERT_TRUE(me);
  EXPECT_EQ(me->body, R"({"name":"admin","role":"admin","scope":[]})");
}

TEST(Server, DrawsTheLiveControllerForGraphvizAndListsTheTracks) {
  LiveServer s;
  auto c = s.client();
  auto r = c.Post("/api/v1/patches", s.auth(),
                  "rpl {\n  add mission M = visit point (1, 2);\n  add token k in M;\n}\n",
                  "text/plain");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  s.e.cycle();
  auto dot = c.Get("/api/v1/controller.dot", s.auth());
  ASSERT_TRUE(dot);
  EXPECT_EQ(dot->status, 200);
  EXPECT_EQ(dot->body.rfind("digraph csl {", 0), 0u) << dot->body;
  EXPECT_NE(dot->body.find("\"m:M\""), std::string::npos) << dot->body;
  EXPECT_NE(dot->body.find("&#9679; Task k"), std::string::npos) << "the token is drawn";
  auto state = c.Get("/api/v1/state", s.auth());
  ASSERT_TRUE(state);
  EXPECT_NE(state->body.find(R"("points":[[1.0,2.0,null]])"), std::string::npos) << state->body;
  auto tracks = c.Get("/api/v1/tracks", s.auth());
  ASSERT_TRUE(tracks);
  EXPECT_EQ(tracks->status, 200);
  EXPECT_EQ(tracks->body, R"({"tracks":[]})") << "the engine here has no fleet";
}

}  // namespace
}  // namespace csl::server

namespace csl::server {
namespace {

TEST(Server, SendsTheStateTheHistoryAndThePageUncompressedEvenToABrowserThatTakesBrotli) {
  LiveServer s;
  auto c = s.client();
  httplib::Headers headers = s.auth();
  headers.emplace("Accept-Encoding", "gzip, deflate, br");
  for (const char* path : {"/api/v1/state", "/api/v1/history", "/page/lib/viz-global.js"}) {
    auto r = c.Get(path, headers);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
    EXPECT_EQ(r->get_header_value("Content-Encoding"), "") << path << ": compressing takes seconds";
  }
}

}  // namespace
}  // namespace csl::server
