#include "gui/dialogs.h"

#include <FL/Fl.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_File_Chooser.H>
#include <FL/Fl_Hold_Browser.H>
#include <FL/Fl_Input.H>
#include <FL/Fl_Return_Button.H>
#include <FL/Fl_Window.H>
#include <FL/filename.H>

#include <vector>

#include "ops/registry.h"

namespace topmod {

namespace {

// Centres a dialog over the application's first window (or leaves it where it is).
void centre(Fl_Window& dlg) {
  Fl_Window* main = Fl::first_window();
  if (main && main != &dlg) dlg.position(main->x() + (main->w() - dlg.w()) / 2, main->y() + (main->h() - dlg.h()) / 3);
}

struct PathDialog {
  Fl_Input* input = nullptr;
  const char* pattern = "*";
  const char* title = "";
  bool save = false;
  bool accepted = false;
};

void run_modal(Fl_Window& dlg) {
  dlg.end();
  dlg.set_modal();
  centre(dlg);
  dlg.show();
  while (dlg.shown()) Fl::wait();
}

}  // namespace

std::string ask_path(const char* title, const std::string& initial, const char* pattern, bool save) {
  Fl_Window dlg(560, 100, title);
  PathDialog st;
  st.pattern = pattern;
  st.title = title;
  st.save = save;
  Fl_Input input(60, 15, 490, 26, "Path:");
  input.value(initial.c_str());
  st.input = &input;
  Fl_Button browse(10, 60, 100, 28, "Browse...");
  browse.callback(
      [](Fl_Widget*, void* d) {
        auto* s = static_cast<PathDialog*>(d);
        // The chooser starts in the directory of what is typed.
        char dir[FL_PATH_MAX];
        fl_filename_absolute(dir, sizeof dir, s->input->value());
        Fl_File_Chooser fc(dir, s->pattern, s->save ? Fl_File_Chooser::CREATE : Fl_File_Chooser::SINGLE, s->title);
        fc.preview(0);
        fc.show();
        while (fc.shown()) Fl::wait();
        if (fc.value()) {
          s->input->value(fc.value());
          s->input->take_focus();
        }
      },
      &st);
  Fl_Return_Button ok(340, 60, 100, 28, save ? "Save" : "OK");
  ok.callback(
      [](Fl_Widget* w, void* d) {
        static_cast<PathDialog*>(d)->accepted = true;
        w->window()->hide();
      },
      &st);
  Fl_Button cancel(450, 60, 100, 28, "Cancel");
  cancel.callback([](Fl_Widget* w, void*) { w->window()->hide(); });
  input.take_focus();
  input.position(input.size(), 0);  // all selected: typing replaces it
  run_modal(dlg);
  if (!st.accepted || !*input.value()) return "";
  char expanded[FL_PATH_MAX], absolute[FL_PATH_MAX];
  fl_filename_expand(expanded, sizeof expanded, input.value());
  fl_filename_absolute(absolute, sizeof absolute, expanded);
  return absolute;
}

namespace {

struct ToolDialog {
  const Registry* reg = nullptr;
  Fl_Input* input = nullptr;
  Fl_Hold_Browser* list = nullptr;
  std::vector<const OperatorSpec*> tools;
  bool accepted = false;
};

std::string lowercase(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

// The tool whose label or CLI name begins the typed text (any case), followed by the end,
// a space or ':'; the longest such wins ("Wireframe Modeling 2" over "Wireframe
// Modeling"). `rest` is what follows it: the parameters.
const OperatorSpec* typed_tool(const ToolDialog& st, const std::string& text, std::string* rest = nullptr) {
  const std::string typed = lowercase(text);
  const OperatorSpec* best = nullptr;
  size_t best_size = 0;
  for (const OperatorSpec* s : st.tools)
    for (const std::string& key : {lowercase(s->label), s->name}) {
      if (key.size() <= best_size || typed.compare(0, key.size(), key) != 0) continue;
      if (typed.size() == key.size() || typed[key.size()] == ' ' || typed[key.size()] == ':') {
        best = s;
        best_size = key.size();
      }
    }
  if (best && rest) *rest = text.substr(best_size);
  return best;
}

// The list shows "Label  (cli-name)" for the tools the typed text names or is part of.
void refill(ToolDialog& st) {
  const std::string text = st.input->value();
  const std::string typed = lowercase(text);
  const OperatorSpec* named = typed_tool(st, text);
  st.list->clear();
  for (const OperatorSpec* s : st.tools)
    if (s == named || lowercase(s->label).find(typed) != std::string::npos || s->name.find(typed) != std::string::npos)
      st.list->add((s->label + "  (" + s->name + ")").c_str(), const_cast<OperatorSpec*>(s));
  if (st.list->size() > 0) st.list->select(1);
}

const OperatorSpec* listed_tool(const ToolDialog& st) {
  return st.list->value() > 0 ? static_cast<const OperatorSpec*>(st.list->data(st.list->value())) : nullptr;
}

}  // namespace

// The typed label or CLI name becomes the CLI name, so that "Catmull-Clark levels=2" and
// "catmull-clark levels=2" give the same command; the parameters follow as typed.
std::string ask_tool_command(const Registry& reg) {
  Fl_Window dlg(420, 330, "Tool by name");
  ToolDialog st;
  st.reg = &reg;
  for (const OperatorSpec& s : reg.all())
    if (!s.creates_mesh) st.tools.push_back(&s);
  Fl_Input input(10, 25, 400, 26, "Tool and parameters (e.g. Catmull-Clark levels=2):");
  input.align(FL_ALIGN_TOP_LEFT);
  input.when(FL_WHEN_CHANGED);
  st.input = &input;
  Fl_Hold_Browser list(10, 60, 400, 220);
  st.list = &list;
  input.callback([](Fl_Widget*, void* d) { refill(*static_cast<ToolDialog*>(d)); }, &st);
  list.callback(
      [](Fl_Widget*, void* d) {
        auto* s = static_cast<ToolDialog*>(d);
        const OperatorSpec* picked = listed_tool(*s);
        if (picked && Fl::event_clicks()) {
          s->input->value(picked->name.c_str());
          s->accepted = true;
          s->input->window()->hide();
        }
      },
      &st);
  Fl_Return_Button ok(200, 290, 100, 28, "Open");
  ok.callback(
      [](Fl_Widget* w, void* d) {
        static_cast<ToolDialog*>(d)->accepted = true;
        w->window()->hide();
      },
      &st);
  Fl_Button cancel(310, 290, 100, 28, "Cancel");
  cancel.callback([](Fl_Widget* w, void*) { w->window()->hide(); });
  refill(st);
  input.take_focus();
  run_modal(dlg);
  if (!st.accepted) return "";
  const std::string text = input.value();
  std::string rest;
  if (const OperatorSpec* named = typed_tool(st, text, &rest)) return named->name + rest;
  // Text that names no tool becomes the first one listed, with what follows its first word.
  const OperatorSpec* listed = listed_tool(st);
  if (!listed) return text;
  const size_t end = text.find_first_of(" :");
  return listed->name + (end == std::string::npos ? "" : text.substr(end));
}

}  // namespace topmod
