#include "gui/tool_panel.h"

#include <FL/Fl.H>
#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Check_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Input.H>
#include <FL/Fl_Return_Button.H>
#include <FL/Fl_Scroll.H>
#include <FL/Fl_Slider.H>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace topmod {

namespace {

constexpr int kTitleH = 60, kMessageH = 96, kButtonsH = 40, kRowH = 44;

// A slider whose Shift-drag and Shift-arrows move by a tenth of its step, for values
// finer than the soft range's steps.
class FineSlider : public Fl_Slider {
 public:
  FineSlider(int x, int y, int w, int h) : Fl_Slider(x, y, w, h) { type(FL_HOR_NICE_SLIDER); }
  bool integer = false;

  int handle(int e) override {
    const bool fine = (Fl::event_state() & FL_SHIFT) && !integer;
    if (fine && (e == FL_PUSH || e == FL_DRAG)) {
      if (e == FL_PUSH) {
        press_x_ = Fl::event_x();
        press_value_ = value();
        take_focus();
        return 1;
      }
      set(press_value_ + (Fl::event_x() - press_x_) * step() / 10);
      return 1;
    }
    if (fine && e == FL_KEYBOARD && (Fl::event_key() == FL_Left || Fl::event_key() == FL_Right)) {
      set(value() + (Fl::event_key() == FL_Right ? 1 : -1) * step() / 10);
      return 1;
    }
    return Fl_Slider::handle(e);
  }

 private:
  void set(double v) {
    v = std::clamp(v, std::min(minimum(), maximum()), std::max(minimum(), maximum()));
    if (v == value()) return;
    value(v);
    set_changed();
    do_callback();
  }
  int press_x_ = 0;
  double press_value_ = 0;
};

// A slider's value as text with the digits its step shows (one more for the fine steps):
// "2.35", not "2.3500000000000001".
std::string slider_text(double v, double step, bool integer) {
  if (integer) return std::to_string(std::lround(v));
  const int digits = step > 0 ? std::max(0, int(-std::floor(std::log10(step) + 1e-9))) + 1 : 6;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::vector<std::string> split3(const std::string& text) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == ';') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  if (parts.size() == 1) parts = {parts[0], parts[0], parts[0]};  // one number: all three
  parts.resize(3);
  return parts;
}

bool is_number_type(ParamType t) { return t == ParamType::Int || t == ParamType::Double; }

}  // namespace

// A text field. With live previews every keystroke is already the preview's, so Enter
// here is the panel's Apply, straight from the field that has the keyboard (not left to
// the window's shortcut search, which depends on what is under the pointer).
class FieldInput : public Fl_Input {
 public:
  FieldInput(int x, int y, int w, int h, std::function<void()> apply)
      : Fl_Input(x, y, w, h), apply_(std::move(apply)) {}
  ~FieldInput() override { Fl::remove_timeout(run_apply, &apply_); }
  int handle(int e) override {
    const bool enter = e == FL_KEYBOARD && (Fl::event_key() == FL_Enter || Fl::event_key() == FL_KP_Enter);
    if (enter && !(when() & FL_WHEN_ENTER_KEY) && apply_) {
      // Applying may close the tool and delete this field: run it after this event.
      Fl::add_timeout(0.0, run_apply, &apply_);
      return 1;
    }
    return Fl_Input::handle(e);
  }

 private:
  static void run_apply(void* apply) {
    const std::function<void()> run = *static_cast<std::function<void()>*>(apply);  // outlives the field
    run();
  }
  std::function<void()> apply_;
};

struct ToolPanel::Field {
  ToolPanel* panel = nullptr;
  const ParamSpec* spec = nullptr;
  const PickSlot* slot = nullptr;
  Fl_Input* text[3] = {nullptr, nullptr, nullptr};
  FineSlider* slider = nullptr;
  Fl_Check_Button* check = nullptr;
  Fl_Choice* choice = nullptr;
  Fl_Box* picks = nullptr;
  Fl_Widget* labelled = nullptr;  // the widget carrying the label
  std::string label, tooltip, shown_tooltip, picks_text;
};

