#pragma once
// What the 3D view needs from the platform's OpenGL: MuJoCo 2.2 renders with the fixed-function
// pipeline, so it needs a compatibility context, which the default surface format must ask for
// before the QApplication exists. The offscreen platform (headless widget tests) has no OpenGL
// widgets at all, so the 3D dock asks first whether it may create one.

#include <QString>

namespace trajlab {

// Sets the default surface format to OpenGL 2.1 with no profile (Mesa then answers with its
// newest compatibility context), depth 24, stencil 8, no multisampling in Qt's own framebuffer.
// Call before constructing the QApplication.
void useMujocoGlFormat();

// Empty when the running platform can show an OpenGL widget with a compatibility context; else
// why not, for the user.
QString openGlUnavailableReason();

}  // namespace trajlab
