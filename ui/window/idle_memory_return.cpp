#include "window/idle_memory_return.h"

#include <QCoreApplication>
#include <QEvent>

namespace trajlab {
namespace {

// The events that mean the window is busy: the user's input, and the deliveries of worker threads
// (their results and progress arrive as queued calls). Paints and timers do not count: an
// animation alone does not allocate for re-planning.
bool isActivity(QEvent::Type type) {
  switch (type) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::TouchUpdate:
    case QEvent::MetaCall:
      return true;
    default:
      return false;
  }
}

}  // namespace

IdleMemoryReturn::IdleMemoryReturn(std::chrono::milliseconds quiet, std::function<void()> giveBack,
                                   QObject* parent)
    : QObject(parent), giveBack_(std::move(giveBack)) {
  timer_.setSingleShot(true);
  timer_.setInterval(quiet);
  connect(&timer_, &QTimer::timeout, this, [this] { giveBack_(); });
  QCoreApplication::instance()->installEventFilter(this);
}

IdleMemoryReturn::~IdleMemoryReturn() {
  QCoreApplication::instance()->removeEventFilter(this);
}

bool IdleMemoryReturn::eventFilter(QObject* watched, QEvent* event) {
  if (isActivity(event->type())) timer_.start();
  return QObject::eventFilter(watched, event);
}

}  // namespace trajlab
