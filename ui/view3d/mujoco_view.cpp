#include "view3d/mujoco_view.h"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace trajlab {

MujocoView::MujocoView(QWidget* parent) : QOpenGLWidget(parent) {
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&render_);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
}

MujocoView::~MujocoView() {
  // The context may still exist (the widget dies before its window): free its resources now.
  if (renderMade_ && context()) releaseGl();
  if (sceneMade_) mjv_freeScene(&scene_);
}

void MujocoView::setModel(mjModel* model, mjData* data) {
  // Abstract scene (mjv_): sized for the model's geoms plus the caller's.
  if (sceneMade_) mjv_freeScene(&scene_);
  sceneMade_ = false;
  model_ = model;
  data_ = data;
  ++modelGeneration_;  // the GL resources follow in the next paintGL
  if (model_) {
    mjv_makeScene(model_, &scene_, kMaxGeoms);
    sceneMade_ = true;
    // Software GL (Mesa's llvmpipe, Xvfb) at 900 × 700: shadows, reflections and 4× MSAA cost
    // 2× each; without them the view keeps about 30 frames/s on this project's shared machine.
    scene_.flags[mjRND_SHADOW] = 0;
    scene_.flags[mjRND_REFLECTION] = 0;
    model_->vis.quality.offsamples = 0;
  }
  update();
}

void MujocoView::setCamera(const mjvCamera& camera) {
  camera_ = camera;
  update();
}

void MujocoView::initializeGL() {
  // A new Qt context (first show, or the dock moved to another window): the old one is gone with
  // everything MuJoCo made in it, which aboutToBeDestroyed freed.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &MujocoView::releaseGl);
}

void MujocoView::releaseGl() {
  makeCurrent();
  freeRenderContext();
  doneCurrent();
}

QSize MujocoView::viewportPixels() const {
  const double ratio = devicePixelRatioF();
  return {std::max(1, static_cast<int>(std::lround(width() * ratio))),
          std::max(1, static_cast<int>(std::lround(height() * ratio)))};
}

void MujocoView::makeRenderContext(QSize viewport) {
  // GL (mjr_): MuJoCo's offscreen buffer must hold the whole viewport; MuJoCo 2.2 cannot resize
  // it, so a larger widget makes the context anew with the model's offscreen size raised.
  freeRenderContext();
  model_->vis.global.offwidth = std::max(model_->vis.global.offwidth, viewport.width());
  model_->vis.global.offheight = std::max(model_->vis.global.offheight, viewport.height());
  mjr_makeContext(model_, &render_, mjFONTSCALE_100);
  renderMade_ = true;
  renderGeneration_ = modelGeneration_;
}

void MujocoView::freeRenderContext() {
  if (!renderMade_) return;
  mjr_freeContext(&render_);
  renderMade_ = false;
}

void MujocoView::paintGL() {
  QOpenGLExtraFunctions* gl = context()->extraFunctions();
  const QSize viewport = viewportPixels();
  if (!model_ || !data_) {
    gl->glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    gl->glClear(GL_COLOR_BUFFER_BIT);
    return;
  }
  QElapsedTimer clock;
  clock.start();
  if (!renderMade_ || renderGeneration_ != modelGeneration_ ||
      viewport.width() > render_.offWidth || viewport.height() > render_.offHeight)
    makeRenderContext(viewport);

  // Abstract scene (mjv_): the model's geoms at the pose in data_ (the caller ran mj_forward),
  // seen from the camera, then the caller's decorations.
  mjv_updateScene(model_, data_, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (decorator_) decorator_(*model_, option_, scene_);

  // GL (mjr_): render into MuJoCo's offscreen framebuffer, then copy the same rectangle into
  // Qt's framebuffer (resolving MuJoCo's multisampling), and give Qt its framebuffer back.
  const mjrRect rect{0, 0, viewport.width(), viewport.height()};
  mjr_setBuffer(mjFB_OFFSCREEN, &render_);
  mjr_render(rect, &scene_, &render_);
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, render_.offFBO);
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  gl->glBlitFramebuffer(0, 0, rect.width, rect.height, 0, 0, rect.width, rect.height,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
  lastFrameMs_ = clock.nsecsElapsed() * 1e-6;
}

// --- Camera ---

void MujocoView::moveCamera(int action, QPointF delta) {
  if (!model_) return;
  // Abstract camera (mjv_): MuJoCo scales motion by the viewport height, as in its simulate.
  mjv_moveCamera(model_, action, delta.x() / height(), delta.y() / height(), &scene_, &camera_);
  update();
}

void MujocoView::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->position();
  setFocus(Qt::MouseFocusReason);
}

void MujocoView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF delta = event->position() - lastMouse_;
  lastMouse_ = event->position();
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  if (event->buttons() & Qt::LeftButton)
    moveCamera(shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V, delta);
  else if (event->buttons() & Qt::RightButton)
    moveCamera(shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V, delta);
  else if (event->buttons() & Qt::MiddleButton)
    moveCamera(mjMOUSE_ZOOM, delta);
}

void MujocoView::wheelEvent(QWheelEvent* event) {
  // One notch (120) zooms as much as in MuJoCo's simulate.
  moveCamera(mjMOUSE_ZOOM, QPointF(0, -0.05 * height() * event->angleDelta().y() / 120.0));
  event->accept();
}

void MujocoView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (!model_ || !data_ || width() <= 0 || height() <= 0) return;
  // Abstract scene (mjv_): the model point under the cursor becomes the camera's look-at point.
  mjtNum point[3];
  int geom = -1, skin = -1;
  const double aspect = static_cast<double>(width()) / height();
  const double relX = event->position().x() / width();
  const double relY = 1.0 - event->position().y() / height();
  if (mjv_select(model_, data_, &option_, aspect, relX, relY, &scene_, point, &geom, &skin) >= 0) {
    std::copy(point, point + 3, camera_.lookat);
    update();
  }
}

void MujocoView::keyPressEvent(QKeyEvent* event) {
  if ((event->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier &&
      (event->key() == Qt::Key_Right || event->key() == Qt::Key_Left)) {
    emit stepRequested(event->key() == Qt::Key_Right ? +1 : -1);
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

}  // namespace trajlab
