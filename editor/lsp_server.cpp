#include "editor/lsp_server.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "editor/lsp_features.h"
#include "editor/lsp_transport.h"
#include "frontend/load.h"

namespace csl::editor {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Messages read by the reader thread, taken by the server loop. Shared, so that the
// reader may outlive the loop when the server exits while the input is still open.
struct Inbox {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<std::string> messages;
  bool closed = false;  // the input ended
  bool woken = false;   // an analysis finished
};

struct OpenDocument {
  std::string path;
  std::string text;
  std::int64_t version = 0;
  std::optional<Clock::time_point> due;  // analyse then (debounced)
  std::unique_ptr<AnalysedDocument> analysed;
  nlohmann::json check_diagnostics = nlohmann::json::array();  // published for analysed
  // The analysis warnings come second, from a worker thread (they can take a second on
  // a large controller): for analysis_version, while the text is still that version.
  std::future<std::vector<Diagnostic>> analysis;
  std::int64_t analysis_version = -1;
  bool analysis_wanted = false;  // the text changed while an analysis was running
  std::jthread worker;           // last member: joined first when the document closes
};

// JSON-RPC error codes (LSP 3.17).
constexpr int kMethodNotFound = -32601;
constexpr int kInvalidParams = -32602;
constexpr int kRequestFailed = -32803;
constexpr int kServerNotInitialized = -32002;

class Server {
 public:
  Server(std::ostream& out, const ServerOptions& options, std::function<void()> wake)
      : out_(out), options_(options), wake_(std::move(wake)) {
    settings_.state_budget = options.analysis_budget;
    settings_.search_max_elements = options.analysis_search_max_elements;
    settings_.run_analysis = false;  // the check only: the analysis runs in the background
  }

  // Publishes the analysis warnings that are ready (for the text they were made for).
  void collect_analyses() {
    for (auto& [uri, doc] : documents_) {
      if (!doc.analysis.valid() ||
          doc.analysis.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        continue;
      }
      std::vector<Diagnostic> warnings = doc.analysis.get();
      if (doc.analysis_version == doc.version && doc.analysed && !doc.due) {
        json all = doc.check_diagnostics;
        AnalysedDocument& analysed = *doc.analysed;
        analysed.diagnostics.insert(analysed.diagnostics.end(), warnings.begin(), warnings.end());
        for (json& d : lsp_diagnostics(context(uri, doc), warnings)) all.push_back(std::move(d));
        notify("textDocument/publishDiagnostics", {{"uri", uri}, {"version", doc.version}, {"diagnostics", all}});
      }
      if (doc.analysis_wanted) start_analysis(doc);
    }
  }

  // Handles one message; false once the server should stop.
  bool handle(const std::string& body) {
    json message = json::parse(body, nullptr, false);
    if (message.is_discarded() || !message.is_object()) {
      send({{"jsonrpc", "2.0"}, {"id", nullptr}, {"error", {{"code", -32700}, {"message", "parse error"}}}});
      return true;
    }
    const std::string method = message.value("method", "");
    const json params = message.contains("params") ? message["params"] : json::object();
    if (!message.contains("id")) return notification(method, params);
    const json id = message["id"];
    if (method.empty()) return true;  // a response to a request of ours: none are sent
    if (!initialized_ && method != "initialize") {
      error(id, kServerNotInitialized, "the server is not initialized");
      return true;
    }
    try {
      respond(id, request(method, params));
    } catch (const FeatureError& e) {
      error(id, kRequestFailed, e.what());
    } catch (const UnknownMethod&) {
      error(id, kMethodNotFound, "unknown method " + method);
    } catch (const json::exception& e) {
      error(id, kInvalidParams, std::string("invalid params: ") + e.what());
    }
    return true;
  }

