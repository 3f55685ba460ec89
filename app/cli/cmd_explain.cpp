// trajlab-cli explain: every method in plain words (core/teach), as text or JSON.

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "plan/method_info.h"
#include "teach/method_explanation.h"

namespace trajlab::cli {

namespace {

// `text` with every line indented by `indent`.
std::string indented(const std::string& text, const std::string& indent) {
  std::string out = indent;
  for (char c : text) {
    out += c;
    if (c == '\n') out += indent;
  }
  return out;
}

nlohmann::ordered_json explanationJson(const MethodInfo& info, const MethodExplanation& e) {
  nlohmann::ordered_json equations = nlohmann::ordered_json::array();
  for (const Equation& eq : e.equations)
    equations.push_back({{"name", eq.name}, {"text", eq.text}});
  return {{"id", std::string(info.id)},      {"name", std::string(info.name)},
          {"in_paper", info.inPaper},        {"summary", e.summary},
          {"segments", e.segments},          {"boundary_conditions", e.boundaryConditions},
          {"continuity", e.continuity},      {"lookahead_knots", e.lookaheadKnots},
          {"lookahead_why", e.lookaheadWhy}, {"equations", equations},
          {"misprints", e.misprints},        {"paper_finding", e.paperFinding}};
}

void printExplanation(const MethodInfo& info, const MethodExplanation& e, std::ostream& out) {
  out << info.name << " (" << info.id << ")" << (info.inPaper ? "" : " — TrajLab's extension")
      << "\n\n"
      << e.summary << "\n\nSegments:\n";
  for (const std::string& s : e.segments) out << "  - " << s << "\n";
  out << "\nBoundary conditions:\n" << indented(e.boundaryConditions, "  ") << "\n";
  out << "\nContinuity:\n" << indented(e.continuity, "  ") << "\n";
  out << "\nLook-ahead: " << e.lookaheadWhy << "\n\nEquations:\n";
  for (const Equation& eq : e.equations)
    out << "  " << eq.name << ":\n" << indented(eq.text, "      ") << "\n";
  out << "\nThe paper's misprints:\n";
  if (e.misprints.empty()) out << "  (none concern this method)\n";
  for (const std::string& m : e.misprints) out << "  - " << m << "\n";
  out << "\nTable 2:\n" << indented(e.paperFinding, "  ") << "\n";
}

int runExplain(const Args& args, std::ostream& out, std::ostream&) {
  if (args.positional.size() > 1) throw UsageError("unexpected argument " + args.positional[1]);
  const bool json = args.has("--json");
  if (args.positional.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    size_t width = 0;
    for (const MethodInfo& info : allMethods()) width = std::max(width, info.id.size());
    for (const MethodInfo& info : allMethods()) {
      const MethodExplanation& e = explain(info.method);
      if (json)
        list.push_back(explanationJson(info, e));
      else
        out << info.id << std::string(width + 2 - info.id.size(), ' ') << e.summary << "\n";
    }
    if (json)
      out << nlohmann::ordered_json{{"methods", list}}.dump(2) << "\n";
    else
      out << "\n'trajlab-cli explain METHOD_ID' explains one method.\n";
    return kOk;
  }
  const MethodInfo& info = methodInfo(methodFromId(args.positional[0]));
  const MethodExplanation& e = explain(info.method);
  if (json)
    out << explanationJson(info, e).dump(2) << "\n";
  else
    printExplanation(info, e, out);
  return kOk;
}

}  // namespace

Command explainCommand() {
  return {"explain",
          "every planning method in plain words: pieces, continuity, look-ahead, equations",
          "usage: trajlab-cli explain [METHOD_ID] [--json]\n\n"
          "Without METHOD_ID: one line for every method. With it: the method's pieces, boundary\n"
          "conditions, continuity, look-ahead (the planner's own), the corrected equations, the\n"
          "paper's misprints that concern it and what the paper's Table 2 shows for it.\n"
          "--json prints the same fields as JSON.\n",
          {{}, {"--json"}},
          runExplain};
}

}  // namespace trajlab::cli
