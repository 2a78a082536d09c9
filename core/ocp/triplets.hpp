#pragma once
// A sparse matrix's pattern and its values from one function. The function that evaluates
// a Jacobian or a Hessian emits (row, column, value) in a fixed order; run once into a
// pattern sink it records the positions, and at every evaluation into a values sink it
// writes the values in order and checks each position against the pattern. Pattern and
// values cannot drift apart: a function whose order changed with the point fails at once.
#include <vector>

namespace wmr {

class TripletSink {
 public:
  // Records positions into rows/cols (cleared first).
  static TripletSink pattern(std::vector<int>& rows, std::vector<int>& cols);
  // Writes `size` values into `out`, checking each entry's position against rows/cols.
  static TripletSink values(const std::vector<int>& rows, const std::vector<int>& cols,
                            double* out, int size);

  void add(int row, int col, double value) {
    if (rowsOut_) {
      rowsOut_->push_back(row), colsOut_->push_back(col);
    } else if (n_ < size_ && (*rowsIn_)[n_] == row && (*colsIn_)[n_] == col) {
      out_[n_] = value;
    } else {
      mismatch_ = true;
    }
    ++n_;
  }
  // Values: every entry matched its position and the count matched the pattern.
  bool ok() const { return !mismatch_ && (rowsOut_ || n_ == size_); }
  int count() const { return n_; }

 private:
  TripletSink() = default;
  std::vector<int>* rowsOut_ = nullptr;
  std::vector<int>* colsOut_ = nullptr;
  const std::vector<int>* rowsIn_ = nullptr;
  const std::vector<int>* colsIn_ = nullptr;
  double* out_ = nullptr;
  int size_ = 0;
  int n_ = 0;
  bool mismatch_ = false;
};

}  // namespace wmr
