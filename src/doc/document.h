#pragma once
// The document the modeler edits: the mesh, the selection, the undo history, the file
// name and the dirty flag. GUI-free, so every behaviour here is unit-tested.
//
// Undo keeps, per step, what the step changed in the mesh (a MeshDelta: the differing
// bytes of its arrays, found by comparing the mesh before and after) and the selection
// before and after: undo and redo restore them exactly, slot for slot. A local edit on a
// 1M-face mesh costs a few KiB of history, a whole-mesh operation about one copy of the
// mesh. The history holds at most `max_steps` undo steps and `max_bytes` bytes across
// undo and redo; the oldest steps go first (the most recent undo step, and after an
// undo the step just undone, always stay).
//
// To find what a step changed the document keeps a second copy of the present mesh
// (the shadow) and compares against it; operators run on the mesh itself, with the
// shadow as the backup a refusal restores. So a document holds two meshes at rest, but
// no step copies a whole mesh (running an operator used to make two copies), and the
// peak during a step is lower than before.
//
// The comparison itself is local too: the document remembers the mesh's sync point
// (Mesh::take_sync_point) at which the shadow was last equal to the mesh, and a step compares
// only the blocks the mesh's change log names as written since (MeshDelta::record with a
// sync point), so a local edit on a 1M-face mesh reads a few KiB, not both meshes.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "dlfl/mesh.h"
#include "dlfl/mesh_delta.h"
#include "doc/selection.h"
#include "ops/registry.h"

namespace topmod {

struct HistoryLimits {
  size_t max_steps = 128;              // at least 64 is what a user can expect
  size_t max_bytes = size_t(2) << 30;  // 2 GiB of recorded changes across undo and redo
};

class Document {
 public:
  Document();
  explicit Document(Mesh mesh, std::string file_name = "");

  const Mesh& mesh() const { return mesh_; }
  // The mesh without a pending preview (the mesh itself when there is none): what picks
  // and ranks refer to.
  const Mesh& base_mesh() const { return shadow_; }
  const Selection& selection() const { return selection_; }
  // Selection changes are not undo steps (as in the original); operations record them.
  void set_selection(Selection s);
  // Switches the mode: the selection is converted to the new kind (convert_selection), or
  // with `convert` false dropped (a tool that picks afresh).
  void set_selection_mode(SelectionMode m, bool convert = true);

  // ---- editing: each call is one undo step ------------------------------------------
  // Runs a registry operator on the mesh (a primitive replaces it). On refusal (an
  // exception) nothing changes and the exception propagates. The result's elements
  // become the selection.
  OperatorResult apply(const OperatorSpec& spec, const ParamValues& values, const OperatorContext& ctx = {});
  // The same with CLI-style texts; element parameters not given come from the selection
  // (see selection_arguments).
  OperatorResult apply(const OperatorSpec& spec, const std::map<std::string, std::string>& raw,
                       const OperatorContext& ctx = {});
  // Commits a mesh computed elsewhere (a previewed result) as one step named `label`.
  void commit(const std::string& label, Mesh result, Selection selection);
  // Moves vertices (the geometry tool, dragging): one step.
  void move_vertices(const std::string& label, const std::vector<VertexId>& vs, const std::vector<Vec3>& positions);

  // ---- previews: a change shown on the mesh before it becomes an undo step ------------
  // An operator run in place on the mesh, as apply() runs it, but held apart from the
  // history: mesh() shows it; keep_preview() makes it one undo step, drop_preview() takes
  // the mesh back byte for byte. Both cost what the preview changed (the shadow keeps the
  // state before the preview, and the change log names what to compare), not the mesh.
  // A new preview drops the one before. On refusal the mesh is as before the call and the
  // exception propagates. The selection stays the picks the preview ran with.
  //
  // Every other change (apply, commit, move_vertices, undo, redo, reset, open) drops a
  // pending preview first; save() and write_recovery() write the document without it;
  // dirty() does not count it.
  OperatorResult preview(const OperatorSpec& spec, const ParamValues& values, const OperatorContext& ctx = {});
  // Vertex positions as a preview (a drag step): later calls move them further, still
  // one preview.
  void preview_positions(const std::vector<VertexId>& vs, const std::vector<Vec3>& positions);
  bool has_preview() const { return preview_pending_; }
  void drop_preview();
  // Makes the preview one undo step named `label` whose selection afterwards is `after`
  // (the selection before is the picks it ran with). False when no preview is pending.
  bool keep_preview(const std::string& label, Selection after);

  // ---- undo / redo ----------------------------------------------------------------------
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::string undo_label() const { return undo_.empty() ? "" : undo_.back().label; }
  std::string redo_label() const { return redo_.empty() ? "" : redo_.back().label; }
  bool undo();
  bool redo();
  size_t undo_steps() const { return undo_.size(); }
  size_t redo_steps() const { return redo_.size(); }
  size_t history_bytes() const { return history_bytes_; }
  void set_history_limits(const HistoryLimits& l);
  const HistoryLimits& history_limits() const { return limits_; }
  void clear_history();

