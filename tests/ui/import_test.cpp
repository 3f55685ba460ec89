// File ▸ Import… and a drop of a drawing: the path replaced by the file's, as one undoable edit.

#include <numbers>

#include "common/resource_dir.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

using ImportTest = WindowTest;

QString slotFile() {
  return QString::fromStdString(resourceDir() + "/examples/slot.ngc");
}

TEST_F(ImportTest, FileImportReplacesThePathByTheGcodePartUndoably) {
  dialogs->openAnswer = slotFile();
  QAction* import = menuAction(*window, "&File", "&Import…");
  ASSERT_NE(import, nullptr);
  import->trigger();
  settle();
  EXPECT_TRUE(dialogs->errors.empty()) << dialogs->errors.front().toStdString();
  EXPECT_TRUE(dialogs->openFilter.startsWith("Drawings (*.ngc"));
  const Scenario& s = project()->scenario();
  ASSERT_EQ(s.path.type, PathSpec::Type::Compound);
  EXPECT_EQ(s.path.start, Vec2(0.4, -0.05));
  ASSERT_EQ(s.path.pieces.size(), 3u);
  EXPECT_EQ(s.path.pieces[1].kind, PathPiece::Kind::Arc);
  EXPECT_NEAR(shown().prepared.path.length(), 0.1 + 0.05 * std::numbers::pi, 1e-12);
  // The robot and planner stay; one Undo brings the line back.
  EXPECT_EQ(s.planner.method, paperExample().planner.method);
  project()->undoStack()->undo();
  settle();
  EXPECT_EQ(project()->scenario().path.type, PathSpec::Type::Polyline);
}

TEST_F(ImportTest, DroppingAGcodeFileImportsIt) {
  EXPECT_TRUE(dropFile(slotFile()));
  EXPECT_TRUE(dialogs->errors.empty()) << dialogs->errors.front().toStdString();
  EXPECT_EQ(project()->scenario().path.type, PathSpec::Type::Compound);
  EXPECT_TRUE(project()->fileName().isEmpty());  // imported, not opened
}

TEST_F(ImportTest, ABadDrawingIsShownInTheErrorDialogAndChangesNothing) {
  const QString file = dir.filePath("bad.ngc");
  writeFile(file, "G0 X400\nG1 X450\nG7 X1\n");
  dialogs->openAnswer = file;
  menuAction(*window, "&File", "&Import…")->trigger();
  settle();
  ASSERT_EQ(dialogs->errors.size(), 1u);
  EXPECT_TRUE(dialogs->errors[0].contains("bad.ngc:3: G7 is not read"))
      << dialogs->errors[0].toStdString();
  EXPECT_EQ(project()->scenario(), paperExample());
}

}  // namespace
}  // namespace trajlab