ToolPanel::ToolPanel(int x, int y, int w, int h) : Fl_Group(x, y, w, h) {
  box(FL_FLAT_BOX);
  title_ = new Fl_Box(x + 5, y + 5, w - 10, kTitleH);
  title_->align(FL_ALIGN_INSIDE | FL_ALIGN_TOP_LEFT | FL_ALIGN_WRAP);
  title_->labelsize(13);
  scroll_ = new Fl_Scroll(x, y + kTitleH + 10, w, h - kTitleH - 10 - kMessageH - kButtonsH);
  scroll_->type(Fl_Scroll::VERTICAL);
  scroll_->end();
  message_ = new Fl_Box(x + 5, y + h - kMessageH - kButtonsH, w - 10, kMessageH - 4);
  message_->box(FL_THIN_DOWN_BOX);
  message_->align(FL_ALIGN_INSIDE | FL_ALIGN_TOP_LEFT | FL_ALIGN_WRAP);
  message_->labelsize(12);
  apply_ = new Fl_Return_Button(x + 10, y + h - 35, 120, 28, "Apply");
  apply_->callback(
      [](Fl_Widget*, void* d) {
        auto* p = static_cast<ToolPanel*>(d);
        if (p->on_apply) p->on_apply();
      },
      this);
  close_ = new Fl_Button(x + 140, y + h - 35, 120, 28, "Close (Esc)");
  close_->callback(
      [](Fl_Widget*, void* d) {
        auto* p = static_cast<ToolPanel*>(d);
        if (p->on_close) p->on_close();
      },
      this);
  end();
  resizable(scroll_);
  show_session(nullptr, true);
}

ToolPanel::~ToolPanel() = default;

void ToolPanel::resize(int x, int y, int w, int h) {
  Fl_Widget::resize(x, y, w, h);
  place();
}

void ToolPanel::place() {
  const int X = x(), Y = y(), W = w(), H = h();
  title_->resize(X + 5, Y + 5, W - 10, kTitleH);
  scroll_->resize(X, Y + kTitleH + 10, W, H - kTitleH - 10 - kMessageH - kButtonsH);
  message_->resize(X + 5, Y + H - kMessageH - kButtonsH, W - 10, kMessageH - 4);
  apply_->resize(X + 10, Y + H - 35, 120, 28);
  close_->resize(X + 140, Y + H - 35, 120, 28);
  redraw();
}

