#include "explain/explanation_html.h"

#include <QObject>

#include "explain/math_html.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "shared/palette.h"
#include "teach/method_explanation.h"

namespace trajlab {

namespace {

QString escaped(const std::string& text) {
  return QString::fromStdString(text).toHtmlEscaped();
}

QString heading(const QString& text) {
  return "<h3>" + text + "</h3>";
}

// Prose of the explanation, its formulas typeset (math_html.h).
QString prose(const std::string& text) {
  return QString::fromStdString(proseHtml(parseProse(text)));
}

QString paragraph(const std::string& text) {
  return "<p>" + prose(text) + "</p>";
}

QString list(const std::vector<std::string>& items) {
  QString html = "<ul>";
  for (const std::string& item : items) html += "<li>" + prose(item) + "</li>";
  return html + "</ul>";
}

// An equation: its name, then the typeset formula, shaded.
QString equation(const Equation& eq) {
  return "<p><b>" + prose(eq.name) + "</b></p>" +
         QString::fromStdString(equationHtml(parseEquation(eq.text), "#f1f3f6"));
}

}  // namespace

QString explanationHtml(const PlannerSettings& settings) {
  const MethodInfo& info = methodInfo(settings.method);
  const MethodExplanation& e = explain(settings.method);
  QString html =
      QString("<h2 style=\"color: %1\">%2</h2>")
          .arg(methodColor(settings.method).darker(130).name(), escaped(methodLabel(settings)));
  html +=
      QString("<p style=\"color: #666\">%1%2</p>")
          .arg(QString::fromUtf8(info.id.data(), static_cast<int>(info.id.size())),
               info.inPaper ? QString() : QObject::tr(" — TrajLab's extension, not in the paper"));
  html += "<p><b>" + prose(e.summary) + "</b></p>";
  html += heading(QObject::tr("Segments")) + list(e.segments);
  html += heading(QObject::tr("Boundary conditions")) + paragraph(e.boundaryConditions);
  html += heading(QObject::tr("Continuity")) + paragraph(e.continuity);
  html += heading(QObject::tr("Look-ahead")) + paragraph(e.lookaheadWhy);
  html += heading(QObject::tr("Equations"));
  for (const Equation& eq : e.equations) html += equation(eq);
  html += heading(QObject::tr("The paper's misprints"));
  html += e.misprints.empty() ? "<p>" + QObject::tr("None concern this method.") + "</p>"
                              : list(e.misprints);
  html += heading(QObject::tr("Table 2")) + paragraph(e.paperFinding);
  return html;
}

}  // namespace trajlab