  // For tests: every step also computes its delta by the whole comparison and counts the
  // steps where the two differ (never, unless a mesh write escaped the change log).
  void set_check_deltas(bool on) { check_deltas_ = on; }
  size_t delta_mismatches() const { return delta_mismatches_; }
  // What the last step's comparison read.
  const MeshDelta::RecordStats& last_record() const { return last_record_; }

  // ---- files ----------------------------------------------------------------------------
  // Replaces the document by a file's mesh (.obj/.off/.dlfl); history cleared, clean.
  // Throws IoError with the reader's message; the document is unchanged then.
  std::vector<std::string> open(const std::string& path);
  // Replaces the document by a new mesh (File > New); history cleared, clean, no file.
  void reset(Mesh mesh, const std::string& file_name = "");
  // Saves atomically to `path` (or the document's file when empty); clean afterwards.
  std::vector<std::string> save(const std::string& path = "");
  const std::string& file_name() const { return file_name_; }
  bool dirty() const { return (preview_pending_ ? preview_base_revision_ : revision_) != saved_revision_; }
  // Changes with every change of the mesh (also by undo, redo and previews): views
  // compare it.
  uint64_t revision() const { return revision_; }

  // ---- autosave -------------------------------------------------------------------------
  // Writes the mesh to `path` (.dlfl, atomically) and the document's file name to
  // `path` + ".source", so a restored session knows where it came from.
  void write_recovery(const std::string& path) const;
  // Reads a recovery file: the mesh and the file name it was recorded for. Throws IoError.
  static std::pair<Mesh, std::string> read_recovery(const std::string& path);
  // Removes a recovery file and its ".source" (after a clean exit or a save).
  static void remove_recovery(const std::string& path);
  // Restores a recovery file: the mesh replaces the document's, which stays dirty.
  void restore_recovery(const std::string& path);

 private:
  // An undo step's delta takes the present mesh back to before the change, a redo
  // step's forward to after it (applying a delta turns it around, so undo and redo
  // move one step between the lists). Both know the selection before (the picks it
  // used) and after (what it selected), and the revision of the state they lead to.
  struct Step {
    std::string label;
    MeshDelta delta;
    Selection before, after;
    uint64_t revision;
    size_t bytes;  // what the step holds: see step_bytes()
  };
  static size_t step_bytes(const Step& s);
  // Records a change already made to mesh_ (delta leads back to before it, the
  // selection then was `before`, the present selection is the step's `after`).
  void push_step(const std::string& label, MeshDelta delta, Selection before);
  // Undo (forward = false: from undo_ to redo_) and redo (the other way).
  bool travel(bool forward);
  void enforce_limits();
  // MeshDelta::record(shadow_, now) through the change log (now is mesh_ or a result
  // about to replace it); the shadow is then equal to `now`.
  MeshDelta record(const Mesh& now);
  // Takes mesh_ back to shadow_ where the change log says they may differ (a pending
  // preview, a refused operator): O(what changed); a whole copy only when that fails.
  void restore_from_shadow();
  // Room in the mesh's and the shadow's arrays for local changes (see document.cpp).
  void keep_headroom();

  Mesh mesh_;
  Mesh shadow_;  // == mesh_ between calls: what the next step is compared with
  // mesh_'s sync point when shadow_ was last made equal to it: every byte where they may
  // differ lies in a block mesh_'s log marks as written since.
  Mesh::SyncPoint synced_ = mesh_.take_sync_point();
  MeshDelta::RecordStats last_record_;
  bool check_deltas_ = false;
  size_t delta_mismatches_ = 0;
  Selection selection_;
  std::string file_name_;
  std::deque<Step> undo_, redo_;
  size_t history_bytes_ = 0;
  HistoryLimits limits_;
  uint64_t revision_ = 0, saved_revision_ = 0, next_revision_ = 1;
  // A pending preview: mesh_ holds it, shadow_ and synced_ the state before it, whose
  // revision is preview_base_revision_.
  bool preview_pending_ = false;
  uint64_t preview_base_revision_ = 0;
  // An operator is working on mesh_ (its progress calls let the event loop run, and an
  // autosave in): until it returns, the document's work is the shadow.
  bool operator_running_ = false;
  struct RunningOperator;
  // The work as it stands without a preview or a running operator: what is saved.
  const Mesh& work_mesh() const { return preview_pending_ || operator_running_ ? shadow_ : mesh_; }
};

// Texts for the element parameters of `spec` taken from the selection, in selection
// order: Face/Faces from the selected faces, Edge(s), Vertex/Vertices likewise, Corner
// parameters from the selected corners one by one (c1 from the first, c2 from the
// second, ...), Corners from all of them. Parameters the selection cannot fill are left
// out, so parse_params names what is missing.
std::map<std::string, std::string> selection_arguments(const OperatorSpec& spec, const Mesh& mesh,
                                                       const Selection& sel);

// The index of a corner in its face, walking from the face's first corner: how the
// command line names a corner (f1=FACE,c1=INDEX).
uint32_t index_in_face(const Mesh& mesh, CornerId c);

// The selection an operator's result gives: its elements of the given mode.
Selection selection_from_result(const Mesh& mesh, const OperatorResult& r, SelectionMode mode);

}  // namespace topmod