  // Analyses the documents whose debounce has run out; the earliest pending due time.
  std::optional<Clock::time_point> analyse_due() {
    std::optional<Clock::time_point> next;
    const Clock::time_point now = Clock::now();
    for (auto& [uri, doc] : documents_) {
      if (!doc.due) continue;
      if (*doc.due <= now) {
        doc.due.reset();
        analyse(uri, doc);
      } else if (!next || *doc.due < *next) {
        next = doc.due;
      }
    }
    return next;
  }

  void flush_all() {
    for (auto& [uri, doc] : documents_) {
      if (doc.due) {
        doc.due.reset();
        analyse(uri, doc);
      }
    }
  }

  [[nodiscard]] int exit_code() const { return shutdown_ ? 0 : 1; }

 private:
  struct UnknownMethod {};

  void send(const json& message) { write_message(out_, message.dump()); }
  void respond(const json& id, const json& result) { send({{"jsonrpc", "2.0"}, {"id", id}, {"result", result}}); }
  void error(const json& id, int code, const std::string& text) {
    send({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", text}}}});
  }
  void notify(const std::string& method, const json& params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
  }

  json initialize(const json& params) {
    initialized_ = true;
    if (params.contains("initializationOptions") && params["initializationOptions"].is_object()) {
      const json& init = params["initializationOptions"];
      if (init.contains("controller") && init["controller"].is_string()) {
        settings_.controller = init["controller"].get<std::string>();
        if (settings_.controller.rfind("file://", 0) == 0) settings_.controller = uri_to_path(settings_.controller);
      }
    }
    // UTF-8 positions when the client offers them (LSP 3.17), else UTF-16 as the default.
    std::string encoding = "utf-16";
    if (params.contains("capabilities")) {
      const json& caps = params["capabilities"];
      if (caps.contains("general") && caps["general"].contains("positionEncodings")) {
        for (const json& e : caps["general"]["positionEncodings"]) {
          if (e == "utf-8") encoding = "utf-8";
        }
      }
    }
    utf16_ = encoding == "utf-16";
    return {{"capabilities",
             {{"positionEncoding", encoding},
              {"textDocumentSync", {{"openClose", true}, {"change", 2}}},
              {"hoverProvider", true},
              {"definitionProvider", true},
              {"referencesProvider", true},
              {"renameProvider", true},
              {"documentSymbolProvider", true},
              {"documentFormattingProvider", true},
              {"completionProvider", json::object()},
              {"semanticTokensProvider", {{"legend", semantic_tokens_legend()}, {"full", true}, {"range", true}}}}},
            {"serverInfo", {{"name", "cslc lsp"}}}};
  }

  json request(const std::string& method, const json& params) {
    if (method == "initialize") return initialize(params);
    if (method == "shutdown") {
      shutdown_ = true;
      return nullptr;
    }
    static constexpr std::array<std::string_view, 9> kDocumentRequests = {
        "textDocument/semanticTokens/range",
        "textDocument/hover",          "textDocument/definition", "textDocument/references",
        "textDocument/rename",         "textDocument/documentSymbol", "textDocument/formatting",
        "textDocument/completion",     "textDocument/semanticTokens/full"};
    if (std::find(kDocumentRequests.begin(), kDocumentRequests.end(), method) == kDocumentRequests.end()) {
      throw UnknownMethod{};
    }
    const std::string uri = params.at("textDocument").at("uri").get<std::string>();
    auto it = documents_.find(uri);
    if (it == documents_.end()) throw FeatureError("the document is not open: " + uri);
    OpenDocument& doc = it->second;
    if (doc.due || !doc.analysed) {  // a request sees the latest text
      doc.due.reset();
      analyse(uri, doc);
    }
    const FeatureContext ctx = context(uri, doc);
    if (method == "textDocument/hover") return hover(ctx, params);
    if (method == "textDocument/definition") return definition(ctx, params);
    if (method == "textDocument/references") return references(ctx, params);
    if (method == "textDocument/rename") return rename(ctx, params);
    if (method == "textDocument/documentSymbol") return document_symbols(ctx);
    if (method == "textDocument/formatting") return formatting(ctx);
    if (method == "textDocument/completion") return completion(ctx);
    if (method == "textDocument/semanticTokens/full") return semantic_tokens(ctx);
    if (method == "textDocument/semanticTokens/range") {
      return semantic_tokens(ctx, params.at("range").at("start").at("line").get<std::uint32_t>(),
                             params.at("range").at("end").at("line").get<std::uint32_t>());
    }
    throw UnknownMethod{};
  }

  bool notification(const std::string& method, const json& params) {
    if (method == "exit") return false;
    if (!initialized_) return true;
    try {
      if (method == "textDocument/didOpen") {
        const json& item = params.at("textDocument");
        const std::string uri = item.at("uri").get<std::string>();
        OpenDocument& doc = documents_[uri];
        doc.path = uri_to_path(uri);
        doc.text = item.at("text").get<std::string>();
        doc.version = item.value("version", 0);
        doc.due = Clock::now();  // the first diagnostics at once
      } else if (method == "textDocument/didChange") {
        const std::string uri = params.at("textDocument").at("uri").get<std::string>();
        auto it = documents_.find(uri);
        if (it == documents_.end()) return true;
        // Incremental synchronisation: the changes apply in order (one without a range
        // replaces the whole text). A change outside the text asks for nothing we can do
        // but re-analyse what we have; the client's next full text repairs it.
        for (const json& change : params.at("contentChanges")) apply_content_change(it->second.text, change, utf16_);
        it->second.version = params["textDocument"].value("version", it->second.version);
        it->second.due = Clock::now() + std::chrono::milliseconds(options_.debounce_ms);
      } else if (method == "textDocument/didClose") {
        const std::string uri = params.at("textDocument").at("uri").get<std::string>();
        documents_.erase(uri);
        notify("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", json::array()}});
      }
    } catch (const json::exception&) {
      // a malformed notification has no response: ignore it
    }
    return true;
  }

