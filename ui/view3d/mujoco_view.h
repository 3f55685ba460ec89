#pragma once
// An OpenGL widget that shows a MuJoCo model with MuJoCo's own renderer. It keeps MuJoCo's three
// layers apart: the caller owns the engine (mjModel, mjData: it sets the pose), this widget builds
// the abstract scene (mjv_: the model's geoms at that pose, then the caller's decorations) and
// renders it (mjr_) into MuJoCo's offscreen buffer, which it copies into Qt's framebuffer (MuJoCo
// cannot draw into Qt's framebuffer directly: it rebinds framebuffer 0).
// Mouse: left-drag rotates, right-drag pans (Shift: in the horizontal plane), wheel or middle-drag
// zooms, double-click centres on the point under the cursor; ← and → ask for a step in time.
// The GL resources (mjrContext) are made in paintGL for the current model and viewport size and
// freed whenever Qt's context goes away (undocking makes a new one).

#include <mujoco/mujoco.h>

#include <QOpenGLWidget>
#include <QPointF>
#include <functional>

namespace trajlab {

class MujocoView : public QOpenGLWidget {
  Q_OBJECT
 public:
  // Adds decorations to the abstract scene after the model's own geoms (mjv_ calls only).
  using Decorator =
      std::function<void(const mjModel& model, const mjvOption& option, mjvScene& scene)>;

  explicit MujocoView(QWidget* parent = nullptr);
  ~MujocoView() override;

  // The model to show and the data holding its pose; not owned, null shows nothing. The caller
  // keeps both alive until it sets others (or null). The widget may raise the model's offscreen
  // buffer size (vis.global.offwidth/offheight) to fit the viewport.
  void setModel(mjModel* model, mjData* data);
  void setDecorator(Decorator decorator) { decorator_ = std::move(decorator); }

  const mjvCamera& camera() const { return camera_; }
  void setCamera(const mjvCamera& camera);

  // Geoms the abstract scene can hold: the model's, the ghosts' and the decorations.
  static constexpr int kMaxGeoms = 8000;
  // Wall time of the last frame's scene update and render [ms].
  double lastFrameMs() const { return lastFrameMs_; }

 signals:
  void stepRequested(int direction);  // ← (−1) or → (+1)

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QSize viewportPixels() const;  // the widget in device pixels
  void makeRenderContext(QSize viewport);
  void freeRenderContext();
  void releaseGl();  // frees the render context in Qt's context (which must still exist)
  void moveCamera(int action, QPointF delta);

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  unsigned modelGeneration_ = 0;  // counts setModel calls with a new model
  Decorator decorator_;
  mjvCamera camera_;
  mjvOption option_;
  mjvScene scene_;
  bool sceneMade_ = false;
  mjrContext render_;
  bool renderMade_ = false;
  unsigned renderGeneration_ = 0;  // the model generation render_ was made for
  QPointF lastMouse_;
  double lastFrameMs_ = 0;
};

}  // namespace trajlab
