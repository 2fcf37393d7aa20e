// An SDL2 window with an OpenGL 3.3 core context.
#include <SDL.h>

#include <string>

#include "breakwave/engine/context.hpp"

namespace breakwave::engine {

Result<std::unique_ptr<Window>> Window::create(const WindowSettings& settings) {
  if (settings.width < 1 || settings.height < 1)
    return Status(StatusCode::invalid_argument, "window size must be at least 1x1");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
    return Status(StatusCode::unsupported, std::string("SDL video: ") + SDL_GetError());
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);  // the renderer has its own depth buffer
  Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI;
  if (settings.resizable) flags |= SDL_WINDOW_RESIZABLE;
  std::unique_ptr<Window> w(new Window());
  w->window_ = SDL_CreateWindow(settings.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                settings.width, settings.height, flags);
  if (!w->window_) return Status(StatusCode::unsupported, std::string("SDL_CreateWindow: ") + SDL_GetError());
  w->gl_context_ = SDL_GL_CreateContext(w->window_);
  if (!w->gl_context_)
    return Status(StatusCode::unsupported, std::string("SDL_GL_CreateContext (3.3 core): ") + SDL_GetError());
  SDL_GL_SetSwapInterval(settings.vsync ? 1 : 0);
  return w;
}

Window::~Window() {
  if (gl_context_) SDL_GL_DeleteContext(static_cast<SDL_GLContext>(gl_context_));
  if (window_) SDL_DestroyWindow(window_);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

int Window::drawable_width() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_, &w, &h);
  return w;
}

int Window::drawable_height() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_, &w, &h);
  return h;
}

void Window::set_title(const std::string& title) { SDL_SetWindowTitle(window_, title.c_str()); }

void Window::swap() { SDL_GL_SwapWindow(window_); }

}  // namespace breakwave::engine
