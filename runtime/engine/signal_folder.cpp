#include "runtime/engine/signal_folder.h"

#include <fmt/format.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "frontend/xml/signal_xml.h"
#include "ir/signal_names.h"
#include "runtime/engine/rpl_folder.h"
#include "runtime/engine/signal_json.h"
#include "support/diagnostic_printer.h"

namespace csl::runtime {
namespace {

// NAME of "NAME.json" / "NAME.xml" when NAME is a signal name; empty otherwise.
std::string signal_of(const std::string& file) {
  for (std::string_view ext : {".json", ".xml"}) {
    if (file.size() > ext.size() && file.ends_with(ext)) {
      std::string name = file.substr(0, file.size() - ext.size());
      if (ir::is_signal_name(name)) return name;
    }
  }
  return {};
}

std::optional<SignalUpdate> parse_xml_signal(const std::string& path, const std::string& text,
                                             const std::string& name, std::string& error) {
  SourceManager sources;
  Diagnostics diags;
  const SourceId id = sources.add(path, text);
  auto doc = frontend::read_signal_xml(sources, id, diags);
  if (!doc) {
    error = diagnostics_text(sources, diags);
    return std::nullopt;
  }
  SignalUpdate update{name, doc->value, std::nullopt, "folder", {}};
  if (doc->lat && doc->lon) update.point = GeoPoint{*doc->lat, *doc->lon};
  if (auto bad = signal_update_error(update)) {
    error = *bad;
    return std::nullopt;
  }
  return update;
}

}  // namespace

std::string default_signals_dir(const std::string& rpl_dir) {
  std::filesystem::path p(rpl_dir);
  while (!p.empty() && !p.has_filename() && p.has_parent_path() && p != p.parent_path()) {
    p = p.parent_path();  // "run/rpl/" -> "run/rpl"
  }
  return p.string() + ".signals";
}

void SignalFolder::resume(const std::map<std::string, std::string>& last_keys) {
  for (const auto& [name, key] : last_keys) {
    const auto at = key.find('@');
    if (at != std::string::npos) seen_[key.substr(0, at)] = key;
  }
}

std::vector<SignalUpdate> SignalFolder::poll(double now) {
  (void)now;
  std::vector<SignalUpdate> out;
  std::error_code ec;
  std::vector<std::string> files;
  for (std::filesystem::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    std::string file = it->path().filename().string();
    if (!signal_of(file).empty()) files.push_back(std::move(file));
  }
  std::sort(files.begin(), files.end());  // a deterministic order within one cycle
  for (const std::string& file : files) {
    const std::string name = signal_of(file);
    const std::string path = (std::filesystem::path(dir_) / file).string();
    FolderFile read = read_folder_file(path, max_file_bytes_);
    if (read.status == RplPoll::Status::Absent) continue;  // renamed away since the listing
    // A refused file is keyed too (by its identity when it has one), so it is refused once.
    std::string identity = read.identity;
    if (identity.empty()) {
      struct stat st {};
      identity = ::lstat(path.c_str(), &st) == 0
                     ? fmt::format("{}:{}:{}.{:09}", static_cast<std::uintmax_t>(st.st_ino),
                                   static_cast<std::intmax_t>(st.st_size),
                                   static_cast<std::intmax_t>(st.st_mtim.tv_sec),
                                   static_cast<long>(st.st_mtim.tv_nsec))
                     : "?";
    }
    const std::string key = file + "@" + identity;
    auto& seen = seen_[file];
    if (seen == key) continue;
    seen = key;
    std::string error = read.error;
    std::optional<SignalUpdate> update;
    if (read.status == RplPoll::Status::Ready) {
      update = file.ends_with(".json") ? parse_signal_json(read.text, name, "folder", error)
                                       : parse_xml_signal(path, read.text, name, error);
    }
    if (!update) {
      if (log_ != nullptr) {
        *log_ << fmt::format("cslrun: refused the signal file {}: {}\n", path, error) << std::flush;
      }
      writer_.write_atomic(path + ".rejected.txt", fmt::format("{}: {}\n", path, error),
                           kPrivateFileMode);
      continue;
    }
    update->key = key;
    out.push_back(std::move(*update));
  }
  return out;
}

}  // namespace csl::runtime
