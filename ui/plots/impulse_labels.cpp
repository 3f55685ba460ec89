#include "plots/impulse_labels.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace trajlab {

namespace {

// What a label stands for: the knots from `first` to `last` [px], per joint the jumps it holds.
struct Run {
  double first = 0, last = 0;
  struct Joint {
    int count = 0;
    double dv = 0;      // the jump, when it is the only one
    double maxAbs = 0;  // the largest |jump|
  };
  std::array<Joint, 2> joints;

  void merge(const Run& next) {
    last = next.last;
    for (int j = 0; j < 2; ++j) {
      Joint& mine = joints[j];
      const Joint& theirs = next.joints[j];
      if (mine.count == 0) mine.dv = theirs.dv;
      mine.count += theirs.count;
      mine.maxAbs = std::max(mine.maxAbs, theirs.maxAbs);
    }
  }
};

QString lineText(int joint, const Run::Joint& jumps, const QString& unit) {
  if (jumps.count == 1)
    return QString("δθ%1 %2%3").arg(joint + 1).arg(jumps.dv, 0, 'f', 1).arg(unit);
  return QString("δθ%1 ×%2, max %3%4")
      .arg(joint + 1)
      .arg(jumps.count)
      .arg(jumps.maxAbs, 0, 'f', 1)
      .arg(unit);
}

// A run's lines, stacked from the band's top, centred over its knots and kept inside the band.
std::vector<ImpulseLabel> linesOf(const Run& run, const ImpulseLabelBand& band,
                                  const QFontMetrics& fm) {
  std::vector<ImpulseLabel> lines;
  int width = 0;
  for (int j = 0; j < 2; ++j) {
    if (run.joints[j].count == 0) continue;
    ImpulseLabel line{lineText(j, run.joints[j], band.unit), j, run.joints[j].count, {}};
    line.box =
        fm.boundingRect(QRect(), Qt::TextDontClip | Qt::AlignTop | Qt::AlignHCenter, line.text)
            .marginsAdded(band.padding);
    width = std::max(width, line.box.width());
    lines.push_back(line);
  }
  double centre = 0.5 * (run.first + run.last);
  centre = std::min(centre, band.right - 0.5 * width);
  centre = std::max(centre, band.left + 0.5 * width);
  int top = band.top;
  for (ImpulseLabel& line : lines) {
    line.box.moveTo(static_cast<int>(std::lround(centre - 0.5 * line.box.width())), top);
    top += line.box.height() + 1;
  }
  return lines;
}

// The horizontal extent of a run's label [px].
std::pair<int, int> extent(const std::vector<ImpulseLabel>& lines) {
  int left = lines.front().box.left(), right = lines.front().box.right();
  for (const ImpulseLabel& line : lines) {
    left = std::min(left, line.box.left());
    right = std::max(right, line.box.right());
  }
  return {left, right};
}

}  // namespace

std::vector<ImpulseLabel> layOutImpulseLabels(const std::vector<ImpulseMark>& marks,
                                              const ImpulseLabelBand& band,
                                              const QFontMetrics& fm) {
  // The knots in view, in time order, each one run.
  std::vector<ImpulseMark> sorted = marks;
  std::sort(sorted.begin(), sorted.end(),
            [](const ImpulseMark& a, const ImpulseMark& b) { return a.t < b.t; });
  std::vector<Run> knots;
  double lastT = 0;
  for (const ImpulseMark& mark : sorted) {
    const double x = band.toPixel(mark.t);
    if (!(x >= band.left && x <= band.right)) continue;
    if (knots.empty() || std::abs(mark.t - lastT) > 1e-9) knots.push_back(Run{x, x, {}});
    lastT = mark.t;
    Run::Joint& jumps = knots.back().joints[mark.joint == 0 ? 0 : 1];
    if (jumps.count == 0) jumps.dv = mark.dv;
    ++jumps.count;
    jumps.maxAbs = std::max(jumps.maxAbs, std::abs(mark.dv));
  }

  // Left to right: a label that comes closer than the gap to the one before merges with it, and
  // the merged label is checked against its own predecessor again. Labels are centred over their
  // knots (clamped to the band), so they stay in order and only neighbours can meet.
  std::vector<std::pair<Run, std::vector<ImpulseLabel>>> placed;
  for (const Run& knot : knots) {
    placed.push_back({knot, linesOf(knot, band, fm)});
    while (placed.size() >= 2) {
      auto& before = placed[placed.size() - 2];
      const auto& last = placed.back();
      if (extent(before.second).second + band.gap <= extent(last.second).first) break;
      before.first.merge(last.first);
      before.second = linesOf(before.first, band, fm);
      placed.pop_back();
    }
  }
  std::vector<ImpulseLabel> labels;
  for (const auto& [run, lines] : placed) labels.insert(labels.end(), lines.begin(), lines.end());
  return labels;
}

}  // namespace trajlab
