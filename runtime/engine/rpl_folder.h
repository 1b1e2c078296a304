#pragma once
// The RPL folder (the paper, section IV.A): patches arrive as 1.xml, 2.xml, ... and the
// engine reads the next expected number, at most one per cycle.
//
// The protocol for writers: write the patch as `N.xml.tmp` (or any name not of the form
// `N.xml`) and rename it to `N.xml` when complete; rename is atomic, so the engine never
// reads half a file. Files ending in `.tmp` are ignored. Only `N.xml` is read (not
// `.csl` text): the paper names the files N.xml. Writers in this repository (timed
// patches, the experiment) all go through RplFolder::submit().
//
// Missing numbers: if N.xml is absent the engine waits for it, also when higher numbers
// are present (their presence is only reported, "waiting for 3.xml (4.xml present)"),
// because applying 4 before 3 would apply patches out of the writer's order. To give up
// on a number, write any N.xml (an empty file is rejected and the folder moves on).
//
// Only a regular file in the folder is read: a symbolic link named N.xml (to
// /etc/shadow, /proc/self/environ, ...) is rejected unread, as are directories, FIFOs,
// devices and files over the size limit. Rejection files are created private (0600).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "runtime/engine/atomic_file.h"

namespace csl::runtime {

struct RplPoll {
  enum class Status {
    Absent,      // N.xml does not exist (yet)
    Ready,       // text holds the whole file
    Unreadable,  // exists but cannot be read: error says why; it is rejected
  };
  Status status = Status::Absent;
  std::int64_t number = 0;
  std::string name;  // "N.xml"
  std::string path;  // DIR/N.xml
  std::string text;
  std::string error;
};

// The folder's bounds (EngineConfig carries them; docs/ENGINE.md).
struct RplFolderLimits {
  // A patch file larger than this is rejected unread, and so never copied into the
  // journal. Patches are small edits: 16 MiB holds ~40,000 missions in XML. It stays
  // within the readers' own limit (frontend/xml/limits.h, 256 MiB), so what the folder
  // accepts the reader can read.
  std::size_t max_patch_bytes = std::size_t{16} << 20;
  // A rejection file is cut at this size (at a line end), with a last line saying how
  // many lines and bytes are left out; the journal keeps the whole text.
  std::size_t max_rejection_bytes = std::size_t{256} << 10;
};

// The safe read of one file of a folder that writers fill by rename (the RPL folder, the
// signals folder): only a regular file is read (a symbolic link, directory, FIFO or
// device is refused unread), whole, within `max_bytes`. `identity` names the file read
// (inode, size, modification time), so that a reader can tell a file written again.
struct FolderFile {
  RplPoll::Status status = RplPoll::Status::Absent;
  std::string text;
  std::string error;
  std::string identity;
};
FolderFile read_folder_file(const std::string& path, std::size_t max_bytes);

class RplFolder {
 public:
  explicit RplFolder(std::string dir, RplFolderLimits limits = {})
      : dir_(std::move(dir)), limits_(limits) {}

  [[nodiscard]] const std::string& dir() const { return dir_; }
  [[nodiscard]] const RplFolderLimits& limits() const { return limits_; }
  [[nodiscard]] static std::string file_name(std::int64_t number);
  // The number of a name "N.xml" (N decimal, positive, no leading zeros).
  [[nodiscard]] static std::optional<std::int64_t> number_of(std::string_view name);
  [[nodiscard]] std::string path_of(std::int64_t number) const;
  // Where the diagnostics of a rejected N.xml go: DIR/N.xml.rejected.txt.
  [[nodiscard]] std::string rejection_path(std::int64_t number) const;

  // Looks for N.xml and reads it whole when it is a regular file within the size limit.
  [[nodiscard]] RplPoll poll(std::int64_t number) const;
  // The smallest number > `number` whose N.xml exists (for the waiting message); scans
  // the folder, so callers use it only when they print.
  [[nodiscard]] std::optional<std::int64_t> next_present_after(std::int64_t number) const;

  // Writes N.xml.rejected.txt (private, cut at max_rejection_bytes) through `writer`.
  WriteResult write_rejection(FileWriter& writer, std::int64_t number, std::string_view text) const;
  // `text` cut as write_rejection cuts it.
  [[nodiscard]] static std::string capped(std::string_view text, std::size_t max_bytes);

  // The writer's side. submit() writes `text` as the next free number N >= at_least
  // (one more than the highest N.xml or N.xml.rejected.txt present): a new temporary
  // file, fsync'ed, then linked to N.xml, which never replaces a file another writer put
  // there (the next number is tried instead). Returns N, or nullopt with `error`.
  // `before_link`, if given, is told each number just before N.xml is linked under it (a
  // reader may see the file from then on: the server tells the engine N's author first).
  std::optional<std::int64_t> submit(
      std::string_view text, SyncMode sync, std::string& error, std::int64_t at_least = 1,
      const std::function<void(std::int64_t)>& before_link = nullptr) const;
  // Writes `text` as N.xml for a number chosen earlier (submit_number()). Succeeds when
  // N.xml already holds exactly `text` (the write is being redone after a crash); an
  // N.xml with other content is an error.
  bool submit_as(std::int64_t number, std::string_view text, SyncMode sync,
                 std::string& error) const;
  // The number submit() would use now.
  [[nodiscard]] std::int64_t submit_number(std::int64_t at_least = 1) const;

 private:
  std::string dir_;
  RplFolderLimits limits_;
};

}  // namespace csl::runtime
