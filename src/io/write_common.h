#pragma once
// Internal to src/io: what the writers share.
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dlfl/geometry.h"
#include "dlfl/mesh.h"
#include "io/mesh_io.h"

namespace topmod::io_detail {

// The number a writer gives each live vertex: its rank (live vertices in storage
// order, from 0). Identity without a table when no vertex slot is dead.
class VertexNumbers {
 public:
  explicit VertexNumbers(const Mesh& m);
  uint32_t operator[](VertexId v) const { return table_.empty() ? v.idx : table_[v.idx]; }
  uint32_t operator[](uint32_t v) const { return table_.empty() ? v : table_[v]; }

 private:
  std::vector<uint32_t> table_;
};

// What a polygon list (OBJ, OFF) cannot carry exactly: point-spheres, 2-gons,
// self-loops, multi-edges. One warning line per kind found, naming .dlfl.
struct ExactnessReport {
  size_t point_spheres = 0, two_gons = 0, self_loops = 0, multi_edges = 0;
};
ExactnessReport exactness_report(const Mesh& m);
void add_exactness_warnings(const Mesh& m, const char* format, std::vector<std::string>& warnings);
void add_exactness_warnings(const ExactnessReport& r, const char* format, std::vector<std::string>& warnings);

// exactness_report() one face at a time, so that a writer can fuse it with its own
// pass over the faces (every live face must be given once, written or not; the face's
// corner records are then read once for both). Self-loops are seen side by side. For
// multi-edges each vertex keeps a 15-bit set of a hash of the higher-numbered vertices
// its sides reach: a side whose bit is already set (a repeat, or a hash collision)
// has the vertex's rotation walked at once (its faces are neighbours of the face at
// hand, so in cache) and the vertex marked done. So most rotations are never walked,
// and a side looks up nothing but its own vertex's two bytes.
class ExactnessScan {
 public:
  explicit ExactnessScan(const Mesh& m);
  void face(uint32_t f);
  // face(f) in parts, for a caller that walks the face's corners itself: begin_face(f)
  // (false for a point-sphere, which has no sides), then side() for every corner k,
  // with v its vertex and w the next corner's.
  bool begin_face(uint32_t f);
  void side(uint32_t k, uint32_t v, uint32_t w) {
    if (v < w) {
      uint16_t& h = higher_[v];
      const uint16_t bit = uint16_t(1u << hash15(w));
      if (!(h & (bit | kDone))) {
        h = uint16_t(h | bit);
      } else if (!(h & kDone)) {
        r_.multi_edges += repeats_around(v, k);
        h = kDone;
      }
    } else if (v == w) {
      ++self_loop_sides_;  // both sides of a self-loop start at its vertex: halved in report()
    }
  }
  ExactnessReport report() const;

 private:
  static constexpr uint16_t kDone = 0x8000;
  // 0..14 from a vertex number. Not linear in it (a multiply, a shift-xor, a
  // multiply), so that neighbours at fixed offsets (rows of a grid) do not collide
  // systematically.
  static uint32_t hash15(uint32_t w) {
    uint32_t r = w * 0x9E3779B1u;
    r ^= r >> 15;
    return uint32_t((uint64_t(r * 0x2C1B3C6Du) * 15) >> 32);
  }
  size_t repeats_around(uint32_t v, uint32_t start);
  const Mesh& m_;
  const Mesh::CornerRecord* corners_;
  std::vector<uint16_t> higher_;  // per vertex slot: bits 0-14 the hash set, bit 15 done
  std::vector<uint32_t> mark_;    // per vertex slot, made on first need
  size_t self_loop_sides_ = 0;
  ExactnessReport r_;
};

// Text produced through a small buffer that is handed on whenever it fills (appended
// to a string, or written to a file): a large file never needs all of its text in
// fresh memory at once, and the buffer stays in cache. room(n) takes any n.
class ChunkWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  static constexpr size_t kChunk = size_t(1) << 18;
  explicit ChunkWriter(Sink sink);
  char* room(size_t n) {
    if (size_t(end_ - cur_) < n) make_room(n);
    return cur_;
  }
  void commit(char* cursor) { cur_ = cursor; }
  void append(std::string_view s) {
    char* c = room(s.size());
    std::memcpy(c, s.data(), s.size());
    cur_ = c + s.size();
  }
  void put_char(char ch) { *room(1) = ch, ++cur_; }
  // Hands on what is buffered.
  void flush();

 private:
  void make_room(size_t n);
  Sink sink_;
  std::unique_ptr<char[]> buf_;
  size_t capacity_;
  char* cur_;
  char* end_;
};

// The crease angle shading_normals (dlfl/geometry.h) is given for options.normals
// (which must not be NormalsMode::none).
double normals_crease(const WriteOptions& options);

// The OBJ text of write_obj_text, produced into `out` (finish with out.flush()).
void write_obj(ChunkWriter& out, const Mesh& mesh, const WriteOptions& options, std::vector<std::string>* warnings,
               const std::string& mtllib);

// write_file_atomically with the contents produced by `produce` as they are written:
// the temporary file gets each chunk in turn and is renamed over `path` once
// `produce` returns; on any error (or exception from `produce`) it is removed.
void write_file_atomically(const std::string& path, const std::function<void(ChunkWriter&)>& produce);

}  // namespace topmod::io_detail
