#pragma once
// The cheapest candidates of a row, for the lazy allocator (internal to allocation/).

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace rbso::allocation_detail {

// Up to this many of ~1,000 pairs are chosen through a heap of the least seen (a pair rarely beats
// its top, so the branch is predicted): 1.2-6.7 us against 7.8-8.8 us for nth_element, which wins
// from about 48 on (uniform values, 1,000 pairs).
constexpr std::size_t kHeapMost = 32;

// The k <= kHeapMost least of the (value, column) pairs offered, in order when sorted().
class LeastPairs {
 public:
  explicit LeastPairs(std::size_t k) : k_(std::min(k, kHeapMost)) {}
  void offer(const std::pair<double, int>& p) {
    if (size_ < k_) {
      heap_[size_++] = p;
      if (size_ == k_) std::make_heap(heap_.begin(), end());  // the greatest of the least on top
    } else if (k_ > 0 && p < heap_.front()) {
      std::pop_heap(heap_.begin(), end());
      heap_[size_ - 1] = p;
      std::push_heap(heap_.begin(), end());
    }
  }
  // Whether a pair of this value could still be taken, when its column exceeds every offered one.
  bool takes(double value) const { return size_ < k_ || value < heap_.front().first; }
  std::size_t size() const { return size_; }
  const std::pair<double, int>* sorted() {
    std::sort(heap_.begin(), end());
    return heap_.data();
  }

 private:
  std::array<std::pair<double, int>, kHeapMost>::iterator end() {
    return heap_.begin() + static_cast<std::ptrdiff_t>(size_);
  }
  std::size_t k_;
  std::size_t size_ = 0;
  std::array<std::pair<double, int>, kHeapMost> heap_;
};

// Puts the `k` least (value, column) pairs first, in order (distinct columns: a total order), and
// returns how many that is (k, or fewer when there are fewer pairs); what follows them is
// unspecified.
inline std::size_t leastFirst(std::vector<std::pair<double, int>>& pairs, std::size_t k) {
  k = std::min(k, pairs.size());
  const auto last = pairs.begin() + static_cast<std::ptrdiff_t>(k);
  if (k <= kHeapMost && k < pairs.size()) {
    LeastPairs least(k);
    for (const auto& p : pairs) least.offer(p);
    const std::pair<double, int>* sorted = least.sorted();
    std::copy(sorted, sorted + k, pairs.begin());
    return k;
  }
  if (k < pairs.size()) std::nth_element(pairs.begin(), last, pairs.end());
  std::sort(pairs.begin(), last);
  return k;
}

// Appends to `out` the columns of the `k` least (values[c], c), in order, among the columns
// c < n that keep(c) accepts: leastFirst() on those pairs, without building them where k <=
// kHeapMost (the columns come in ascending order, so a value no less than the heap's top is
// passed over before keep() is asked). `scratch` holds the pairs otherwise.
template <class Keep>
void appendLeastColumns(const double* values, int n, std::size_t k, const Keep& keep,
                        std::vector<std::pair<double, int>>& scratch, std::vector<int>& out) {
  if (k == 0) return;
  if (k <= kHeapMost) {
    LeastPairs least(k);
    for (int c = 0; c < n; ++c) {
      if (least.takes(values[c]) && keep(c)) least.offer({values[c], c});
    }
    const std::pair<double, int>* sorted = least.sorted();
    for (std::size_t i = 0; i < least.size(); ++i) out.push_back(sorted[i].second);
    return;
  }
  scratch.clear();
  for (int c = 0; c < n; ++c) {
    if (keep(c)) scratch.emplace_back(values[c], c);
  }
  const std::size_t m = leastFirst(scratch, k);
  for (std::size_t i = 0; i < m; ++i) out.push_back(scratch[i].second);
}

}  // namespace rbso::allocation_detail
