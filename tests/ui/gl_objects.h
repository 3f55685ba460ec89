#pragma once
// Counts the OpenGL objects alive in a widget's context: textures, buffers, renderbuffers and
// framebuffers, and display lists (MuJoCo 2.2 keeps its meshes and fonts in lists), by asking
// glIs* of every name from 1 up to one past the highest name a new object of each kind gets.

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <algorithm>
#include <ostream>

namespace trajlab {

struct GlObjects {
  int textures = 0, buffers = 0, renderbuffers = 0, framebuffers = 0, lists = 0;
  bool operator==(const GlObjects&) const = default;
};

inline std::ostream& operator<<(std::ostream& out, const GlObjects& g) {
  return out << g.textures << " textures, " << g.buffers << " buffers, " << g.renderbuffers
             << " renderbuffers, " << g.framebuffers << " framebuffers, " << g.lists
             << " display lists";
}

inline GlObjects countGlObjects(QOpenGLWidget* widget) {
  widget->makeCurrent();
  QOpenGLContext* context = widget->context();
  QOpenGLExtraFunctions* gl = context->extraFunctions();
  using IsList = unsigned char (*)(GLuint);
  using GenLists = GLuint (*)(GLsizei);
  using DeleteLists = void (*)(GLuint, GLsizei);
  const auto isList = reinterpret_cast<IsList>(context->getProcAddress("glIsList"));
  const auto genLists = reinterpret_cast<GenLists>(context->getProcAddress("glGenLists"));
  const auto deleteLists = reinterpret_cast<DeleteLists>(context->getProcAddress("glDeleteLists"));
  // The highest name in use is below the one the driver hands out next (Mesa counts up); the
  // scan goes a margin beyond in case a freed name below was handed out again.
  constexpr GLuint kMargin = 4096;
  GLuint probe[4] = {};
  gl->glGenTextures(1, &probe[0]);
  gl->glGenBuffers(1, &probe[1]);
  gl->glGenRenderbuffers(1, &probe[2]);
  gl->glGenFramebuffers(1, &probe[3]);
  const GLuint list = genLists(1);
  gl->glDeleteTextures(1, &probe[0]);
  gl->glDeleteBuffers(1, &probe[1]);
  gl->glDeleteRenderbuffers(1, &probe[2]);
  gl->glDeleteFramebuffers(1, &probe[3]);
  deleteLists(list, 1);
  const GLuint end = std::max({probe[0], probe[1], probe[2], probe[3], list}) + kMargin;
  GlObjects count;
  for (GLuint name = 1; name < end; ++name) {
    count.textures += gl->glIsTexture(name) ? 1 : 0;
    count.buffers += gl->glIsBuffer(name) ? 1 : 0;
    count.renderbuffers += gl->glIsRenderbuffer(name) ? 1 : 0;
    count.framebuffers += gl->glIsFramebuffer(name) ? 1 : 0;
    count.lists += isList(name) ? 1 : 0;
  }
  widget->doneCurrent();
  return count;
}

}  // namespace trajlab
