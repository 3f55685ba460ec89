#pragma once
// What a recovery copy holds: the unsaved scenario exactly as the project file would hold it (its
// "view" included), the file it belongs to and when it was written. The copy is a JSON object
//   {"trajlab_recovery": 1, "saved_at": "2024-05-01T12:00:03.250Z", "file": "/abs/x.json" | null,
//    "scenario": {…the project file's object…}}
// so that a person can cut the scenario out of a copy TrajLab no longer reads.

#include <QDateTime>
#include <QString>
#include <string>

#include "scenario/scenario.h"

namespace trajlab {

struct RecoveryCopy {
  Scenario scenario;  // the unsaved work, viewJson = the window's view when it was written
  QString fileName;   // absolute name of the project's file; "" = never saved (untitled)
  QDateTime savedAt;  // when the copy was written (UTC)
};

// The format number this version writes and reads ("trajlab_recovery").
constexpr int kRecoveryFormat = 1;

// The copy's file text (2-space indented JSON).
std::string recoveryCopyToJson(const RecoveryCopy& copy);

// Reads the copy FILE (a regular file of at most limits::kMaxInputFileBytes). Throws Error naming
// FILE, the key, the value and the rule: "FILE: trajlab_recovery = 2 must be 1 (the recovery copy
// format this version reads)", "cannot read FILE: it is a folder", "FILE: not valid JSON: …",
// "FILE: scenario: …" (the scenario's own problems, as opening a project file reports them).
RecoveryCopy readRecoveryCopy(const QString& file);

// Deletes the copy FILE when it is there. Throws Error "cannot remove FILE: reason".
void removeRecoveryCopy(const QString& file);

}  // namespace trajlab
