#include "doc/document.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/export.h"
#include "io/mesh_io.h"

namespace topmod {

Document::Document() = default;

Document::Document(Mesh mesh, std::string file_name)
    : mesh_(std::move(mesh)), shadow_(mesh_), file_name_(std::move(file_name)) {
  synced_ = mesh_.take_sync_point();
  keep_headroom();
}

void Document::keep_headroom() {
  // A local change that adds elements would otherwise reallocate its arrays, and
  // std::vector's growth doubles them: on a 1M-face mesh a preview would then cost a
  // copy of the mesh and hold twice its bytes (and the shadow, brought to the preview by
  // a recording, as much again). So both keep room for a sixty-fourth more of each kind
  // (at least 4096), made again once half of it is used; a reallocation happens here, at
  // rest, once per that much growth. (Capacities are not visible: a reserve that changed
  // the bytes held was one that reallocated, and then it reserves the whole room.)
  auto keep = [](Mesh& m) {
    auto room = [](size_t n) { return std::max<size_t>(4096, n / 64); };
    const size_t v = m.vertex_capacity(), f = m.face_capacity(), c = m.corner_capacity();
    const size_t held = m.memory_bytes();
    m.reserve(v + room(v) / 2, f + room(f) / 2, c + room(c) / 2);
    if (m.memory_bytes() != held) m.reserve(v + room(v), f + room(f), c + room(c));
  };
  keep(mesh_);
  keep(shadow_);
}

MeshDelta Document::record(const Mesh& now) {
  std::optional<MeshDelta> whole;
  if (check_deltas_) whole = MeshDelta::between(shadow_, now);
  MeshDelta::RecordStats st;
  MeshDelta d = MeshDelta::record(shadow_, now, synced_, &st);
  if (whole && !(*whole == d)) ++delta_mismatches_;
  last_record_ = st;
  return d;
}

void Document::set_selection(Selection s) {
  s.prune(preview_pending_ ? shadow_ : mesh_);  // picks name elements of the mesh without the preview
  selection_ = std::move(s);
}

void Document::set_selection_mode(SelectionMode m, bool convert) {
  if (selection_.mode == m) return;
  if (convert) {
    selection_ = convert_selection(shadow_, selection_, m);
  } else {
    selection_ = Selection{};
    selection_.mode = m;
  }
}

size_t Document::step_bytes(const Step& s) {
  auto sel = [](const Selection& x) {
    return x.faces.capacity() * sizeof(FaceId) + x.edges.capacity() * sizeof(EdgeId) +
           x.vertices.capacity() * sizeof(VertexId) + x.corners.capacity() * sizeof(CornerId);
  };
  return sizeof(Step) + s.label.capacity() + s.delta.memory_bytes() + sel(s.before) + sel(s.after);
}

void Document::push_step(const std::string& label, MeshDelta delta, Selection before) {
  for (const Step& s : redo_) history_bytes_ -= s.bytes;
  redo_.clear();
  undo_.push_back({label, std::move(delta), std::move(before), selection_, revision_, 0});
  undo_.back().bytes = step_bytes(undo_.back());
  history_bytes_ += undo_.back().bytes;
  revision_ = next_revision_++;
  enforce_limits();
  keep_headroom();
}

void Document::enforce_limits() {
  if (limits_.max_steps == 0) {
    clear_history();
    return;
  }
  // The newest undo step stays even when it alone is over the byte budget, and so does
  // the step just undone (the newest redo step).
  while (undo_.size() > 1 && (undo_.size() > limits_.max_steps || history_bytes_ > limits_.max_bytes)) {
    history_bytes_ -= undo_.front().bytes;
    undo_.pop_front();
  }
  while (redo_.size() > 1 && history_bytes_ > limits_.max_bytes) {
    history_bytes_ -= redo_.front().bytes;
    redo_.pop_front();
  }
}

void Document::set_history_limits(const HistoryLimits& l) {
  limits_ = l;
  enforce_limits();
}

void Document::clear_history() {
  undo_.clear();
  redo_.clear();
  history_bytes_ = 0;
}

Selection selection_from_result(const Mesh& m, const OperatorResult& r, SelectionMode mode) {
  Selection s;
  s.mode = mode;
  // The result's elements of the current mode become the selection; a result without
  // any of that kind leaves the selection empty.
  switch (mode) {
    case SelectionMode::Faces:
      s.faces = r.faces;
      break;
    case SelectionMode::Edges:
      s.edges = r.edges;
      break;
    case SelectionMode::Vertices:
      s.vertices = r.vertices;
      break;
    case SelectionMode::Corners:
      s.corners = r.corners;
      break;
  }
  s.prune(m);
  return s;
}

// Marks an operator's run on mesh_, also when it throws.
struct Document::RunningOperator {
  explicit RunningOperator(Document& d) : doc(d) { doc.operator_running_ = true; }
  ~RunningOperator() { doc.operator_running_ = false; }
  RunningOperator(const RunningOperator&) = delete;
  RunningOperator& operator=(const RunningOperator&) = delete;
  Document& doc;
};

OperatorResult Document::apply(const OperatorSpec& spec, const ParamValues& values, const OperatorContext& ctx) {
  drop_preview();
  // What run_operator does (run, and on a refusal put the mesh back), with the shadow as
  // the backup: the operator works on mesh_ itself and no copy of the mesh is made.
  OperatorResult r;
  MeshDelta delta;
  try {
    const RunningOperator running(*this);
    r = spec.run(mesh_, values, ctx);
    delta = record(mesh_);  // strong guarantee: shadow_ unchanged if it throws
  } catch (...) {
    mesh_ = shadow_;  // copy assignment into mesh_'s own storage
    synced_ = mesh_.take_sync_point();
    throw;
  }
  synced_ = mesh_.take_sync_point();
  Selection sel = selection_from_result(mesh_, r, selection_.mode);
  Selection before = std::move(selection_);
  selection_ = std::move(sel);
  push_step(spec.name, std::move(delta), std::move(before));
  return r;
}

OperatorResult Document::apply(const OperatorSpec& spec, const std::map<std::string, std::string>& raw,
                               const OperatorContext& ctx) {
  drop_preview();
  std::map<std::string, std::string> args = selection_arguments(spec, mesh_, selection_);
  for (const auto& [k, v] : raw) args[k] = v;
  return apply(spec, parse_params(spec, mesh_, args), ctx);
}

void Document::commit(const std::string& label, Mesh result, Selection selection) {
  drop_preview();
  // `result` is another mesh: its log says nothing about shadow_, so this compares whole.
  MeshDelta delta = record(result);  // may throw (memory): nothing changed then
  Selection before = std::move(selection_);
  mesh_ = std::move(result);
  synced_ = mesh_.take_sync_point();
  selection.prune(mesh_);
  selection_ = std::move(selection);
  push_step(label, std::move(delta), std::move(before));
}

void Document::move_vertices(const std::string& label, const std::vector<VertexId>& vs,
                             const std::vector<Vec3>& positions) {
  drop_preview();
  if (vs.size() != positions.size()) throw InvalidInput(label + ": as many positions as vertices are needed");
  for (VertexId v : vs)
    if (!mesh_.is_alive(v)) throw InvalidInput(label + ": vertex slot " + std::to_string(v.idx) + " does not exist");
  for (size_t i = 0; i < vs.size(); ++i) mesh_.set_position(vs[i], positions[i]);
  MeshDelta delta;
  try {
    delta = record(mesh_);
  } catch (...) {
    // The shadow still has them (and synced_ stays valid: the blocks written since it
    // are compared next time, equal or not).
    for (VertexId v : vs) mesh_.set_position(v, shadow_.position(v));
    throw;
  }
  synced_ = mesh_.take_sync_point();
  push_step(label, std::move(delta), selection_);
}

// ---- previews -----------------------------------------------------------------------------

void Document::restore_from_shadow() {
  // The delta from the state before to the present one, found where the log says, taken
  // back; then the shadow, brought forward by the recording, back as well.
  MeshDelta d;
  try {
    d = record(mesh_);
  } catch (...) {
    mesh_ = shadow_;  // the recording left the shadow as it was: copy it whole
    synced_ = mesh_.take_sync_point();
    return;
  }
  d.apply(mesh_);
  try {
    d.copy_changes(mesh_, shadow_);
  } catch (...) {
    shadow_ = mesh_;
  }
  synced_ = mesh_.take_sync_point();
}

OperatorResult Document::preview(const OperatorSpec& spec, const ParamValues& values, const OperatorContext& ctx) {
  drop_preview();
  OperatorResult r;
  try {
    const RunningOperator running(*this);
    r = spec.run(mesh_, values, ctx);
  } catch (...) {
    restore_from_shadow();
    throw;
  }
  preview_pending_ = true;
  preview_base_revision_ = revision_;
  revision_ = next_revision_++;
  return r;
}

void Document::preview_positions(const std::vector<VertexId>& vs, const std::vector<Vec3>& positions) {
  if (vs.size() != positions.size()) throw InvalidInput("as many positions as vertices are needed");
  for (VertexId v : vs)
    if (!mesh_.is_alive(v)) throw InvalidInput("vertex slot " + std::to_string(v.idx) + " does not exist");
  for (size_t i = 0; i < vs.size(); ++i) mesh_.set_position(vs[i], positions[i]);
  if (!preview_pending_) {
    preview_pending_ = true;
    preview_base_revision_ = revision_;
  }
  revision_ = next_revision_++;
}

void Document::drop_preview() {
  if (!preview_pending_) return;
  restore_from_shadow();
  preview_pending_ = false;
  revision_ = preview_base_revision_;
}

bool Document::keep_preview(const std::string& label, Selection after) {
  if (!preview_pending_) return false;
  MeshDelta delta = record(mesh_);  // may throw (memory): the preview stays pending then
  synced_ = mesh_.take_sync_point();
  preview_pending_ = false;
  revision_ = preview_base_revision_;
  Selection before = std::move(selection_);
  after.prune(mesh_);
  selection_ = std::move(after);
  push_step(label, std::move(delta), std::move(before));
  return true;
}

bool Document::travel(bool forward) {
  drop_preview();
  std::deque<Step>& from = forward ? redo_ : undo_;
  std::deque<Step>& to = forward ? undo_ : redo_;
  if (from.empty()) return false;
  MeshDelta& delta = from.back().delta;
  delta.apply(mesh_);  // throws before changing anything; then holds the way back
  try {
    delta.copy_changes(mesh_, shadow_);  // throws (memory) before changing anything
  } catch (...) {
    delta.apply(mesh_);  // back to shadow_'s state; synced_ stays valid
    throw;
  }
  synced_ = mesh_.take_sync_point();
  Step s = std::move(from.back());
  from.pop_back();
  history_bytes_ -= s.bytes;
  selection_ = forward ? s.after : s.before;
  std::swap(revision_, s.revision);
  s.bytes = step_bytes(s);
  history_bytes_ += s.bytes;
  to.push_back(std::move(s));
  enforce_limits();
  keep_headroom();
  return true;
}

bool Document::undo() { return travel(false); }

bool Document::redo() { return travel(true); }

std::vector<std::string> Document::open(const std::string& path) {
  ReadResult r = read_mesh(path);  // throws IoError: nothing changed
  reset(std::move(r.mesh), path);
  return r.warnings;
}

void Document::reset(Mesh mesh, const std::string& file_name) {
  preview_pending_ = false;  // the shadow is replaced below
  shadow_ = mesh;
  mesh_ = std::move(mesh);
  synced_ = mesh_.take_sync_point();
  Selection s;
  s.mode = selection_.mode;
  selection_ = s;
  file_name_ = file_name;
  clear_history();
  revision_ = next_revision_++;
  saved_revision_ = revision_;
  keep_headroom();
}

std::vector<std::string> Document::save(const std::string& path) {
  const std::string target = path.empty() ? file_name_ : path;
  if (target.empty()) throw IoError("the document has no file name yet: choose one (Save As)");
  // The shadow is the document without a pending preview (and equal to mesh_ otherwise).
  auto warnings = export_mesh(target, work_mesh());  // atomic: temporary file, then rename
  file_name_ = target;
  saved_revision_ = preview_pending_ ? preview_base_revision_ : revision_;
  return warnings;
}

void Document::write_recovery(const std::string& path) const {
  write_file_atomically(path, write_dlfl_text(work_mesh()));
  write_file_atomically(path + ".source", file_name_ + "\n");
}

std::pair<Mesh, std::string> Document::read_recovery(const std::string& path) {
  ReadResult r = read_mesh(path);
  std::string source;
  std::ifstream in(path + ".source");
  if (in) std::getline(in, source);
  return {std::move(r.mesh), source};
}

void Document::remove_recovery(const std::string& path) {
  std::remove(path.c_str());
  std::remove((path + ".source").c_str());
}

void Document::restore_recovery(const std::string& path) {
  auto [mesh, source] = read_recovery(path);
  reset(std::move(mesh), source);
  saved_revision_ = ~uint64_t(0);  // not saved: the restored work still needs a save
}

// ---- selection -> parameters -------------------------------------------------------------

namespace {
template <class Id, class Range>
std::vector<uint32_t> rank_table(size_t capacity, Range range) {
  std::vector<uint32_t> t(capacity, Mesh::kNone);
  uint32_t r = 0;
  for (Id x : range) t[x.idx] = r++;
  return t;
}
template <class Id>
std::string rank_list(const std::vector<Id>& ids, const std::vector<uint32_t>& ranks) {
  std::string s;
  for (Id x : ids) {
    if (x.idx >= ranks.size() || ranks[x.idx] == Mesh::kNone) continue;
    if (!s.empty()) s += ';';
    s += std::to_string(ranks[x.idx]);
  }
  return s;
}
}  // namespace

uint32_t index_in_face(const Mesh& m, CornerId c) {
  uint32_t i = 0;
  for (CornerId k : m.face_corners(m.face(c))) {
    if (k == c) return i;
    ++i;
  }
  return 0;
}

std::map<std::string, std::string> selection_arguments(const OperatorSpec& spec, const Mesh& m, const Selection& sel) {
  std::map<std::string, std::string> out;
  const auto face_ranks = rank_table<FaceId>(m.face_capacity(), m.faces());
  std::vector<uint32_t> edge_ranks, vertex_ranks;
  size_t next_corner = 0;
  for (const ParamSpec& p : spec.params) {
    std::string text;
    switch (p.type) {
      case ParamType::Face:
        if (!sel.faces.empty()) text = rank_list(std::vector<FaceId>{sel.faces.front()}, face_ranks);
        break;
      case ParamType::Faces:
        text = rank_list(sel.faces, face_ranks);
        break;
      case ParamType::Edge:
      case ParamType::Edges:
        if (edge_ranks.empty()) edge_ranks = rank_table<EdgeId>(m.edge_capacity(), m.edges());
        text = p.type == ParamType::Edges ? rank_list(sel.edges, edge_ranks)
               : sel.edges.empty()        ? ""
                                          : rank_list(std::vector<EdgeId>{sel.edges.front()}, edge_ranks);
        break;
      case ParamType::Vertex:
      case ParamType::Vertices:
        if (vertex_ranks.empty()) vertex_ranks = rank_table<VertexId>(m.vertex_capacity(), m.vertices());
        text = p.type == ParamType::Vertices ? rank_list(sel.vertices, vertex_ranks)
               : sel.vertices.empty()        ? ""
                                             : rank_list(std::vector<VertexId>{sel.vertices.front()}, vertex_ranks);
        break;
      case ParamType::Corner:
        if (next_corner < sel.corners.size()) {
          const CornerId c = sel.corners[next_corner++];
          if (m.is_alive(c)) {
            out[p.face_key] = std::to_string(face_ranks[m.face(c).idx]);
            out[p.name] = std::to_string(index_in_face(m, c));
          }
        }
        continue;
      case ParamType::Corners:
        for (CornerId c : sel.corners)
          if (m.is_alive(c)) {
            if (!text.empty()) text += ';';
            text += std::to_string(face_ranks[m.face(c).idx]);
            text += '.';
            text += std::to_string(index_in_face(m, c));
          }
        break;
      default:
        continue;
    }
    if (!text.empty()) out[p.name] = text;
  }
  return out;
}

}  // namespace topmod
