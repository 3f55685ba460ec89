#include "parameters/parameter_panel.h"
#include "shared/method_text.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include "common/limits.h"
#include "parameters/number_field.h"
#include "path/path.h"
#include "plan/method_info.h"
#include "project/commands.h"
#include "shared/display_units.h"

namespace trajlab {

namespace {

// Display units of the panel: cm, deg, ms (SI inside).
constexpr double kCm = 100.0;
constexpr double kMs = 1000.0;

QLabel* messageLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setStyleSheet("color: #b00020;");
  label->hide();
  return label;
}

QString pathKindName(PathSpec::Type type) {
  switch (type) {
    case PathSpec::Type::Arc:
      return QObject::tr("Arc");
    case PathSpec::Type::Freehand:
      return QObject::tr("Freehand");
    case PathSpec::Type::Compound:
      return QObject::tr("Lines and arcs");
    case PathSpec::Type::Polyline:
      break;
  }
  return QObject::tr("Polyline");
}

}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent), problem_(messageLabel(this)) {
  problem_->setStyleSheet(
      "color: #b00020; background: #fdecee; border: 1px solid #e8a0a8; border-radius: 3px; "
      "padding: 4px;");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(buildPlannerGroup());
  layout->addWidget(buildKnotsGroup());
  layout->addWidget(buildTimingGroup());
  layout->addWidget(buildRobotGroup());
  layout->addWidget(buildPathGroup());
  layout->addWidget(problem_);  // last, so that it pushes no control down when it appears
  layout->addStretch(1);
  setScenario(scenario_);
}

// --- Groups ---

QWidget* ParameterPanel::buildPlannerGroup() {
  auto* box = new QGroupBox(tr("Planner"), this);
  auto* form = new QFormLayout(box);
  method_ = new QComboBox(box);
  method_->setToolTip(
      tr("Planning method, in the paper's notation (Ctrl+1 … Ctrl+9 pick the first nine)"));
  // The paper's methods first, then the extensions under a separator.
  bool extensions = false;
  for (const MethodInfo& info : allMethods()) {
    if (!info.inPaper && !extensions) {
      method_->insertSeparator(method_->count());
      extensions = true;
    }
    method_->addItem(methodName(info.method), static_cast<int>(info.method));
    method_->setItemData(method_->count() - 1,
                         tr("%1 — %2\nneeds at least %3 knot segment(s)%4")
                             .arg(methodId(info.method), methodSummary(info.method))
                             .arg(info.minSegments)
                             .arg(info.inPaper ? QString() : tr("\n(beyond the paper)")),
                         Qt::ToolTipRole);
  }
  methodMessage_ = messageLabel(box);
  // Reserved: two lines, shown or not, so that the controls below do not jump.
  methodMessage_->setMinimumHeight(2 * methodMessage_->fontMetrics().lineSpacing());
  methodMessage_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  methodMessage_->show();
  methodSummary_ = new QLabel(box);
  methodSummary_->setWordWrap(true);
  methodSummary_->setStyleSheet("color: palette(mid);");
  connect(method_, &QComboBox::activated, this, [this](int index) {
    Scenario s = scenario_;
    s.planner.method = static_cast<Method>(method_->itemData(index).toInt());
    emit edited(s, tr("Method %1").arg(method_->itemText(index)), {});
  });

  block_ = new NumberField(tr("m"), 1, limits::kMaxStoredSegments, 0, QString(), box);
  block_->setSliderRange(1, 32);
  block_->setToolTip(
      tr("Block size m of the spline-block method: m = 2 is 3-3…3, m = n the global spline"));
  bind(block_, "block", tr("block size"),
       [](Scenario& s, double v) { s.planner.blockSize = static_cast<int>(v); });
  blend_ = new NumberField(tr("tb/tf"), 0.001, 0.5, 3, QString(), box);  // the core: (0, 0.5]
  blend_->setSliderRange(0.01, 0.5);
  blend_->setToolTip(tr("Blend ratio r = tb/tf of the LSPB segments (BBPB is r = 0.5)"));
  bind(blend_, "blend", tr("blend ratio"), [](Scenario& s, double v) { s.planner.blendRatio = v; });

  useAlpha_ = new QCheckBox(tr("set start/stop α"), box);
  useAlpha_->setToolTip(tr(
      "Mixed LSPB methods: choose the blend time from a start/stop acceleration α instead of r"));
  alpha_ = new NumberField(tr("α"), 0.1, radToDeg(limits::kMaxAlpha), 1, tr(" °/s²"), box);
  alpha_->setSliderRange(10, 100000, true);
  alpha_->setToolTip(tr("Start/stop acceleration α of the LSPB end segments"));
  bind(alpha_, "alpha", tr("α"), [](Scenario& s, double v) { s.planner.alpha = degToRad(v); });
  connect(useAlpha_, &QCheckBox::toggled, this, [this](bool on) {
    Scenario s = scenario_;
    // The default: the largest acceleration of the current plan, which its blends reach, so that
    // the start/stop blends can be planned with it (a smaller α may need blends over tf/2).
    if (on)
      s.planner.alpha = suggestedAlpha_ > 0 ? suggestedAlpha_ : degToRad(alpha_->value());
    else
      s.planner.alpha.reset();
    emit edited(s, on ? tr("Use start/stop α") : tr("Blend time from r"), {});
  });

  form->addRow(tr("Method"), method_);
  form->addRow(QString(), methodSummary_);
  form->addRow(QString(), methodMessage_);
  form->addRow(tr("Block size m"), block_);
  form->addRow(tr("Blend tb/tf"), blend_);
  form->addRow(useAlpha_);
  form->addRow(tr("α"), alpha_);
  return box;
}

