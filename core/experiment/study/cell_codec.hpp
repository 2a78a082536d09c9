#pragma once
// A study cell's result as one line of text and back, exactly: every double as a hexadecimal
// float, so that a cell run on another process or read from a journal gives the same digits
// in every output as one run here (point_pool.hpp, journal.hpp).
#include <string>

#include "core/experiment/study/study.hpp"

namespace wmr::study {

std::string encodeCell(const CellResult& r);
// `r` has its index, column and row set; the lanes' designs and (17) are the cell's
// (`c.designs()`, `c.cell(r.index)`), which the line does not carry. Throws StudyError for a
// line that is not a cell's.
void decodeCell(const StudyConfig& c, const std::string& line, CellResult& r);

// The pieces both codecs share: doubles as "%a", read back by strtod.
void putNumber(std::string& out, double v);
double takeNumber(const char*& at);
long takeInteger(const char*& at);

}  // namespace wmr::study
