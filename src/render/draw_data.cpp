#include "render/draw_data.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "dlfl/geometry.h"

namespace topmod {

namespace {
template <MeshArray A>
using Tag = std::integral_constant<MeshArray, A>;
}  // namespace

uint32_t pack_normal(const Vec3& n) {
  auto q = [](double x) { return uint32_t(int32_t(std::lround(std::clamp(x, -1.0, 1.0) * 511.0)) & 0x3ff); };
  return q(n.x) | (q(n.y) << 10) | (q(n.z) << 20);
}

size_t SlotRanges::slots() const {
  size_t s = 0;
  for (auto [a, b] : ranges) s += b - a;
  return s;
}

void SlotRanges::assign(std::vector<uint32_t>& slots, uint32_t gap) {
  ranges.clear();
  std::sort(slots.begin(), slots.end());
  for (uint32_t s : slots) {
    if (!ranges.empty() && s <= ranges.back().second + gap)
      ranges.back().second = std::max(ranges.back().second, s + 1);
    else
      ranges.push_back({s, s + 1});
  }
}

size_t MeshDrawData::Changes::bytes() const {
  return corners.slots() * (sizeof(DrawVertex) + 5 * sizeof(uint32_t)) + vertices.slots() * sizeof(uint32_t) +
         face_states.slots() + edge_states.slots() + vertex_states.slots() +
         (3 * draw_triangles.slots() + 2 * draw_lines.slots()) * sizeof(uint32_t);
}

template <int K>
void MeshDrawData::CompactList<K>::sync(uint32_t c, const uint32_t* src, bool record) {
  bool live = false;
  for (int k = 1; k < K; ++k) live |= src[k] != src[0];
  if (at.size() <= c) at.resize(size_t(c) + 1, kAbsent);
  uint32_t e = at[c];
  if (live) {
    if (e == kAbsent) {
      e = uint32_t(slot.size());
      at[c] = e;
      slot.push_back(c);
      items.resize(items.size() + K);
    } else if (std::equal(src, src + K, &items[size_t(e) * K])) {
      return;
    }
    std::copy(src, src + K, &items[size_t(e) * K]);
    if (record) dirty.push_back(e);
  } else if (e != kAbsent) {
    // Swap-remove: the last entry fills the hole, so the list stays dense.
    const uint32_t last = uint32_t(slot.size() - 1);
    if (e != last) {
      std::copy_n(&items[size_t(last) * K], K, &items[size_t(e) * K]);
      slot[e] = slot[last];
      at[slot[e]] = e;
      if (record) dirty.push_back(e);
    }
    slot.pop_back();
    items.resize(items.size() - K);
    at[c] = kAbsent;
  }
}

void MeshDrawData::sync_lists(const uint32_t* corners, size_t n, bool record) {
  for (size_t i = 0; i < n; ++i) {
    const uint32_t c = corners[i];
    tri_list_.sync(c, &triangles_[3 * size_t(c)], record);
    line_list_.sync(c, &lines_[2 * size_t(c)], record);
  }
}

void MeshDrawData::rebuild_lists() {
  const size_t nc = vertices_.size();
  tri_list_.clear();
  line_list_.clear();
  tri_list_.at.assign(nc, tri_list_.kAbsent);
  line_list_.at.assign(nc, line_list_.kAbsent);
  for (uint32_t c = 0; c < nc; ++c) sync_lists(&c, 1, false);
}

void MeshDrawData::reset() {
  built_ = false;
  tri_list_.clear();
  line_list_.clear();
  vertices_.clear();
  triangles_.clear();
  lines_.clear();
  points_.clear();
  face_states_.clear();
  edge_states_.clear();
  vertex_states_.clear();
  highlight_ = {};
}

void MeshDrawData::set_state(std::vector<uint8_t>& states, std::vector<uint32_t>& dirty, uint32_t slot, uint8_t value) {
  if (slot >= states.size() || states[slot] == value) return;
  states[slot] = value;
  if (!full_) dirty.push_back(slot);
}

void MeshDrawData::write_face(const Mesh& m, FaceId f) {
  const CornerId c0 = m.first_corner(f);
  const uint32_t n = m.degree(f);
  // A concave face is ear-clipped: its i-th triangle still goes to the slot of its i-th
  // corner (i = 1..n-2 from the first corner) but need not contain that corner.
  thread_local FaceTriangulator tri;
  const bool clipped = n >= 4 && tri.run(m, f);
  uint32_t i = 0;
  for (CornerId c : m.face_corners(f)) {
    uint32_t* t = &triangles_[3 * size_t(c.idx)];
    if (i >= 1 && i + 1 < n && clipped) {
      for (int k = 0; k < 3; ++k) t[k] = tri.corners()[tri.triangles()[i - 1][k]];
    } else if (i >= 1 && i + 1 < n) {
      t[0] = c0.idx;
      t[1] = c.idx;
      t[2] = m.next(c).idx;
    } else {
      t[0] = t[1] = t[2] = 0;
    }
    vertices_[c.idx].face = f.idx;
    write_corner_line(m, c.idx);
    if (!full_) dirty_corners_.push_back(c.idx);
    ++i;
  }
  const uint8_t st = face_states_[f.idx] & ~kStateHidden;
  set_state(face_states_, dirty_face_states_, f.idx, st);
}

void MeshDrawData::write_corner_line(const Mesh& m, uint32_t c) {
  const CornerId k(c);
  const bool live_edge = m.is_alive(k) && m.is_primary(k);
  lines_[2 * size_t(c)] = live_edge ? c : 0;
  lines_[2 * size_t(c) + 1] = live_edge ? m.next(k).idx : 0;
  const uint8_t st = live_edge ? (edge_states_[c] & ~kStateHidden) : uint8_t(kStateHidden);
  set_state(edge_states_, dirty_edge_states_, c, st);
}

void MeshDrawData::write_vertex(const Mesh& m, uint32_t vi) {
  const VertexId v(vi);
  if (!m.is_alive(v)) {
    points_[vi] = 0;
    set_state(vertex_states_, dirty_vertex_states_, vi, kStateHidden);
    if (!full_) dirty_vertices_.push_back(vi);
    return;
  }
  Vec3 n;
  if (!m.is_point_sphere(v))
    // Newell's normal is area-weighted, so big faces count more.
    for (CornerId c : m.vertex_corners(v)) n += newell_normal(m, m.face(c));
  n = unit(n);
  if (n == Vec3{}) n = {0, 0, 1};
  const uint32_t packed = pack_normal(n);
  const Vec3& p = m.position(v);
  for (CornerId c : m.vertex_corners(v)) {
    DrawVertex& d = vertices_[c.idx];
    d.position[0] = float(p.x);
    d.position[1] = float(p.y);
    d.position[2] = float(p.z);
    d.normal = packed;
    if (has_texcoords_) {
      const Vec2 t = m.texcoord(c);
      d.uv[0] = float(t.u);
      d.uv[1] = float(t.v);
    }
    if (!full_) dirty_corners_.push_back(c.idx);
  }
  points_[vi] = m.corner(v).idx;
  set_state(vertex_states_, dirty_vertex_states_, vi, vertex_states_[vi] & ~kStateHidden);
  if (!full_) dirty_vertices_.push_back(vi);
}

void MeshDrawData::full_rebuild(const Mesh& m) {
  full_ = true;
  has_texcoords_ = m.has_texcoords();
  const size_t nc = m.corner_capacity(), nf = m.face_capacity(), nv = m.vertex_capacity();
  vertices_.assign(nc, DrawVertex{});
  triangles_.assign(3 * nc, 0);
  lines_.assign(2 * nc, 0);
  points_.assign(nv, 0);
  face_states_.assign(nf, kStateHidden);
  edge_states_.assign(nc, kStateHidden);
  vertex_states_.assign(nv, kStateHidden);
  for (FaceId f : m.faces()) write_face(m, f);
  for (uint32_t v = 0; v < nv; ++v) write_vertex(m, v);
  rebuild_lists();
  shadow_.assign(m);
  // The renderer is handed a const mesh: it reads it, and takes its point as a reader.
  synced_ = m.take_sync_point_as_reader();
  built_ = true;
  // Selections made on the previous mesh are re-applied to this one where they exist.
  Highlight h = highlight_;
  highlight_ = {};
  set_highlight(m, h);
}

DrawUpdateStats MeshDrawData::update(const Mesh& m) {
  DrawUpdateStats stats;
  const auto& shadow_corners = shadow_.get<MeshArray::kCorners>();
  const size_t oc = shadow_corners.size(), of = shadow_.get<MeshArray::kFaces>().size(),
               ov = shadow_.get<MeshArray::kPositions>().size();
  const size_t nc = m.corner_capacity(), nf = m.face_capacity(), nv = m.vertex_capacity();
  if (!built_ || nc < oc || nf < of || nv < ov || m.has_texcoords() != has_texcoords_) {
    touched_faces_.clear();
    full_rebuild(m);
    stats.full = true;
    stats.corner_slots = nc;
    stats.vertex_slots = nv;
    return stats;
  }
  vertices_.resize(nc, DrawVertex{});
  triangles_.resize(3 * nc, 0);
  lines_.resize(2 * nc, 0);
  points_.resize(nv, 0);
  face_states_.resize(nf, kStateHidden);
  edge_states_.resize(nc, kStateHidden);
  vertex_states_.resize(nv, kStateHidden);
  const size_t dirty_corners_before = dirty_corners_.size(), dirty_vertices_before = dirty_vertices_.size();

  const auto& corners = m.corner_records();
  std::vector<uint32_t> dirty_faces, normal_vertices, dead_corners;

  // Brings the copy of array A in line with the mesh, calling on_changed(i) for every
  // slot that differs (the copy still holds the old value then) or is new. Compares in
  // blocks first: an unchanged block (the common case) costs one memcmp. Only the slots
  // in byte ranges the mesh's log names as written since the copies were last in step
  // can differ (every other slot equals its copy), when it can say.
  std::vector<ByteRange> ranges;
  compared_bytes_ = 0;
  auto follow = [&](auto array, auto&& on_changed) {
    constexpr MeshArray kArray = decltype(array)::value;
    const auto& now = m.array<kArray>();
    auto& before = shadow_.get<kArray>();
    const size_t common = std::min(before.size(), now.size());
    constexpr size_t kBlock = 256;
    const size_t size = sizeof(now[0]);
    auto scan = [&](size_t lo, size_t hi) {
      compared_bytes_ += (hi - lo) * size;
      for (size_t b = lo; b < hi; b += kBlock) {
        const size_t e = std::min(hi, b + kBlock);
        if (std::memcmp(&now[b], &before[b], (e - b) * size) == 0) continue;
        for (size_t i = b; i < e; ++i)
          if (!(now[i] == before[i])) {
            on_changed(uint32_t(i));
            before[i] = now[i];
          }
      }
    };
    if (!tracking_ || !m.changed_ranges(kArray, synced_, ranges)) {
      scan(0, common);
    } else {
      // Ranges at least a block (4 KiB) apart: their slots never overlap.
      for (const ByteRange& r : ranges) {
        const size_t lo = r.begin / size, hi = std::min(common, (r.end + size - 1) / size);
        if (lo < hi) scan(lo, hi);
      }
    }
    before.resize(now.size());
    for (size_t i = common; i < now.size(); ++i) {
      on_changed(uint32_t(i));
      before[i] = now[i];
    }
  };
  auto corner_changed = [&](uint32_t c) {
    if (c < oc) {
      const auto& old = shadow_corners[c];
      if (old.face != Mesh::kNone && old.face < nf) dirty_faces.push_back(old.face);
      if (old.vertex != Mesh::kNone && old.vertex < nv) normal_vertices.push_back(old.vertex);
    }
    if (corners[c].face != Mesh::kNone) {
      dirty_faces.push_back(corners[c].face);
      normal_vertices.push_back(corners[c].vertex);
    } else {
      dead_corners.push_back(c);
    }
  };
  follow(Tag<MeshArray::kCorners>{}, corner_changed);
  if (has_texcoords_)
    follow(Tag<MeshArray::kTexcoords>{}, [&](uint32_t c) {
      if (corners[c].face != Mesh::kNone) normal_vertices.push_back(corners[c].vertex);
    });
  follow(Tag<MeshArray::kFaces>{}, [&](uint32_t f) { dirty_faces.push_back(f); });
  // A moved vertex changes the normals of every vertex of the faces around it.
  std::vector<uint32_t> moved;
  follow(Tag<MeshArray::kPositions>{}, [&](uint32_t v) { moved.push_back(v); });
  follow(Tag<MeshArray::kVertexCorners>{}, [&](uint32_t v) { moved.push_back(v); });
  synced_ = m.take_sync_point_as_reader();  // the copies are equal to the mesh's arrays again
  touched_faces_.clear();
  for (uint32_t v : moved) {
    normal_vertices.push_back(v);
    if (!m.is_alive(VertexId(v)) || m.is_point_sphere(VertexId(v))) continue;
    for (CornerId c : m.vertex_corners(VertexId(v))) {
      touched_faces_.push_back(m.face(c).idx);
      for (CornerId k : m.face_corners(m.face(c))) normal_vertices.push_back(m.vertex(k).idx);
      // A moved corner can make its face concave (or convex again): re-triangulate.
      if (m.degree(m.face(c)) >= 4) dirty_faces.push_back(m.face(c).idx);
    }
  }

  std::sort(dirty_faces.begin(), dirty_faces.end());
  dirty_faces.erase(std::unique(dirty_faces.begin(), dirty_faces.end()), dirty_faces.end());
  touched_faces_.insert(touched_faces_.end(), dirty_faces.begin(), dirty_faces.end());
  std::sort(touched_faces_.begin(), touched_faces_.end());
  touched_faces_.erase(std::unique(touched_faces_.begin(), touched_faces_.end()), touched_faces_.end());
  for (uint32_t f : dirty_faces) {
    if (m.is_alive(FaceId(f))) {
      write_face(m, FaceId(f));
      // The face's shape changes the smooth normals at all of its vertices.
      for (CornerId c : m.face_corners(FaceId(f))) normal_vertices.push_back(m.vertex(c).idx);
    } else {
      set_state(face_states_, dirty_face_states_, f, kStateHidden);
    }
  }
  for (uint32_t c : dead_corners) {
    triangles_[3 * size_t(c)] = triangles_[3 * size_t(c) + 1] = triangles_[3 * size_t(c) + 2] = 0;
    vertices_[c] = DrawVertex{};
    write_corner_line(m, c);
    dirty_corners_.push_back(c);
  }
  std::sort(normal_vertices.begin(), normal_vertices.end());
  normal_vertices.erase(std::unique(normal_vertices.begin(), normal_vertices.end()), normal_vertices.end());
  for (uint32_t v : normal_vertices) write_vertex(m, v);
  // While a full rebuild is still pending upload the dirty lists are not kept: redo all.
  if (full_)
    rebuild_lists();
  else
    sync_lists(dirty_corners_.data() + dirty_corners_before, dirty_corners_.size() - dirty_corners_before, true);

  stats.corner_slots = dirty_corners_.size() - dirty_corners_before;
  stats.vertex_slots = dirty_vertices_.size() - dirty_vertices_before;
  return stats;
}

void MeshDrawData::set_highlight(const Mesh& m, const Highlight& h) {
  auto apply = [&](const Highlight& hl, bool on) {
    auto mark = [&](std::vector<uint8_t>& states, std::vector<uint32_t>& dirty, uint32_t slot, uint8_t bit) {
      if (slot >= states.size()) return;
      set_state(states, dirty, slot, on ? uint8_t(states[slot] | bit) : uint8_t(states[slot] & ~bit));
    };
    for (FaceId f : hl.faces)
      if (m.is_alive(f) || !on) mark(face_states_, dirty_face_states_, f.idx, kStateSelected);
    for (EdgeId e : hl.edges)
      if (m.is_alive(e) || !on) mark(edge_states_, dirty_edge_states_, e.idx, kStateSelected);
    for (VertexId v : hl.vertices)
      if (m.is_alive(v) || !on) mark(vertex_states_, dirty_vertex_states_, v.idx, kStateSelected);
    if (hl.hover_face.valid() && (m.is_alive(hl.hover_face) || !on))
      mark(face_states_, dirty_face_states_, hl.hover_face.idx, kStateHover);
    if (hl.hover_edge.valid() && (m.is_alive(hl.hover_edge) || !on))
      mark(edge_states_, dirty_edge_states_, hl.hover_edge.idx, kStateHover);
    if (hl.hover_vertex.valid() && (m.is_alive(hl.hover_vertex) || !on))
      mark(vertex_states_, dirty_vertex_states_, hl.hover_vertex.idx, kStateHover);
  };
  apply(highlight_, false);
  highlight_ = h;
  apply(highlight_, true);
}

MeshDrawData::Changes MeshDrawData::take_changes() {
  Changes ch;
  if (full_) {
    for (SlotRanges* r : {&ch.corners, &ch.vertices, &ch.face_states, &ch.edge_states, &ch.vertex_states})
      r->full = true;
    ch.corners.ranges = {{0, uint32_t(vertices_.size())}};
    ch.vertices.ranges = {{0, uint32_t(points_.size())}};
    ch.face_states.ranges = {{0, uint32_t(face_states_.size())}};
    ch.edge_states.ranges = {{0, uint32_t(edge_states_.size())}};
    ch.vertex_states.ranges = {{0, uint32_t(vertex_states_.size())}};
    ch.draw_triangles.full = ch.draw_lines.full = true;
    ch.draw_triangles.ranges = {{0, uint32_t(tri_list_.slot.size())}};
    ch.draw_lines.ranges = {{0, uint32_t(line_list_.slot.size())}};
  } else {
    ch.draw_triangles.assign(tri_list_.dirty);
    ch.draw_lines.assign(line_list_.dirty);
    ch.corners.assign(dirty_corners_);
    ch.vertices.assign(dirty_vertices_);
    ch.face_states.assign(dirty_face_states_, 64);
    ch.edge_states.assign(dirty_edge_states_, 64);
    ch.vertex_states.assign(dirty_vertex_states_, 64);
  }
  full_ = false;
  dirty_corners_.clear();
  dirty_vertices_.clear();
  dirty_face_states_.clear();
  dirty_edge_states_.clear();
  dirty_vertex_states_.clear();
  tri_list_.dirty.clear();
  line_list_.dirty.clear();
  return ch;
}

}  // namespace topmod
