#include "doc/selection.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

#include "dlfl/geometry.h"
#include "dlfl/stats.h"

namespace topmod {

const char* selection_mode_name(SelectionMode m) {
  switch (m) {
    case SelectionMode::Faces:
      return "faces";
    case SelectionMode::Edges:
      return "edges";
    case SelectionMode::Vertices:
      return "vertices";
    case SelectionMode::Corners:
      return "corners";
  }
  return "?";
}

namespace {
// Adds elements of one kind to a selection, each once (a mark per slot: a conversion of a
// million faces must not search the list for every edge it adds).
template <class Id>
class OnceEach {
 public:
  // `out` may hold elements already: they count as added.
  OnceEach(std::vector<Id>& out, size_t capacity) : out_(out), seen_(capacity, 0) {
    for (Id x : out_)
      if (x.idx < seen_.size()) seen_[x.idx] = 1;
  }
  void add(Id x) {
    if (x.valid() && !seen_[x.idx]) seen_[x.idx] = 1, out_.push_back(x);
  }

 private:
  std::vector<Id>& out_;
  std::vector<uint8_t> seen_;
};

template <class Id>
bool contains_in(const std::vector<Id>& v, Id x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}
template <class Id>
bool toggle_in(std::vector<Id>& v, Id x) {
  auto it = std::find(v.begin(), v.end(), x);
  if (it != v.end()) {
    v.erase(it);
    return false;
  }
  v.push_back(x);
  return true;
}
// Marks per slot, for the set operations below.
template <class Id>
std::vector<char> marks(const std::vector<Id>& v, size_t capacity) {
  std::vector<char> m(capacity, 0);
  for (Id x : v)
    if (x.idx < capacity) m[x.idx] = 1;
  return m;
}
// Elements already selected keep their order; added ones follow in storage order.
template <class Id, class Range>
std::vector<Id> ordered(const std::vector<Id>& old, const std::vector<char>& keep, Range range) {
  std::vector<Id> out;
  std::vector<char> seen(keep.size(), 0);
  for (Id x : old)
    if (x.idx < keep.size() && keep[x.idx] && !seen[x.idx]) out.push_back(x), seen[x.idx] = 1;
  for (Id x : range)
    if (keep[x.idx] && !seen[x.idx]) out.push_back(x), seen[x.idx] = 1;
  return out;
}
}  // namespace

bool Selection::contains(FaceId f) const { return contains_in(faces, f); }
bool Selection::contains(EdgeId e) const { return contains_in(edges, e); }
bool Selection::contains(VertexId v) const { return contains_in(vertices, v); }
bool Selection::contains(CornerId c) const { return contains_in(corners, c); }
bool Selection::toggle(FaceId f) { return toggle_in(faces, f); }
bool Selection::toggle(EdgeId e) { return toggle_in(edges, e); }
bool Selection::toggle(VertexId v) { return toggle_in(vertices, v); }
bool Selection::toggle(CornerId c) { return toggle_in(corners, c); }

void Selection::prune(const Mesh& m) {
  std::erase_if(faces, [&](FaceId f) { return !m.is_alive(f); });
  std::erase_if(edges, [&](EdgeId e) { return !m.is_alive(e); });
  std::erase_if(vertices, [&](VertexId v) { return !m.is_alive(v); });
  std::erase_if(corners, [&](CornerId c) { return !m.is_alive(c); });
}

Selection select_all(const Mesh& m, const Selection& s) {
  Selection r = select_none(s);
  switch (s.mode) {
    case SelectionMode::Faces:
      for (FaceId f : m.faces()) r.faces.push_back(f);
      break;
    case SelectionMode::Edges:
      for (EdgeId e : m.edges()) r.edges.push_back(e);
      break;
    case SelectionMode::Vertices:
      for (VertexId v : m.vertices()) r.vertices.push_back(v);
      break;
    case SelectionMode::Corners:
      for (CornerId c : m.corners()) r.corners.push_back(c);
      break;
  }
  return r;
}

Selection select_none(const Selection& s) {
  Selection r;
  r.mode = s.mode;
  return r;
}

Selection select_inverse(const Mesh& m, const Selection& s) {
  Selection r = select_none(s);
  switch (s.mode) {
    case SelectionMode::Faces: {
      auto k = marks(s.faces, m.face_capacity());
      for (FaceId f : m.faces())
        if (!k[f.idx]) r.faces.push_back(f);
      break;
    }
    case SelectionMode::Edges: {
      auto k = marks(s.edges, m.edge_capacity());
      for (EdgeId e : m.edges())
        if (!k[e.idx]) r.edges.push_back(e);
      break;
    }
    case SelectionMode::Vertices: {
      auto k = marks(s.vertices, m.vertex_capacity());
      for (VertexId v : m.vertices())
        if (!k[v.idx]) r.vertices.push_back(v);
      break;
    }
    case SelectionMode::Corners: {
      auto k = marks(s.corners, m.corner_capacity());
      for (CornerId c : m.corners())
        if (!k[c.idx]) r.corners.push_back(c);
      break;
    }
  }
  return r;
}

namespace {

// Grow (shrink = false) or shrink the selection by one step of adjacency.
Selection grow_or_shrink(const Mesh& m, const Selection& s, bool shrink) {
  Selection r = s;
  switch (s.mode) {
    case SelectionMode::Faces: {
      // Grow adds the faces across an edge from a selected face; shrink drops the
      // selected faces that have an unselected one across an edge.
      auto sel = marks(s.faces, m.face_capacity());
      auto out = sel;
      for (FaceId f : m.faces()) {
        if (!sel[f.idx]) continue;
        for (CornerId c : m.face_corners(f)) {
          const CornerId o = m.mate(c);
          if (!o.valid()) continue;
          const FaceId g = m.face(o);
          if (shrink) {
            if (!sel[g.idx]) out[f.idx] = 0;
          } else {
            out[g.idx] = 1;
          }
        }
      }
      r.faces = ordered(s.faces, out, m.faces());
      break;
    }
    case SelectionMode::Vertices: {
      auto sel = marks(s.vertices, m.vertex_capacity());
      auto out = sel;
      for (VertexId v : m.vertices()) {
        if (!sel[v.idx] || m.is_point_sphere(v)) continue;
        for (CornerId c : m.vertex_corners(v)) {
          const VertexId w = m.vertex(m.next(c));
          if (shrink) {
            if (!sel[w.idx]) out[v.idx] = 0;
          } else {
            out[w.idx] = 1;
          }
        }
      }
      r.vertices = ordered(s.vertices, out, m.vertices());
      break;
    }
    case SelectionMode::Edges: {
      auto sel = marks(s.edges, m.edge_capacity());
      // A vertex is "touched" when a selected edge ends there; "clean" when every edge
      // there is selected.
      std::vector<char> touched(m.vertex_capacity(), 0), clean(m.vertex_capacity(), 1);
      for (EdgeId e : m.edges())
        for (int i = 0; i < 2; ++i) {
          const VertexId v = m.edge_vertex(e, i);
          if (sel[e.idx])
            touched[v.idx] = 1;
          else
            clean[v.idx] = 0;
        }
      auto out = sel;
      for (EdgeId e : m.edges()) {
        const VertexId a = m.edge_vertex(e, 0), b = m.edge_vertex(e, 1);
        if (shrink) {
          if (sel[e.idx] && (!clean[a.idx] || !clean[b.idx])) out[e.idx] = 0;
        } else if (touched[a.idx] || touched[b.idx]) {
          out[e.idx] = 1;
        }
      }
      r.edges = ordered(s.edges, out, m.edges());
      break;
    }
    case SelectionMode::Corners: {
      // Corners grow to all corners of their vertices, and shrink back to none of a
      // vertex whose corners are not all selected.
      auto sel = marks(s.corners, m.corner_capacity());
      auto out = sel;
      for (VertexId v : m.vertices()) {
        bool any = false, all = true;
        for (CornerId c : m.vertex_corners(v)) {
          if (sel[c.idx])
            any = true;
          else
            all = false;
        }
        for (CornerId c : m.vertex_corners(v)) out[c.idx] = shrink ? (all ? 1 : 0) : (any ? 1 : 0);
      }
      r.corners = ordered(s.corners, out, m.corners());
      break;
    }
  }
  return r;
}

}  // namespace

Selection select_grow(const Mesh& m, const Selection& s) { return grow_or_shrink(m, s, false); }
Selection select_shrink(const Mesh& m, const Selection& s) { return grow_or_shrink(m, s, true); }

Selection select_connected(const Mesh& m, const Selection& s) {
  std::vector<uint32_t> comp;
  label_components(m, comp);
  std::set<uint32_t> chosen;
  for (FaceId f : s.faces)
    if (m.is_alive(f)) chosen.insert(comp[m.vertex(m.first_corner(f)).idx]);
  for (EdgeId e : s.edges)
    if (m.is_alive(e)) chosen.insert(comp[m.edge_vertex(e, 0).idx]);
  for (VertexId v : s.vertices)
    if (m.is_alive(v)) chosen.insert(comp[v.idx]);
  for (CornerId c : s.corners)
    if (m.is_alive(c)) chosen.insert(comp[m.vertex(c).idx]);
  Selection r = select_none(s);
  auto in = [&](VertexId v) { return chosen.count(comp[v.idx]) > 0; };
  switch (s.mode) {
    case SelectionMode::Faces:
      for (FaceId f : m.faces())
        if (in(m.vertex(m.first_corner(f)))) r.faces.push_back(f);
      break;
    case SelectionMode::Edges:
      for (EdgeId e : m.edges())
        if (in(m.edge_vertex(e, 0))) r.edges.push_back(e);
      break;
    case SelectionMode::Vertices:
      for (VertexId v : m.vertices())
        if (in(v)) r.vertices.push_back(v);
      break;
    case SelectionMode::Corners:
      for (CornerId c : m.corners())
        if (in(m.vertex(c))) r.corners.push_back(c);
      break;
  }
  return r;
}

std::vector<EdgeId> edge_loop(const Mesh& m, EdgeId start) {
  std::vector<EdgeId> loop{start};
  if (!m.is_alive(start) || m.is_self_loop(start)) return loop;
  std::set<uint32_t> seen{start.idx};
  // Walk away from each end: at a valence-4 vertex the loop continues on the edge two
  // steps round the rotation from the one it arrived by.
  std::vector<EdgeId> back;
  for (int end = 1; end >= 0; --end) {
    EdgeId e = start;
    VertexId v = m.edge_vertex(start, end);
    for (;;) {
      if (m.valence(v) != 4) break;
      CornerId at;
      for (CornerId c : m.vertex_corners(v))
        if (m.edge(c) == e) at = c;
      if (!at.valid()) break;
      const EdgeId next = m.edge(m.next_around_vertex(m.next_around_vertex(at)));
      if (!next.valid() || m.is_self_loop(next) || seen.count(next.idx)) break;
      seen.insert(next.idx);
      (end == 1 ? loop : back).push_back(next);
      v = m.edge_vertex(next, 0) == v ? m.edge_vertex(next, 1) : m.edge_vertex(next, 0);
      e = next;
    }
  }
  std::reverse(back.begin(), back.end());
  back.insert(back.end(), loop.begin(), loop.end());
  return back;
}

std::vector<EdgeId> edge_ring(const Mesh& m, EdgeId start) {
  std::vector<EdgeId> ring{start};
  if (!m.is_alive(start)) return ring;
  std::set<uint32_t> seen{start.idx};
  std::vector<EdgeId> back;
  for (int side = 0; side < 2; ++side) {
    CornerId c = m.side(start, side);
    for (;;) {
      if (m.degree(m.face(c)) != 4) break;
      const CornerId opp = m.next(m.next(c));
      const EdgeId e = m.edge(opp);
      if (!e.valid() || seen.count(e.idx)) break;
      seen.insert(e.idx);
      (side == 0 ? ring : back).push_back(e);
      c = m.mate(opp);
    }
  }
  std::reverse(back.begin(), back.end());
  back.insert(back.end(), ring.begin(), ring.end());
  return back;
}

Selection select_edge_loop(const Mesh& m, const Selection& s) {
  Selection r = s;
  r.mode = SelectionMode::Edges;
  for (EdgeId e : s.edges)
    for (EdgeId x : edge_loop(m, e)) r.add(x);
  return r;
}

Selection select_edge_ring(const Mesh& m, const Selection& s) {
  Selection r = s;
  r.mode = SelectionMode::Edges;
  for (EdgeId e : s.edges)
    for (EdgeId x : edge_ring(m, e)) r.add(x);
  return r;
}

Selection select_face_loop(const Mesh& m, const Selection& s) {
  Selection r = select_none(s);
  r.mode = SelectionMode::Faces;
  r.faces = s.faces;
  OnceEach<FaceId> add(r.faces, m.face_capacity());
  auto loop_across = [&](EdgeId e) {
    for (EdgeId x : edge_ring(m, e))
      for (int i = 0; i < 2; ++i) {
        const FaceId f = m.face(m.side(x, i));
        if (m.degree(f) == 4) add.add(f);
      }
  };
  for (EdgeId e : s.edges)
    if (m.is_alive(e)) loop_across(e);
  // From faces: the loop runs through two consecutive selected faces across the edge they
  // share; a face paired with neither the one before nor the one after runs across its
  // first edge.
  //
  //   +---+---+---+---+        f1, f2 selected and sharing e: the loop is the quads
  //   |   |f1 e f2|   |  ...   the edge ring of e crosses, both ways along the row.
  //   +---+---+---+---+
  auto shared_edge = [&](FaceId f, FaceId g) {
    if (m.is_alive(f) && m.is_alive(g))
      for (CornerId c : m.face_corners(f))
        if (m.mate(c).valid() && m.face(m.mate(c)) == g) return m.edge(c);
    return EdgeId();
  };
  bool paired_with_previous = false;
  for (size_t i = 0; i < s.faces.size(); ++i) {
    const FaceId f = s.faces[i];
    const EdgeId with_next = i + 1 < s.faces.size() ? shared_edge(f, s.faces[i + 1]) : EdgeId();
    if (with_next.valid()) {
      loop_across(with_next);
    } else if (!paired_with_previous && m.is_alive(f) && m.degree(f) == 4) {
      loop_across(m.edge(m.first_corner(f)));
    }
    paired_with_previous = with_next.valid();
  }
  return r;
}

Selection select_similar_area(const Mesh& m, const Selection& s) {
  Selection r = select_none(s);
  r.mode = SelectionMode::Faces;
  r.faces = s.faces;
  std::vector<double> areas;
  for (FaceId f : s.faces)
    if (m.is_alive(f)) areas.push_back(face_area(m, f));
  // |a - x| <= 1% of x means x in [a / 1.01, a / 0.99]: one search in the sorted areas.
  std::sort(areas.begin(), areas.end());
  OnceEach<FaceId> add(r.faces, m.face_capacity());
  for (FaceId f : m.faces()) {
    const double a = face_area(m, f);
    const auto it = std::lower_bound(areas.begin(), areas.end(), a / 1.01);
    if (it != areas.end() && *it <= a / 0.99) add.add(f);
  }
  return r;
}

Selection select_same_material(const Mesh& m, const Selection& s) {
  Selection r = select_none(s);
  r.mode = SelectionMode::Faces;
  r.faces = s.faces;
  std::vector<uint8_t> wanted(m.material_names().size(), 0);
  for (FaceId f : s.faces)
    if (m.is_alive(f) && m.material(f) < wanted.size()) wanted[m.material(f)] = 1;
  OnceEach<FaceId> add(r.faces, m.face_capacity());
  for (FaceId f : m.faces())
    if (m.material(f) < wanted.size() && wanted[m.material(f)]) add.add(f);
  return r;
}

Selection select_similar(const Mesh& m, const Selection& s) {
  Selection r = s;
  switch (s.mode) {
    case SelectionMode::Faces: {
      std::set<uint32_t> degrees;
      for (FaceId f : s.faces)
        if (m.is_alive(f)) degrees.insert(m.degree(f));
      OnceEach<FaceId> add(r.faces, m.face_capacity());
      for (FaceId f : m.faces())
        if (degrees.count(m.degree(f))) add.add(f);
      break;
    }
    case SelectionMode::Vertices:
    case SelectionMode::Corners: {
      std::set<uint32_t> valences;
      for (VertexId v : s.vertices)
        if (m.is_alive(v)) valences.insert(m.valence(v));
      for (CornerId c : s.corners)
        if (m.is_alive(c)) valences.insert(m.valence(m.vertex(c)));
      if (s.mode == SelectionMode::Vertices) {
        OnceEach<VertexId> add(r.vertices, m.vertex_capacity());
        for (VertexId v : m.vertices())
          if (valences.count(m.valence(v))) add.add(v);
      } else {
        OnceEach<CornerId> add(r.corners, m.corner_capacity());
        for (CornerId c : m.corners())
          if (valences.count(m.valence(m.vertex(c)))) add.add(c);
      }
      break;
    }
    case SelectionMode::Edges: {
      auto len = [&](EdgeId e) { return distance(m.position(m.edge_vertex(e, 0)), m.position(m.edge_vertex(e, 1))); };
      std::vector<double> lengths;
      for (EdgeId e : s.edges)
        if (m.is_alive(e)) lengths.push_back(len(e));
      OnceEach<EdgeId> add(r.edges, m.edge_capacity());
      for (EdgeId e : m.edges())
        for (double l : lengths)
          if (std::abs(len(e) - l) <= 0.01 * std::max(l, 1e-12)) {
            add.add(e);
            break;
          }
      break;
    }
  }
  return r;
}

Selection select_checkerboard(const Mesh& m, const Selection& s) {
  Selection r = select_none(s);
  r.mode = SelectionMode::Faces;
  std::vector<int> dist(m.face_capacity(), -1);
  std::deque<FaceId> queue;
  auto seed = [&](FaceId f) {
    if (!m.is_alive(f) || dist[f.idx] >= 0) return;
    dist[f.idx] = 0;
    queue.push_back(f);
  };
  for (FaceId f : s.faces) seed(f);
  // Every component gets a start: the selected face in it, or its first face.
  for (FaceId f : m.faces()) {
    if (queue.empty()) seed(f);
    while (!queue.empty()) {
      const FaceId g = queue.front();
      queue.pop_front();
      for (CornerId c : m.face_corners(g)) {
        const CornerId o = m.mate(c);
        if (!o.valid()) continue;
        const FaceId h = m.face(o);
        if (dist[h.idx] < 0) {
          dist[h.idx] = dist[g.idx] + 1;
          queue.push_back(h);
        }
      }
    }
  }
  for (FaceId f : m.faces())
    if (dist[f.idx] % 2 == 0) r.faces.push_back(f);
  return r;
}

namespace {
// The corners of every selected element, in selection order (a face's in face order, a
// vertex's in rotation order, an edge's its two sides): what every conversion starts from.
template <class F>
void for_each_selected_corner(const Mesh& m, const Selection& s, F&& f) {
  switch (s.mode) {
    case SelectionMode::Faces:
      for (FaceId x : s.faces)
        if (m.is_alive(x))
          for (CornerId c : m.face_corners(x)) f(c);
      break;
    case SelectionMode::Edges:
      for (EdgeId e : s.edges)
        if (m.is_alive(e)) f(m.side(e, 0)), f(m.side(e, 1));
      break;
    case SelectionMode::Vertices:
      for (VertexId v : s.vertices)
        if (m.is_alive(v))
          for (CornerId c : m.vertex_corners(v)) f(c);
      break;
    case SelectionMode::Corners:
      for (CornerId c : s.corners)
        if (m.is_alive(c)) f(c);
      break;
  }
}
}  // namespace

Selection convert_selection(const Mesh& m, const Selection& s, SelectionMode to) {
  if (s.mode == to) return s;
  Selection out;
  out.mode = to;
  switch (to) {
    case SelectionMode::Faces: {
      OnceEach<FaceId> faces(out.faces, m.face_capacity());
      for_each_selected_corner(m, s, [&](CornerId c) {
        faces.add(m.face(c));
        // An edge's faces are those of both its sides; a vertex's, of all its corners.
        if (s.mode == SelectionMode::Edges && m.mate(c).valid()) faces.add(m.face(m.mate(c)));
      });
      break;
    }
    case SelectionMode::Edges: {
      OnceEach<EdgeId> edges(out.edges, m.edge_capacity());
      // A corner starts the side leaving its vertex, and every edge at a vertex has a side
      // leaving it: a vertex's corners name all its edges.
      for_each_selected_corner(m, s, [&](CornerId c) { edges.add(m.edge(c)); });
      break;
    }
    case SelectionMode::Vertices: {
      OnceEach<VertexId> vertices(out.vertices, m.vertex_capacity());
      for_each_selected_corner(m, s, [&](CornerId c) { vertices.add(m.vertex(c)); });
      break;
    }
    case SelectionMode::Corners: {
      OnceEach<CornerId> corners(out.corners, m.corner_capacity());
      for_each_selected_corner(m, s, [&](CornerId c) { corners.add(c); });
      break;
    }
  }
  return out;
}

}  // namespace topmod
