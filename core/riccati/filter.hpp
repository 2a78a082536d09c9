#pragma once
// The filter of Waechter & Biegler's line search (Ipopt's; Nocedal & Wright 15.4): pairs of
// (constraint violation theta, barrier objective phi) that a trial point must improve on in
// at least one of the two. Fixed capacity: no allocation after construction.
#include <algorithm>
#include <vector>

namespace wmr::riccati {

class Filter {
 public:
  explicit Filter(int capacity = 64) : theta_(capacity), phi_(capacity) {}
  void clear() { n_ = 0; }
  // Whether (theta, phi) is dominated by an entry: not acceptable to the filter.
  bool rejects(double theta, double phi) const {
    for (int i = 0; i < n_; ++i)
      if (theta >= theta_[i] && phi >= phi_[i]) return true;
    return false;
  }
  // Adds an entry; when full, the oldest goes (the bound on theta_max still holds).
  void add(double theta, double phi) {
    if (n_ == static_cast<int>(theta_.size())) {
      std::copy(theta_.begin() + 1, theta_.end(), theta_.begin());
      std::copy(phi_.begin() + 1, phi_.end(), phi_.begin());
      --n_;
    }
    theta_[n_] = theta, phi_[n_] = phi;
    ++n_;
  }

 private:
  std::vector<double> theta_, phi_;
  int n_ = 0;
};

}  // namespace wmr::riccati
