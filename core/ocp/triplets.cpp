#include "core/ocp/triplets.hpp"

namespace wmr {

TripletSink TripletSink::pattern(std::vector<int>& rows, std::vector<int>& cols) {
  rows.clear();
  cols.clear();
  TripletSink s;
  s.rowsOut_ = &rows;
  s.colsOut_ = &cols;
  return s;
}

TripletSink TripletSink::values(const std::vector<int>& rows, const std::vector<int>& cols,
                                double* out, int size) {
  TripletSink s;
  s.rowsIn_ = &rows;
  s.colsIn_ = &cols;
  s.out_ = out;
  s.size_ = size;
  return s;
}

}  // namespace wmr