QWidget* ParameterPanel::buildKnotsGroup() {
  auto* box = new QGroupBox(tr("Knots"), this);
  auto* form = new QFormLayout(box);
  knotMode_ = new QComboBox(box);
  knotMode_->addItem(tr("n segments, ends ÷ s"), static_cast<int>(KnotSpec::Mode::Segments));
  knotMode_->addItem(tr("at path vertices"), static_cast<int>(KnotSpec::Mode::Vertices));
  knotMode_->addItem(tr("for an accuracy (deviation)"),
                     static_cast<int>(KnotSpec::Mode::Deviation));
  knotMode_->setToolTip(
      tr("Knots evenly along the path with the two end segments s times shorter, "
         "one knot at every vertex of a polyline (taught points), "
         "or the fewest such segments that keep the method's path error within a tolerance"));
  // Each mode keeps its own values (n; the tolerance and error kind): only the mode changes.
  connect(knotMode_, &QComboBox::activated, this, [this](int index) {
    Scenario s = scenario_;
    s.knots.mode = static_cast<KnotSpec::Mode>(knotMode_->itemData(index).toInt());
    emit edited(s, tr("Knots %1").arg(knotMode_->itemText(index)), {});
  });
  segments_ = new NumberField(tr("n"), 1, limits::kMaxStoredSegments, 0, QString(), box);
  segments_->setSliderRange(1, limits::kMaxStoredSegments, true);
  segments_->setToolTip(
      tr("Number of knot segments n (n + 1 knots P0 … Pn; the paper's example has 8)"));
  bind(segments_, "segments", tr("n"),
       [](Scenario& s, double v) { s.knots.segments = static_cast<int>(v); });
  s_ = new NumberField(tr("s"), 1, limits::kMaxEndFactor, 2, QString(), box);
  s_->setSliderRange(1, 10);
  s_->setToolTip(
      tr("End-segment factor s ≥ 1: the first and last segments are s times shorter "
         "than the interior ones (the paper's example: 2.97)"));
  bind(s_, "s", tr("s"), [](Scenario& s, double v) { s.knots.s = v; });
  // The deviation spec: the file's tolerance_cm is in cm, the panel's length unit.
  tolerance_ = new NumberField(tr("tolerance"), 0.0001, limits::kMaxToleranceCm, 4, tr(" cm"), box);
  tolerance_->setSliderRange(0.001, 10, true);
  tolerance_->setToolTip(
      tr("The largest Cartesian path error the scenario's own method may make: "
         "n is the fewest segments that keep within it"));
  bind(tolerance_, "tolerance", tr("tolerance"),
       [](Scenario& s, double v) { s.knots.toleranceCm = v; });
  errorKind_ = new QComboBox(box);
  errorKind_->addItem(tr("time-synchronous"),
                      static_cast<int>(KnotSpec::ErrorKind::TimeSynchronous));
  errorKind_->addItem(tr("geometric"), static_cast<int>(KnotSpec::ErrorKind::Geometric));
  errorKind_->setToolTip(
      tr("Which path error the tolerance bounds: from the desired point at the same time "
         "(time-synchronous) or from the nearest point of the path (geometric)"));
  connect(errorKind_, &QComboBox::activated, this, [this](int index) {
    Scenario s = scenario_;
    s.knots.error = static_cast<KnotSpec::ErrorKind>(errorKind_->itemData(index).toInt());
    emit edited(s, tr("Knot error %1").arg(errorKind_->itemText(index)), {});
  });
  searchInfo_ = new QLabel(box);
  searchInfo_->setWordWrap(true);
  searchInfo_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  searchInfo_->setToolTip(tr("What the knot search found for the shown plan (read-only)"));
  form->addRow(tr("Placement"), knotMode_);
  form->addRow(tr("Segments n"), segments_);
  form->addRow(tr("End factor s"), s_);
  form->addRow(tr("Tolerance"), tolerance_);
  form->addRow(tr("Error"), errorKind_);
  form->addRow(tr("Found"), searchInfo_);
  return box;
}

