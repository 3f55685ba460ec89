#include "view3d/gl_support.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

namespace trajlab {

void useMujocoGlFormat() {
  // Asking for 3.0 or newer gives a core context with Mesa even with CompatibilityProfile set,
  // and MuJoCo 2.2 then fails ("ARB_framebuffer_object required").
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(2, 1);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

QString openGlUnavailableReason() {
  static const QString reason = [] {
    const QString platform = QGuiApplication::platformName();
    // These platforms create no native windows: an OpenGL widget cannot be shown there.
    if (platform == "offscreen" || platform == "minimal")
      return QObject::tr("the \"%1\" platform has no OpenGL windows").arg(platform);
    QOpenGLContext context;
    if (!context.create()) return QObject::tr("no OpenGL context could be created");
    QOffscreenSurface surface;
    surface.create();
    if (!context.makeCurrent(&surface)) return QObject::tr("the OpenGL context does not work");
    const QSurfaceFormat format = context.format();
    const bool compatible = format.profile() != QSurfaceFormat::CoreProfile &&
                            format.renderableType() == QSurfaceFormat::OpenGL;
    context.doneCurrent();
    if (!compatible)
      return QObject::tr("OpenGL %1.%2 without a compatibility profile")
          .arg(format.majorVersion())
          .arg(format.minorVersion());
    return QString();
  }();
  return reason;
}

}  // namespace trajlab
