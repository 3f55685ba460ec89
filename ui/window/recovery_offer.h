#pragma once
// At start: the recovery copies left by TrajLab instances that did not exit cleanly, offered one
// by one, newest first (Restore / Discard / Later). A copy that cannot be read is reported (its
// name, what is wrong and the rule) and moved aside, never deleted. Restored work gets this
// instance's own copy before the copy it came from is deleted, so a crash at any moment loses
// nothing.

#include <optional>

#include "window/dialogs.h"

namespace trajlab {

class MainWindow;
class RecoveryKeeper;

// Offers the orphaned copies in `keeper`'s folder through `dialogs`, or answers with `answer`
// when it is set (--recovery). Restore puts the copy's scenario and view on `window` as unsaved
// work belonging to the copy's file (Project::recover) and ends the offer: copies not yet offered
// stay for the next start, as the status bar says. Call it at start, before anything is edited.
// True when a copy was restored.
bool offerRecovery(MainWindow& window, RecoveryKeeper& keeper, Dialogs& dialogs,
                   std::optional<Dialogs::RecoveryChoice> answer);

}  // namespace trajlab