  FeatureContext context(const std::string& uri, const OpenDocument& doc) const {
    FeatureContext ctx{*doc.analysed, uri, {}, utf16_};
    if (!doc.analysed->controller_path.empty()) ctx.controller_uri = path_to_uri(doc.analysed->controller_path);
    return ctx;
  }

  void analyse(const std::string& uri, OpenDocument& doc) {
    if (doc.text.size() > options_.max_document_bytes) {
      notify("textDocument/publishDiagnostics",
             {{"uri", uri},
              {"diagnostics",
               json::array({{{"range", {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}}},
                             {"severity", 2},
                             {"source", "cslc"},
                             {"message", fmt::format("not analysed: {} bytes, more than the server's limit of {}",
                                                     doc.text.size(), options_.max_document_bytes)}}})}});
      doc.analysed = analyse_document(doc.path, "", settings_);
      return;
    }
    if (!csl_document(doc)) {
      // Editors hand every .xml file to the server: only CSL's (MCL/RPL) get diagnostics.
      doc.analysed = analyse_document(doc.path, "", settings_);
      doc.analysed->diagnostics.clear();
      notify("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", json::array()}});
      return;
    }
    doc.analysed = analyse_document(doc.path, doc.text, settings_);
    doc.check_diagnostics = lsp_diagnostics(context(uri, doc));
    notify("textDocument/publishDiagnostics",
           {{"uri", uri}, {"version", doc.version}, {"diagnostics", doc.check_diagnostics}});
    doc.analysis_wanted = true;
    if (!doc.analysis.valid()) start_analysis(doc);
  }

  // A .csl file, or an XML file whose root is <MCL> or <RPL> (judged by its text: the
  // first of them before any other element name would need a parse).
  static bool csl_document(const OpenDocument& doc) {
    if (frontend::detect_syntax(doc.path, doc.text) != frontend::Syntax::Xml) return true;
    for (std::size_t at = doc.text.find('<'); at != std::string::npos; at = doc.text.find('<', at + 1)) {
      const char next = at + 1 < doc.text.size() ? doc.text[at + 1] : '\0';
      if (next == '?' || next == '!') continue;  // declaration, comment, DOCTYPE
      return doc.text.compare(at, 4, "<MCL") == 0 || doc.text.compare(at, 4, "<RPL") == 0;
    }
    return true;  // no element yet: let the reader say what is missing
  }

  // Starts the analysis of the current text, if it is a controller without errors.
  void start_analysis(OpenDocument& doc) {
    doc.analysis_wanted = false;
    if (!options_.analysis || !doc.analysed || !doc.analysed->document || !doc.analysed->document->is_mcl()) return;
    for (const Diagnostic& d : doc.analysed->diagnostics) {
      if (d.severity == Severity::Error) return;
    }
    doc.analysis_version = doc.version;
    std::promise<std::vector<Diagnostic>> promise;
    doc.analysis = promise.get_future();
    // The previous worker has finished (its future was ready): assigning joins it.
    doc.worker = std::jthread([promise = std::move(promise), mcl = std::get<ast::MclDocument>(doc.analysed->document->body),
                               settings = settings_, wake = wake_]() mutable {
      promise.set_value(analysis_diagnostics(mcl, settings));
      wake();  // after the value is set, so the loop finds it ready
    });
  }

  std::ostream& out_;
  ServerOptions options_;
  std::function<void()> wake_;  // tells the loop that an analysis finished
  AnalysisSettings settings_;
  bool initialized_ = false;
  bool shutdown_ = false;
  bool utf16_ = true;
  std::map<std::string, OpenDocument> documents_;
};

}  // namespace

