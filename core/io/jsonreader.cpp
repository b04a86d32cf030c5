#include "io/jsonreader.h"

#include "base/fielderror.h"
#include "base/plaintext.h"

#include <QJsonDocument>
#include <QJsonParseError>
#include <QLocale>

#include <cmath>

namespace gs {

std::optional<QJsonObject> JsonReader::parse(const QByteArray& data)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(data, &pe);
    if (pe.error != QJsonParseError::NoError) {
        const QByteArray before = data.left(pe.offset);
        const qsizetype line = before.count('\n') + 1;
        const qsizetype col = pe.offset - (before.lastIndexOf('\n') + 1) + 1;
        m_error = QStringLiteral("%1: line %2, column %3: invalid JSON: %4")
                      .arg(m_file)
                      .arg(line)
                      .arg(col)
                      .arg(pe.errorString());
        return std::nullopt;
    }
    if (!doc.isObject()) {
        m_error = QStringLiteral("%1: the document must be a JSON object").arg(m_file);
        return std::nullopt;
    }
    return doc.object();
}

QString JsonReader::describe(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Undefined: return QStringLiteral("(missing)");
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Bool: return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double: return QString::number(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    case QJsonValue::String: return formatText(v.toString());
    case QJsonValue::Array: return QStringLiteral("[array of %1]").arg(v.toArray().size());
    case QJsonValue::Object: return QStringLiteral("{object}");
    }
    return QString();
}

void JsonReader::fail(const QString& path, const QString& valueText, const QString& reason)
{
    if (m_error.isEmpty())
        m_error = QStringLiteral("%1: %2 = %3: %4")
                      .arg(escapeUnprintable(m_file), m_base.isEmpty() ? path : join(m_base, path), valueText, reason);
}

void JsonReader::header(const QJsonObject& root, const char* format, int version)
{
    const QString f = string(root, "format", QString());
    if (ok() && f != QLatin1String(format))
        fail(QStringLiteral("format"), QJsonValue(f), QStringLiteral("must be \"%1\"").arg(QLatin1String(format)));
    const int v = integer(root, "version", QString());
    if (ok() && v != version)
        fail(QStringLiteral("version"), QString::number(v),
             QStringLiteral("unsupported version (this build reads version %1)").arg(version));
}

void JsonReader::onlyKeys(const QJsonObject& o, const QString& path, std::initializer_list<const char*> allowed)
{
    QStringList names;
    for (const char* a : allowed)
        names << QString::fromLatin1(a);
    onlyKeys(o, path, names);
}

void JsonReader::onlyKeys(const QJsonObject& o, const QString& path, const QStringList& allowed)
{
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!allowed.contains(it.key())) {
            fail(join(path, it.key()), it.value(),
                 QStringLiteral("unknown field (expected one of: %1)").arg(allowed.join(QStringLiteral(", "))));
            return;
        }
}

QJsonValue JsonReader::require(const QJsonObject& o, const char* key, const QString& path)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        fail(join(path, QString::fromLatin1(key)), v, QStringLiteral("required field is missing"));
    return v;
}

QJsonObject JsonReader::object(const QJsonObject& o, const char* key, const QString& path)
{
    const QJsonValue v = require(o, key, path);
    if (!ok())
        return {};
    if (!v.isObject())
        fail(join(path, QString::fromLatin1(key)), v, QStringLiteral("must be an object"));
    return v.toObject();
}

QJsonArray JsonReader::array(const QJsonObject& o, const char* key, const QString& path)
{
    const QJsonValue v = require(o, key, path);
    if (!ok())
        return {};
    if (!v.isArray())
        fail(join(path, QString::fromLatin1(key)), v, QStringLiteral("must be an array"));
    return v.toArray();
}

QString JsonReader::string(const QJsonObject& o, const char* key, const QString& path)
{
    const QJsonValue v = require(o, key, path);
    if (!ok())
        return {};
    if (!v.isString())
        fail(join(path, QString::fromLatin1(key)), v, QStringLiteral("must be a string"));
    return v.toString();
}

QString JsonReader::name(const QJsonObject& o, const char* key, const QString& path)
{
    const QString s = string(o, key, path);
    if (const QString why = nameProblem(s); ok() && !why.isEmpty())
        fail(join(path, QString::fromLatin1(key)), QJsonValue(s), why);
    return s;
}

QString JsonReader::text(const QJsonObject& o, const char* key, const QString& path)
{
    const QString s = string(o, key, path);
    QString rest = s;
    rest.remove(u'\n').remove(u'\t');
    if (const qsizetype at = firstUnprintable(rest); ok() && at >= 0)
        fail(join(path, QString::fromLatin1(key)), QJsonValue(s),
             QStringLiteral("free text may hold line breaks and tabs, no other control character"));
    return s;
}

double JsonReader::numberAt(const QJsonValue& v, const QString& path)
{
    if (!ok())
        return std::nan("");
    if (!v.isDouble()) {
        fail(path, v, QStringLiteral("must be a number"));
        return std::nan("");
    }
    const double d = v.toDouble();
    if (!std::isfinite(d)) {
        fail(path, v, QStringLiteral("must be a finite number"));
        return std::nan("");
    }
    return d;
}

double JsonReader::number(const QJsonObject& o, const char* key, const QString& path)
{
    const QJsonValue v = require(o, key, path);
    return numberAt(v, join(path, QString::fromLatin1(key)));
}

std::optional<double> JsonReader::optionalNumber(const QJsonObject& o, const char* key, const QString& path)
{
    if (!o.contains(QLatin1String(key)))
        return std::nullopt;
    return number(o, key, path);
}

int JsonReader::integer(const QJsonObject& o, const char* key, const QString& path)
{
    const double d = number(o, key, path);
    if (!ok())
        return 0;
    if (d != std::floor(d)) {
        fail(join(path, QString::fromLatin1(key)), QString::number(d, 'g', QLocale::FloatingPointShortest),
             QStringLiteral("must be an integer"));
        return 0;
    }
    if (std::abs(d) > 2147483647.0) {
        fail(join(path, QString::fromLatin1(key)), QString::number(d, 'g', QLocale::FloatingPointShortest),
             QStringLiteral("must lie in [-2147483647, 2147483647]"));
        return 0;
    }
    return int(d);
}

long long JsonReader::integer64(const QJsonObject& o, const char* key, const QString& path)
{
    const double d = number(o, key, path);
    if (!ok())
        return 0;
    if (d != std::floor(d) || std::abs(d) > 9007199254740992.0) {
        fail(join(path, QString::fromLatin1(key)), QString::number(d, 'g', QLocale::FloatingPointShortest),
             QStringLiteral("must be an integer of at most 2^53 in magnitude"));
        return 0;
    }
    return (long long)d;
}

double JsonReader::nonNegative(double v, const QString& path)
{
    if (ok() && !(v >= 0.0))
        fail(path, QString::number(v, 'g', QLocale::FloatingPointShortest), QStringLiteral("must be >= 0"));
    return v;
}

}  // namespace gs
