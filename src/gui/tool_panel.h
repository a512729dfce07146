#pragma once
// The tool panel: the fields of the open tool, made from its ParamSpecs (labels, ranges,
// soft ranges and steps, defaults, help), the picks it has and needs, the session's
// message in a wrapping area, Apply and Close. It holds no state of its own beyond the
// widgets: every change goes to the ToolSession (on_change) and every refresh() reads it.
//
// Number fields take typed text (any value of the hard range; the session checks it) and
// have a slider over the soft range in steps of the spec's step (Shift: a tenth of it).
#include <FL/Fl_Group.H>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "doc/tool_session.h"

class Fl_Box;
class Fl_Button;
class Fl_Scroll;
class Fl_Widget;

namespace topmod {

class ToolPanel : public Fl_Group {
 public:
  ToolPanel(int x, int y, int w, int h);
  ~ToolPanel() override;

  // Builds the fields of the session's tool, or shows "no tool" (nullptr). `live`: fields
  // report every keystroke and slider move (small meshes); otherwise on Enter, leaving the
  // field or releasing the slider.
  void show_session(const ToolSession* session, bool live);
  // Field texts, pick boxes and the message area from the session (a field being typed in
  // keeps its text).
  void refresh();
  // A message of the modeler's own in the message area (when no tool is open).
  void set_note(const std::string& text, bool error);
  // A text field of the panel has the keyboard (viewport shortcuts wait).
  bool editing() const;

  // A field changed: its key and the value as text ("" for a field emptied whose default
  // the operator computes).
  std::function<void(const std::string& key, const std::string& text)> on_change;
  std::function<void()> on_apply, on_close;

  void resize(int x, int y, int w, int h) override;

 private:
  struct Field;
  static void field_cb(Fl_Widget* w, void* data);
  void changed(Field& f, Fl_Widget* w);
  void place();  // positions the fixed parts

  const ToolSession* session_ = nullptr;
  Fl_Box* title_ = nullptr;
  Fl_Scroll* scroll_ = nullptr;
  Fl_Box* message_ = nullptr;
  Fl_Button* apply_ = nullptr;
  Fl_Button* close_ = nullptr;
  std::string title_text_, message_text_;
  std::vector<std::unique_ptr<Field>> fields_;
};

}  // namespace topmod
