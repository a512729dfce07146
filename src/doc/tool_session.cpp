#include "doc/tool_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "dlfl/geometry.h"

namespace topmod {

SelectionMode selection_mode_of(PickKind k) {
  switch (k) {
    case PickKind::Edge:
      return SelectionMode::Edges;
    case PickKind::Vertex:
      return SelectionMode::Vertices;
    case PickKind::Corner:
      return SelectionMode::Corners;
    default:
      return SelectionMode::Faces;
  }
}

PickKind pick_kind_of(SelectionMode m) {
  switch (m) {
    case SelectionMode::Faces:
      return PickKind::Face;
    case SelectionMode::Edges:
      return PickKind::Edge;
    case SelectionMode::Vertices:
      return PickKind::Vertex;
    case SelectionMode::Corners:
      return PickKind::Corner;
  }
  return PickKind::None;
}

std::string pick_kind_word(PickKind k, bool plural) {
  switch (k) {
    case PickKind::Face:
      return plural ? "faces" : "face";
    case PickKind::Edge:
      return plural ? "edges" : "edge";
    case PickKind::Vertex:
      return plural ? "vertices" : "vertex";
    case PickKind::Corner:
      return plural ? "corners" : "corner";
    case PickKind::None:
      break;
  }
  return plural ? "elements" : "element";
}

namespace {

// The selection's list of one kind, as slot numbers.
std::vector<uint32_t> slots_of(const Selection& s, PickKind k) {
  std::vector<uint32_t> out;
  auto take = [&out](const auto& v) {
    for (auto x : v) out.push_back(x.idx);
  };
  switch (k) {
    case PickKind::Face:
      take(s.faces);
      break;
    case PickKind::Edge:
      take(s.edges);
      break;
    case PickKind::Vertex:
      take(s.vertices);
      break;
    case PickKind::Corner:
      take(s.corners);
      break;
    case PickKind::None:
      break;
  }
  return out;
}

// Appends `item` to a list separated by `sep`.
void join_to(std::string& list, char sep, const std::string& item) {
  if (!list.empty()) list += sep;
  list += item;
}

const char* ordinal(size_t i) {
  static const char* const words[] = {"first", "second", "third", "fourth", "fifth", "sixth"};
  return i < 6 ? words[i] : "next";
}

template <class Id>
PickKind kind_of() {
  if constexpr (std::is_same_v<Id, FaceId>) return PickKind::Face;
  if constexpr (std::is_same_v<Id, EdgeId>) return PickKind::Edge;
  if constexpr (std::is_same_v<Id, VertexId>) return PickKind::Vertex;
  return PickKind::Corner;
}

template <class Id>
std::vector<Id>& list_of(Selection& s) {
  if constexpr (std::is_same_v<Id, FaceId>) return s.faces;
  if constexpr (std::is_same_v<Id, EdgeId>) return s.edges;
  if constexpr (std::is_same_v<Id, VertexId>) return s.vertices;
  if constexpr (std::is_same_v<Id, CornerId>) return s.corners;
}

// Keeps only the picks of kind k, at most `cap` of them.
void keep_kind(Selection& s, PickKind k, size_t cap) {
  if (k != PickKind::Face) s.faces.clear();
  if (k != PickKind::Edge) s.edges.clear();
  if (k != PickKind::Vertex) s.vertices.clear();
  if (k != PickKind::Corner) s.corners.clear();
  auto trim = [cap](auto& v) {
    if (v.size() > cap) v.resize(cap);
  };
  trim(s.faces), trim(s.edges), trim(s.vertices), trim(s.corners);
}

// Values pre-filled where operators.md's default does not fit the model. A handle's
// weights: the tangent length of a cubic Hermite curve between two faces is about their
// distance apart (25 suits a model some tens of units across and makes a loop far larger
// than a unit cube). The Menger sponge's thickness: refused at half the shortest edge or
// more, so on a small model a third of that edge.
enum class Rule { FaceDistance, ShortestEdge };
struct Suggestion {
  const char* op;
  const char* key;
  Rule rule;
};
constexpr Suggestion kSuggestions[] = {{"add-handle-hermite", "weight1", Rule::FaceDistance},
                                       {"add-handle-hermite", "weight2", Rule::FaceDistance},
                                       {"add-handle-bezier", "weight1", Rule::FaceDistance},
                                       {"add-handle-bezier", "weight2", Rule::FaceDistance},
                                       {"menger-sponge", "thickness", Rule::ShortestEdge}};

// Two significant digits: a value a user can read and type again.
double two_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);  // through text: 1.4, not 1.4000000000000001
  return std::strtod(buf, nullptr);
}

