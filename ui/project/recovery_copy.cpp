#include "project/recovery_copy.h"

#include <QDir>
#include <QFile>
#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/file_io.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"
#include "scenario/strict_json.h"

namespace trajlab {

namespace {

constexpr std::array<const char*, 4> kKeys{"trajlab_recovery", "saved_at", "file", "scenario"};

// "FILE: KEY = VALUE must be RULE".
Error badValue(const std::string& file, const std::string& key, const Json& value,
               const std::string& rule) {
  return Error(file + ": " + key + " = " + shownJson(value) + " must be " + rule);
}

}  // namespace

std::string recoveryCopyToJson(const RecoveryCopy& copy) {
  Json root = Json::object();
  root["trajlab_recovery"] = kRecoveryFormat;
  root["saved_at"] = copy.savedAt.toUTC().toString(Qt::ISODateWithMs).toStdString();
  root["file"] = copy.fileName.isEmpty() ? Json() : Json(copy.fileName.toStdString());
  root["scenario"] = parseStrictJson(scenarioToJson(copy.scenario));
  return root.dump(2) + "\n";
}

RecoveryCopy readRecoveryCopy(const QString& fileName) {
  const std::string file = fileName.toStdString();
  const std::string text = readFile(file);  // regular files of bounded size only
  Json root;
  try {
    root = parseStrictJson(text);
  } catch (const JsonError& e) {
    throw Error(file + ": " + e.what());
  }
  if (!root.is_object())
    throw Error(file + ": the copy must be a JSON object, not " + shownJson(root));

  // Exactly the four keys, each of its form.
  for (const auto& [key, value] : root.items())
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      throw Error(file + ": " + key +
                  ": unknown key (a recovery copy holds trajlab_recovery, saved_at, file and "
                  "scenario)");
  for (const char* key : kKeys)
    if (!root.contains(key)) throw Error(file + ": " + key + " is missing");
  const Json& format = root["trajlab_recovery"];
  if (!format.is_number_integer() || format.get<long long>() != kRecoveryFormat)
    throw badValue(
        file, "trajlab_recovery", format,
        std::to_string(kRecoveryFormat) + " (the recovery copy format this version reads)");
  RecoveryCopy copy;
  const Json& savedAt = root["saved_at"];
  if (savedAt.is_string())
    copy.savedAt = QDateTime::fromString(QString::fromStdString(savedAt.get<std::string>()),
                                         Qt::ISODateWithMs);
  if (!copy.savedAt.isValid())
    throw badValue(file, "saved_at", savedAt, "a time such as \"2024-05-01T12:00:03.250Z\"");
  const Json& owner = root["file"];
  if (owner.is_string()) copy.fileName = QString::fromStdString(owner.get<std::string>());
  if (!owner.is_null() && !(owner.is_string() && QDir::isAbsolutePath(copy.fileName)))
    throw badValue(file, "file", owner, "an absolute file name, or null (never saved)");

  // The scenario, checked as opening the project file checks it (its view too).
  const std::string source = file + ": scenario";
  if (!root["scenario"].is_object())
    throw badValue(file, "scenario", root["scenario"], "a scenario object");
  copy.scenario = parseScenario(root["scenario"].dump(), source);
  return copy;
}

void removeRecoveryCopy(const QString& file) {
  QFile copy(file);
  if (copy.exists() && !copy.remove())
    throw Error("cannot remove " + file.toStdString() + ": " + copy.errorString().toStdString());
}

}  // namespace trajlab
