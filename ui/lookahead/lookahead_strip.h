#pragma once
// The look-ahead window, animated: a strip along the motion's time axis that shows, at the time
// cursor, what the on-line planner has received (knots solid, the rest dim), the knots the piece
// under execution was planned from (a dashed box) and those the planner keeps (a solid box), the
// piece under execution (highlighted), the pieces already fixed (solid) and those not yet planned
// (dashed), and in words: "received P0…P5 of P0…P8 · executing piece 3 of 8 (block 2, P2P3),
// planned from P2…P5 · 4 planned · holds 2 knots (P4…P5), 16 coefficients, 272 bytes". Pieces and
// blocks are numbered from 1 there. The states come from core/teach's LookaheadTimeline: the
// scenario's own method run knot by knot through TrajLab's on-line planner.

#include <QColor>
#include <QWidget>
#include <memory>
#include <optional>

#include "teach/lookahead_timeline.h"

namespace trajlab {

struct PlanSet;

class LookaheadStrip : public QWidget {
  Q_OBJECT
 public:
  explicit LookaheadStrip(QWidget* parent = nullptr);

  // The plans whose own method is shown (null: nothing); re-runs the planner knot by knot.
  void setPlans(const std::shared_ptr<const PlanSet>& plans);
  void setTime(double t);  // the time cursor [s]

  // What is shown at the cursor; empty without plans.
  std::optional<LookaheadState> state() const;
  // The strip's sentence ("3-3…3 on-line: received P0…P3 of P0…P8 · …"), or why there is
  // nothing to show.
  QString caption() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;

 private:
  QString captionFor(const LookaheadState& state) const;
  void updateHeight();  // the caption wrapped to the width, and the track under it

  std::optional<LookaheadTimeline> timeline_;
  std::vector<double> knotTimes_;  // t_0 … t_n [s]
  QString method_;                 // the method's paper notation
  QColor color_;                   // and its colour
  QString problem_;                // why there is no timeline ("" when there is one)
  double time_ = 0;
  int captionHeight_ = 20;  // [px]
};

}  // namespace trajlab