double shortest_edge(const Mesh& m) {
  double d = 1e300;
  for (EdgeId e : m.edges())
    d = std::min(d, distance(m.position(m.edge_vertex(e, 0)), m.position(m.edge_vertex(e, 1))));
  return d;
}

}  // namespace

// ---- ToolSession ---------------------------------------------------------------------------

ToolSession::ToolSession(Document& doc, const OperatorSpec& spec) : doc_(doc), spec_(spec), options_(spec) {
  doc_.drop_preview();
  options_.params.clear();
  for (const ParamSpec& p : spec_.params) {
    const PickKind k = topmod::pick_kind(p.type);
    if (k == PickKind::None) {
      options_.params.push_back(p);
      continue;
    }
    slots_.push_back({&p, k, pick_count(p.type) == 0, false});
  }
  // A kind's clicks go to its first list, or to its single parameters in turn.
  for (PickSlot& s : slots_) {
    const auto first_list =
        std::find_if(slots_.begin(), slots_.end(), [&s](const PickSlot& t) { return t.kind == s.kind && t.many; });
    s.clicked = first_list == slots_.end() ? !s.many : &*first_list == &s;
  }
  if (!slots_.empty()) {
    Selection sel = doc_.selection();
    const PickKind k = pick_kind_of(sel.mode);
    const bool fits =
        std::any_of(slots_.begin(), slots_.end(), [k](const PickSlot& t) { return t.clicked && t.kind == k; });
    if (fits) {
      size_t cap = 0;
      for (const PickSlot& t : slots_)
        if (t.clicked && t.kind == k) cap = t.many ? size_t(-1) : cap + 1;
      keep_kind(sel, k, cap);
      doc_.set_selection(std::move(sel));
    } else {
      const auto first = std::find_if(slots_.begin(), slots_.end(), [](const PickSlot& t) { return t.clicked; });
      doc_.set_selection_mode(selection_mode_of(first->kind), /*convert=*/false);
    }
  }
  suggest();
  prompt();
}

ToolSession::~ToolSession() {
  if (previewing_) doc_.drop_preview();
}

PickKind ToolSession::pick_kind() const {
  if (slots_.empty()) return PickKind::None;
  const PickKind k = pick_kind_of(doc_.selection().mode);
  for (const PickSlot& s : slots_)
    if (s.clicked && s.kind == k) return k;
  for (const PickSlot& s : slots_)
    if (s.clicked) return s.kind;
  return PickKind::None;
}

std::vector<uint32_t> ToolSession::picks_of(PickKind k) const { return slots_of(doc_.selection(), k); }

std::vector<uint32_t> ToolSession::slot_picks(const PickSlot& s) const {
  if (!s.clicked) return {};
  std::vector<uint32_t> all = picks_of(s.kind);
  if (s.many) return all;
  size_t pos = 0;
  for (const PickSlot& t : slots_) {
    if (&t == &s) break;
    if (t.clicked && t.kind == s.kind) ++pos;
  }
  if (pos < all.size()) return {all[pos]};
  return {};
}

bool ToolSession::picks_complete() const {
  for (const PickSlot& s : slots_)
    if (s.param->required && slot_picks(s).empty() && !is_set(s.param->name)) return false;
  return true;
}

template <class Id>
bool ToolSession::pick_element(Id x, PickKind kind, bool add) {
  bool list = false, taken = false;
  size_t singles = 0;
  for (const PickSlot& s : slots_) {
    if (!s.clicked || s.kind != kind) continue;
    taken = true;
    list = list || s.many;
    singles += s.many ? 0 : 1;
  }
  if (!taken) return false;
  if (previewing_) {
    doc_.drop_preview();  // the picks name elements of the mesh without the preview
    previewing_ = false;
  }
  if (!doc_.base_mesh().is_alive(x)) return false;
  Selection s = doc_.selection();
  if (s.mode != selection_mode_of(kind)) {
    s = Selection{};
    s.mode = selection_mode_of(kind);
  }
  std::vector<Id>& v = list_of<Id>(s);
  if (list) {
    if (add) {
      s.toggle(x);
    } else {
      v.assign(1, x);
    }
  } else if (std::find(v.begin(), v.end(), x) == v.end()) {
    if (v.size() >= singles) v.clear();  // all given: a new click starts them again
    v.push_back(x);
  }
  doc_.set_selection(std::move(s));
  suggest();
  prompt();
  return true;
}

