#include "export/codetext.h"

#include "base/plaintext.h"

#include <QStringList>

namespace gs {

QByteArray cLineComment(const QString& text)
{
    QStringList parts = text.split(u'\\');
    for (QString& p : parts)
        p = escapeUnprintable(p);
    QString out = parts.join(QStringLiteral("\\x5c"));
    for (qsizetype at = out.indexOf(QStringLiteral("??")); at >= 0; at = out.indexOf(QStringLiteral("??"), at))
        out.replace(at + 1, 1, QStringLiteral("\\x3f"));
    return out.toUtf8();
}

QByteArray pythonComment(const QString& text) { return escapeUnprintable(text).toUtf8(); }

QByteArray pythonString(const QString& text)
{
    QString body = escapeUnprintable(text);
    body.replace(u'"', QStringLiteral("\\\""));
    return '"' + body.toUtf8() + '"';
}

QByteArray maestroComment(const QString& text)
{
    QByteArray out;
    const QString escaped = escapeUnprintable(text);
    for (qsizetype i = 0; i < escaped.size(); ++i) {
        const QChar c = escaped[i];
        if (c.unicode() < 0x80)
            out += char(c.unicode());
        else
            out += "\\u" + QByteArray::number(c.unicode(), 16).rightJustified(4, '0');
    }
    return out;
}

}  // namespace gs