QWidget* ParameterPanel::buildTimingGroup() {
  auto* box = new QGroupBox(tr("Timing"), this);
  auto* form = new QFormLayout(box);
  timingMode_ = new QComboBox(box);
  timingMode_->addItems(
      {tr("constant speed"), tr("total duration"), tr("equal segment time"), tr("taught times")});
  timingMode_->setToolTip(tr("How the knot times are chosen"));
  connect(timingMode_, &QComboBox::activated, this, [this](int index) {
    Scenario s = scenario_;
    s.timing.mode = static_cast<TimingSpec::Mode>(index);
    emit edited(s, tr("Timing: %1").arg(timingMode_->itemText(index)), {});
  });
  speed_ = new NumberField(tr("speed"), 0.01, limits::kMaxSpeed * kCm, 2, tr(" cm/s"), box);
  speed_->setSliderRange(0.5, 100);
  speed_->setToolTip(tr("Constant Cartesian tool speed along the path"));
  bind(speed_, "speed", tr("speed"), [](Scenario& s, double v) { s.timing.speed = v / kCm; });
  duration_ = new NumberField(tr("duration"), 0.01, limits::kMaxDuration, 2, tr(" s"), box);
  duration_->setSliderRange(0.05, 60);
  duration_->setToolTip(tr("Time for the whole path at constant speed"));
  bind(duration_, "duration", tr("duration"), [](Scenario& s, double v) { s.timing.duration = v; });
  segmentTime_ =
      new NumberField(tr("segment time"), 0.001, limits::kMaxSegmentTime, 3, tr(" s"), box);
  segmentTime_->setSliderRange(0.005, 5);
  segmentTime_->setToolTip(tr("Every knot segment takes this long"));
  bind(segmentTime_, "segment_time", tr("segment time"),
       [](Scenario& s, double v) { s.timing.segmentTime = v; });
  servo_ =
      new NumberField(tr("servo period"), 0.01, limits::kMaxServoPeriod * kMs, 2, tr(" ms"), box);
  servo_->setSliderRange(0.1, 50);
  servo_->setToolTip(tr("Servo period: the sampling interval of the trajectory (the paper: 1 ms)"));
  bind(servo_, "servo", tr("servo period"), [](Scenario& s, double v) { s.servoPeriod = v / kMs; });
  form->addRow(tr("Mode"), timingMode_);
  form->addRow(tr("Speed"), speed_);
  form->addRow(tr("Duration"), duration_);
  form->addRow(tr("Segment time"), segmentTime_);
  form->addRow(tr("Servo period"), servo_);
  return box;
}

