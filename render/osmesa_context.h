// An offscreen OpenGL context (Mesa's OSMesa, software llvmpipe) that owns
// its RGBA8 colour buffer: no display, no GPU. Compatibility profile, so the
// scene renderer can use fixed-function GL with client-side vertex arrays.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace efsim::render {

class OsmesaContext {
 public:
  // Creates a context with a 24-bit depth buffer and a width×height buffer.
  // Throws std::runtime_error("OSMesa: cannot create a GL context") on failure.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds the context and its buffer to this thread (OSMesa contexts are
  // current per thread); call before issuing GL commands.
  void make_current();
  // Re-binds with a buffer of another size (no-op when the size is the same).
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // The colour buffer, RGBA8, rows bottom-up (GL convention). Valid after glFinish().
  const std::vector<std::uint8_t>& pixels() const { return buffer_; }
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  void* ctx_ = nullptr;  // OSMesaContext (kept opaque so GL headers stay out of this header)
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace efsim::render
