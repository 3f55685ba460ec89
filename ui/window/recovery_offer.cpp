#include "window/recovery_offer.h"

#include <QFileInfo>
#include <QStatusBar>

#include "project/project.h"
#include "project/recovery_keeper.h"
#include "scenario/view_state.h"
#include "window/main_window.h"

namespace trajlab {

namespace {

// What the work belongs to, in words: "“x.json” (/abs/x.json)" or "the untitled scenario “name”".
QString workName(const RecoveryCopy& copy) {
  if (copy.fileName.isEmpty())
    return QObject::tr("the untitled scenario “%1”")
        .arg(QString::fromStdString(copy.scenario.name));
  return QObject::tr("“%1” (%2)").arg(QFileInfo(copy.fileName).fileName(), copy.fileName);
}

// Reports a copy that cannot be read and moves it aside, where it is not offered again.
void reportUnreadable(MainWindow& window, Dialogs& dialogs, ClaimedCopy& claimed,
                      const QString& why) {
  QString text = QObject::tr("A recovery copy cannot be read:\n%1\n\n").arg(why);
  try {
    text += QObject::tr("It was moved aside to %1, where TrajLab does not offer it again.")
                .arg(claimed.keepAside());
  } catch (const std::exception& e) {
    text += QObject::tr("It stays where it is and is reported again at the next start (%1).")
                .arg(e.what());
  }
  dialogs.error(&window, QObject::tr("Recovery copy unreadable"), text);
}

// Deletes a copy, or says why it could not be.
void discard(MainWindow& window, Dialogs& dialogs, ClaimedCopy& claimed) {
  try {
    claimed.discard();
  } catch (const std::exception& e) {
    dialogs.error(&window, QObject::tr("Recovery copy not deleted"), e.what());
  }
}

}  // namespace

bool offerRecovery(MainWindow& window, RecoveryKeeper& keeper, Dialogs& dialogs,
                   std::optional<Dialogs::RecoveryChoice> answer) {
  const auto orphans = keeper.store().claimOrphans();
  for (size_t i = 0; i < orphans.size(); ++i) {
    ClaimedCopy& claimed = *orphans[i];
    RecoveryCopy copy;
    try {
      copy = claimed.read();
    } catch (const std::exception& e) {
      reportUnreadable(window, dialogs, claimed, e.what());
      continue;
    }
    const auto choice =
        answer ? *answer : dialogs.askRestore(&window, workName(copy), copy.savedAt);
    if (choice == Dialogs::RecoveryChoice::Later) continue;
    if (choice == Dialogs::RecoveryChoice::Discard) {
      discard(window, dialogs, claimed);
      continue;
    }
    // Restore: the work on the window, its own copy written, only then the old copy deleted.
    window.project()->recover(copy.scenario, copy.fileName);
    window.applyViewState(viewStateFromJson(copy.scenario.viewJson));
    if (keeper.writeNow())
      discard(window, dialogs, claimed);
    else
      dialogs.error(&window, QObject::tr("Recovery copy kept"),
                    QObject::tr("The work is restored, but this window's recovery copy could not "
                                "be written, so the copy it came from stays: %1")
                        .arg(claimed.file()));
    const size_t left = orphans.size() - i - 1;
    window.statusBar()->showMessage(
        left == 0 ? QObject::tr("Restored the unsaved work on %1").arg(workName(copy))
                  : QObject::tr("Restored the unsaved work on %1; %2 more recovery copies are "
                                "kept for the next start")
                        .arg(workName(copy))
                        .arg(left),
        10000);
    return true;
  }
  return false;
}

}  // namespace trajlab
