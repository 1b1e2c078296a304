// The server in-process, over string streams (the node test in tests/lsp drives the
// real binary with a real client).
#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "editor/lsp_features.h"
#include "editor/lsp_server.h"
#include "editor/lsp_transport.h"

namespace csl::editor {
namespace {

using nlohmann::json;

std::string frame(const json& message) {
  const std::string body = message.dump();
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

std::vector<json> run(const std::vector<json>& messages, int* code = nullptr) {
  std::string input;
  for (const json& m : messages) input += frame(m);
  std::istringstream in(input);
  std::ostringstream out;
  const int exit_code = run_language_server(in, out, ServerOptions{});
  if (code != nullptr) *code = exit_code;
  std::istringstream replies(out.str());
  std::vector<json> got;
  while (std::optional<std::string> body = read_message(replies)) got.push_back(json::parse(*body));
  return got;
}

json request(int id, const std::string& method, const json& params) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}};
}
json notification(const std::string& method, const json& params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", params}};
}

TEST(LanguageServer, PublishesDiagnosticsOnOpenAndExitsCleanlyAfterShutdown) {
  int code = -1;
  const std::vector<json> got = run(
      {request(1, "initialize", {{"capabilities", json::object()}}),
       notification("textDocument/didOpen",
                    {{"textDocument",
                      {{"uri", "file:///tmp/x.csl"}, {"version", 1}, {"text", "mcl {\n  oarc 6: 4 -> 99;\n}\n"}}}}),
       request(2, "shutdown", nullptr), notification("exit", nullptr)},
      &code);
  EXPECT_EQ(code, 0);
  bool published = false;
  for (const json& m : got) {
    if (m.value("method", "") != "textDocument/publishDiagnostics") continue;
    published = true;
    ASSERT_FALSE(m["params"]["diagnostics"].empty());
    EXPECT_EQ(m["params"]["diagnostics"][0]["range"]["start"]["line"], 1);
  }
  EXPECT_TRUE(published);
}

TEST(LanguageServer, AnswersUnknownRequestsWithMethodNotFound) {
  const std::vector<json> got = run({request(1, "initialize", {{"capabilities", json::object()}}),
                                     request(2, "workspace/unheardOf", json::object())});
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1]["error"]["code"], -32601);
}

TEST(LanguageServer, RefusesRequestsBeforeInitialize) {
  const std::vector<json> got = run({request(1, "textDocument/hover", json::object())});
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["error"]["code"], -32002);
}

TEST(LanguageServer, ExitsWithOneWhenTheInputEndsWithoutShutdown) {
  int code = -1;
  run({request(1, "initialize", {{"capabilities", json::object()}})}, &code);
  EXPECT_EQ(code, 1);
}

// Records the threads that write to or flush the output.
class ThreadRecordingBuffer : public std::stringbuf {
 public:
  std::set<std::thread::id> writers;
 protected:
  int sync() override {
    record();
    return std::stringbuf::sync();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    record();
    return std::stringbuf::xsputn(s, n);
  }
  int_type overflow(int_type c) override {
    record();
    return std::stringbuf::overflow(c);
  }
 private:
  void record() {
    std::lock_guard lock(mutex_);
    writers.insert(std::this_thread::get_id());
  }
  std::mutex mutex_;
};

TEST(LanguageServer, OnlyItsLoopTouchesTheOutputEvenWhenTheInputIsTiedToIt) {
  // As std::cin is tied to std::cout: a tied stream flushes its tie before each read,
  // which from the reader thread would race with the loop's writes.
  std::string input = frame(request(1, "initialize", {{"capabilities", json::object()}}));
  input += frame(notification("textDocument/didOpen",
                              {{"textDocument", {{"uri", "file:///tmp/t.csl"}, {"version", 1}, {"text", "mcl {\n}\n"}}}}));
  input += frame(request(2, "shutdown", nullptr)) + frame(notification("exit", nullptr));
  std::istringstream in(input);
  ThreadRecordingBuffer buffer;
  std::ostream out(&buffer);
  in.tie(&out);
  EXPECT_EQ(run_language_server(in, out, ServerOptions{}), 0);
  EXPECT_EQ(buffer.writers, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ContentChange, ReplacesTheRangeCountedInUtf16Units) {
  std::string text = "mcl {\n  mission \"\xC3\xA9t\xC3\xA9\" = visit point (1, 2);\n}\n";
  // `"été"`: the t is character 12 in UTF-16 units, byte 13.
  const json change = {{"range", {{"start", {{"line", 1}, {"character", 12}}}, {"end", {{"line", 1}, {"character", 13}}}}},
                       {"text", "T"}};
  ASSERT_TRUE(apply_content_change(text, change, true));
  EXPECT_EQ(text, "mcl {\n  mission \"\xC3\xA9T\xC3\xA9\" = visit point (1, 2);\n}\n");
}

TEST(ContentChange, WithoutARangeReplacesTheWholeText) {
  std::string text = "old";
  ASSERT_TRUE(apply_content_change(text, {{"text", "new"}}, true));
  EXPECT_EQ(text, "new");
}

TEST(ContentChange, RefusesARangeOutsideTheText) {
  std::string text = "a\n";
  EXPECT_FALSE(apply_content_change(
      text, {{"range", {{"start", {{"line", 5}, {"character", 0}}}, {"end", {{"line", 5}, {"character", 1}}}}}, {"text", "x"}},
      true));
  EXPECT_EQ(text, "a\n");
}

}  // namespace
}  // namespace csl::editor
