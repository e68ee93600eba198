// A discrete space that is the product of named factors, indexed with the
// first factor varying fastest (SPEC §1: ego + 4·rival + 16·blk + 32·aggr + 96·los).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace efsim::planner {

struct Factor {
  std::string name;
  std::vector<std::string> values;  // in index order
};

class FactoredSpace {
 public:
  FactoredSpace() = default;
  explicit FactoredSpace(std::vector<Factor> factors);  // throws on an empty factor

  std::size_t size() const { return size_; }
  std::size_t num_factors() const { return factors_.size(); }
  const Factor& factor(std::size_t k) const { return factors_[k]; }
  const std::vector<Factor>& factors() const { return factors_; }

  // tuple[k] is the value index of factor k; throws std::out_of_range if invalid.
  std::size_t index(const std::vector<int>& tuple) const;
  std::vector<int> tuple(std::size_t index) const;
  int value(std::size_t index, std::size_t factor) const;  // one factor of an index
  // "at-before-no-normal-yes": value names joined with '-', in factor order.
  std::string name(std::size_t index) const;

 private:
  std::vector<Factor> factors_;
  std::vector<std::size_t> strides_;
  std::size_t size_ = 0;
};

}  // namespace efsim::planner
