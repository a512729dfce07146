#pragma once
// Typed 32-bit index handles. A handle is an index into the mesh's arrays, so it
// stays meaningful on a copy of the mesh (undo snapshots, previews).
#include <cstdint>
#include <functional>
#include <limits>

namespace topmod {

template <class Tag>
struct Handle {
  static constexpr uint32_t kInvalid = std::numeric_limits<uint32_t>::max();
  uint32_t idx = kInvalid;

  constexpr Handle() = default;
  constexpr explicit Handle(uint32_t i) : idx(i) {}
  constexpr bool valid() const { return idx != kInvalid; }
  constexpr explicit operator bool() const { return valid(); }
  constexpr auto operator<=>(const Handle&) const = default;
};

struct VertexTag {};
struct EdgeTag {};
struct FaceTag {};
struct CornerTag {};

using VertexId = Handle<VertexTag>;
using EdgeId = Handle<EdgeTag>;
using FaceId = Handle<FaceTag>;
using CornerId = Handle<CornerTag>;

}  // namespace topmod

template <class Tag>
struct std::hash<topmod::Handle<Tag>> {
  size_t operator()(const topmod::Handle<Tag>& h) const noexcept { return std::hash<uint32_t>{}(h.idx); }
};
