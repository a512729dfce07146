#include "render/gl_program.h"

#include "render/gl.h"

namespace topmod {

unsigned compile_shader(unsigned kind, const char* source, std::string* log) {
  const unsigned s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  int ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok) return s;
  char buf[4096];
  glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
  if (log) *log += buf;
  glDeleteShader(s);
  return 0;
}

unsigned link_program(const char* vertex_source, const char* fragment_source, std::string* log) {
  const unsigned v = compile_shader(GL_VERTEX_SHADER, vertex_source, log);
  const unsigned f = compile_shader(GL_FRAGMENT_SHADER, fragment_source, log);
  if (!v || !f) {
    if (v) glDeleteShader(v);
    if (f) glDeleteShader(f);
    return 0;
  }
  const unsigned p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);  // freed with the program
  glDeleteShader(f);
  int ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok) return p;
  char buf[4096];
  glGetProgramInfoLog(p, sizeof buf, nullptr, buf);
  if (log) *log += buf;
  glDeleteProgram(p);
  return 0;
}

}  // namespace topmod
