// A weight that exists only in test builds, added the way docs/architecture.md ("Adding a
// weight") says: one row in the table of parameters. Linked into test_parameters and into
// the test build's second CLI (wmr-nmpc-cli-extended, with tests/terminal_penalty.cpp), it must reach the scenario files,
// the log, the flags, the studies and the Controller panel with no other edit.
#include "core/settings/parameter.hpp"

namespace {

const wmr::settings::Parameter& kNewWeight = wmr::settings::registerParameter({
    .name = "q_test",
    .section = wmr::settings::Section::Controller,
    .range = wmr::limits::kWeight,
    .help = "a test build's extra weight of the stage cost",
    .initial = 1.0,
});

}  // namespace

namespace wmr::test {
const settings::Parameter& newWeight() { return kNewWeight; }
}  // namespace wmr::test