void ToolPanel::show_session(const ToolSession* session, bool live) {
  session_ = session;
  scroll_->clear();
  fields_.clear();
  scroll_->scroll_to(0, 0);
  if (!session) {
    title_text_ = "No tool.\nChoose one in the Tools or Remeshing menu.";
    title_->label(title_text_.c_str());
    title_->tooltip(nullptr);
    apply_->deactivate();
    close_->deactivate();
    message_text_.clear();
    message_->label("");
    redraw();
    return;
  }
  const OperatorSpec& spec = session->spec();
  title_text_ = spec.label + "  (" + spec.name + ")\n" + spec.description;
  title_->label(title_text_.c_str());
  title_->tooltip(title_text_.c_str());  // the whole text where the box cuts a long description
  scroll_->begin();
  const int x = scroll_->x() + 10, w = scroll_->w() - 30;
  int y = scroll_->y() + 20;  // the first label sits above its field
  const Fl_When when_text = live ? FL_WHEN_CHANGED : Fl_When(FL_WHEN_ENTER_KEY_ALWAYS | FL_WHEN_RELEASE);
  const Fl_When when_other = live ? FL_WHEN_CHANGED : FL_WHEN_RELEASE;
  for (const ParamSpec& p : spec.params) {
    auto f = std::make_unique<Field>();
    f->panel = this;
    f->spec = &p;
    std::ostringstream tip;
    tip << p.description;
    if (p.has_range()) tip << " (" << range_text(p) << ")";
    if (!p.default_value.empty()) tip << "; default " << p.default_value;
    f->tooltip = tip.str();
    f->label = p.label;
    for (const PickSlot& s : session->slots())
      if (s.param == &p) f->slot = &s;
    auto text_field = [&](int fx, int fw, int type) {
      auto* in = new FieldInput(fx, y, fw, 22, [this] {
        if (on_apply) on_apply();
      });
      in->type(type);
      in->when(when_text);
      in->callback(field_cb, f.get());
      in->tooltip(f->tooltip.c_str());
      return in;
    };
    if (f->slot && f->slot->clicked) {
      // What was picked, in a box of its own under the parameter's label.
      f->picks = new Fl_Box(x, y, w, 22);
      f->picks->box(FL_BORDER_BOX);
      f->picks->align(FL_ALIGN_INSIDE | FL_ALIGN_LEFT | FL_ALIGN_CLIP);
      f->picks->labelsize(12);
      f->labelled = new Fl_Box(x, y - 20, w, 20);
      f->labelled->box(FL_NO_BOX);
    } else if (f->slot) {
      f->text[0] = text_field(x, 80, FL_INT_INPUT);  // a rank, typed
      f->labelled = f->text[0];
    } else if (is_number_type(p.type)) {
      const bool integer = p.type == ParamType::Int;
      // A slider over the soft range when there is one; the field alone otherwise.
      const bool slide = p.has_range() && p.soft_max > p.soft_min;
      f->text[0] = text_field(x, slide ? 80 : w, integer ? FL_INT_INPUT : FL_FLOAT_INPUT);
      f->labelled = f->text[0];
      if (slide) {
        f->slider = new FineSlider(x + 86, y, w - 86, 22);
        f->slider->integer = integer;
        f->slider->bounds(p.soft_min, p.soft_max);
        f->slider->step(p.step > 0 ? p.step : (integer ? 1.0 : 0.01));
        f->slider->when(when_other);
        f->slider->callback(field_cb, f.get());
        f->slider->tooltip(f->tooltip.c_str());
      }
    } else if (p.type == ParamType::Bool) {
      f->check = new Fl_Check_Button(x, y, w, 22);
      f->check->callback(field_cb, f.get());
      f->labelled = f->check;
    } else if (p.type == ParamType::Choice) {
      f->choice = new Fl_Choice(x, y, w, 22);
      for (const auto& c : p.choices) f->choice->add(c.c_str());
      f->choice->callback(field_cb, f.get());
      f->labelled = f->choice;
    } else if (p.type == ParamType::Vec3) {
      const int cw = (w - 10) / 3;
      for (int k = 0; k < 3; ++k) f->text[k] = text_field(x + k * (cw + 5), cw, FL_FLOAT_INPUT);
      f->labelled = f->text[0];
    } else {
      f->text[0] = text_field(x, w, FL_NORMAL_INPUT);
      f->labelled = f->text[0];
    }
    f->labelled->align(f->check || f->picks ? FL_ALIGN_INSIDE | FL_ALIGN_LEFT : FL_ALIGN_TOP_LEFT);
    f->labelled->tooltip(f->tooltip.c_str());
    fields_.push_back(std::move(f));
    y += kRowH;
  }
  if (spec.params.empty()) {
    auto* b = new Fl_Box(x, y - 20, w, 22, "(no parameters)");
    b->align(FL_ALIGN_INSIDE | FL_ALIGN_LEFT);
  }
  scroll_->end();
  close_->activate();
  refresh();
}