QWidget* ParameterPanel::buildRobotGroup() {
  auto* box = new QGroupBox(tr("Robot"), this);
  auto* form = new QFormLayout(box);
  l1_ = new NumberField(tr("l1"), 0.1, limits::kMaxLinkLength * kCm, 1, tr(" cm"), box);
  l1_->setSliderRange(1, 100);
  l1_->setToolTip(tr("Upper arm length l1, base to elbow"));
  bind(l1_, "l1", tr("l1"), [](Scenario& s, double v) { s.robot.l1 = v / kCm; });
  l2_ = new NumberField(tr("l2"), 0.1, limits::kMaxLinkLength * kCm, 1, tr(" cm"), box);
  l2_->setSliderRange(1, 100);
  l2_->setToolTip(tr("Forearm length l2, elbow to tool"));
  bind(l2_, "l2", tr("l2"), [](Scenario& s, double v) { s.robot.l2 = v / kCm; });
  elbow_ = new QComboBox(box);
  elbow_->addItems({tr("θ2 ≥ 0 (elbow +1)"), tr("θ2 ≤ 0 (elbow −1)")});
  elbow_->setToolTip(tr("Inverse-kinematics branch used for every knot"));
  connect(elbow_, &QComboBox::activated, this, [this](int index) {
    Scenario s = scenario_;
    s.robot.elbow = index == 0 ? 1 : -1;
    emit edited(s, tr("Elbow %1").arg(elbow_->itemText(index)), {});
  });

  // Joint limits: two rows of [lo, hi] in degrees.
  auto* limits = new QWidget(box);
  auto* grid = new QGridLayout(limits);
  grid->setContentsMargins(0, 0, 0, 0);
  for (int j = 0; j < 2; ++j) {
    grid->addWidget(new QLabel(j == 0 ? tr("θ1") : tr("θ2"), limits), j, 0);
    for (int side = 0; side < 2; ++side) {
      auto* spin = new QDoubleSpinBox(limits);
      spin->setRange(-360, 360);
      spin->setDecimals(1);
      spin->setSuffix(tr("°"));
      spin->setKeyboardTracking(false);
      spin->setToolTip(tr("%1 limit of θ%2").arg(side == 0 ? tr("Lower") : tr("Upper")).arg(j + 1));
      limits_[j][side] = spin;
      grid->addWidget(spin, j, side + 1);
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this, j, side](double v) {
        Scenario s = scenario_;
        s.robot.jointLimitsDeg[j][side] = v;
        emit edited(
            s, tr("θ%1 %2 limit %3°").arg(j + 1).arg(side == 0 ? tr("lower") : tr("upper")).arg(v),
            QString("limit%1%2").arg(j).arg(side));
      });
    }
  }
  form->addRow(tr("l1"), l1_);
  form->addRow(tr("l2"), l2_);
  form->addRow(tr("Elbow"), elbow_);
  form->addRow(tr("Limits"), limits);
  return box;
}

QWidget* ParameterPanel::buildPathGroup() {
  auto* box = new QGroupBox(tr("Path"), this);
  auto* form = new QFormLayout(box);
  pathInfo_ = new QLabel(box);
  pathInfo_->setWordWrap(true);
  smoothing_ = new NumberField(tr("smoothing"), 0, limits::kMaxSmoothing * kCm, 2, tr(" cm"), box);
  smoothing_->setSliderRange(0, 5);
  smoothing_->setToolTip(tr("Freehand strokes: standard deviation of the Gaussian smoothing"));
  bind(smoothing_, "smoothing", tr("smoothing"),
       [](Scenario& s, double v) { s.path.smoothing = v / kCm; });
  form->addRow(pathInfo_);
  form->addRow(tr("Smoothing"), smoothing_);
  return box;
}

// --- Edits ---

void ParameterPanel::bind(NumberField* field, const QString& key, const QString& label,
                          void (*set)(Scenario&, double)) {
  connect(field, &NumberField::edited, this, [this, field, key, label, set](double v) {
    Scenario s = scenario_;
    set(s, v);
    // A held slider is one gesture (one undo step however long); typing merges by time.
    const QString merge =
        field->slider()->isSliderDown()
            ? ScenarioEditCommand::gestureKey(key + QString::number(field->sliderPresses()))
            : key;
    emit edited(s, tr("Set %1 = %2").arg(label, field->spinBox()->textFromValue(v)), merge);
  });
}

