#include "base/plaintext.h"

#include <QChar>

namespace gs {

namespace {

QString hex(char32_t c, int digits) { return QStringLiteral("%1").arg(uint(c), digits, 16, QChar(u'0')); }

QString escapeOf(char32_t c)
{
    switch (c) {
    case U'\n': return QStringLiteral("\\n");
    case U'\r': return QStringLiteral("\\r");
    case U'\t': return QStringLiteral("\\t");
    default: break;
    }
    if (c < 0x100)
        return QStringLiteral("\\x") + hex(c, 2);
    if (c < 0x10000)
        return QStringLiteral("\\u") + hex(c, 4);
    return QStringLiteral("\\U") + hex(c, 8);
}

/// Calls `f(codePoint, indexInUtf16, lengthInUtf16)` for each code point; a lone surrogate is one code point.
template <typename F>
void forEachCodePoint(QStringView s, F f)
{
    for (qsizetype i = 0; i < s.size();) {
        const QChar c = s[i];
        if (c.isHighSurrogate() && i + 1 < s.size() && s[i + 1].isLowSurrogate()) {
            f(QChar::surrogateToUcs4(c, s[i + 1]), i, 2);
            i += 2;
        } else {
            f(char32_t(c.unicode()), i, 1);
            ++i;
        }
    }
}

}  // namespace

bool isUnprintable(char32_t c)
{
    if (c > 0x10FFFF || QChar::isSurrogate(c) || QChar::isNonCharacter(c))
        return true;
    switch (QChar::category(c)) {
    case QChar::Other_Control:
    case QChar::Other_Format:
    case QChar::Other_Surrogate:
    case QChar::Separator_Line:
    case QChar::Separator_Paragraph: return true;
    default: return false;
    }
}

qsizetype firstUnprintable(QStringView s)
{
    qsizetype at = -1;
    forEachCodePoint(s, [&](char32_t c, qsizetype i, qsizetype) {
        if (at < 0 && isUnprintable(c))
            at = i;
    });
    return at;
}

QString escapeUnprintable(QStringView s)
{
    QString out;
    out.reserve(s.size());
    forEachCodePoint(s, [&](char32_t c, qsizetype i, qsizetype n) {
        if (c == U'\\')
            out += QStringLiteral("\\\\");
        else if (isUnprintable(c))
            out += escapeOf(c);
        else
            out += s.mid(i, n);
    });
    return out;
}

QString nameProblem(QStringView name)
{
    const qsizetype at = firstUnprintable(name);
    if (at >= 0) {
        QString one;
        forEachCodePoint(name.mid(at), [&](char32_t c, qsizetype, qsizetype) {
            if (one.isEmpty())
                one = escapeOf(c);
        });
        return QStringLiteral("a name is printable text: this one holds a control character (%1, character %2)")
            .arg(one)
            .arg(at + 1);
    }
    if (name.size() > kMaxNameLength)
        return QStringLiteral("a name is at most %1 characters: this one has %2").arg(kMaxNameLength).arg(name.size());
    return QString();
}

}  // namespace gs
