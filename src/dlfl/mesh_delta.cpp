#include "dlfl/mesh_delta.h"

#include <algorithm>
#include <utility>

#include "dlfl/errors.h"

namespace topmod {

namespace {
// Makes room for n elements the way push_back does (doubling), so a copy that follows a
// growing mesh one step at a time reallocates now and then, not on every step.
template <class T, class A>
void grow(std::vector<T, A>& v, size_t n) {
  if (n > v.capacity()) v.reserve(std::max(n, 2 * v.capacity()));
}
}  // namespace

void MeshDelta::views(const Mesh& m, View (&out)[kMeshArrays]) {
  Mesh::for_each_array([&](auto at) { out[int(at.tag)] = Mesh::bytes_of(at.of(m)); });
}

MeshDelta::Scalars MeshDelta::scalars_of(const Mesh& m) {
  return {m.has_texcoords_, m.has_normals_,    m.num_vertices_,   m.num_edges_,       m.num_faces_,
          m.num_corners_,   m.material_names_, m.material_looks_, m.face_group_names_};
}

void MeshDelta::swap_scalars(Mesh& m, Scalars& s) {
  std::swap(m.has_texcoords_, s.has_texcoords);
  std::swap(m.has_normals_, s.has_normals);
  std::swap(m.num_vertices_, s.num_vertices);
  std::swap(m.num_edges_, s.num_edges);
  std::swap(m.num_faces_, s.num_faces);
  std::swap(m.num_corners_, s.num_corners);
  m.material_names_.swap(s.material_names);
  m.material_looks_.swap(s.material_looks);
  m.face_group_names_.swap(s.face_group_names);
}

MeshDelta::ArrayDelta MeshDelta::diff(View from, View to, const std::vector<ByteRange>* ranges, size_t* compared) {
  ArrayDelta d;
  d.size_now = to.bytes;
  d.size_other = from.bytes;
  const unsigned char* a = from.data;
  const unsigned char* b = to.data;
  const size_t common = std::min(from.bytes, to.bytes);

  // A run of differing lines [start, end) is trimmed to its first and last differing
  // byte: both exist, since its first and last line differ.
  size_t total = 0;
  auto close = [&](size_t start, size_t end) {
    while (a[start] == b[start]) ++start;
    while (a[end - 1] == b[end - 1]) --end;
    d.runs.push_back(start);
    d.runs.push_back(end - start);
    total += end - start;
  };
  constexpr size_t kOpen = ~size_t(0);
  size_t run = kOpen;
  // Compares the blocks of [lo, hi) (lo block-aligned; hi too, or `common`).
  auto scan = [&](size_t lo, size_t hi) {
    for (size_t s = lo; s < hi; s += kBlockBytes) {
      const size_t len = std::min(kBlockBytes, hi - s);
      if (std::memcmp(a + s, b + s, len) == 0) {
        if (run != kOpen) close(run, s), run = kOpen;
        continue;
      }
      for (size_t l = s; l < s + len; l += kLineBytes) {
        const size_t ll = std::min(kLineBytes, s + len - l);
        if (std::memcmp(a + l, b + l, ll) != 0) {
          if (run == kOpen) run = l;
        } else if (run != kOpen) {
          close(run, l), run = kOpen;
        }
      }
    }
  };
  if (!ranges) {
    scan(0, common);
    if (run != kOpen) close(run, common);
    if (compared) *compared += common;
  } else {
    // Blocks outside the ranges are equal: skipping one ends an open run at its start,
    // as comparing it would.
    size_t at = 0;  // end of the last range scanned
    for (const ByteRange& r : *ranges) {
      const size_t lo = r.begin, hi = std::min(r.end, common);
      if (lo >= hi) continue;
      if (run != kOpen && lo != at) close(run, at), run = kOpen;
      scan(lo, hi);
      at = hi;
      if (compared) *compared += hi - lo;
    }
    if (run != kOpen) close(run, at);
  }
  d.runs.shrink_to_fit();

  d.bytes = Buffer(total);
  unsigned char* q = d.bytes.data.get();
  for (size_t i = 0; i < d.runs.size(); i += 2) {
    std::memcpy(q, a + d.runs[i], d.runs[i + 1]);
    q += d.runs[i + 1];
  }
  if (from.bytes > common) d.tail = Buffer(a + common, from.bytes - common);
  return d;
}

MeshDelta MeshDelta::between(const Mesh& from, const Mesh& to) {
  View vf[kMeshArrays], vt[kMeshArrays];
  views(from, vf);
  views(to, vt);
  MeshDelta d;
  for (int k = 0; k < kMeshArrays; ++k) d.arrays_[k] = diff(vf[k], vt[k]);
  Scalars sf = scalars_of(from);
  if (!(sf == scalars_of(to))) {
    d.other_ = std::move(sf);
    d.scalars_differ_ = true;
  }
  return d;
}

MeshDelta MeshDelta::record(Mesh& shadow, const Mesh& now) {
  MeshDelta d = between(shadow, now);
  d.copy_changes(now, shadow);
  return d;
}

MeshDelta MeshDelta::record(Mesh& shadow, const Mesh& now, const Mesh::SyncPoint& since, RecordStats* stats) {
  View vf[kMeshArrays], vt[kMeshArrays];
  views(shadow, vf);
  views(now, vt);
  MeshDelta d;
  RecordStats st;
  std::vector<ByteRange> ranges;
  for (int k = 0; k < kMeshArrays; ++k) {
    const bool tracked = now.changed_ranges(MeshArray(k), since, ranges);
    st.tracked_arrays += tracked;
    d.arrays_[k] = diff(vf[k], vt[k], tracked ? &ranges : nullptr, &st.compared_bytes);
  }
  Scalars sf = scalars_of(shadow);
  if (!(sf == scalars_of(now))) {
    d.other_ = std::move(sf);
    d.scalars_differ_ = true;
  }
  d.copy_changes(now, shadow);
  if (stats) *stats = st;
  return d;
}

void MeshDelta::check_sizes(const Mesh& m, bool start) const {
  View v[kMeshArrays];
  views(m, v);
  for (int k = 0; k < kMeshArrays; ++k) {
    const size_t expected = start ? arrays_[k].size_now : arrays_[k].size_other;
    if (v[k].bytes != expected)
      throw PreconditionError(std::string("mesh delta: the mesh is not in the state this delta ") +
                              (start ? "starts from" : "leads to") + " (its " + Mesh::array_name(MeshArray(k)) +
                              " array has " + std::to_string(v[k].bytes) + " bytes, expected " +
                              std::to_string(expected) + ")");
  }
}

void MeshDelta::apply(Mesh& mesh) {
  check_sizes(mesh, true);
  View v[kMeshArrays];
  views(mesh, v);

  // Everything that can throw (allocation) first, so a failure leaves the mesh alone;
  // the swaps after it cannot fail.
  Buffer new_tails[kMeshArrays];
  Mesh::for_each_array([&](auto at) {
    using T = typename decltype(at)::Element;
    const int k = int(at.tag);
    ArrayDelta& d = arrays_[k];
    const size_t common = std::min(d.size_now, d.size_other);
    if (d.size_now > common) new_tails[k] = Buffer(v[k].data + common, d.size_now - common);
    grow(at.of(mesh), d.size_other / sizeof(T));
    mesh.log_.reserve(at.tag, std::max(d.size_now, d.size_other));  // marking cannot fail then
  });

  Mesh::for_each_array([&](auto at) {
    using T = typename decltype(at)::Element;
    const int k = int(at.tag);
    auto& vec = at.of(mesh);
    ArrayDelta& d = arrays_[k];
    const MeshArray array = at.tag;
    unsigned char* p = reinterpret_cast<unsigned char*>(vec.data());
    unsigned char* q = d.bytes.data.get();
    for (size_t i = 0; i < d.runs.size(); i += 2) {
      std::swap_ranges(p + d.runs[i], p + d.runs[i] + d.runs[i + 1], q);
      mesh.log_.mark(array, d.runs[i], d.runs[i] + d.runs[i + 1]);
      q += d.runs[i + 1];
    }
    if (d.size_now != d.size_other) {
      const size_t common = std::min(d.size_now, d.size_other);
      vec.resize(d.size_other / sizeof(T));  // within the reserved capacity: no allocation
      if (d.tail.size) {
        std::memcpy(reinterpret_cast<unsigned char*>(vec.data()) + common, d.tail.data.get(), d.tail.size);
        mesh.log_.mark(array, common, common + d.tail.size);
      }
      d.tail = std::move(new_tails[k]);
      std::swap(d.size_now, d.size_other);
    }
  });
  if (scalars_differ_) swap_scalars(mesh, other_);
}

void MeshDelta::copy_changes(const Mesh& from, Mesh& to) const {
  check_sizes(from, true);
  check_sizes(to, false);
  View v[kMeshArrays];
  views(from, v);
  // Allocations first, as in apply().
  Scalars s = scalars_differ_ ? scalars_of(from) : Scalars{};
  Mesh::for_each_array([&](auto at) {
    using T = typename decltype(at)::Element;
    const ArrayDelta& d = arrays_[int(at.tag)];
    grow(at.of(to), d.size_now / sizeof(T));
    to.log_.reserve(at.tag, std::max(d.size_now, d.size_other));
  });
  Mesh::for_each_array([&](auto at) {
    using T = typename decltype(at)::Element;
    const int k = int(at.tag);
    auto& vec = at.of(to);
    const ArrayDelta& d = arrays_[k];
    const MeshArray array = at.tag;
    vec.resize(d.size_now / sizeof(T));  // within the reserved capacity
    unsigned char* p = reinterpret_cast<unsigned char*>(vec.data());
    for (size_t i = 0; i < d.runs.size(); i += 2) {
      std::memcpy(p + d.runs[i], v[k].data + d.runs[i], d.runs[i + 1]);
      to.log_.mark(array, d.runs[i], d.runs[i] + d.runs[i + 1]);
    }
    const size_t common = std::min(d.size_now, d.size_other);
    if (d.size_now > common) {
      std::memcpy(p + common, v[k].data + common, d.size_now - common);
      to.log_.mark(array, common, d.size_now);
    }
  });
  if (scalars_differ_) swap_scalars(to, s);
}

bool MeshDelta::operator==(const MeshDelta& o) const {
  if (scalars_differ_ != o.scalars_differ_ || (scalars_differ_ && !(other_ == o.other_))) return false;
  auto same = [](const Buffer& x, const Buffer& y) {
    return x.size == y.size && (x.size == 0 || std::memcmp(x.data.get(), y.data.get(), x.size) == 0);
  };
  for (int k = 0; k < kMeshArrays; ++k) {
    const ArrayDelta &x = arrays_[k], &y = o.arrays_[k];
    if (x.size_now != y.size_now || x.size_other != y.size_other || x.runs != y.runs || !same(x.bytes, y.bytes) ||
        !same(x.tail, y.tail))
      return false;
  }
  return true;
}

bool MeshDelta::empty() const {
  if (scalars_differ_) return false;
  for (const ArrayDelta& d : arrays_)
    if (!d.empty()) return false;
  return true;
}

size_t MeshDelta::changed_bytes() const {
  size_t n = 0;
  for (const ArrayDelta& d : arrays_) n += d.bytes.size + d.tail.size;
  return n;
}

size_t MeshDelta::memory_bytes() const {
  size_t n = sizeof(MeshDelta) + changed_bytes();
  for (const ArrayDelta& d : arrays_) n += d.runs.capacity() * sizeof(uint64_t);
  n += other_.material_names.capacity() * sizeof(std::string);
  for (const std::string& s : other_.material_names) n += s.capacity() > 15 ? s.capacity() + 1 : 0;
  return n;
}

}  // namespace topmod
