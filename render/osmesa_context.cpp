// OSMesa context RAII wrapper (see osmesa_context.h).
#include "render/osmesa_context.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <stdexcept>

namespace efsim::render {

OsmesaContext::OsmesaContext(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument("OSMesa: image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " out of range (1..16384)");
  // RGBA, 24-bit depth, no stencil/accum, no sharing: a legacy (compatibility)
  // context, which is all fixed-function drawing needs.
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesa: cannot create a GL context");
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  make_current();
}

OsmesaContext::~OsmesaContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_))
    throw std::runtime_error("OSMesa: cannot make the GL context current (" +
                             std::to_string(width_) + "x" + std::to_string(height_) + ")");
}

void OsmesaContext::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument("OSMesa: image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " out of range (1..16384)");
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  make_current();
}

std::string OsmesaContext::renderer() const {
  const auto* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace efsim::render
