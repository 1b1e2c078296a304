#pragma once
// Who may use the operator server (docs/SERVER.md, "Authentication"). A users file:
//   {"users":[{"name":"ann","role":"operator","token_sha256":"<hex>","scope":["Z"]}]}
// holds each token only as its SHA-256 (OpenSSL's EVP); a token presented is hashed
// and compared with every user's hash in constant time. Without a users file the server
// makes one admin with a fresh random token (getrandom) and prints it.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace csl::server {

enum class Role { Viewer, Operator, Admin };
std::string_view to_string(Role role);
std::optional<Role> role_from(std::string_view name);

struct User {
  std::string name;
  Role role = Role::Viewer;
  std::string token_sha256;        // 64 lower-case hex digits
  std::vector<std::string> scope;  // composite mission ids; empty: everything
};

// Bounds of a users file (docs/SERVER.md).
inline constexpr std::size_t kMaxUsersFileBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxUsers = 10000;

// Lower-case hex SHA-256 of `text`.
std::string sha256_hex(std::string_view text);
// A fresh random token: 32 bytes from getrandom, as 64 hex digits. Empty if the system
// has no randomness to give (never falls back to a weaker source).
std::string random_token();

class Users {
 public:
  // Reads and checks a users file; nullopt with `error` naming the file and what is wrong.
  static std::optional<Users> load(const std::string& path, std::string& error);
  // One admin, "admin", with `token`.
  static Users single_admin(const std::string& token);

  // The user whose token this is, compared in constant time against every user.
  [[nodiscard]] std::optional<User> authenticate(std::string_view token) const;
  [[nodiscard]] const std::vector<User>& users() const { return users_; }

 private:
  std::vector<User> users_;
};

// cslrun users add: adds NAME (refused if present) to FILE (created when absent) and
// returns the new token, to be printed once; nullopt with `error`.
std::optional<std::string> add_user(const std::string& path, const std::string& name, Role role,
                                    const std::vector<std::string>& scope, std::string& error);

}  // namespace csl::server
