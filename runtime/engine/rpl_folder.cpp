#include "runtime/engine/rpl_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "frontend/xml/limits.h"

namespace csl::runtime {
namespace {

static_assert(RplFolderLimits{}.max_patch_bytes <= frontend::XmlLimits{}.max_bytes,
              "the RPL folder's default limit is within the XML reader's");

std::string too_large(std::size_t limit) {
  return fmt::format("file too large (more than {} bytes, the folder's limit)", limit);
}

bool read_at_most(int fd, std::size_t limit, std::string& out, std::string& error) {
  char buffer[1 << 16];
  while (true) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) return true;
    if (n < 0) {
      if (errno == EINTR) continue;
      error = std::string("cannot read: ") + std::strerror(errno);
      return false;
    }
    out.append(buffer, static_cast<std::size_t>(n));
    if (out.size() > limit) {  // the file grew after fstat
      error = too_large(limit);
      return false;
    }
  }
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISLNK(mode)) return "is a symbolic link (a patch must be a regular file in the folder)";
  return "not a regular file";
}

}  // namespace

std::optional<std::int64_t> RplFolder::number_of(std::string_view name) {
  constexpr std::string_view kSuffix = ".xml";
  if (name.size() <= kSuffix.size() || !name.ends_with(kSuffix)) return std::nullopt;
  std::string_view digits(name.data(), name.size() - kSuffix.size());
  if (digits.empty() || digits[0] == '0') return std::nullopt;
  std::int64_t n = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return n;
}

std::string RplFolder::file_name(std::int64_t number) { return std::to_string(number) + ".xml"; }

std::string RplFolder::path_of(std::int64_t number) const {
  return (std::filesystem::path(dir_) / file_name(number)).string();
}

std::string RplFolder::rejection_path(std::int64_t number) const {
  return path_of(number) + ".rejected.txt";
}

RplPoll RplFolder::poll(std::int64_t number) const {
  RplPoll result;
  result.number = number;
  result.name = file_name(number);
  result.path = path_of(number);
  FolderFile file = read_folder_file(result.path, limits_.max_patch_bytes);
  result.status = file.status;
  result.text = std::move(file.text);
  result.error = std::move(file.error);
  return result;
}

FolderFile read_folder_file(const std::string& path, std::size_t max_bytes) {
  FolderFile result;
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) != 0) {
    if (errno == ENOENT) return result;  // Absent
    result.status = RplPoll::Status::Unreadable;
    result.error = std::string("cannot examine file: ") + std::strerror(errno);
    return result;
  }
  result.status = RplPoll::Status::Unreadable;
  // Decided on the name itself: a FIFO or device is never opened, a link never followed.
  if (!S_ISREG(lst.st_mode)) {
    result.error = kind_of(lst.st_mode);
    return result;
  }
  int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    result.error = errno == ELOOP ? kind_of(S_IFLNK)
                                  : std::string("cannot open: ") + std::strerror(errno);
    return result;
  }
  // The file opened is checked again: the name may have been replaced since lstat.
  struct stat st {};
  std::string text;
  bool ok = false;
  if (::fstat(fd, &st) != 0) {
    result.error = std::string("cannot examine file: ") + std::strerror(errno);
  } else if (!S_ISREG(st.st_mode)) {
    result.error = kind_of(st.st_mode);
  } else if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    result.error = too_large(max_bytes);
  } else {
    ok = read_at_most(fd, max_bytes, text, result.error);
  }
  ::close(fd);
  if (!ok) return result;
  result.status = RplPoll::Status::Ready;
  result.text = std::move(text);
  result.identity = fmt::format("{}:{}:{}.{:09}", static_cast<std::uintmax_t>(st.st_ino),
                                static_cast<std::intmax_t>(st.st_size),
                                static_cast<std::intmax_t>(st.st_mtim.tv_sec),
                                static_cast<long>(st.st_mtim.tv_nsec));
  return result;
}

std::optional<std::int64_t> RplFolder::next_present_after(std::int64_t number) const {
  std::optional<std::int64_t> best;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    auto n = number_of(it->path().filename().string());
    if (n && *n > number && (!best || *n < *best)) best = n;
  }
  return best;
}

std::string RplFolder::capped(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  std::size_t cut = text.rfind('\n', max_bytes == 0 ? 0 : max_bytes - 1);
  cut = cut == std::string_view::npos ? 0 : cut + 1;
  const std::string_view rest = text.substr(cut);
  const auto lines = std::count(rest.begin(), rest.end(), '\n') + (rest.ends_with('\n') ? 0 : 1);
  return fmt::format("{}... {} more lines ({} bytes) not shown: the rejection file is limited to "
                     "{} bytes; the journal has the whole text\n",
                     text.substr(0, cut), lines, rest.size(), max_bytes);
}

WriteResult RplFolder::write_rejection(FileWriter& writer, std::int64_t number,
                                       std::string_view text) const {
  return writer.write_atomic(rejection_path(number), capped(text, limits_.max_rejection_bytes),
                             kPrivateFileMode);
}

std::int64_t RplFolder::submit_number(std::int64_t at_least) const {
  std::int64_t highest = at_least - 1;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    std::string name = it->path().filename().string();
    if (name.ends_with(".rejected.txt")) name.resize(name.size() - std::strlen(".rejected.txt"));
    if (auto n = number_of(name)) highest = std::max(highest, *n);
  }
  return highest + 1;
}

bool RplFolder::submit_as(std::int64_t number, std::string_view text, SyncMode sync,
                          std::string& error) const {
  const std::string path = path_of(number);
  const std::string tmp =
      write_temporary(dir_, file_name(number), text, sync, kPublicFileMode, error);
  if (tmp.empty()) return false;
  // link, not rename: it fails rather than replace an N.xml that is already there.
  const int rc = ::link(tmp.c_str(), path.c_str());
  const int err = errno;
  ::unlink(tmp.c_str());
  if (rc != 0 && err != EEXIST) {
    error = fmt::format("{}: cannot submit: {}", path, std::strerror(err));
    return false;
  }
  if (rc != 0) {
    RplPoll there = poll(number);
    if (there.status != RplPoll::Status::Ready || there.text != text) {
      error = fmt::format("{}: another writer put a different file there", path);
      return false;
    }
  }
  if (sync == SyncMode::Full) sync_directory(dir_);
  return true;
}

std::optional<std::int64_t> RplFolder::submit(
    std::string_view text, SyncMode sync, std::string& error, std::int64_t at_least,
    const std::function<void(std::int64_t)>& before_link) const {
  const std::string tmp = write_temporary(dir_, "submit", text, sync, kPublicFileMode, error);
  if (tmp.empty()) return std::nullopt;
  // Another writer may take a number between the scan and the link: then try the next.
  std::int64_t number = submit_number(at_least);
  for (int attempt = 0; attempt < 1000; ++attempt, ++number) {
    if (before_link) before_link(number);
    if (::link(tmp.c_str(), path_of(number).c_str()) == 0) {
      ::unlink(tmp.c_str());
      if (sync == SyncMode::Full) sync_directory(dir_);
      return number;
    }
    if (errno != EEXIST) break;
  }
  error = fmt::format("{}: cannot submit: {}", path_of(number), std::strerror(errno));
  ::unlink(tmp.c_str());
  return std::nullopt;
}

}  // namespace csl::runtime
