#pragma once
// The RPL folder (the paper, section IV.A): patches arrive as 1.xml, 2.xml, ... and the
// engine reads the next expected number, at most one per cycle.
//
// The protocol for writers: write the patch as `N.xml.tmp` (or any name not of the form
// `N.xml`) and rename it to `N.xml` when complete; rename is atomic, so the engine never
// reads half a file. Files ending in `.tmp` are ignored. Only `N.xml` is read (not
// `.csl` text): the paper names the files N.xml.
//
// Missing numbers: if N.xml is absent the engine waits for it, also when higher numbers
// are present (their presence is only reported, "waiting for 3.xml (4.xml present)"),
// because applying 4 before 3 would apply patches out of the writer's order. To give up
// on a number, write any N.xml (an empty file is rejected and the folder moves on).
#include <cstdint>
#include <optional>
#include <string>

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

class RplFolder {
 public:
  // Files larger than this are rejected unread ("too large").
  static constexpr std::uintmax_t kMaxFileSize = 64u * 1024u * 1024u;

  explicit RplFolder(std::string dir) : dir_(std::move(dir)) {}

  [[nodiscard]] const std::string& dir() const { return dir_; }
  [[nodiscard]] static std::string file_name(std::int64_t number);
  [[nodiscard]] std::string path_of(std::int64_t number) const;
  // Where the diagnostics of a rejected N.xml go: DIR/N.xml.rejected.txt.
  [[nodiscard]] std::string rejection_path(std::int64_t number) const;

  // Looks for N.xml and reads it whole when it is there.
  [[nodiscard]] RplPoll poll(std::int64_t number) const;
  // The smallest number > `number` whose N.xml exists (for the waiting message); scans
  // the folder, so callers use it only when they print.
  [[nodiscard]] std::optional<std::int64_t> next_present_after(std::int64_t number) const;

 private:
  std::string dir_;
};

}  // namespace csl::runtime
