// The OpenGL core API. With GLVND, libOpenGL.so exports every core entry point, so the
// prototypes are used directly and no loader is needed, under EGL and SDL alike.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
