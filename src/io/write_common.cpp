#include "io/write_common.h"

#include <algorithm>
#include <cstring>

namespace topmod::io_detail {

double normals_crease(const WriteOptions& options) {
  switch (options.normals) {
    case NormalsMode::flat:
      return 0;
    case NormalsMode::crease:
      return options.crease_angle;
    default:
      return 180;
  }
}

VertexNumbers::VertexNumbers(const Mesh& m) {
  if (m.num_vertices() == m.vertex_capacity()) return;
  table_.assign(m.vertex_capacity(), Mesh::kNone);
  uint32_t n = 0;
  for (VertexId v : m.vertices()) table_[v.idx] = n++;
}

ExactnessScan::ExactnessScan(const Mesh& m)
    : m_(m), corners_(m.corner_records().data()), higher_(m.vertex_capacity(), 0) {}

bool ExactnessScan::begin_face(uint32_t f) {
  const Mesh::FaceRecord& fr = m_.face_records()[f];
  if (fr.size == 1 && corners_[fr.first].mate == Mesh::kNone) {
    ++r_.point_spheres;
    return false;  // its vertex has no other corner and no edge
  }
  if (fr.size == 2 && !m_.is_boundary(FaceId(f))) ++r_.two_gons;
  return true;
}

void ExactnessScan::face(uint32_t f) {
  if (!begin_face(f)) return;
  const uint32_t first = m_.face_records()[f].first;
  uint32_t k = first, v = corners_[k].vertex;
  do {
    const uint32_t next = corners_[k].next, w = corners_[next].vertex;
    side(k, v, w);
    k = next;
    v = w;
  } while (k != first);
}

// Around a vertex every edge shows up once as an outgoing side: a higher-numbered
// neighbour met again is a multi-edge (counted from the lower-numbered end).
size_t ExactnessScan::repeats_around(uint32_t v, uint32_t start) {
  constexpr int kLocal = 32;
  uint32_t seen[kLocal];  // the higher-numbered neighbours met so far
  int n = 0;
  size_t repeats = 0;
  uint32_t c = start;
  do {
    const Mesh::CornerRecord& cr = corners_[c];
    const uint32_t w = corners_[cr.next].vertex;
    if (v < w) {
      bool again = false;
      for (int i = 0; i < n; ++i) again |= seen[i] == w;
      if (again) {
        ++repeats;
      } else if (n < kLocal) {
        seen[n++] = w;
      } else {
        break;  // a vertex of high valence: O(valence) with the mark array below
      }
    }
    c = corners_[cr.prev].mate & Mesh::kIndexMask;  // next around v
  } while (c != start);
  if (n < kLocal) return repeats;
  if (mark_.empty()) mark_.assign(m_.vertex_capacity(), Mesh::kNone);
  repeats = 0;
  c = start;
  do {
    const Mesh::CornerRecord& cr = corners_[c];
    const uint32_t w = corners_[cr.next].vertex;
    if (v < w) {
      if (mark_[w] == v)
        ++repeats;
      else
        mark_[w] = v;
    }
    c = corners_[cr.prev].mate & Mesh::kIndexMask;
  } while (c != start);
  return repeats;
}

ExactnessReport ExactnessScan::report() const {
  ExactnessReport r = r_;
  r.self_loops = self_loop_sides_ / 2;
  return r;
}

ExactnessReport exactness_report(const Mesh& m) {
  ExactnessScan scan(m);
  const RecordArray<Mesh::FaceRecord>& faces = m.face_records();
  for (uint32_t f = 0; f < faces.size(); ++f)
    if (faces[f].first != Mesh::kNone) scan.face(f);
  return scan.report();
}

void add_exactness_warnings(const ExactnessReport& r, const char* format, std::vector<std::string>& warnings) {
  std::string what;
  auto add = [&](size_t n, const char* one, const char* many) {
    if (!n) return;
    if (!what.empty()) what += ", ";
    what += std::to_string(n) + " " + (n == 1 ? one : many);
  };
  add(r.point_spheres, "point-sphere", "point-spheres");
  add(r.two_gons, "2-gon", "2-gons");
  add(r.self_loops, "self-loop", "self-loops");
  add(r.multi_edges, "multi-edge", "multi-edges");
  if (what.empty()) return;
  warnings.push_back(std::string(format) + " cannot hold this mesh exactly (" + what +
                     "): reading the file back drops or refuses them; save as .dlfl to keep them");
}

void add_exactness_warnings(const Mesh& m, const char* format, std::vector<std::string>& warnings) {
  add_exactness_warnings(exactness_report(m), format, warnings);
}

ChunkWriter::ChunkWriter(Sink sink)
    : sink_(std::move(sink)), buf_(new char[kChunk]), capacity_(kChunk), cur_(buf_.get()), end_(buf_.get() + kChunk) {}

void ChunkWriter::flush() {
  if (cur_ > buf_.get()) sink_(std::string_view(buf_.get(), size_t(cur_ - buf_.get())));
  cur_ = buf_.get();
}

void ChunkWriter::make_room(size_t n) {
  flush();
  if (n > capacity_) {
    buf_.reset(new char[n]);
    capacity_ = n;
    cur_ = buf_.get();
  }
  end_ = buf_.get() + capacity_;
}

}  // namespace topmod::io_detail
