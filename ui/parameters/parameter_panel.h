#pragma once
// Everything a user tunes besides the path: planner method and settings, knots, timing, servo
// period, robot. Every change is emitted at once as an edited scenario; the panel shows the core's
// complaint beside the control it is about.

#include <QWidget>
#include <optional>

#include "pipeline/knot_search.h"
#include "scenario/scenario.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace trajlab {

class NumberField;

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  void setScenario(const Scenario& scenario);  // shows it; emits nothing
  // Shows why the scenario cannot be planned, beside the control concerned (or on top).
  void showProblem(const QString& message);
  void clearProblems();
  // The default start/stop α offered when "set start/stop α" is ticked [rad/s²]: the current
  // plan's largest joint acceleration (≤ 0: none planned).
  void setSuggestedAlpha(double alpha);
  // What the deviation knot search found for the shown plan (PreparedScenario::knotSearch; none
  // for other knot modes): the resolved n and the errors at n and n − 1, shown read-only, and the
  // knot count of the path summary. Ignored while it does not answer the scenario's own spec.
  void setKnotSearch(const std::optional<KnotSearch>& search);

  // The controls, for tests and for the main window's shortcuts.
  QComboBox* methodBox() const { return method_; }
  NumberField* segmentsField() const { return segments_; }
  NumberField* sField() const { return s_; }
  NumberField* blendField() const { return blend_; }
  NumberField* blockField() const { return block_; }
  NumberField* alphaField() const { return alpha_; }
  QCheckBox* alphaBox() const { return useAlpha_; }
  QComboBox* knotModeBox() const { return knotMode_; }        // item data: KnotSpec::Mode
  NumberField* toleranceField() const { return tolerance_; }  // deviation tolerance [cm]
  QComboBox* errorKindBox() const { return errorKind_; }      // item data: KnotSpec::ErrorKind
  QLabel* knotSearchLabel() const { return searchInfo_; }     // the resolved n and its errors
  QLabel* pathInfoLabel() const { return pathInfo_; }         // the path summary

 signals:
  void edited(const trajlab::Scenario& scenario, const QString& text, const QString& mergeKey);

 private:
  QWidget* buildPlannerGroup();
  QWidget* buildKnotsGroup();
  QWidget* buildTimingGroup();
  QWidget* buildRobotGroup();
  QWidget* buildPathGroup();
  // Connects a field so that a user change applies `set` to a copy of the scenario and emits it.
  void bind(NumberField* field, const QString& key, const QString& label,
            void (*set)(Scenario&, double));
  void updateEnabled();
  // The search shown, when it answers the scenario's deviation spec (else null).
  const KnotSearch* currentSearch() const;
  void updateKnotSearch();  // the resolved-n line and the path summary

  Scenario scenario_;
  double suggestedAlpha_ = 0;
  QLabel* problem_;
  QComboBox* method_;
  QLabel* methodMessage_;
  QLabel* methodSummary_;
  NumberField* block_;
  NumberField* blend_;
  QCheckBox* useAlpha_;
  NumberField* alpha_;
  QComboBox* knotMode_;
  NumberField* segments_;
  NumberField* s_;
  NumberField* tolerance_;
  QComboBox* errorKind_;
  QLabel* searchInfo_;
  std::optional<KnotSearch> knotSearch_;
  QComboBox* timingMode_;
  NumberField* speed_;
  NumberField* duration_;
  NumberField* segmentTime_;
  NumberField* servo_;
  NumberField* l1_;
  NumberField* l2_;
  QComboBox* elbow_;
  QDoubleSpinBox* limits_[2][2];
  QLabel* pathInfo_;
  NumberField* smoothing_;
};

}  // namespace trajlab
