#include "runtime/engine/rpl_folder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace csl::runtime {
namespace {

// Parses "N.xml" with N a positive decimal without leading zeros.
std::optional<std::int64_t> number_of(const std::string& name) {
  constexpr std::string_view kSuffix = ".xml";
  if (name.size() <= kSuffix.size() || !name.ends_with(kSuffix)) return std::nullopt;
  std::string_view digits(name.data(), name.size() - kSuffix.size());
  if (digits.empty() || digits[0] == '0') return std::nullopt;
  std::int64_t n = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return n;
}

bool read_all(int fd, std::string& out, std::string& error) {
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
    if (out.size() > RplFolder::kMaxFileSize) {
      error = "file too large (more than 64 MiB)";
      return false;
    }
  }
}

}  // namespace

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
  struct stat lst {};
  if (::lstat(result.path.c_str(), &lst) != 0) {
    if (errno == ENOENT) return result;  // Absent
    result.status = RplPoll::Status::Unreadable;
    result.error = std::string("cannot examine file: ") + std::strerror(errno);
    return result;
  }
  result.status = RplPoll::Status::Unreadable;
  struct stat st {};
  if (::stat(result.path.c_str(), &st) != 0) {
    result.error = errno == ENOENT ? "broken symbolic link"
                                   : std::string("cannot examine file: ") + std::strerror(errno);
    return result;
  }
  if (S_ISDIR(st.st_mode)) {
    result.error = "is a directory, not a file";
    return result;
  }
  if (!S_ISREG(st.st_mode)) {
    result.error = "not a regular file";
    return result;
  }
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxFileSize) {
    result.error = "file too large (more than 64 MiB)";
    return result;
  }
  int fd = ::open(result.path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    result.error = std::string("cannot open: ") + std::strerror(errno);
    return result;
  }
  std::string text;
  bool ok = read_all(fd, text, result.error);
  ::close(fd);
  if (!ok) return result;
  result.status = RplPoll::Status::Ready;
  result.text = std::move(text);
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

}  // namespace csl::runtime