void ParameterPanel::setScenario(const Scenario& scenario) {
  scenario_ = scenario;
  const auto& p = scenario.planner;
  {
    const QSignalBlocker block(method_);
    method_->setCurrentIndex(method_->findData(static_cast<int>(p.method)));
  }
  methodSummary_->setText(methodSummary(p.method));
  block_->setValue(p.blockSize);
  blend_->setValue(methodInfo(p.method).fixedBlendRatio.value_or(p.blendRatio));
  {
    const QSignalBlocker block(useAlpha_);
    useAlpha_->setChecked(p.alpha.has_value());
  }
  if (p.alpha)
    alpha_->setValue(radToDeg(*p.alpha));
  else if (suggestedAlpha_ > 0)
    alpha_->setValue(radToDeg(suggestedAlpha_));
  {
    const QSignalBlocker block(knotMode_);
    knotMode_->setCurrentIndex(knotMode_->findData(static_cast<int>(scenario.knots.mode)));
  }
  // Knots at the vertices apply to polylines and compound paths only (arcs have none; a freehand
  // stroke's are its resampling).
  if (auto* model = qobject_cast<QStandardItemModel*>(knotMode_->model())) {
    QStandardItem* vertices = model->item(1);
    const bool polyline = scenario.path.type == PathSpec::Type::Polyline ||
                          scenario.path.type == PathSpec::Type::Compound;
    vertices->setEnabled(polyline || scenario.knots.mode == KnotSpec::Mode::Vertices);
    vertices->setToolTip(polyline ? QString() : tr("Only a polyline has vertices to put knots at"));
  }
  segments_->setValue(scenario.knots.segments);
  s_->setValue(scenario.knots.s);
  tolerance_->setValue(scenario.knots.toleranceCm);
  {
    const QSignalBlocker block(errorKind_);
    errorKind_->setCurrentIndex(errorKind_->findData(static_cast<int>(scenario.knots.error)));
  }
  {
    const QSignalBlocker block(timingMode_);
    timingMode_->setCurrentIndex(static_cast<int>(scenario.timing.mode));
  }
  // Taught times come with an imported trajectory (a CSV with a t column), one per vertex.
  if (auto* model = qobject_cast<QStandardItemModel*>(timingMode_->model())) {
    QStandardItem* taught = model->item(static_cast<int>(TimingSpec::Mode::Taught));
    taught->setEnabled(!scenario.timing.times.empty());
    taught->setToolTip(scenario.timing.times.empty()
                           ? tr("Only an imported taught trajectory has times for its points")
                           : QString());
  }
  speed_->setValue(scenario.timing.speed * kCm);
  duration_->setValue(scenario.timing.duration);
  segmentTime_->setValue(scenario.timing.segmentTime);
  servo_->setValue(scenario.servoPeriod * kMs);
  l1_->setValue(scenario.robot.l1 * kCm);
  l2_->setValue(scenario.robot.l2 * kCm);
  {
    const QSignalBlocker block(elbow_);
    elbow_->setCurrentIndex(scenario.robot.elbow >= 0 ? 0 : 1);
  }
  for (int j = 0; j < 2; ++j)
    for (int side = 0; side < 2; ++side) {
      const QSignalBlocker block(limits_[j][side]);
      limits_[j][side]->setValue(scenario.robot.jointLimitsDeg[j][side]);
    }
  smoothing_->setValue(scenario.path.smoothing * kCm);

  updateKnotSearch();
  updateEnabled();
}

void ParameterPanel::setKnotSearch(const std::optional<KnotSearch>& search) {
  knotSearch_ = search;
  updateKnotSearch();
}

const KnotSearch* ParameterPanel::currentSearch() const {
  const KnotSpec& spec = scenario_.knots;
  if (spec.mode != KnotSpec::Mode::Deviation || !knotSearch_) return nullptr;
  // The search measures the scenario's own method on its own spec; a plan of another one (still
  // being replaced) says nothing about this one.
  if (!(knotSearch_->spec == spec) || knotSearch_->method != scenario_.planner.method)
    return nullptr;
  return &*knotSearch_;
}

