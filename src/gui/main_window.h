#pragma once
// The modeler's main window: menus generated from the operator registry, the viewport,
// a tool-options panel generated from the active operator's parameters (live preview
// on a copy; Apply commits one undo step; Esc cancels), a status bar with a progress bar
// and a cancel button for long operations, preferences, autosave, drag and drop.
#include <FL/Fl_Double_Window.H>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "doc/document.h"
#include "gui/viewport.h"

class Fl_Menu_Bar;
class Fl_Box;
class Fl_Scroll;
class Fl_Progress;
class Fl_Button;
class Fl_Widget;
class Fl_Group;

namespace topmod {

class MainWindow : public Fl_Double_Window {
 public:
  MainWindow(int w, int h);
  ~MainWindow() override;

  // Opens a file, or the bundled mesh when `path` is empty. False when it failed (the
  // message is in the status bar and on stderr).
  bool open_file(const std::string& path);
  void new_from_primitive(const OperatorSpec& spec);
  // Offers the recovery file a crashed session left, if any (asks first).
  void offer_recovery();
  std::string recovery_path() const;

  int handle(int event) override;
  void resize(int x, int y, int w, int h) override;

  // ---- actions (menu callbacks land here) ------------------------------------------
  void action_open();
  void action_open_recent(int index);
  bool action_save();
  bool action_save_as();
  void action_export();
  void action_screenshot();
  void action_quit();
  void action_undo();
  void action_redo();
  void travel_history(bool forward);  // undo (false) or redo (true), with the status message
  void action_delete_selected();
  void action_preferences();
  void action_shade(ShadeMode m);
  void action_toggle(const char* what);
  void action_view(ViewPreset v);
  void action_cull(CullMode c);
  void action_moving_resolution(float fraction);  // 0: automatic
  void action_texture_image();
  void action_clear_texture();
  void action_frame_selection();
  void action_reset_camera();
  void action_select_mode(SelectionMode m);
  void action_select(const std::string& what);
  void action_tool(const OperatorSpec* spec, bool quick, const std::map<std::string, std::string>& values = {});
  void action_geometry_tool();
  // Opens a tool typed by name, with parameters as on the command line (F3).
  void action_tool_by_name();
  void action_shortcuts();
  void action_about();

 private:
  struct ParamWidget {
    const ParamSpec* spec;
    Fl_Widget* widget;
    Fl_Widget* extra[2] = {nullptr, nullptr};  // Vec3: y and z inputs
  };

  void build_menus();
  void layout();
  void refresh_view(bool mesh_changed);
  void update_status();
  void set_message(const std::string& m, bool error = false);
  void update_recent(const std::string& path);
  void rebuild_recent_menu();

  // Tool panel and previews.
  void open_panel(const OperatorSpec* spec);
  void close_panel();
  std::map<std::string, std::string> panel_values() const;
  bool picks_complete() const;
  void update_preview();
  void apply_tool();
  void cancel_tool();
  OperatorContext progress_context();
  void end_progress();
  static void panel_changed_cb(Fl_Widget*, void*);
  // Sets a panel widget from a parameter text; false when the panel has no such widget.
  bool set_panel_value(const std::string& name, const std::string& text);

  // Picking.
  void handle_click(const PickHit& h, bool shift);
  void handle_hover(const PickHit& h);
  void handle_rectangle(double x0, double y0, double x1, double y1, bool shift);
  Highlight highlight() const;

  bool confirm_discard();
  void load_preferences();
  void save_preferences();
  double autosave_interval() const;  // seconds, 0: off
  void schedule_autosave();
  static void autosave_cb(void*);

  Document doc_;
  Viewport* view_ = nullptr;
  Fl_Menu_Bar* menu_ = nullptr;
  Fl_Box* status_ = nullptr;
  Fl_Progress* progress_ = nullptr;
  Fl_Button* cancel_ = nullptr;
  Fl_Group* panel_ = nullptr;
  Fl_Box* panel_title_ = nullptr;
  Fl_Scroll* panel_scroll_ = nullptr;
  Fl_Button* apply_ = nullptr;
  Fl_Button* close_ = nullptr;
  std::string status_text_, message_, panel_title_text_;
  bool message_is_error_ = false;

  // The active tool: its spec, its widgets, its preview.
  const OperatorSpec* tool_ = nullptr;
  std::unique_ptr<OperatorSpec> geometry_spec_;
  std::vector<ParamWidget> widgets_;
  std::vector<std::unique_ptr<std::string>> labels_;  // FLTK keeps label pointers
  std::optional<Mesh> preview_;
  Selection preview_selection_;
  std::string preview_error_;

  PickHit hover_;
  bool cancel_requested_ = false;
  bool progress_shown_ = false;
  bool running_ = false;  // an operator runs (its progress calls let events in)
  double progress_started_ = 0;

  // Vertex dragging.
  std::vector<VertexId> drag_vertices_;
  std::vector<Vec3> drag_start_;

  RenderStyle style_;
  std::string texture_path_;
  std::vector<std::string> recent_;
  int autosave_minutes_ = 3;
  int camera_preset_ = 0;  // 0 TopMod/Maya, 1 Blender
  uint64_t autosaved_revision_ = 0;
};

// The spec of the geometry tool (move, rotate, scale selected vertices numerically): not
// in the registry (it edits positions only) but driven by the same panel.
OperatorSpec geometry_tool_spec();

}  // namespace topmod
