// The OpenGL API as OSMesa exports it: every GL 4.5 entry point is a real symbol of
// libOSMesa, so prototypes are enough and no loader is needed (PLATFORM.md).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
