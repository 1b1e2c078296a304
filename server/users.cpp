#include "server/users.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <sys/random.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runtime/engine/atomic_file.h"

namespace csl::server {
namespace {

std::string hex(const unsigned char* bytes, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    out += kDigits[bytes[i] >> 4];
    out += kDigits[bytes[i] & 0xf];
  }
  return out;
}

bool is_hex_digest(std::string_view s) {
  if (s.size() != 64) return false;
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

std::optional<std::string> read_small_file(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = fmt::format("{}: cannot read: {}", path, std::strerror(errno));
    return std::nullopt;
  }
  std::string text;
  text.resize(kMaxUsersFileBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxUsersFileBytes) {
    error = fmt::format("{}: a users file is at most {} bytes", path, kMaxUsersFileBytes);
    return std::nullopt;
  }
  return text;
}

std::optional<std::vector<User>> parse_users(const std::string& path, const std::string& text,
                                             std::string& error) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("users") || !j["users"].is_array()) {
    error = fmt::format("{}: expected a JSON object {{\"users\": [...]}}", path);
    return std::nullopt;
  }
  if (j["users"].size() > kMaxUsers) {
    error = fmt::format("{}: more than {} users", path, kMaxUsers);
    return std::nullopt;
  }
  std::vector<User> users;
  std::size_t index = 0;
  for (const nlohmann::json& u : j["users"]) {
    ++index;
    const auto bad = [&](std::string_view what) {
      error = fmt::format("{}: user {}: {}", path, index, what);
      return std::nullopt;
    };
    if (!u.is_object()) return bad("not an object");
    User user;
    if (!u.contains("name") || !u["name"].is_string() || u["name"].get<std::string>().empty()) {
      return bad("\"name\" must be a non-empty string");
    }
    user.name = u["name"].get<std::string>();
    std::optional<Role> role;
    if (u.contains("role") && u["role"].is_string()) role = role_from(u["role"].get<std::string>());
    if (!role) return bad("\"role\" must be viewer, operator or admin");
    user.role = *role;
    if (!u.contains("token_sha256") || !u["token_sha256"].is_string() ||
        !is_hex_digest(u["token_sha256"].get<std::string>())) {
      return bad("\"token_sha256\" must be 64 lower-case hex digits (the SHA-256 of the token)");
    }
    user.token_sha256 = u["token_sha256"].get<std::string>();
    if (u.contains("scope")) {
      if (!u["scope"].is_array()) return bad("\"scope\" must be an array of mission ids");
      for (const nlohmann::json& s : u["scope"]) {
        if (!s.is_string()) return bad("\"scope\" must be an array of mission ids");
        user.scope.push_back(s.get<std::string>());
      }
    }
    for (const User& other : users) {
      if (other.name == user.name) return bad("\"" + user.name + "\" appears twice");
    }
    users.push_back(std::move(user));
  }
  return users;
}

}  // namespace

std::string_view to_string(Role role) {
  switch (role) {
    case Role::Viewer: return "viewer";
    case Role::Operator: return "operator";
    case Role::Admin: return "admin";
  }
  return "viewer";
}

std::optional<Role> role_from(std::string_view name) {
  if (name == "viewer") return Role::Viewer;
  if (name == "operator") return Role::Operator;
  if (name == "admin") return Role::Admin;
  return std::nullopt;
}

std::string sha256_hex(std::string_view text) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int size = 0;
  if (EVP_Digest(text.data(), text.size(), digest.data(), &size, EVP_sha256(), nullptr) != 1) {
    return {};
  }
  return hex(digest.data(), size);
}

std::string random_token() {
  std::array<unsigned char, 32> bytes{};
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::getrandom(bytes.data() + got, bytes.size() - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      return {};
    }
    got += static_cast<std::size_t>(n);
  }
  return hex(bytes.data(), bytes.size());
}

std::optional<Users> Users::load(const std::string& path, std::string& error) {
  auto text = read_small_file(path, error);
  if (!text) return std::nullopt;
  auto users = parse_users(path, *text, error);
  if (!users) return std::nullopt;
  Users out;
  out.users_ = std::move(*users);
  return out;
}

Users Users::single_admin(const std::string& token) {
  Users out;
  out.users_.push_back(User{"admin", Role::Admin, sha256_hex(token), {}});
  return out;
}

std::optional<User> Users::authenticate(std::string_view token) const {
  if (token.empty()) return std::nullopt;
  const std::string digest = sha256_hex(token);
  if (digest.size() != 64) return std::nullopt;
  std::optional<User> found;
  // Every user is compared, whoever matches, so the time says nothing about which.
  for (const User& user : users_) {
    if (CRYPTO_memcmp(digest.data(), user.token_sha256.data(), 64) == 0 && !found) found = user;
  }
  return found;
}

std::optional<std::string> add_user(const std::string& path, const std::string& name, Role role,
                                    const std::vector<std::string>& scope, std::string& error) {
  nlohmann::json j{{"users", nlohmann::json::array()}};
  if (std::ifstream(path).good()) {
    auto text = read_small_file(path, error);
    if (!text || !parse_users(path, *text, error)) return std::nullopt;
    j = nlohmann::json::parse(*text);
  }
  for (const nlohmann::json& u : j["users"]) {
    if (u["name"] == name) {
      error = fmt::format("{}: there is a user \"{}\" already", path, name);
      return std::nullopt;
    }
  }
  if (name.empty()) {
    error = "the user's name must not be empty";
    return std::nullopt;
  }
  std::string token = random_token();
  if (token.empty()) {
    error = "no randomness from getrandom: no token made";
    return std::nullopt;
  }
  nlohmann::json user{{"name", name}, {"role", to_string(role)}, {"token_sha256", sha256_hex(token)}};
  if (!scope.empty()) user["scope"] = scope;
  j["users"].push_back(std::move(user));
  runtime::WriteResult written =
      runtime::write_file_atomic(path, j.dump(2) + "\n", runtime::SyncMode::Full, runtime::kPrivateFileMode);
  if (!written.ok) {
    error = fmt::format("{}: cannot write: {}", path, written.error);
    return std::nullopt;
  }
  return token;
}

}  // namespace csl::server
