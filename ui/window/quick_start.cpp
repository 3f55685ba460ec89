#include "window/quick_start.h"

#include <QObject>

namespace trajlab {

QString quickStartHtml() {
  return QObject::tr(
      "<h3>Draw a path</h3>"
      "<table>"
      "<tr><td><b>V</b></td><td>select: drag knots, vertices or the arc's handles; "
      "<b>Delete</b> removes a vertex</td></tr>"
      "<tr><td><b>L</b></td><td>line: drag, or click twice</td></tr>"
      "<tr><td><b>P</b></td><td>polyline: click the points, double-click or <b>Enter</b> ends, "
      "<b>Backspace</b> drops the last, <b>Esc</b> cancels</td></tr>"
      "<tr><td><b>A</b></td><td>arc: click the centre, the start, then move round and click the "
      "end</td></tr>"
      "<tr><td><b>D</b></td><td>freehand: drag</td></tr>"
      "<tr><td><b>G</b> · <b>F</b></td><td>snap to the grid · fit the path into view (wheel "
      "zooms, right-drag pans)</td></tr>"
      "</table>"
      "<p>A point the arm cannot reach is refused where the cursor is, with the reason. Dragging "
      "a knot turns the path into the polyline through the knots.</p>"
      "<h3>Tune and compare</h3>"
      "<p>The <b>Parameters</b> on the left re-plan at once: method, knot count n, end factor s, "
      "block size, blend ratio, timing, servo period, robot. A combination a method cannot plan "
      "is explained beside the control; the last valid result stays on screen. Large scenarios "
      "plan in the background: the status bar shows the progress and <b>Cancel</b>.</p>"
      "<p><b>Table 2</b> (bottom) lists every method for θ1, θ2 or the worse of the two; click a "
      "header to sort, the best value of each column is green, ✓ overlays a method, a "
      "double-click makes it current. On the paper's example the paper's own Table 2 is beside "
      "it.</p>"
      "<h3>The plots</h3>"
      "<p>Rows: joint position (joint limits dashed), velocity, acceleration (velocity jumps as "
      "δ arrows), and the path error (joint, left axis; Cartesian, right axis) against time. "
      "Dotted lines are the knots P0…Pn, shaded bands the planning blocks. Hover for values, "
      "drag to pan, wheel to zoom time, <b>R</b> or double-click resets.</p>"
      "<h3>Keys</h3>"
      "<table>"
      "<tr><td><b>Space</b></td><td>play / pause</td></tr>"
      "<tr><td><b>PageUp</b> · <b>PageDown</b></td><td>previous / next knot</td></tr>"
      "<tr><td><b>Home</b> · <b>End</b></td><td>start / end of the motion</td></tr>"
      "<tr><td><b>Ctrl+Z</b> · <b>Ctrl+Shift+Z</b></td><td>undo / redo every edit</td></tr>"
      "<tr><td><b>Ctrl+1</b> … <b>Ctrl+9</b></td><td>the first nine methods</td></tr>"
      "<tr><td><b>Ctrl+S</b> · <b>Ctrl+Shift+S</b></td><td>save · save as</td></tr>"
      "<tr><td><b>Ctrl+E</b> · <b>Ctrl+Shift+E</b></td><td>export the trajectory · the "
      "plots</td></tr>"
      "</table>"
      "<p>The playback keys work whenever no text is being edited (press <b>Enter</b> to commit "
      "a typed value).</p>");
}

}  // namespace trajlab
