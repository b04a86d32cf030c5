#pragma once
// Whole-file reads and atomic writes, with messages that name the file. Shared by every file format.

#include <QByteArray>
#include <QString>

namespace gs {

/// Empty on success (then `data` holds the file), otherwise "path: cannot read: reason".
QString readWholeFile(const QString& path, QByteArray& data);
/// Writes through QSaveFile: on any failure the previous file is untouched. Empty on success, otherwise
/// "path: cannot write: reason".
QString writeFileAtomically(const QString& path, const QByteArray& data);

}  // namespace gs
