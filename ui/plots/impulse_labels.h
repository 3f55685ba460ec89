#pragma once
// Where the δ labels of the acceleration plot go: one label per knot with impulses, a line per
// joint ("δθ1 −32.7°/s"), in a band at the top of the row. Where neighbouring knots' labels would
// overlap, the knots merge into one label centred over them that names how many jumps it stands
// for and the largest ("δθ2 ×3, max 9.9°/s"), until no two labels overlap. So every impulse is
// on a label, and a label never covers another. Pure layout, in pixels: the plot places the texts.

#include <QFontMetrics>
#include <QMargins>
#include <QRect>
#include <QString>
#include <functional>
#include <vector>

namespace trajlab {

// One velocity jump: when, which joint (0, 1), how large (signed, in the unit written).
struct ImpulseMark {
  double t = 0;
  int joint = 0;
  double dv = 0;
};

// One line of a label: its text, the joint it is of, how many jumps it stands for, and its box in
// pixels (the text's bounding rect under `fm` with the padding, as QCPItemText draws it).
struct ImpulseLabel {
  QString text;
  int joint = 0;
  int count = 1;
  QRect box;
};

struct ImpulseLabelBand {
  std::function<double(double)> toPixel;  // time [s] → x [px]
  double left = 0, right = 0;             // the band's horizontal extent [px]
  int top = 0;                            // its top [px]: the first line's top
  double gap = 6;                         // the least space between two labels [px]
  QMargins padding;                       // around each line's text
  QString unit;                           // written after the values ("°/s")
};

// Lays out the labels of `marks` (any order; marks at the same time within 1e-9 s are one knot).
// Marks whose pixel x falls outside [left, right] are not labelled (out of view).
std::vector<ImpulseLabel> layOutImpulseLabels(const std::vector<ImpulseMark>& marks,
                                              const ImpulseLabelBand& band, const QFontMetrics& fm);

}  // namespace trajlab
