#pragma once
// Gait files (schema: docs/gait-file.md).
// CSV: a header row and one row per frame, angles in degrees, positions in metres: readable as-is by a
//   spreadsheet, pandas or PlotJuggler. Its quality report goes beside it, in FILE.csv.quality.json.
// JSON: "format": "gaitswarm-gait", "version": 2, with the robot, the parameters (swing keyframes included), the
//   quality report and the frames; it reads back exactly: every value as stored (angles to the last bit a degree
//   conversion keeps). Version 1 files (the same without keyframes) read too.
// Writes are atomic (QSaveFile).

#include "gait/gaitgenerator.h"
#include "io/fileio.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>

namespace gs {

inline constexpr int kGaitFormatVersion = 2;  ///< the JSON's version written; 1 (no "gait.keyframes") is read too
inline constexpr int kOldestGaitFormatVersion = 1;
inline constexpr int kGaitQualityFormatVersion = 1;  ///< FILE.csv.quality.json (unchanged by keyframes)

/// The CSV columns, in order (documented in docs/gait-file.md).
QStringList gaitCsvColumns();
QByteArray gaitToCsv(const Gait& gait);
QJsonObject qualityToJson(const QualityReport& q);
QJsonObject gaitToJson(const Gait& gait);

/// Writes FILE.csv (plus FILE.csv.quality.json) or FILE.json by the suffix. Empty on success; on a failure no
/// file is replaced.
QString saveGait(const Gait& gait, const QString& path);
/// What saveGait() writes, for a caller that writes it together with other files; empty with `error` set for an
/// unknown suffix.
std::vector<OutputFile> gaitOutputFiles(const Gait& gait, const QString& path, QString* error = nullptr);
/// FILE.csv's quality report: FILE.csv.quality.json.
QString gaitQualityPath(const QString& csvPath);

struct GaitLoad {
    std::optional<Gait> gait;
    QString error;
};
GaitLoad parseGaitJson(const QByteArray& json, const QString& fileLabel);
GaitLoad loadGaitJson(const QString& path);

}  // namespace gs
