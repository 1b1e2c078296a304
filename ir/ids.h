#pragma once
// Small typed ids: an index into one store of the Net (or of the runtime's task store),
// typed by a tag so that a MissionId can never be passed where a TransitionId is meant.
// Index -1 is "none". Ids are never reused: deleting an entity leaves a tombstone.
#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace csl::ir {

template <typename Tag>
struct Id {
  std::int32_t index = -1;

  constexpr Id() = default;
  constexpr explicit Id(std::int32_t i) : index(i) {}
  static constexpr Id none() { return Id(); }
  [[nodiscard]] constexpr bool valid() const { return index >= 0; }
  [[nodiscard]] constexpr std::size_t slot() const { return static_cast<std::size_t>(index); }
  friend constexpr bool operator==(Id, Id) = default;
  friend constexpr auto operator<=>(Id, Id) = default;
};

struct MissionTag;
struct TransitionTag;
struct InputArcTag;
struct OutputArcTag;
struct TaskTag;

using MissionId = Id<MissionTag>;
using TransitionId = Id<TransitionTag>;
using InputArcId = Id<InputArcTag>;
using OutputArcId = Id<OutputArcTag>;
using TaskId = Id<TaskTag>;

}  // namespace csl::ir

template <typename Tag>
struct std::hash<csl::ir::Id<Tag>> {
  std::size_t operator()(csl::ir::Id<Tag> id) const noexcept {
    return std::hash<std::int32_t>{}(id.index);
  }
};
