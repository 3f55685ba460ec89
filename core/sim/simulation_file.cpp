#include "sim/simulation_file.h"

#include "common/error.h"
#include "common/file_io.h"
#include "io/export_meta.h"
#include "io/finite_values.h"
#include "io/number_text.h"
#include "io/trajectory_file.h"
#include "plan/method_info.h"

namespace trajlab {

namespace {

constexpr const char* kActualColumns[] = {"q1_act", "q2_act", "dq1_act", "dq2_act",
                                          "tau1",   "tau2",   "x_act",   "y_act"};

}  // namespace

std::string simulationCsv(const PlanResult& plan, const SimulationResult& sim) {
  const Method method = plan.settings.method;
  std::string text = kSimulationCsvHeader;
  text.reserve(plan.samples.size() * 300);
  for (size_t k = 0; k < plan.samples.size(); ++k) {
    const TrackedSample& s = sim.samples[k];
    requireFiniteSample(plan.samples[k], method);
    const double actual[] = {s.q[0],      s.q[1],      s.dq[0],   s.dq[1],
                             s.torque[0], s.torque[1], s.tool[0], s.tool[1]};
    for (int c = 0; c < 8; ++c)
      requireFinite(actual[c], methodInfo(method).id, kActualColumns[c], s.t);
    // The plan's row without its newline, then the actual values.
    appendCsvRow(text, plan.samples[k]);
    text.pop_back();
    for (double v : actual) text += "," + exactNumber(v);
    text += '\n';
  }
  return text;
}

void saveSimulation(const std::string& file, const ExportMeta& meta, const PlanResult& plan,
                    const SimulationResult& sim) {
  const std::string ext = fileExtension(file);
  if (ext != ".csv")
    throw Error(file + ": the simulation is written as CSV (.csv), not '" + ext + "'");
  writeFileAtomically(file, metaCsvLines(meta) + simulationCsv(plan, sim));
}

}  // namespace trajlab
