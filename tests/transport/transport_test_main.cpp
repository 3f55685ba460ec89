// transport_tests' main: a QCoreApplication exists (never run), as in a program's main() that
// opens serial links (core/transport/link_open.h), and Qt's messages are recorded for the tests.

#include <gtest/gtest.h>

#include <QCoreApplication>

#include "qt_messages.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QCoreApplication application(argc, argv);
  trajlab::recordQtMessages();
  return RUN_ALL_TESTS();
}
