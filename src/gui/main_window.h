#pragma once
// The modeler's main window: menus generated from the operator registry (menus.cpp), the
// viewport, the tool panel (tool_panel.h) driving a ToolSession (doc/tool_session.h: the
// one path by which a tool changes the document: previews in place, Apply one undo step,
// Esc), a status bar spanning the window with a progress bar and a cancel button for long
// operations, file actions (file_actions.cpp), preferences (preferences.cpp), autosave,
// drag and drop.
#include <FL/Fl_Double_Window.H>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "doc/document.h"
#include "doc/tool_session.h"
#include "gui/menu_tables.h"
#include "gui/viewport.h"
#include "io/mesh_io.h"

class Fl_Menu_Bar;
class Fl_Box;
class Fl_Progress;
class Fl_Button;

namespace topmod {

class ToolPanel;

class MainWindow : public Fl_Double_Window {
 public:
  MainWindow(int w, int h);
  ~MainWindow() override;

  // Opens a file, or the bundled mesh when `path` is empty. False when it failed (the
  // message is in the status bar and on stderr).
  bool open_file(const std::string& path);
  void new_from_primitive(const OperatorSpec& spec);
  // File > New for a primitive with parameters: its panel, as a tool's; Apply makes the
  // result a new untitled document, as new_from_primitive does.
  void new_from_primitive_panel(const OperatorSpec& spec);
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
  void travel_history(bool forward);  // undo (false) or redo (true), with the status message
  void action_delete_selected();
  void action_preferences();
  void action_shade(ShadeMode m);
  void action_toggle(const DisplayFlag& flag);
  void action_view(ViewPreset v);
  void action_cull(CullMode c);
  void action_moving_resolution(float fraction);  // 0: automatic
  void action_texture_image();
  void action_clear_texture();
  void action_frame_selection();
  void action_reset_camera();
  void action_select_mode(SelectionMode m);
  void action_select(const SelectCommand& command);
  // Opens a tool; `quick` (its keyboard shortcut): a tool that needs no single picks
  // applies at once when its preview succeeds. `values`: texts as on the command line.
  void action_tool(const OperatorSpec* spec, bool quick, const std::map<std::string, std::string>& values = {});
  // The registry's transform on the vertices of the selection.
  void action_geometry_tool();
  // Opens a tool typed by name, with parameters as on the command line (F3).
  void action_tool_by_name();
  // Opens the last applied tool again with its last values (applied at once when it needs
  // no clicks, as a shortcut would).
  void action_repeat_last_tool();
  void action_shortcuts();
  void action_about();

 private:
  void build_menus();
  void rebuild_recent_menu();
  void layout();
  // Shows the document's mesh (redrawn when its revision changed) and the highlight.
  void refresh_view();
  void update_status();
  void set_message(const std::string& m, bool error = false);
  void update_recent(const std::string& path);

  // The tool and its session.
  void session_changed(const std::string& key, const std::string& text);
  // Makes the preview of the open tool and shows it (and what the session says).
  void preview_tool();
  void apply_tool();
  // Esc or Close: drops the preview, closes the tool.
  void close_tool();
  OperatorContext progress_context();
  void end_progress();
  void show_progress(bool on);

  // Picking.
  void handle_click(const PickHit& h, bool shift);
  void handle_hover(const PickHit& h);
  void handle_rectangle(double x0, double y0, double x1, double y1, bool shift);
  // New picks or selection: the session's when a tool is open.
  void change_selection(Selection s);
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
  ToolPanel* panel_ = nullptr;
  std::string status_text_, message_;
  std::string traced_message_;  // the tool's message last written to the trace
  bool message_is_error_ = false;
  uint64_t shown_revision_ = ~uint64_t(0);  // the document revision the view shows

  std::unique_ptr<ToolSession> session_;  // the open tool
  // The last tool applied and the values typed for its parameters (picks excluded: the
  // repeat takes the selection of its time), for Tools > Repeat Last.
  const OperatorSpec* last_tool_ = nullptr;
  std::map<std::string, std::string> last_values_;
  std::unique_ptr<VertexDrag> drag_;  // a vertex drag under way

  PickHit hover_;
  bool cancel_requested_ = false;
  bool progress_shown_ = false;
  bool running_ = false;  // an operator runs (its progress calls let events in)
  double progress_started_ = 0;

  RenderStyle style_;
  std::string texture_path_;
  WriteOptions export_options_;  // what the export options dialog answered last (this session)
  std::vector<std::string> recent_;
  int autosave_minutes_ = 3;
  int camera_preset_ = 0;  // 0 TopMod/Maya, 1 Blender
  uint64_t autosaved_revision_ = 0;
};

}  // namespace topmod
