// Per-frame uploads reuse their GL buffers: storage is reallocated only when a frame is
// larger than any before, and then with headroom.
#include <gtest/gtest.h>

#include <vector>

#include "breakwave/engine/context.hpp"
#include "gpu_buffer.hpp"

namespace breakwave::engine::detail {
namespace {

TEST(GrowingBuffer, ReallocatesOnlyWhenAFrameIsLarger) {
  Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
  ASSERT_TRUE(context.ok()) << context.status().message();
  std::vector<char> bytes(4000, 'x');
  GrowingBuffer buffer(GL_ARRAY_BUFFER);
  buffer.upload(bytes.data(), 1000);
  EXPECT_EQ(buffer.capacity(), 1000u);
  buffer.upload(bytes.data(), 900);   // smaller: same storage
  EXPECT_EQ(buffer.capacity(), 1000u);
  buffer.upload(bytes.data(), 1200);  // a little larger: grows by half again
  EXPECT_EQ(buffer.capacity(), 1500u);
  buffer.upload(bytes.data(), 1400);
  EXPECT_EQ(buffer.capacity(), 1500u);
  buffer.upload(bytes.data(), 4000);  // much larger: exactly what is needed
  EXPECT_EQ(buffer.capacity(), 4000u);
  GLint size = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  EXPECT_EQ(size, 4000);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace breakwave::engine::detail