void ToolPanel::refresh() {
  if (!session_) return;
  Fl_Widget* focus = Fl::focus();
  for (auto& fp : fields_) {
    Field& f = *fp;
    const ParamSpec& p = *f.spec;
    const std::string value = session_->value(p.name);
    // The label says when the value is a suggestion made from the model (the tooltip
    // says from what).
    auto sug = session_->suggested().find(p.name);
    const bool suggested = sug != session_->suggested().end();
    f.label = p.label + (suggested ? " (suggested)" : "");
    f.shown_tooltip = suggested ? "suggested from " + sug->second + "; " + f.tooltip : f.tooltip;
    f.labelled->tooltip(f.shown_tooltip.c_str());
    for (Fl_Input* in : f.text)
      if (in) in->tooltip(f.shown_tooltip.c_str());
    if (p.type == ParamType::Vec3 && value.empty() && !session_->is_set(p.name))
      f.label += " (computed from the picks)";
    if (f.picks) {
      const std::string have = session_->slot_text(*f.slot);
      f.picks_text = !have.empty()  ? have
                     : f.slot->many ? "(click " + pick_kind_word(f.slot->kind, true) + ")"
                                    : "(click a " + pick_kind_word(f.slot->kind) + ")";
      f.picks->label(f.picks_text.c_str());
    }
    f.labelled->label(f.label.c_str());
    if (f.check) f.check->value(value == "true" || value == "1" || value == "yes" || value == "on");
    if (f.choice)
      for (size_t i = 0; i < p.choices.size(); ++i)
        if (p.choices[i] == value) f.choice->value(int(i));
    if (p.type == ParamType::Vec3 && !f.slot) {
      const bool typing = focus == f.text[0] || focus == f.text[1] || focus == f.text[2];
      const std::vector<std::string> parts = value.empty() ? std::vector<std::string>{"", "", ""} : split3(value);
      for (int k = 0; k < 3; ++k)
        if (!typing) f.text[k]->value(parts[size_t(k)].c_str());
    } else if (f.text[0] && focus != f.text[0]) {
      f.text[0]->value(value.c_str());
    }
    if (f.slider && focus != f.slider) {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (end != value.c_str()) f.slider->value(f.slider->clamp(v));
    }
  }
  message_text_ = session_->message();
  message_->label(message_text_.c_str());
  message_->labelcolor(session_->message_is_error() ? FL_DARK_RED : FL_FOREGROUND_COLOR);
  if (session_->picks_complete())
    apply_->activate();
  else
    apply_->deactivate();
  redraw();
}

void ToolPanel::set_note(const std::string& text, bool error) {
  message_text_ = text;
  message_->label(message_text_.c_str());
  message_->labelcolor(error ? FL_DARK_RED : FL_FOREGROUND_COLOR);
  message_->redraw();
}

bool ToolPanel::editing() const {
  Fl_Widget* f = Fl::focus();
  return f && contains(f) && dynamic_cast<Fl_Input*>(f) != nullptr;
}

void ToolPanel::field_cb(Fl_Widget* w, void* data) {
  auto* f = static_cast<Field*>(data);
  f->panel->changed(*f, w);
}

void ToolPanel::changed(Field& f, Fl_Widget* w) {
  const ParamSpec& p = *f.spec;
  std::string text;
  if (w == f.slider) {
    text = slider_text(f.slider->value(), f.slider->step(), p.type == ParamType::Int);
    f.text[0]->value(text.c_str());
  } else if (f.check) {
    text = f.check->value() ? "true" : "false";
  } else if (f.choice) {
    if (f.choice->value() < 0) return;
    text = p.choices[size_t(f.choice->value())];
  } else if (p.type == ParamType::Vec3 && !f.slot) {
    const std::string a = f.text[0]->value(), b = f.text[1]->value(), c = f.text[2]->value();
    if (!(a.empty() && b.empty() && c.empty())) text = a + ";" + b + ";" + c;
  } else if (f.text[0]) {
    text = f.text[0]->value();
    if (f.slider) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end != text.c_str()) f.slider->value(f.slider->clamp(v));
    }
  }
  if (on_change) on_change(p.name, text);
}

}  // namespace topmod
