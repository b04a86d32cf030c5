#pragma once
// Reads typed values out of a QJsonObject while tracking the JSON path, so every rejection names the file,
// the path, the value and the reason. The first error wins; later reads become no-ops returning NaN/empty.

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <initializer_list>
#include <optional>

namespace gs {

class JsonReader {
public:
    /// `basePath` prefixes every path (for objects embedded in a larger file, e.g. "robot").
    explicit JsonReader(QString file, QString basePath = QString())
        : m_file(std::move(file))
        , m_base(std::move(basePath))
    {
    }

    bool ok() const { return m_error.isEmpty(); }
    /// "file: path = value: reason"
    const QString& error() const { return m_error; }

    /// Parses a whole document that must be an object; on failure sets error() with line and column.
    std::optional<QJsonObject> parse(const QByteArray& data);

    static QString join(const QString& path, const QString& key) { return path.isEmpty() ? key : path + u'.' + key; }
    static QString index(const QString& path, qsizetype i) { return QStringLiteral("%1[%2]").arg(path).arg(i); }
    static QString describe(const QJsonValue& v);

    void fail(const QString& path, const QString& valueText, const QString& reason);
    void fail(const QString& path, const QJsonValue& v, const QString& reason) { fail(path, describe(v), reason); }

    /// Checks the "format" and "version" members every GaitSwarm file starts with.
    void header(const QJsonObject& root, const char* format, int version);
    /// Rejects keys outside `allowed` (a typo must not silently fall back to a default).
    void onlyKeys(const QJsonObject& o, const QString& path, std::initializer_list<const char*> allowed);
    void onlyKeys(const QJsonObject& o, const QString& path, const QStringList& allowed);

    QJsonObject object(const QJsonObject& o, const char* key, const QString& path);
    QJsonArray array(const QJsonObject& o, const char* key, const QString& path);
    QString string(const QJsonObject& o, const char* key, const QString& path);
    /// A string that names something (a robot, a joint, a project): printable text, at most kMaxNameLength
    /// characters (base/plaintext.h), else refused.
    QString name(const QJsonObject& o, const char* key, const QString& path);
    /// Free text (a robot's `source`): line breaks and tabs allowed, no other control character.
    QString text(const QJsonObject& o, const char* key, const QString& path);
    /// A finite number; NaN after an error.
    double number(const QJsonObject& o, const char* key, const QString& path);
    std::optional<double> optionalNumber(const QJsonObject& o, const char* key, const QString& path);
    int integer(const QJsonObject& o, const char* key, const QString& path);
    /// An integer up to 2^53 in magnitude (what a JSON number holds exactly), for counts.
    long long integer64(const QJsonObject& o, const char* key, const QString& path);
    double numberAt(const QJsonValue& v, const QString& path);

    double nonNegative(double v, const QString& path);

private:
    QJsonValue require(const QJsonObject& o, const char* key, const QString& path);
    QString m_file;
    QString m_base;
    QString m_error;
};

}  // namespace gs
