#pragma once
// Whole-file writes and reads for tests that arrange files on disk (plain QFile: the code under test is what
// writes through QSaveFile).

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTest>

namespace test {

/// Writes `data` to `path`; a failure fails the calling test (its QVERIFY returns from this helper only).
inline void writeFile(const QString& path, const QByteArray& data)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly), qPrintable(path + QStringLiteral(": ") + f.errorString()));
    QCOMPARE(f.write(data), data.size());
}

/// The file's bytes, or empty when it cannot be read.
inline QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace test