void ParameterPanel::updateKnotSearch() {
  const bool deviation = scenario_.knots.mode == KnotSpec::Mode::Deviation;
  const KnotSearch* search = currentSearch();
  if (!deviation)
    searchInfo_->setText(tr("— (deviation mode only)"));
  else if (!search)
    searchInfo_->setText(tr("searching…"));
  else {
    QString text = tr("n = %1, error %2 cm").arg(search->n).arg(search->errorAtN * kCm, 0, 'g', 3);
    if (search->errorBelow)
      text +=
          tr("\nat n − 1 = %1: %2 cm").arg(search->n - 1).arg(*search->errorBelow * kCm, 0, 'g', 3);
    else
      text += tr("\n(the fewest %1 takes)").arg(methodName(search->method));
    searchInfo_->setText(text);
  }
  // The greyed n of a deviation spec is the n its search found, not the stored one.
  if (deviation && search)
    segments_->setValue(search->n);
  else if (deviation)
    segments_->setBlank();

  // Path summary: kind, length, knot count (the resolved count for a deviation spec).
  QString info = pathKindName(scenario_.path.type);
  try {
    const Path path = scenario_.path.build();
    info += tr(" · %1 cm").arg(path.length() * kCm, 0, 'f', 1);
    if (scenario_.knots.mode == KnotSpec::Mode::Vertices)
      info += tr(" · knots at %1 vertices").arg(path.vertices().size());
    else if (deviation)
      info += search ? tr(" · %1 knots (for %2 cm)")
                           .arg(search->n + 1)
                           .arg(scenario_.knots.toleranceCm, 0, 'g', 4)
                     : tr(" · knots for %1 cm").arg(scenario_.knots.toleranceCm, 0, 'g', 4);
    else
      info += tr(" · %1 knots").arg(scenario_.knots.segments + 1);
  } catch (const std::exception& e) {
    info += " · " + inDisplayUnits(e.what());
  }
  pathInfo_->setText(info);
}

void ParameterPanel::updateEnabled() {
  // The settings the method's descriptor says it reads.
  const MethodInfo& method = methodInfo(scenario_.planner.method);
  const MethodTunables& uses = method.tunables;
  block_->setEnabled(method.tunesBlockSize());
  blend_->setEnabled(uses.blendRatio && !(uses.alpha && scenario_.planner.alpha));
  useAlpha_->setEnabled(uses.alpha);
  alpha_->setEnabled(uses.alpha && scenario_.planner.alpha.has_value());
  const bool segmentsMode = scenario_.knots.mode == KnotSpec::Mode::Segments;
  segments_->setEnabled(segmentsMode);
  const bool deviation = scenario_.knots.mode == KnotSpec::Mode::Deviation;
  s_->setEnabled(segmentsMode || deviation);
  tolerance_->setEnabled(deviation);
  errorKind_->setEnabled(deviation);
  searchInfo_->setEnabled(deviation);
  speed_->setEnabled(scenario_.timing.mode == TimingSpec::Mode::Speed);
  duration_->setEnabled(scenario_.timing.mode == TimingSpec::Mode::Duration);
  segmentTime_->setEnabled(scenario_.timing.mode == TimingSpec::Mode::Equal);
  smoothing_->setEnabled(scenario_.path.type == PathSpec::Type::Freehand);
}

// --- Problems: routed by what the core's message names ---

void ParameterPanel::setSuggestedAlpha(double alpha) {
  suggestedAlpha_ = alpha;
  if (!scenario_.planner.alpha && alpha > 0) alpha_->setValue(radToDeg(alpha));
}

void ParameterPanel::showProblem(const QString& message) {
  clearProblems();
  if (message.startsWith("planner.blend_ratio"))
    blend_->setMessage(message);
  else if (message.startsWith("planner.block_size"))
    block_->setMessage(message);
  else if (message.startsWith("planner.alpha"))
    alpha_->setMessage(message);
  else if (message.startsWith("knots.tolerance_cm"))
    tolerance_->setMessage(message);
  else if (message.contains("needs at least")) {
    methodMessage_->setText(message);
    segments_->setMessage(tr("too few for this method"));
  } else {
    problem_->setText(tr("Not planned — showing the last valid result:\n%1").arg(message));
    problem_->show();
  }
}

void ParameterPanel::clearProblems() {
  problem_->hide();
  problem_->clear();
  methodMessage_->clear();
  for (NumberField* f : {block_, blend_, alpha_, segments_, tolerance_}) f->setMessage({});
}

}  // namespace trajlab
