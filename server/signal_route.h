#pragma once
// POST /api/v1/signals/NAME (docs/SERVER.md, "Signals"): sets or clears an external
// signal (docs/SEMANTICS.md section 10) with the body {"value": true, "lat": .., "lon": ..}.
// Needs the operator or admin role. A scoped operator may set a signal only when the live
// controller uses it and every use (an input arc whose condition names it, a mission
// placed `at signal` it) is declared inside one of the operator's composites: a signal
// read outside the scope would let the operator act there. The update is queued for the
// engine's next cycle (202); the engine journals it with the source "server:USER".
#include <optional>
#include <string>
#include <string_view>

#include "runtime/core/csl_state.h"
#include "runtime/engine/signal_queue.h"
#include "server/users.h"

namespace csl::server {

struct SignalAnswer {
  int status = 202;
  std::string message;  // the error (status >= 400) or what was accepted
};

// Why `user` may not set `name` in `state`, or nullopt (docs/SERVER.md, "Scopes").
std::optional<std::string> signal_scope_violation(const runtime::CslState& state,
                                                  const std::string& name, const User& user);

// Everything after authentication: the role, the name, the body, the scope, the queue.
SignalAnswer post_signal(const User& user, const runtime::CslState& state, const std::string& name,
                         std::string_view body, runtime::SignalQueue* queue);

}  // namespace csl::server