bool ToolSession::pick(FaceId f, bool add) { return pick_element(f, PickKind::Face, add); }
bool ToolSession::pick(EdgeId e, bool add) { return pick_element(e, PickKind::Edge, add); }
bool ToolSession::pick(VertexId v, bool add) { return pick_element(v, PickKind::Vertex, add); }
bool ToolSession::pick(CornerId c, bool add) { return pick_element(c, PickKind::Corner, add); }

void ToolSession::set_picks(Selection s) {
  if (previewing_) {
    doc_.drop_preview();
    previewing_ = false;
  }
  doc_.set_selection(std::move(s));
  suggest();
  prompt();
}

void ToolSession::clear_picks() { set_picks(select_none(doc_.selection())); }

// ---- parameters ----------------------------------------------------------------------------

std::string ToolSession::value(const std::string& key) const {
  auto it = values_.find(key);
  if (it != values_.end()) return it->second;
  const ParamSpec* p = spec_.find_param(key);
  return p ? p->default_value : "";
}

void ToolSession::set_value(const std::string& key, const std::string& text) {
  if (previewing_) {
    doc_.drop_preview();
    previewing_ = false;
  }
  values_[key] = text;
  suggested_.erase(key);
  prompt();
}

void ToolSession::reset_value(const std::string& key) {
  if (previewing_) {
    doc_.drop_preview();
    previewing_ = false;
  }
  values_.erase(key);
  suggested_.erase(key);
  suggest();
  prompt();
}

void ToolSession::suggest() {
  const Mesh& m = doc_.base_mesh();
  for (const Suggestion& s : kSuggestions) {
    // Only until the user types the value.
    if (spec_.name != s.op || (is_set(s.key) && !suggested_.count(s.key))) continue;
    const ParamSpec* p = spec_.find_param(s.key);
    if (!p) continue;
    double v = 0;
    std::string why;
    if (s.rule == Rule::FaceDistance) {
      std::vector<FaceId> faces;
      for (CornerId c : doc_.selection().corners)
        if (m.is_alive(c)) faces.push_back(m.face(c));
      if (faces.size() >= 2) v = distance(centroid(m, faces[1]), centroid(m, faces[0]));
      why = "the distance between the picked faces";
    } else if (!suggested_.count(s.key)) {  // the mesh's edges: once
      const double limit = shortest_edge(m) / 2, given = std::strtod(p->default_value.c_str(), nullptr);
      if (given >= limit && limit > 0) v = limit * 2 / 3;
      why = "two thirds of half the shortest edge";
    } else {
      continue;
    }
    if (!(v > 0)) {
      if (suggested_.erase(s.key)) values_.erase(s.key);
      continue;
    }
    values_[s.key] = number_text(std::clamp(two_digits(v), p->min, p->max));
    suggested_[s.key] = why;
  }
}

ParamValues ToolSession::values_for_run() const {
  const Mesh& m = doc_.base_mesh();
  std::map<std::string, std::string> raw;
  for (const auto& [k, v] : values_)
    if (options_.find_param(k)) raw[k] = v;
  ParamValues values = parse_params(options_, m, raw);
  for (const PickSlot& s : slots_) {
    const ParamSpec& p = *s.param;
    const std::vector<uint32_t> picks = slot_picks(s);
    if (picks.empty() && is_set(p.name) && p.type != ParamType::Corner) {
      // A typed element number (a parameter clicks do not fill): read as the CLI reads it.
      OperatorSpec one = options_;
      one.params = {p};
      const ParamValues typed = parse_params(one, m, {{p.name, values_.at(p.name)}});
      switch (s.kind) {
        case PickKind::Face:
          values.set(p.name, typed.get_faces(p.name));
          break;
        case PickKind::Edge:
          values.set(p.name, typed.get_edges(p.name));
          break;
        case PickKind::Vertex:
          values.set(p.name, typed.get_vertices(p.name));
          break;
        default:
          values.set(p.name, typed.get_corners(p.name));
          break;
      }
      continue;
    }
    const bool given = !picks.empty();
    switch (s.kind) {
      case PickKind::Face: {
        std::vector<FaceId> v;
        for (uint32_t i : picks) v.push_back(FaceId(i));
        values.set(p.name, std::move(v), given);
        break;
      }
      case PickKind::Edge: {
        std::vector<EdgeId> v;
        for (uint32_t i : picks) v.push_back(EdgeId(i));
        values.set(p.name, std::move(v), given);
        break;
      }
      case PickKind::Vertex: {
        std::vector<VertexId> v;
        for (uint32_t i : picks) v.push_back(VertexId(i));
        values.set(p.name, std::move(v), given);
        break;
      }
      case PickKind::Corner: {
        std::vector<CornerPick> v;
        for (uint32_t i : picks) {
          const CornerId c(i);
          v.push_back({m.face(c), index_in_face(m, c), c});
        }
        values.set(p.name, std::move(v), given);
        break;
      }
      case PickKind::None:
        break;
    }
  }
  return values;
}

