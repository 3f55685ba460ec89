#include "io/streamed_csv.h"

#include "io/trajectory_file.h"

namespace trajlab {

StreamSummary streamTrajectoryCsv(const Scenario& scenario, std::optional<Method> method,
                                  std::ostream& out, const std::string& target,
                                  StreamOutput output) {
  const Method used = method ? *method : scenario.planner.method;
  const auto check = [&](const Sample& s) { requireFiniteSample(s, used); };
  if (output == StreamOutput::Final) streamPlan(scenario, method, target, check);
  out << kTrajectoryCsvHeader;
  std::string row;
  return streamPlan(scenario, method, target, [&](const Sample& s) {
    check(s);
    row.clear();
    appendCsvRow(row, s);
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  });
}

}  // namespace trajlab
