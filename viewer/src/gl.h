#pragma once
// OpenGL 3.3 core entry points. Mesa/glvnd's libGL exports the core functions, so the
// prototypes are used directly (no loader); GLFW must be included after this with
// GLFW_INCLUDE_NONE.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