// ---- preview, apply, cancel ----------------------------------------------------------------

bool ToolSession::update(const OperatorContext& ctx) {
  if (previewing_) doc_.drop_preview();
  previewing_ = false;
  cancelled_ = false;
  result_ = {};
  result_selection_ = {};
  if (!picks_complete()) {
    prompt();
    return false;
  }
  try {
    const ParamValues values = values_for_run();
    result_ = doc_.preview(spec_, values, ctx);
    previewing_ = true;
    result_selection_ = selection_from_result(doc_.mesh(), result_, doc_.selection().mode);
    set_message(result_.message, false);
    return true;
  } catch (const Cancelled&) {
    cancelled_ = true;
    set_message("cancelled: no change (Apply runs it again, Esc closes the tool)", false);
  } catch (const InvalidInput& e) {
    set_message(word_refusal(e, &spec_, Wording::Panel), true);
  } catch (const Error& e) {
    set_message(e.what(), true);
  }
  return false;
}

bool ToolSession::apply(const OperatorContext& ctx) {
  if (!has_preview() && !update(ctx)) return false;
  doc_.keep_preview(spec_.name, result_selection_);
  previewing_ = false;
  result_selection_ = {};
  // A tool of single picks (two corners, two faces) starts its picks again; one of a
  // list keeps what it made selected (extrude again).
  const bool singles =
      std::any_of(slots_.begin(), slots_.end(), [](const PickSlot& s) { return s.clicked && !s.many; });
  if (singles) doc_.set_selection(select_none(doc_.selection()));
  suggest();
  prompt();
  return true;
}

void ToolSession::cancel() {
  if (previewing_) doc_.drop_preview();
  previewing_ = false;
  cancelled_ = false;
  result_ = {};
  result_selection_ = {};
  prompt();
}

const Selection& ToolSession::shown_selection() const { return has_preview() ? result_selection_ : doc_.selection(); }

// ---- words ---------------------------------------------------------------------------------

void ToolSession::set_message(std::string m, bool error) {
  message_ = std::move(m);
  message_error_ = error;
}

void ToolSession::prompt() {
  cancelled_ = false;
  for (const PickSlot& s : slots_) {
    if (!s.param->required || !slot_picks(s).empty() || is_set(s.param->name)) continue;
    if (!s.clicked) {
      set_message("type " + s.param->label + ": " + s.param->description, false);
      return;
    }
    if (s.many) {
      set_message("click one or more " + pick_kind_word(s.kind, true) + ": " + s.param->description, false);
      return;
    }
    size_t pos = 0, count = 0;
    for (const PickSlot& t : slots_) {
      if (!t.clicked || t.kind != s.kind || t.many) continue;
      if (&t == &s) pos = count;
      ++count;
    }
    const std::string kind = pick_kind_word(s.kind);
    if (count > 1) {
      set_message(std::string("click the ") + ordinal(pos) + " " + kind, false);
    } else {
      set_message(std::string(kind == "edge" ? "click an " : "click a ") + kind, false);
    }
    return;
  }
  set_message("", false);
}

std::string ToolSession::pick_arguments() const {
  const Mesh& m = doc_.base_mesh();
  std::string out;
  auto add = [&out](const std::string& kv) { join_to(out, ',', kv); };
  for (const PickSlot& s : slots_) {
    const ParamSpec& p = *s.param;
    const std::vector<uint32_t> picks = slot_picks(s);
    if (picks.empty()) continue;
    if (s.kind == PickKind::Corner) {
      std::string list;
      for (uint32_t i : picks) {
        const CornerId c(i);
        const std::string f = std::to_string(rank_of(m, m.face(c))), k = std::to_string(index_in_face(m, c));
        if (p.type == ParamType::Corner) {
          add(p.face_key + "=" + f);
          add(p.name + "=" + k);
        } else {
          join_to(list, ';', f + "." + k);
        }
      }
      if (!list.empty()) add(p.name + "=" + list);
      continue;
    }
    std::string list;
    for (uint32_t i : picks) {
      const uint32_t r = s.kind == PickKind::Face   ? rank_of(m, FaceId(i))
                         : s.kind == PickKind::Edge ? rank_of(m, EdgeId(i))
                                                    : rank_of(m, VertexId(i));
      join_to(list, ';', std::to_string(r));
    }
    add(p.name + "=" + list);
  }
  return out;
}

