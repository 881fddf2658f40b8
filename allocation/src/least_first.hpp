#pragma once
// The cheapest candidates of a row, for the lazy allocator (internal to allocation/).

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace rbso::allocation_detail {

// Puts the `k` least (value, column) pairs first, in order (distinct columns: a total order), and
// returns how many that is (k, or fewer when there are fewer pairs); what follows them is
// unspecified. Up to 32 of ~1,000 pairs, through a heap of the least seen (a pair rarely beats its
// top, so the branch is predicted): 1.2-6.7 us against 7.8-8.8 us for nth_element, which wins
// from about 48 on (uniform values, 1,000 pairs).
inline std::size_t leastFirst(std::vector<std::pair<double, int>>& pairs, std::size_t k) {
  k = std::min(k, pairs.size());
  const auto last = pairs.begin() + static_cast<std::ptrdiff_t>(k);
  constexpr std::size_t kHeapMost = 32;
  if (k > 0 && k <= kHeapMost && k < pairs.size()) {
    std::array<std::pair<double, int>, kHeapMost> heap;
    std::copy(pairs.begin(), last, heap.begin());
    const auto end = heap.begin() + static_cast<std::ptrdiff_t>(k);
    std::make_heap(heap.begin(), end);  // the greatest of the k least so far on top
    for (auto it = last; it != pairs.end(); ++it) {
      if (*it < heap.front()) {
        std::pop_heap(heap.begin(), end);
        *(end - 1) = *it;
        std::push_heap(heap.begin(), end);
      }
    }
    std::copy(heap.begin(), end, pairs.begin());
  } else if (k < pairs.size()) {
    std::nth_element(pairs.begin(), last, pairs.end());
  }
  std::sort(pairs.begin(), last);
  return k;
}

}  // namespace rbso::allocation_detail
