#include "sweep/sweep_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/limits.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "project/project.h"
#include "shared/display_units.h"
#include "shared/method_text.h"
#include "sweep/sweep_heat_map.h"
#include "sweep/sweep_job.h"
#include "sweep/sweep_plot.h"
#include "tune/metric_path.h"
#include "tune/swept_key.h"

namespace trajlab {

namespace {

// The keys offered, with the usual range of each (the file's units: SI, as --set takes them).
struct CommonKey {
  const char* key;
  double from, to;
};
constexpr CommonKey kCommonKeys[] = {
    {"knots.s", 1, 5},
    {"knots.segments", 2, 20},
    {"planner.blend_ratio", 0.05, 0.5},
    {"planner.block_size", 2, 8},
    {"timing.speed", 0.02, 0.2},
    {"servo_period", 0.0005, 0.005},
};

// The metrics offered first; every other known metric follows them.
constexpr const char* kCommonMetrics[] = {
    "max_path_error_cm",       "mean_path_error_cm",      "geometric.max_path_error_cm",
    "joints.0.max_acc_deg_s2", "joints.1.max_acc_deg_s2",
};

void fillMetrics(QComboBox* box) {
  box->setEditable(true);
  box->setInsertPolicy(QComboBox::NoInsert);
  for (const char* m : kCommonMetrics) box->addItem(m);
  box->insertSeparator(box->count());
  for (const std::string& m : knownMetrics())
    if (box->findText(QString::fromStdString(m)) < 0) box->addItem(QString::fromStdString(m));
  box->setCurrentIndex(0);
  box->setMaxVisibleItems(20);
}

// A real key's values in the range boxes.
constexpr int kValueDecimals = 4;

QDoubleSpinBox* valueBox(QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(-1e9, 1e9);
  box->setDecimals(kValueDecimals);
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

SweepPanel::SweepPanel(Project* project, QWidget* parent)
    : QWidget(parent), project_(project), job_(new SweepJob(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(buildSweepForm());
  plot_ = new SweepPlot(this);
  layout->addWidget(plot_, 1);
  heat_ = new SweepHeatMap(this);
  layout->addWidget(heat_, 1);
  heat_->hide();
  layout->addWidget(buildOptimizeForm());

  connect(job_, &SweepJob::progress, this, [this](double fraction) {
    progress_->setValue(static_cast<int>(std::lround(fraction * 100)));
  });
  connect(job_, &SweepJob::busyChanged, this, &SweepPanel::setRunning);
  connect(job_, &SweepJob::sweepDone, this, [this](const SweepResult& result) {
    lastSweep_ = result;
    lastMetric_ = metric_->currentText().toStdString();
    plot_->setCurrentValue(savedKeyValue(project_->scenario(), result.key));
    showSweep();
    if (result.twoKeys())
      showStatus(tr("%1 × %2 values of %3 and %4 × %5 methods")
                     .arg(result.values.size())
                     .arg(result.values2.size())
                     .arg(QString::fromStdString(result.key), QString::fromStdString(result.key2))
                     .arg(result.methods.size()),
                 false);
    else
      showStatus(tr("%1 values of %2 × %3 methods")
                     .arg(result.values.size())
                     .arg(QString::fromStdString(result.key))
                     .arg(result.methods.size()),
                 false);
  });
  connect(job_, &SweepJob::optimizeDone, this, [this](const OptimizeResult& r) {
    lastOptimize_ = r;
    plot_->setOptimum(
        SweepOptimum{r.key, optimized_.method, r.bestValue, optimized_.objective, r.objective});
    const QString value = QString::fromStdString(keyValueText(r.bestValue, r.integer));
    QString text =
        tr("Best %1 = %2: %3 = %4 (%5 values planned)")
            .arg(QString::fromStdString(r.key), value, QString::fromStdString(lastMetric_))
            .arg(r.objective, 0, 'g', 4)
            .arg(r.evaluations);
    for (const LimitValue& l : r.limits)
      text += tr("\n%1 = %2 (limit %3)")
                  .arg(QString::fromStdString(l.limit.metric))
                  .arg(l.value, 0, 'g', 4)
                  .arg(l.limit.limit, 0, 'g', 4);
    optResult_->setText(text);
    optResult_->setStyleSheet({});
    apply_->setEnabled(true);
    showStatus(tr("Optimised"), false);
  });
  connect(job_, &SweepJob::failed, this,
          [this](const QString& message) { showStatus(message, true); });
  connect(job_, &SweepJob::cancelled, this, [this] { showStatus(tr("Cancelled"), false); });
  // The current value's mark follows the scenario (an edit, Apply, Undo).
  connect(project_, &Project::scenarioChanged, this, [this] {
    if (lastSweep_) plot_->setCurrentValue(savedKeyValue(project_->scenario(), lastSweep_->key));
  });
  setRunning(false);
}

// --- Forms ---

QWidget* SweepPanel::buildKeyRange(QWidget* box, const QString& initialKey, QComboBox*& key,
                                   QDoubleSpinBox*& from, QDoubleSpinBox*& to, QSpinBox*& steps) {
  // The key (one of the common ones, or any typed), then "from … to … steps …" in one row.
  key = new QComboBox(box);
  key->setEditable(true);
  key->setInsertPolicy(QComboBox::NoInsert);
  for (const CommonKey& k : kCommonKeys) key->addItem(k.key);
  key->setCurrentText(initialKey);
  from = valueBox(box);
  to = valueBox(box);
  steps = new QSpinBox(box);
  steps->setRange(2, limits::kMaxSweepSteps);
  steps->setValue(11);
  auto* range = new QWidget(box);
  auto* row = new QHBoxLayout(range);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(from, 1);
  row->addWidget(new QLabel(tr("to"), range));
  row->addWidget(to, 1);
  row->addWidget(new QLabel(tr("steps"), range));
  row->addWidget(steps);
  // A key chosen from the list takes its usual range; any key shows whether it is an integer.
  QDoubleSpinBox* const fromBox = from;
  QDoubleSpinBox* const toBox = to;
  connect(key, &QComboBox::textActivated, this,
          [this, fromBox, toBox](const QString& k) { keyChosen(k, fromBox, toBox); });
  connect(key, &QComboBox::currentTextChanged, this,
          [this, fromBox, toBox](const QString& k) { showKeyKind(k, fromBox, toBox); });
  keyChosen(key->currentText(), from, to);
  showKeyKind(key->currentText(), from, to);
  return range;
}

QWidget* SweepPanel::buildSweepForm() {
  auto* box = new QGroupBox(tr("Sweep"), this);
  auto* form = new QFormLayout(box);
  QWidget* range = buildKeyRange(box, kCommonKeys[0].key, key_, from_, to_, steps_);
  key_->setToolTip(
      tr("The scenario key varied, as --set writes it (any numeric key may be typed: "
         "robot.joint_limits_deg.1.0). Values in the file's units (m, s, rad)."));

  // The second parameter (off by default): its key and range, and the method the map shows.
  useSecond_ = new QCheckBox(tr("and a second"), box);
  useSecond_->setToolTip(
      tr("Sweep a second parameter along every value of the first: the plot "
         "becomes a heat map of one method's metric over both"));
  QWidget* range2 = buildKeyRange(box, "knots.segments", key2_, from2_, to2_, steps2_);
  key2_->setToolTip(tr("The second key varied (another than the first)"));
  mapMethod_ = new QComboBox(box);
  for (const MethodInfo& info : allMethods())
    mapMethod_->addItem(methodName(info.method), static_cast<int>(info.method));
  mapMethod_->setCurrentIndex(
      mapMethod_->findData(static_cast<int>(project_->scenario().planner.method)));
  mapMethod_->setToolTip(tr("The method whose metric the heat map shows"));
  connect(mapMethod_, &QComboBox::currentIndexChanged, this, [this] {
    if (lastSweep_ && lastSweep_->twoKeys()) showSweep();
  });

  methods_ = new QListWidget(box);
  for (const MethodInfo& info : allMethods()) {
    auto* item = new QListWidgetItem(methodName(info.method), methods_);
    item->setData(Qt::UserRole, static_cast<int>(info.method));
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
  }
  methods_->setMaximumHeight(5 * methods_->fontMetrics().lineSpacing() + 12);
  methods_->setToolTip(tr("The methods compared at every value"));
  // Defaults: the scenario's own method and one more.
  const Method own = project_->scenario().planner.method;
  const Method other = own == Method::LinearOverlapped ? Method::Cubic : Method::LinearOverlapped;
  checkMethods({own, other});

  metric_ = new QComboBox(box);
  fillMetrics(metric_);
  metric_->setToolTip(
      tr("The metric plotted (and minimised by Optimise): a key path of a "
         "compare --json method row"));
  // A sweep's rows hold every metric: another one is plotted without running again.
  connect(metric_, &QComboBox::currentTextChanged, this, [this](const QString& text) {
    if (!lastSweep_) return;
    try {
      checkMetric(text.toStdString());
    } catch (const std::exception&) {
      return;  // still being typed
    }
    lastMetric_ = text.toStdString();
    showSweep();
  });

  run_ = new QPushButton(tr("Run"), box);
  cancel_ = new QPushButton(tr("Cancel"), box);
  progress_ = new QProgressBar(box);
  progress_->setRange(0, 100);
  // Hidden while idle but keeping its room, so that Run and Cancel stay where they are.
  QSizePolicy keepRoom = progress_->sizePolicy();
  keepRoom.setRetainSizeWhenHidden(true);
  progress_->setSizePolicy(keepRoom);
  auto* buttons = new QWidget(box);
  auto* buttonRow = new QHBoxLayout(buttons);
  buttonRow->setContentsMargins(0, 0, 0, 0);
  buttonRow->addWidget(run_);
  buttonRow->addWidget(cancel_);
  buttonRow->addWidget(progress_, 1);
  connect(run_, &QPushButton::clicked, this, &SweepPanel::runSweep);
  connect(cancel_, &QPushButton::clicked, job_, &SweepJob::cancel);
  status_ = new QLabel(box);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  // The first key with the second's tick beside it, so that the form is no taller while it is off.
  auto* keys = new QWidget(box);
  auto* keysRow = new QHBoxLayout(keys);
  keysRow->setContentsMargins(0, 0, 0, 0);
  keysRow->addWidget(key_, 1);
  keysRow->addWidget(useSecond_);
  form->addRow(tr("Parameter"), keys);
  form->addRow(tr("From"), range);
  form->addRow(tr("and"), key2_);
  form->addRow(tr("From"), range2);
  form->addRow(tr("Map of"), mapMethod_);
  form->addRow(tr("Methods"), methods_);
  form->addRow(tr("Metric"), metric_);
  form->addRow(buttons);
  form->addRow(status_);
  // The second key's range and the map's method only while it is ticked.
  const auto showSecond = [form, range2, this](bool on) {
    form->setRowVisible(key2_, on);
    form->setRowVisible(range2, on);
    form->setRowVisible(mapMethod_, on);
  };
  connect(useSecond_, &QCheckBox::toggled, this, showSecond);
  showSecond(false);
  return box;
}

QWidget* SweepPanel::buildOptimizeForm() {
  auto* box = new QGroupBox(tr("Optimise the metric over [from, to]"), this);
  auto* form = new QFormLayout(box);
  optMethod_ = new QComboBox(box);
  for (const MethodInfo& info : allMethods())
    optMethod_->addItem(methodName(info.method), static_cast<int>(info.method));
  optMethod_->setCurrentIndex(
      optMethod_->findData(static_cast<int>(project_->scenario().planner.method)));
  useLimit_ = new QCheckBox(tr("subject to"), box);
  limitMetric_ = new QComboBox(box);
  fillMetrics(limitMetric_);
  limitMetric_->setCurrentText("joints.1.max_acc_deg_s2");
  limitValue_ = valueBox(box);
  limitValue_->setValue(1000);
  auto* limit = new QWidget(box);
  auto* limitRow = new QHBoxLayout(limit);
  limitRow->setContentsMargins(0, 0, 0, 0);
  limitRow->addWidget(useLimit_);
  limitRow->addWidget(limitMetric_, 1);
  limitRow->addWidget(new QLabel(tr("≤"), limit));
  limitRow->addWidget(limitValue_);
  const auto enableLimit = [this](bool on) {
    limitMetric_->setEnabled(on);
    limitValue_->setEnabled(on);
  };
  connect(useLimit_, &QCheckBox::toggled, this, enableLimit);
  enableLimit(false);

  optimize_ = new QPushButton(tr("Optimise…"), box);
  optimize_->setToolTip(tr("Minimise the metric for this method over [from, to] (in the worker)"));
  apply_ = new QPushButton(tr("Apply"), box);
  apply_->setToolTip(tr("Set the value found on the scenario (one undoable edit)"));
  apply_->setEnabled(false);
  auto* buttons = new QWidget(box);
  auto* buttonRow = new QHBoxLayout(buttons);
  buttonRow->setContentsMargins(0, 0, 0, 0);
  buttonRow->addWidget(optimize_);
  buttonRow->addWidget(apply_);
  buttonRow->addStretch(1);
  connect(optimize_, &QPushButton::clicked, this, &SweepPanel::runOptimize);
  connect(apply_, &QPushButton::clicked, this, &SweepPanel::applyOptimum);
  optResult_ = new QLabel(box);
  optResult_->setWordWrap(true);
  optResult_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  form->addRow(tr("Method"), optMethod_);
  form->addRow(limit);
  form->addRow(buttons);
  form->addRow(optResult_);
  return box;
}

void SweepPanel::keyChosen(const QString& key, QDoubleSpinBox* from, QDoubleSpinBox* to) {
  for (const CommonKey& k : kCommonKeys)
    if (key == k.key) {
      from->setValue(k.from);
      to->setValue(k.to);
    }
}

void SweepPanel::showKeyKind(const QString& key, QDoubleSpinBox* from, QDoubleSpinBox* to) {
  // An integer key's range in integers; a real one's (or a key still being typed) with decimals.
  bool integer = false;
  try {
    integer = SweptKey(project_->scenario(), source(), key.trimmed().toStdString(), from->value())
                  .integer();
  } catch (const std::exception&) {
    // Not a numeric key (or one still being typed): shown as a real one.
  }
  for (QDoubleSpinBox* box : {from, to}) box->setDecimals(integer ? 0 : kValueDecimals);
}

void SweepPanel::showSweep() {
  if (!lastSweep_) return;
  const SweepResult& r = *lastSweep_;
  plot_->setVisible(!r.twoKeys());
  heat_->setVisible(r.twoKeys());
  if (!r.twoKeys()) {
    plot_->setResult(r, lastMetric_);
    return;
  }
  // The chosen method, or the first swept one when it was not swept.
  auto chosen = static_cast<Method>(mapMethod_->currentData().toInt());
  if (std::none_of(r.methods.begin(), r.methods.end(),
                   [&](const SweptMethod& m) { return m.method == chosen; })) {
    chosen = r.methods.front().method;
    const QSignalBlocker quiet(mapMethod_);
    mapMethod_->setCurrentIndex(mapMethod_->findData(static_cast<int>(chosen)));
  }
  heat_->setResult(r, lastMetric_, {chosen});
}

std::vector<Method> SweepPanel::checkedMethods() const {
  std::vector<Method> out;
  for (int i = 0; i < methods_->count(); ++i)
    if (methods_->item(i)->checkState() == Qt::Checked)
      out.push_back(static_cast<Method>(methods_->item(i)->data(Qt::UserRole).toInt()));
  return out;
}

void SweepPanel::checkMethods(const std::vector<Method>& methods) {
  for (int i = 0; i < methods_->count(); ++i) {
    const auto m = static_cast<Method>(methods_->item(i)->data(Qt::UserRole).toInt());
    const bool on = std::find(methods.begin(), methods.end(), m) != methods.end();
    methods_->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
}

// --- Runs ---

std::string SweepPanel::source() const {
  return project_->displayName().toStdString();
}

void SweepPanel::runSweep() {
  SweepSpec spec;
  spec.key = key_->currentText().trimmed().toStdString();
  spec.from = from_->value();
  spec.to = to_->value();
  spec.steps = steps_->value();
  if (useSecond_->isChecked())
    spec.second = SweepAxis{key2_->currentText().trimmed().toStdString(), from2_->value(),
                            to2_->value(), steps2_->value()};
  spec.methods = checkedMethods();
  try {
    checkMetric(metric_->currentText().trimmed().toStdString());
  } catch (const std::exception& e) {
    showStatus(inDisplayUnits(e.what()), true);
    return;
  }
  if (spec.methods.empty()) {
    showStatus(tr("Tick at least one method"), true);
    return;
  }
  showStatus(tr("Sweeping %1…").arg(QString::fromStdString(spec.key)), false);
  job_->startSweep(project_->scenario(), source(), spec);
}

void SweepPanel::runOptimize() {
  OptimizeSpec spec;
  spec.key = key_->currentText().trimmed().toStdString();
  spec.from = from_->value();
  spec.to = to_->value();
  spec.method = static_cast<Method>(optMethod_->currentData().toInt());
  spec.objective = metric_->currentText().trimmed().toStdString();
  if (useLimit_->isChecked())
    spec.limits.push_back(
        {limitMetric_->currentText().trimmed().toStdString(), limitValue_->value()});
  lastOptimize_.reset();
  optimized_ = spec;
  plot_->setOptimum(std::nullopt);
  lastMetric_ = spec.objective;
  apply_->setEnabled(false);
  optResult_->clear();
  showStatus(
      tr("Optimising %1 for %2…").arg(QString::fromStdString(spec.key), methodName(spec.method)),
      false);
  job_->startOptimize(project_->scenario(), source(), spec);
}

void SweepPanel::applyOptimum() {
  if (!lastOptimize_) return;
  const OptimizeResult& r = *lastOptimize_;
  try {
    // The value set as --set sets it, on the scenario as it is now.
    const SweptKey key(project_->scenario(), source(), r.key, r.bestValue);
    Scenario after = key.scenarioAt(r.bestValue);
    after.viewJson = project_->scenario().viewJson;
    project_->edit(after, tr("Optimised %1 = %2")
                              .arg(QString::fromStdString(r.key),
                                   QString::fromStdString(key.valueText(r.bestValue))));
  } catch (const std::exception& e) {
    showStatus(inDisplayUnits(e.what()), true);
  }
}

void SweepPanel::setRunning(bool running) {
  run_->setEnabled(!running);
  optimize_->setEnabled(!running);
  cancel_->setEnabled(running);
  progress_->setVisible(running);
  if (!running) progress_->setValue(0);
}

void SweepPanel::showStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? "color: #b00020;" : "");
}

}  // namespace trajlab
