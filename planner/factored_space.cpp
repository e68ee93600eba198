// FactoredSpace: mixed-radix indexing of a product of named factors, first
// factor fastest (SPEC §1).
#include "planner/factored_space.h"

#include <stdexcept>

namespace efsim::planner {

FactoredSpace::FactoredSpace(std::vector<Factor> factors) : factors_(std::move(factors)) {
  size_ = 1;
  strides_.reserve(factors_.size());
  for (const Factor& f : factors_) {
    if (f.values.empty()) throw std::invalid_argument("factor '" + f.name + "' has no values");
    strides_.push_back(size_);
    size_ *= f.values.size();
  }
  if (factors_.empty()) size_ = 0;
}

std::size_t FactoredSpace::index(const std::vector<int>& tuple) const {
  if (tuple.size() != factors_.size())
    throw std::out_of_range("tuple has " + std::to_string(tuple.size()) + " values, want " +
                            std::to_string(factors_.size()));
  std::size_t idx = 0;
  for (std::size_t k = 0; k < factors_.size(); ++k) {
    const int v = tuple[k];
    if (v < 0 || static_cast<std::size_t>(v) >= factors_[k].values.size())
      throw std::out_of_range("factor '" + factors_[k].name + "': value index " +
                              std::to_string(v) + " out of range");
    idx += strides_[k] * static_cast<std::size_t>(v);
  }
  return idx;
}

std::vector<int> FactoredSpace::tuple(std::size_t index) const {
  if (index >= size_) throw std::out_of_range("index " + std::to_string(index) + " out of range");
  std::vector<int> t(factors_.size());
  for (std::size_t k = 0; k < factors_.size(); ++k) {
    t[k] = static_cast<int>(index % factors_[k].values.size());
    index /= factors_[k].values.size();
  }
  return t;
}

int FactoredSpace::value(std::size_t index, std::size_t factor) const {
  if (index >= size_) throw std::out_of_range("index " + std::to_string(index) + " out of range");
  if (factor >= factors_.size())
    throw std::out_of_range("factor " + std::to_string(factor) + " out of range");
  return static_cast<int>((index / strides_[factor]) % factors_[factor].values.size());
}

std::string FactoredSpace::name(std::size_t index) const {
  const std::vector<int> t = tuple(index);
  std::string out;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k) out += '-';
    out += factors_[k].values[static_cast<std::size_t>(t[k])];
  }
  return out;
}

}  // namespace efsim::planner
