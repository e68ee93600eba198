// Shared by the fuzz targets: a reader may refuse an input only with the
// exceptions its contract names (std::runtime_error / std::invalid_argument,
// both std::exception with a message); anything else - a crash, a sanitizer
// report, a leak, a timeout, running out of memory - is a bug.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string>

namespace efsim::fuzz {

inline std::string input(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Every refusal must say something: an empty message helps nobody.
inline void check_message(const std::exception& e) {
  if (std::string(e.what()).empty()) std::abort();
}

}  // namespace efsim::fuzz