int run_language_server(std::istream& in, std::ostream& out, const ServerOptions& options) {
  // The reader thread must not touch `out`: a tied input stream (std::cin is tied to
  // std::cout) flushes its tie before each read, which from the reader thread races with
  // the loop's writes and can lose a response.
  in.tie(nullptr);
  auto inbox = std::make_shared<Inbox>();
  std::thread reader([inbox, &in] {
    while (std::optional<std::string> body = read_message(in)) {
      std::lock_guard lock(inbox->mutex);
      inbox->messages.push_back(std::move(*body));
      inbox->ready.notify_one();
    }
    std::lock_guard lock(inbox->mutex);
    inbox->closed = true;
    inbox->ready.notify_one();
  });
  Server server(out, options, [inbox] {
    std::lock_guard lock(inbox->mutex);
    inbox->woken = true;
    inbox->ready.notify_one();
  });
  bool running = true;
  bool input_ended = false;
  while (running) {
    std::optional<std::string> body;
    {
      std::unique_lock lock(inbox->mutex);
      std::optional<Clock::time_point> due = server.analyse_due();
      auto has_work = [&] { return !inbox->messages.empty() || inbox->closed || inbox->woken; };
      if (due) {
        inbox->ready.wait_until(lock, *due, has_work);
      } else {
        inbox->ready.wait(lock, has_work);
      }
      inbox->woken = false;
      if (!inbox->messages.empty()) {
        body = std::move(inbox->messages.front());
        inbox->messages.pop_front();
      } else if (inbox->closed) {
        input_ended = true;
        running = false;
      }
    }
    server.collect_analyses();
    if (body) running = server.handle(*body);
  }
  server.flush_all();
  // After `exit` the client closes the input: the reader ends then. If it has not within
  // a moment (a client that keeps the pipe open), it is left blocked in its read, owning
  // nothing of ours but the shared inbox and the stream (std::cin in cslc).
  bool reader_done = false;
  {
    std::unique_lock lock(inbox->mutex);
    reader_done = inbox->ready.wait_for(lock, std::chrono::milliseconds(500), [&] { return inbox->closed; });
  }
  if (reader_done) {
    reader.join();
  } else {
    reader.detach();
  }
  return input_ended ? 1 : server.exit_code();
}

}  // namespace csl::editor
