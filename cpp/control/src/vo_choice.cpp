// The choice: every sample's penalty, the lazy best-first order of the samples by penalty and
// the search for the first admissible one in it.
#include <cstddef>

#include "vofleet/vo_planner.hpp"

namespace vofleet {

bool VoPlanner::next_bucket() {
  const auto buckets = static_cast<std::size_t>(bucket_count_);
  while (next_bucket_ < buckets) {
    const std::size_t b = next_bucket_++;
    const int lo = bucket_start_[b], hi = bucket_start_[b + 1];
    if (lo == hi) continue;
    // Insertion sort by penalty: the bucket holds its samples in index order and the sort is
    // stable, so ties keep the lower index first, as a full sort by (penalty, index) would.
    for (int i = lo + 1; i < hi; ++i) {
      const int item = bucket_items_[static_cast<std::size_t>(i)];
      const double key = penalty_[item];
      int k = i - 1;
      while (k >= lo && penalty_[bucket_items_[static_cast<std::size_t>(k)]] > key) {
        bucket_items_[static_cast<std::size_t>(k + 1)] = bucket_items_[static_cast<std::size_t>(k)];
        --k;
      }
      bucket_items_[static_cast<std::size_t>(k + 1)] = item;
    }
    order_.insert(order_.end(), bucket_items_.begin() + lo, bucket_items_.begin() + hi);
    return true;
  }
  return false;
}

}  // namespace vofleet
