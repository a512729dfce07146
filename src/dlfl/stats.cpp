#include "dlfl/stats.h"

#include <numeric>

#include "dlfl/record_array.h"

namespace topmod {

namespace {

using CornerRecord = Mesh::CornerRecord;
constexpr uint32_t kNone = Mesh::kNone;

// Union-find over vertex slots, the lower slot the root, with path halving.
struct VertexForest {
  RecordArray<uint32_t> parent;  // unset until iota; on huge pages when large
  explicit VertexForest(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t root(uint32_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    a = root(a);
    b = root(b);
    if (a != b) parent[a < b ? b : a] = a < b ? a : b;
  }
};

// Every live corner joins its vertex to the next corner's (the face's sides, so an edge
// is seen from both of its faces: the same components for a mesh whose mates are broken).
// Calls each(c) for every live corner on the way, so a caller folds its own corner pass in.
template <class EachCorner>
VertexForest join_along_faces(const Mesh& mesh, EachCorner&& each) {
  VertexForest forest(mesh.vertex_capacity());
  const CornerRecord* cr = mesh.corner_records().data();
  const uint32_t n = uint32_t(mesh.corner_records().size());
  for (uint32_t c = 0; c < n; ++c) {
    if (cr[c].face == kNone) continue;
    each(c);
    const uint32_t a = cr[c].vertex, b = cr[cr[c].next].vertex;
    if (a != b && forest.parent[a] != forest.parent[b]) forest.unite(a, b);
  }
  return forest;
}

// Component numbers in order of their first vertex (a root is its component's lowest
// vertex, so it is numbered before the rest of it); returns how many.
size_t number_components(const Mesh& mesh, VertexForest& forest, std::vector<uint32_t>& vertex_component) {
  const size_t nv = mesh.vertex_capacity();
  const uint32_t* vc = mesh.vertex_corner_records().data();
  vertex_component.assign(nv, kNone);
  uint32_t n = 0;
  for (uint32_t v = 0; v < nv; ++v) {
    if (vc[v] == kNone) continue;
    const uint32_t r = forest.root(v);
    vertex_component[v] = r == v ? n++ : vertex_component[r];
  }
  return n;
}

// The number of components alone.
size_t count_roots(const Mesh& mesh, VertexForest& forest) {
  const uint32_t* vc = mesh.vertex_corner_records().data();
  size_t n = 0;
  for (uint32_t v = 0; v < mesh.vertex_capacity(); ++v) n += vc[v] != kNone && forest.root(v) == v;
  return n;
}

// Per-component counts; one component (the common case) is the whole mesh's counts.
std::vector<ComponentStats> count_components(const Mesh& mesh, size_t n, const std::vector<uint32_t>& comp) {
  std::vector<ComponentStats> cs(n);
  if (n == 1) {
    cs[0] = {mesh.num_vertices(), mesh.num_edges(), mesh.num_faces()};
    return cs;
  }
  const CornerRecord* cr = mesh.corner_records().data();
  for (VertexId v : mesh.vertices()) ++cs[comp[v.idx]].vertices;
  for (EdgeId e : mesh.edges()) ++cs[comp[mesh.edge_vertex(e, 0).idx]].edges;
  for (FaceId f : mesh.faces()) ++cs[comp[cr[mesh.first_corner(f).idx].vertex]].faces;
  return cs;
}

// A histogram of small counts in an array, larger ones in the map it ends in.
class SmallHistogram {
 public:
  void add(uint32_t value) {
    if (value < kDirect)
      ++direct_[value];
    else
      ++(*large_)[value];
  }
  explicit SmallHistogram(std::map<uint32_t, size_t>& out) : large_(&out) {}
  ~SmallHistogram() {
    for (uint32_t i = 0; i < kDirect; ++i)
      if (direct_[i]) (*large_)[i] += direct_[i];
  }
  SmallHistogram(const SmallHistogram&) = delete;
  SmallHistogram& operator=(const SmallHistogram&) = delete;

 private:
  static constexpr uint32_t kDirect = 64;
  size_t direct_[kDirect] = {};
  std::map<uint32_t, size_t>* large_;
};

}  // namespace

size_t label_components(const Mesh& mesh, std::vector<uint32_t>& vertex_component) {
  VertexForest forest = join_along_faces(mesh, [](uint32_t) {});
  return number_components(mesh, forest, vertex_component);
}

std::vector<ComponentStats> component_stats(const Mesh& mesh) {
  std::vector<uint32_t> comp;
  const size_t n = label_components(mesh, comp);
  return count_components(mesh, n, comp);
}

long genus(const Mesh& mesh) {
  long g = 0;
  for (const ComponentStats& c : component_stats(mesh)) g += c.genus();
  return g;
}

MeshStats compute_stats(const Mesh& mesh) {
  MeshStats s;
  s.vertices = mesh.num_vertices();
  s.edges = mesh.num_edges();
  s.faces = mesh.num_faces();
  s.corners = mesh.num_corners();
  s.euler = long(s.vertices) - long(s.edges) + long(s.faces);

  // One pass over the corners joins the components and counts each vertex's valence
  // (corners at the vertex that have an edge: a point-sphere's one corner has none).
  const CornerRecord* cr = mesh.corner_records().data();
  RecordArray<uint32_t> valence(mesh.vertex_capacity(), 0);
  VertexForest forest = join_along_faces(mesh, [&](uint32_t c) {
    if (cr[c].mate != kNone) ++valence[cr[c].vertex];
  });
  // Vertex labels only when there is more than one component to count apart.
  std::vector<uint32_t> comp;
  size_t n = count_roots(mesh, forest);
  if (n > 1) n = number_components(mesh, forest, comp);
  for (const ComponentStats& c : count_components(mesh, n, comp)) {
    s.component_genus.push_back(c.genus());
    s.genus += c.genus();
  }
  s.components = s.component_genus.size();

  {
    SmallHistogram degrees(s.face_degrees);
    const Mesh::FaceRecord* fr = mesh.face_records().data();
    const uint32_t nf = uint32_t(mesh.face_records().size());
    for (uint32_t f = 0; f < nf; ++f) {
      if (fr[f].first == kNone) continue;
      if (fr[f].size == 1 && cr[fr[f].first].mate == kNone) {
        ++s.point_spheres;
        continue;  // a point-sphere has no degree worth counting as a polygon
      }
      degrees.add(fr[f].size);
      if (mesh.is_boundary(FaceId(f))) ++s.boundary_faces;
    }
  }
  {
    SmallHistogram valences(s.valences);
    const uint32_t* vc = mesh.vertex_corner_records().data();
    for (uint32_t v = 0; v < valence.size(); ++v)
      if (vc[v] != kNone && cr[vc[v]].mate != kNone) valences.add(valence[v]);
  }
  return s;
}

}  // namespace topmod