std::string ToolSession::cli_arguments() const {
  std::string out = pick_arguments();
  for (const ParamSpec& p : spec_.params) {
    auto it = values_.find(p.name);
    if (it == values_.end()) continue;
    if (topmod::pick_kind(p.type) != PickKind::None &&
        !slot_picks(*std::find_if(slots_.begin(), slots_.end(), [&p](const PickSlot& s) {
           return s.param == &p;
         })).empty())
      continue;  // the picks said it
    join_to(out, ',', p.name + "=" + it->second);
  }
  return spec_.name + (out.empty() ? "" : ":" + out);
}

std::string ToolSession::slot_text(const PickSlot& s) const {
  const Mesh& m = doc_.base_mesh();
  const std::vector<uint32_t> picks = slot_picks(s);
  if (picks.empty()) return "";
  std::string out = pick_kind_word(s.kind, picks.size() > 1);
  bool first = true;
  for (uint32_t i : picks) {
    out += first ? " " : ", ";
    first = false;
    switch (s.kind) {
      case PickKind::Face:
        out += std::to_string(rank_of(m, FaceId(i)));
        break;
      case PickKind::Edge:
        out += std::to_string(rank_of(m, EdgeId(i)));
        break;
      case PickKind::Vertex:
        out += std::to_string(rank_of(m, VertexId(i)));
        break;
      default: {
        const CornerId c(i);
        out += std::to_string(index_in_face(m, c)) + " of face " + std::to_string(rank_of(m, m.face(c)));
        break;
      }
    }
  }
  return out;
}

// ---- vertex dragging -----------------------------------------------------------------------

VertexDrag::VertexDrag(Document& doc, std::vector<VertexId> vertices) : doc_(doc), vertices_(std::move(vertices)) {
  doc_.drop_preview();
  for (VertexId v : vertices_) start_.push_back(doc_.mesh().position(v));
  now_ = start_;
}

VertexDrag::~VertexDrag() { cancel(); }

void VertexDrag::move(const Vec3& offset) {
  for (size_t i = 0; i < vertices_.size(); ++i) now_[i] = start_[i] + offset;
  doc_.preview_positions(vertices_, now_);
  moved_ = true;
}

bool VertexDrag::finish() {
  if (!moved_) return false;
  moved_ = false;
  return doc_.keep_preview("move vertices", doc_.selection());
}

void VertexDrag::cancel() {
  if (moved_) doc_.drop_preview();
  moved_ = false;
}

// ---- delete ----------------------------------------------------------------------------------

size_t delete_selected(Document& doc, const Registry& reg) {
  doc.drop_preview();
  const Selection& s = doc.selection();
  const bool edges = s.mode == SelectionMode::Edges;
  if (!edges && s.mode != SelectionMode::Vertices) throw InvalidInput("select edges (or isolated vertices) to delete");
  const OperatorSpec* op = reg.find(edges ? "delete-edge" : "delete-vertex");
  if (!op) throw InvalidInput("there is no delete operator");
  std::vector<EdgeId> es;
  std::vector<VertexId> vs;
  const Mesh& m = doc.mesh();
  for (EdgeId e : s.edges)
    if (m.is_alive(e)) es.push_back(e);
  for (VertexId v : s.vertices)
    if (m.is_alive(v)) vs.push_back(v);
  if ((edges ? es.size() : vs.size()) == 0) throw InvalidInput("nothing selected to delete");
  // The registry's operator once per element, with its defaults (cleanup), the handles in
  // place of ranks; all of it one step.
  OperatorSpec options = *op;
  options.params.clear();
  for (const ParamSpec& p : op->params)
    if (pick_kind(p.type) == PickKind::None) options.params.push_back(p);
  const ParamValues defaults = parse_params(options, m, {});
  const std::string key = op->params.front().name;
  size_t deleted = 0;
  OperatorSpec each = *op;
  each.name = "delete";
  each.run = [&](Mesh& mesh, const ParamValues&, const OperatorContext& ctx) {
    deleted = 0;
    for (size_t i = 0; i < (edges ? es.size() : vs.size()); ++i) {
      ParamValues v = defaults;
      if (edges) {
        if (!mesh.is_alive(es[i])) continue;  // gone with an earlier one
        v.set(key, std::vector<EdgeId>{es[i]});
      } else {
        v.set(key, std::vector<VertexId>{vs[i]});
      }
      op->run(mesh, v, ctx);
      ++deleted;
    }
    return OperatorResult{};
  };
  doc.apply(each, ParamValues{});
  return deleted;
}

}  // namespace topmod
