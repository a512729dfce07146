#pragma once
// A tool session: what happens between choosing a tool and Apply or Esc, without a GUI
// toolkit. The modeler's panel only turns clicks and widget changes into calls here and
// draws what the session holds; the tests drive every operator the same way.
//
//     ToolSession s(doc, *registry.find("add-handle-closest"));
//     s.pick(face_a);            // "click the second face"
//     s.pick(face_b);
//     s.set_value("segments", "6");
//     s.update();                // the preview, made in place on doc's mesh
//     s.apply();                 // one undo step (or s.cancel(): the mesh as before)
//
// What the tool needs picked comes from its element parameters (pick_kind/pick_count of
// their types): a kind's clicks go to its first list parameter (faces=, edges=, ...) when
// it has one, else to its single parameters in order (c1 then c2, f1 then f2). Picks are
// the document's selection: element handles, turned into ranks only to show or echo them
// (cli_arguments). Parameter values are kept as the texts the user typed, per key; the
// others take their defaults, and a parameter without a default (the Hermite handle's
// bend direction) is left for the operator to compute.
//
// A preview is made in place on the document's mesh (Document::preview): no copy of the
// mesh is made or compared, and a change of a parameter or of the picks, Esc and Apply
// cost what the preview changed. Messages say what to pick next in words, or why the
// tool refused (word_refusal, with the panel's labels); they are recomputed with each
// change, so none stays once it is no longer true.
#include <map>
#include <string>
#include <vector>

#include "doc/document.h"

namespace topmod {

// One element parameter the picks (or a typed number) fill.
struct PickSlot {
  const ParamSpec* param = nullptr;
  PickKind kind = PickKind::None;
  bool many = false;     // a list (faces=, ...): takes every pick of its kind
  bool clicked = false;  // clicks fill it (else only a typed value does)
};

SelectionMode selection_mode_of(PickKind k);
PickKind pick_kind_of(SelectionMode m);
// "face", "edge", "vertex", "corner" (plural: "faces", ...).
std::string pick_kind_word(PickKind k, bool plural = false);

class ToolSession {
 public:
  // Opens `spec` on `doc`. A selection of a kind the tool picks is kept as its first
  // picks; otherwise the selection mode becomes the tool's first pick kind (picks empty).
  ToolSession(Document& doc, const OperatorSpec& spec);
  // Drops a pending preview.
  ~ToolSession();
  ToolSession(const ToolSession&) = delete;
  ToolSession& operator=(const ToolSession&) = delete;

  const OperatorSpec& spec() const { return spec_; }
  const std::vector<PickSlot>& slots() const { return slots_; }

  // ---- picks --------------------------------------------------------------------------
  // Whether the tool picks elements, and which kind a click picks now.
  bool picks_elements() const { return !slots_.empty(); }
  PickKind pick_kind() const;
  // A click on an element: a list takes it in place of its picks (`add`: added, or
  // removed when present); single parameters take the picks in turn (once all are
  // given, a new click starts them again). Drops the preview first (the picks name
  // elements of the mesh without it). False when the tool takes no element of this kind.
  bool pick(FaceId f, bool add = false);
  bool pick(EdgeId e, bool add = false);
  bool pick(VertexId v, bool add = false);
  bool pick(CornerId c, bool add = false);
  // Picks set whole (a rectangle, Select All): kept when they fit the tool.
  void set_picks(Selection s);
  void clear_picks();
  // Every required element parameter has its picks.
  bool picks_complete() const;
  // The picks of a slot, as the operator gets them (handles of the mesh without a preview).
  std::vector<uint32_t> slot_picks(const PickSlot& s) const;

  // ---- parameters ---------------------------------------------------------------------
  // The text a field shows: what was typed, else the default ("" when the operator
  // computes it).
  std::string value(const std::string& key) const;
  bool is_set(const std::string& key) const { return values_.count(key) != 0; }
  // A typed value (the text as given; it is checked when the preview is made). Drops
  // the preview.
  void set_value(const std::string& key, const std::string& text);
  void reset_value(const std::string& key);
  // A value the panel pre-fills because the default does not fit the model (a handle's
  // weight from the distance of the picked faces): the key and what it was made from, or
  // empty. It counts as typed.
  const std::map<std::string, std::string>& suggested() const { return suggested_; }

  // ---- preview, apply, cancel ---------------------------------------------------------
  // Makes the preview from the picks and values (dropping the last one): true when it
  // is shown. Not complete picks: nothing runs (the message says what to click).
  bool update(const OperatorContext& ctx = {});
  bool has_preview() const { return previewing_ && doc_.has_preview(); }
  // The preview becomes one undo step (made first when there is none): true when
  // applied. The picks are cleared for the next use of a tool that picks elements.
  bool apply(const OperatorContext& ctx = {});
  // Esc: drops the preview; picks and values stay.
  void cancel();
  // What the preview made (its elements become the selection on Apply).
  const OperatorResult& result() const { return result_; }
  // What a view highlights: the preview's elements while there is one, else the picks.
  const Selection& shown_selection() const;

  // ---- words --------------------------------------------------------------------------
  // What to do next ("click the second face"), what the preview said, or why it was
  // refused (in the panel's words). Empty when there is nothing to say.
  const std::string& message() const { return message_; }
  bool message_is_error() const { return message_error_; }
  bool cancelled() const { return cancelled_; }  // the last update was cancelled (progress)
  // The picks as the command line takes them, by rank ("f1=4,c1=0,f2=5,c2=2"), and the
  // whole --op argument with the typed values ("insert-edge:f1=4,c1=0,f2=5,c2=2").
  std::string pick_arguments() const;
  std::string cli_arguments() const;
  // A short text of a slot's picks for the panel ("faces 4, 7"; "" when none).
  std::string slot_text(const PickSlot& s) const;

 private:
  template <class Id>
  bool pick_element(Id x, PickKind kind, bool add);
  // The picks of kind k as the slots take them, in click order.
  std::vector<uint32_t> picks_of(PickKind k) const;
  ParamValues values_for_run() const;
  void prompt();  // the message for the present picks, before anything runs
  void suggest();
  void set_message(std::string m, bool error);

  Document& doc_;
  const OperatorSpec& spec_;
  OperatorSpec options_;  // spec_ without its element parameters: parses the typed values
  std::vector<PickSlot> slots_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::string> suggested_;
  bool previewing_ = false;
  bool cancelled_ = false;
  OperatorResult result_;
  Selection result_selection_;
  std::string message_;
  bool message_error_ = false;
};

// Vertex dragging through the document's preview: each motion step moves the vertices
// in place (O(vertices dragged)), the end makes it one undo step.
class VertexDrag {
 public:
  VertexDrag(Document& doc, std::vector<VertexId> vertices);
  ~VertexDrag();  // not finished: the vertices go back
  VertexDrag(const VertexDrag&) = delete;
  VertexDrag& operator=(const VertexDrag&) = delete;
  // Moves every vertex to where it started plus `offset`.
  void move(const Vec3& offset);
  // One undo step "move vertices"; false when the vertices never moved.
  bool finish();
  void cancel();
  size_t size() const { return vertices_.size(); }

 private:
  Document& doc_;
  std::vector<VertexId> vertices_;
  std::vector<Vec3> start_, now_;
  bool moved_ = false;
};

// Delete in the modeler: the selected edges through the registry's delete-edge (the
// selected isolated vertices through delete-vertex), as one undo step "delete". Returns
// how many were deleted; refusals (nothing selected, a vertex that still has edges) are
// InvalidInput and change nothing.
size_t delete_selected(Document& doc, const Registry& reg);

}  // namespace topmod
