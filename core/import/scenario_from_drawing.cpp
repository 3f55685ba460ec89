#include "import/scenario_from_drawing.h"

#include <algorithm>

#include "common/error.h"
#include "common/message_text.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab {

namespace {

// The sub-path as a path: a polyline of its piece ends when it has no arc.
PathSpec pathOf(const SubPath& sub) {
  PathSpec path;
  const bool lines = std::all_of(sub.pieces.begin(), sub.pieces.end(), [](const PathPiece& p) {
    return p.kind == PathPiece::Kind::Line;
  });
  if (lines) {
    path.type = PathSpec::Type::Polyline;
    path.points.reserve(sub.pieces.size() + 1);
    path.points.push_back(sub.start);
    for (const PathPiece& piece : sub.pieces) path.points.push_back(piece.end);
  } else {
    path.type = PathSpec::Type::Compound;
    path.start = sub.start;
    path.pieces = sub.pieces;
  }
  return path;
}

}  // namespace

std::string drawingSummary(const Drawing& drawing) {
  std::string text;
  for (std::size_t i = 0; i < drawing.paths.size(); ++i) {
    const SubPath& sub = drawing.paths[i];
    const auto arcs = std::count_if(sub.pieces.begin(), sub.pieces.end(), [](const PathPiece& p) {
      return p.kind == PathPiece::Kind::Arc;
    });
    text += (i ? "\n" : "") + std::to_string(i + 1) + ": " + sub.where + ", from (" +
            fmt(sub.start.x()) + ", " + fmt(sub.start.y()) + ") m, " + fmt(subPathLength(sub)) +
            " m long, " + std::to_string(sub.pieces.size()) + " piece" +
            (sub.pieces.size() == 1 ? "" : "s") + " (" + std::to_string(arcs) + " arc" +
            (arcs == 1 ? "" : "s") + ")" + (sub.times.empty() ? "" : ", with times");
  }
  return text;
}

Scenario scenarioFromDrawing(const Drawing& drawing, const DrawingImport& request,
                             const Scenario& base) {
  const int count = static_cast<int>(drawing.paths.size());
  if (request.path < 0 || request.path > count)
    throw Error("--path " + std::to_string(request.path) + ": " + printable(request.source, 200) +
                " holds " + std::to_string(count) + " sub-path" + (count == 1 ? "" : "s") +
                " (choose 1 to " + std::to_string(count) + "):\n" + drawingSummary(drawing));
  const int k = std::max(request.path, 1);
  const SubPath& sub = drawing.paths[static_cast<std::size_t>(k - 1)];

  Scenario s = base;
  s.name =
      "Imported from " + printable(request.source, 200) +
      (count > 1 ? " (sub-path " + std::to_string(k) + " of " + std::to_string(count) + ")" : "");
  s.viewJson.clear();  // the base's view shows the base's path
  s.path = pathOf(sub);
  // Timing: taught times at the vertices, or a constant speed (asked for, else the file's feed).
  if (!sub.times.empty()) {
    s.knots.mode = KnotSpec::Mode::Vertices;
    s.timing.mode = TimingSpec::Mode::Taught;
    s.timing.times = sub.times;
  } else {
    s.timing.times.clear();
    if (s.timing.mode == TimingSpec::Mode::Taught) s.timing.mode = TimingSpec::Mode::Speed;
  }
  const double speed = request.speed > 0 ? request.speed : sub.times.empty() ? drawing.speed : 0;
  if (speed > 0) {
    s.timing.mode = TimingSpec::Mode::Speed;
    s.timing.speed = speed;
  }

  // The checks `validate` makes: the scenario's, then planning's.
  std::vector<std::string> problems = checkScenario(s);
  if (problems.empty()) problems = planningProblems(s);
  if (!problems.empty()) {
    const std::string where = printable(request.source, 200) + ", sub-path " + std::to_string(k) +
                              " (" + sub.where + "): ";
    for (std::string& problem : problems) problem = where + problem;
    throw ScenarioError(problems);
  }
  return s;
}

}  // namespace trajlab
