// GL contexts the renderer runs in: a headless one (EGL on Mesa's surfaceless platform,
// no X server or display needed) for benchmarks and tests, and an SDL2 window.
// Both give an OpenGL 3.3-or-later core profile context and make it current on the
// calling thread. The renderer draws into its own framebuffer object either way.
#pragma once

#include <memory>
#include <string>

#include "breakwave/status.hpp"

struct SDL_Window;

namespace breakwave::engine {

class HeadlessContext {
 public:
  // Fails with a message naming the EGL step that failed (no platform, no config, ...).
  static Result<std::unique_ptr<HeadlessContext>> create();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  void make_current();

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
};

struct WindowSettings {
  std::string title = "breakwave";
  int width = 1280;
  int height = 720;
  bool resizable = true;
  bool vsync = true;
};

class Window {
 public:
  static Result<std::unique_ptr<Window>> create(const WindowSettings& settings);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  SDL_Window* sdl_window() const { return window_; }
  // Size of the drawable area in pixels (differs from the window size on high-DPI screens).
  int drawable_width() const;
  int drawable_height() const;
  void set_title(const std::string& title);
  void swap();

 private:
  Window() = default;
  SDL_Window* window_ = nullptr;
  void* gl_context_ = nullptr;
};

// "OpenGL 4.5 (Core Profile) Mesa ... | llvmpipe ..." for the current context.
std::string gl_description();

}  // namespace breakwave::engine
