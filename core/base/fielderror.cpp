#include "base/fielderror.h"

#include "base/plaintext.h"

#include <QLocale>
#include <QStringList>

#include <cmath>

namespace gs {

QString formatError(const FieldError& e) { return QStringLiteral("%1 = %2: %3").arg(e.path, e.value, e.reason); }

QString formatErrors(const FieldErrors& errors, const QString& file, const QString& prefix)
{
    QStringList lines;
    for (const FieldError& e : prefixed(errors, prefix))
        lines << (file.isEmpty() ? formatError(e) : QStringLiteral("%1: %2").arg(file, formatError(e)));
    return lines.join(u'\n');
}

FieldErrors prefixed(FieldErrors errors, const QString& prefix)
{
    if (!prefix.isEmpty())
        for (FieldError& e : errors)
            e.path = e.path.isEmpty() ? prefix : e.path.startsWith(u'[') ? prefix + e.path : prefix + u'.' + e.path;
    return errors;
}

QString formatValue(double v)
{
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15)
        return QString::number((long long)v);
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

QString formatConverted(double v)
{
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15)
        return QString::number((long long)v);
    return QString::number(v, 'g', 12);
}

QString formatText(const QString& s)
{
    QString shown = escapeUnprintable(s.size() <= 80 ? QStringView(s) : QStringView(s).left(60));
    shown.replace(u'"', QStringLiteral("\\\""));
    if (s.size() <= 80)
        return u'"' + shown + u'"';
    return QStringLiteral("\"%1…\" (%2 characters)").arg(shown).arg(s.size());
}

}  // namespace gs
