// trajlab-cli plan: plan one method and write the sampled trajectory (.csv or .json).

#include "cli/command.h"
#include "io/trajectory_file.h"
#include "pipeline/plan_result.h"

namespace trajlab::cli {

namespace {

int runPlan(const Args& args, std::ostream& out, std::ostream&) {
  const Scenario scenario = scenarioArgument(args);
  if (!args.has("--out")) throw UsageError("missing --out FILE (.csv or .json)");
  const PreparedScenario prepared = prepare(scenario);
  std::optional<Method> method;
  if (args.has("--method")) method = methodFromId(args.value("--method"));
  const PlanResult result = planMethod(prepared, method);
  saveTrajectory(args.value("--out"), prepared, result);
  out << args.value("--out") << ": " << result.samples.size() << " samples, "
      << result.trajectory.pieces().size() << " pieces of "
      << methodInfo(result.settings.method).name << "\n";
  return kOk;
}

}  // namespace

Command planCommand() {
  return {"plan", "plan one method and write the sampled trajectory",
          "usage: trajlab-cli plan SCENARIO [--method ID] --out FILE [--set key.path=value]...\n\n"
          "Plans SCENARIO with its own method (or ID) and writes the trajectory:\n"
          "  FILE.csv   header t,q1,q2,dq1,dq2,ddq1,ddq2,x,y; one row per servo sample; SI units;\n"
          "             full double precision\n"
          "  FILE.json  the knots, the pieces (t0, duration, coefficients of τ^k per joint) and\n"
          "             the samples\n"
          "The file is written atomically. Method ids: trajlab-cli compare --help.\n",
          {{"--method", "--out"}, {}},
          runPlan};
}

}  // namespace trajlab::cli
