#pragma once
// OpenGL 3.3 core entry points. Mesa's libraries export them directly, so the
// prototypes from glext.h are enough on Linux; the executable links the library that
// provides them (libGL on screen, libOSMesa off screen), never both.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
