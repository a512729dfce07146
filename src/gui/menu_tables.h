#pragma once
// Tables the menus, the actions and the preferences share, so that each display flag and
// each selection command is written once (a flag not in the table cannot be toggled, a
// command not in it cannot be run).
#include <vector>

#include "doc/selection.h"
#include "render/renderer.h"

namespace topmod {

// A display flag: its menu item, its preferences key and the style field it sets (none:
// the viewport's interactive frames).
struct DisplayFlag {
  const char* menu;
  const char* pref;
  bool RenderStyle::*field;
  bool divider_after = false;
  bool with_moving = false;  // listed with the while-moving settings, after the back faces
};
const std::vector<DisplayFlag>& display_flags();

// A selection command of the Selection menu.
struct SelectCommand {
  const char* menu;
  int shortcut;
  const char* word;  // "all", "grow", ...: the status message
  Selection (*run)(const Mesh&, const Selection&);
  bool divider_after = false;
};
const std::vector<SelectCommand>& select_commands();

}  // namespace topmod
