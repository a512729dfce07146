#pragma once
// Building GLSL programs, shared by the renderer's passes and the label layer.
#include <string>

namespace topmod {

// Compiles one shader; on failure appends the driver's log to `*log` (when given) and
// returns 0.
unsigned compile_shader(unsigned kind, const char* source, std::string* log);

// Compiles and links a vertex + fragment program; 0 on failure, with the log appended.
unsigned link_program(const char* vertex_source, const char* fragment_source, std::string* log);

}  // namespace topmod
