#pragma once
// The trajectory CSV written while the stream is planned (trajlab-cli plan --stream): the rows of
// trajectoryCsv, one per servo sample as it comes out of streamPlan.

#include <optional>
#include <ostream>
#include <string>

#include "pipeline/stream_plan.h"

namespace trajlab {

// What happens to a stream's output when something is refused after the first row.
enum class StreamOutput {
  Withdrawable,  // a file written atomically: a refusal midway leaves nothing behind
  Final,         // standard output: the whole stream is first planned and checked without
                 // writing, so that every refusal comes before the first byte
};

// streamPlan writing the trajectory CSV (exactly trajectoryCsv's text) to `out` row by row, each
// sample checked finite (requireFiniteSample) before it is written.
StreamSummary streamTrajectoryCsv(const Scenario& scenario, std::optional<Method> method,
                                  std::ostream& out, const std::string& target,
                                  StreamOutput output);

}  // namespace trajlab
