// Headless GL: EGL on Mesa's surfaceless platform. No X server or display is needed.
// Seen on these machines: eglGetDisplay(EGL_DEFAULT_DISPLAY) fails without a display,
// the surfaceless platform works, eglChooseConfig finds a config only when asked for a
// pbuffer surface type, and Mesa hands out 4.5 core when 3.3 core is requested.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <string>

#include "breakwave/engine/context.hpp"
#include "gl_api.hpp"

namespace breakwave::engine {
namespace {

std::string egl_error(const char* step) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("headless EGL: ") + step + " failed (EGL error " + code + ")";
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create() {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_extensions || std::string(client_extensions).find("EGL_MESA_platform_surfaceless") == std::string::npos)
    return Status(StatusCode::unsupported,
                  "headless EGL: EGL_MESA_platform_surfaceless is not available (install Mesa's EGL: libegl-mesa0)");
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) return Status(StatusCode::unsupported, "headless EGL: no eglGetPlatformDisplayEXT");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) return Status(StatusCode::unsupported, egl_error("eglGetPlatformDisplayEXT"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return Status(StatusCode::unsupported, egl_error("eglInitialize"));

  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) || config_count < 1) {
    eglTerminate(display);
    return Status(StatusCode::unsupported, egl_error("eglChooseConfig (pbuffer, OpenGL)"));
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    return Status(StatusCode::unsupported, egl_error("eglBindAPI(OpenGL)"));
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return Status(StatusCode::unsupported, egl_error("eglCreateContext (OpenGL 3.3 core)"));
  }
  std::unique_ptr<HeadlessContext> result(new HeadlessContext());
  result->display_ = display;
  result->context_ = context;
  // No surface: the renderer draws into its own framebuffer object.
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    return Status(StatusCode::unsupported, egl_error("eglMakeCurrent (surfaceless)"));
  return result;
}

void HeadlessContext::make_current() {
  eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                 static_cast<EGLContext>(context_));
}

HeadlessContext::~HeadlessContext() {
  auto display = static_cast<EGLDisplay>(display_);
  if (!display) return;
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_) eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

std::string gl_description() {
  auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  return "OpenGL " + text(GL_VERSION) + " | " + text(GL_RENDERER);
}

}  // namespace breakwave::engine
