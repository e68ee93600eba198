// Bytes for messages between MPI ranks: fixed-width little-endian integers,
// doubles as their 8 bytes (exact), length-prefixed strings. A Reader throws
// std::runtime_error on a truncated message instead of reading past it.
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace efsim::experiment::wire {

class Writer {
 public:
  void u64(std::uint64_t v) { raw(&v, 8); }
  void i64(std::int64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  void f64s(const std::vector<double>& v) {
    u64(v.size());
    if (!v.empty()) raw(v.data(), 8 * v.size());
  }
  std::string take() { return std::move(out_); }

 private:
  void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  std::uint64_t u64() { return pod<std::uint64_t>(); }
  std::int64_t i64() { return pod<std::int64_t>(); }
  double f64() { return pod<double>(); }
  std::string str() {
    const auto n = count(1);
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::vector<double> f64s() {
    const auto n = count(8);
    std::vector<double> v(n);
    if (n) std::memcpy(v.data(), in_.data() + at_, 8 * n);
    at_ += 8 * n;
    return v;
  }
  std::size_t count(std::size_t item_bytes) {
    const auto n = u64();
    if (item_bytes && n > (in_.size() - at_) / item_bytes) throw std::runtime_error("wire: truncated message");
    return static_cast<std::size_t>(n);
  }
  bool done() const { return at_ == in_.size(); }

 private:
  template <class T>
  T pod() {
    if (at_ + sizeof(T) > in_.size()) throw std::runtime_error("wire: truncated message");
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace efsim::experiment::wire
