// trajlab-cli explain: every method in plain words (core/teach), as text or JSON.

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "plan/method_info.h"
#include "teach/math_markup.h"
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

// Prose and equations of the explanation as plain Unicode (θᵢ₋₁, a/b, cases after a brace).
std::string plain(const std::string& prose) {
  return plainText(parseProse(prose));
}

std::vector<std::string> plain(const std::vector<std::string>& prose) {
  std::vector<std::string> out;
  for (const std::string& p : prose) out.push_back(plain(p));
  return out;
}

std::string plainEquation(const Equation& eq) {
  return plainText(parseEquation(eq.text));
}

nlohmann::ordered_json explanationJson(const MethodInfo& info, const MethodExplanation& e) {
  nlohmann::ordered_json equations = nlohmann::ordered_json::array();
  for (const Equation& eq : e.equations)
    equations.push_back({{"name", plain(eq.name)}, {"text", plainEquation(eq)}});
  return {{"id", std::string(info.id)},
          {"name", std::string(info.name)},
          {"in_paper", info.inPaper},
          {"summary", plain(e.summary)},
          {"segments", plain(e.segments)},
          {"boundary_conditions", plain(e.boundaryConditions)},
          {"continuity", plain(e.continuity)},
          {"lookahead_knots", e.lookaheadKnots},
          {"lookahead_why", plain(e.lookaheadWhy)},
          {"equations", equations},
          {"misprints", plain(e.misprints)},
          {"paper_finding", plain(e.paperFinding)}};
}

void printExplanation(const MethodInfo& info, const MethodExplanation& e, std::ostream& out) {
  out << info.name << " (" << info.id << ")" << (info.inPaper ? "" : " — TrajLab's extension")
      << "\n\n"
      << plain(e.summary) << "\n\nSegments:\n";
  for (const std::string& s : e.segments) out << "  - " << plain(s) << "\n";
  out << "\nBoundary conditions:\n" << indented(plain(e.boundaryConditions), "  ") << "\n";
  out << "\nContinuity:\n" << indented(plain(e.continuity), "  ") << "\n";
  out << "\nLook-ahead: " << plain(e.lookaheadWhy) << "\n\nEquations:\n";
  for (const Equation& eq : e.equations)
    out << "  " << plain(eq.name) << ":\n" << indented(plainEquation(eq), "      ") << "\n";
  out << "\nThe paper's misprints:\n";
  if (e.misprints.empty()) out << "  (none concern this method)\n";
  for (const std::string& m : e.misprints) out << "  - " << plain(m) << "\n";
  out << "\nTable 2:\n" << indented(plain(e.paperFinding), "  ") << "\n";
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
        out << info.id << std::string(width + 2 - info.id.size(), ' ') << plain(e.summary) << "\n";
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
          "Formulas are plain Unicode: θᵢ₋₁ where Unicode has the sub/superscript, else t_b;\n"
          "fractions as a/b; cases one row a line after a brace.\n"
          "--json prints the same fields as JSON.\n",
          {{}, {"--json"}},
          runExplain};
}

}  // namespace trajlab::cli
