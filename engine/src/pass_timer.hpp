// GPU time per render pass from GL timer queries (GL_TIME_ELAPSED, core since GL 3.3).
// One query object per pass; results are read after glFinish, so no pass waits on another.
#pragma once

#include <array>

#include "gl_api.hpp"

namespace breakwave::engine::detail {

template <size_t N>
class PassTimer {
 public:
  PassTimer() = default;
  ~PassTimer() {
    if (made_) glDeleteQueries(static_cast<GLsizei>(N), queries_.data());
  }
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  // Marks every pass as not run this frame.
  void start_frame() { ran_.fill(false); }
  void begin(size_t pass) {
    if (!made_) {
      glGenQueries(static_cast<GLsizei>(N), queries_.data());
      made_ = true;
    }
    glBeginQuery(GL_TIME_ELAPSED, queries_[pass]);
    ran_[pass] = true;
  }
  void end() { glEndQuery(GL_TIME_ELAPSED); }
  // Milliseconds per pass (0 where it did not run); call after glFinish.
  void collect(std::array<double, N>& out) const {
    for (size_t p = 0; p < N; ++p) {
      out[p] = 0.0;
      if (!ran_[p]) continue;
      GLuint64 ns = 0;
      glGetQueryObjectui64v(queries_[p], GL_QUERY_RESULT, &ns);
      out[p] = static_cast<double>(ns) * 1e-6;
    }
  }

 private:
  std::array<GLuint, N> queries_{};
  std::array<bool, N> ran_{};
  bool made_ = false;
};

}  // namespace breakwave::engine::detail
