#pragma once
// Names are data (issue: nothing a robot file says becomes code): the oracles that hold a generated program with
// hostile names against the same program with plain ones, shared by tst_names and fuzz_names. Written here anew,
// not from export/codetext: a line-by-line comparison of the two texts and a decoder of Python's string escapes.

#include "export/arduinosketch.h"
#include "export/cheader.h"
#include "export/exportplan.h"
#include "export/maestroscript.h"
#include "export/micropythonmodule.h"
#include "gait/gaitgenerator.h"
#include "support/clilink.h"

#include <QByteArray>
#include <QList>
#include <QString>
#include <QStringList>

#include <optional>

namespace gs::test {

enum class CodeLanguage { C, Python, Maestro };

/// The hostile names every format meets: line breaks of every kind, comment and string delimiters of C and Python,
/// a trailing backslash and a trigraph (a C line splice), NUL, terminal escapes, a bidirectional override, Python's
/// encoding declaration, and a very long name.
inline QList<std::pair<const char*, QString>> hostileNames()
{
    return {
        {"LF and a preprocessor line", QStringLiteral("kit\n#error injected\nint x;")},
        {"CR", QStringLiteral("kit\r#error injected")},
        {"CRLF", QStringLiteral("kit\r\n#error injected\r\n")},
        {"U+2028 and U+2029", QStringLiteral("kit\u2028#error a\u2029#error b")},
        {"NEL", QStringLiteral("kit\u0085#error nel")},
        {"block comment end", QStringLiteral("*/ int injected; /*")},
        {"double quote and backslash", QStringLiteral("a\"b\\\"c\\")},
        {"trailing backslash", QStringLiteral("kit\\")},
        {"trigraph line splice", QStringLiteral("kit ?\?/")},
        {"triple quotes", QStringLiteral("'''\"\"\" injected \"\"\"'''")},
        {"NUL", QString::fromUtf16(u"kit\0#error nul", 14)},
        {"terminal escapes", QStringLiteral("\x1b[31mred\x1b]0;title\x07\x9b"
                                            "2J")},
        {"bidi override", QStringLiteral("kit\u202e#error\u2066x")},
        {"Python code", QStringLiteral("kit\nprint('INJECTED CODE RUNS')\n#")},
        {"encoding declaration", QStringLiteral("coding: raw_unicode_escape \\u000aprint('INJECTED CODE RUNS')")},
        {"very long", QString(20000, u'x') + QStringLiteral("\n#error long")},
        {"non-ASCII letters (kept)", QStringLiteral("ロボット 🤖 Müller")},
    };
}

struct GeneratedProgram {
    const char* what;
    CodeLanguage language;
    QByteArray text;
};

/// The built-in walk's plans on pwm servos and on a Maestro, computed once.
inline const ExportPlan& basePlan(ExportProtocol protocol)
{
    static const auto build = [](ExportProtocol p) {
        const RobotDescription robot = pwmRobot();
        GaitOutcome o = generateGait(defaultRobot(), GaitParameters{});
        Gait g = std::move(*o.gait);
        g.robot = robot;
        return *buildExportPlan(g, robot, p, 1, QStringLiteral("walk.json"), QStringLiteral("0123abcd")).plan;
    };
    static const ExportPlan pwm = build(ExportProtocol::Pwm), maestro = build(ExportProtocol::Maestro);
    return protocol == ExportProtocol::Maestro ? maestro : pwm;
}

/// `plan` with its names replaced: the robot's, the gait's and (when `joints` is not empty) every joint's.
inline ExportPlan renamed(ExportPlan plan, const QString& robot, const QString& gait, const QString& joint)
{
    plan.robotName = robot;
    plan.gaitName = gait;
    if (!joint.isEmpty())
        for (qsizetype i = 0; i < plan.jointNames.size(); ++i)
            plan.jointNames[i] = joint + QString::number(i);
    return plan;
}

/// `plan` with at most `rows` rows of each of its ramps and frames (a small program for the fuzzer: the names'
/// places are the same in it).
inline ExportPlan trimmed(ExportPlan plan, int rows)
{
    for (ValueRows* r : {&plan.rampIn, &plan.frames, &plan.rampOut})
        if (r->rows() > rows)
            r->values.resize(size_t(rows) * size_t(r->width));
    return plan;
}

/// Every program the exporter writes, for the plan's names; `maxRows` > 0 trims the plans (trimmed()).
inline QList<GeneratedProgram> everyProgram(const QString& robot, const QString& gait, const QString& joint,
                                            int maxRows = 0)
{
    const auto plan = [&](ExportProtocol p) {
        ExportPlan named = renamed(basePlan(p), robot, gait, joint);
        return maxRows > 0 ? trimmed(std::move(named), maxRows) : named;
    };
    const ExportPlan pwm = plan(ExportProtocol::Pwm);
    const ExportPlan maestro = plan(ExportProtocol::Maestro);
    QString error;
    return {{"c-header", CodeLanguage::C, cHeaderText(pwm)},
            {"arduino", CodeLanguage::C, arduinoSketchText(pwm, ExportBoard::Uno, PwmDriver::Servo, &error)},
            {"micropython", CodeLanguage::Python, microPythonText(pwm, ExportBoard::Rp2040)},
            {"maestro-script", CodeLanguage::Maestro, maestroScript(maestro, 1).text}};
}

/// Empty when `hostile` is the program `plain` is with other text in its comments only: as many lines, no raw
/// control byte, no line that a C compiler would join to the next (a final backslash, the trigraph ??/), and every
/// line that differs from plain's differs only after the comment marker both share. Lines starting with
/// `literalLine` (a line of string literals, checked apart) may differ anywhere. Else what is wrong, and where.
inline QString sameProgram(const QByteArray& plain, const QByteArray& hostile, CodeLanguage language,
                           const QByteArray& literalLine = QByteArray())
{
    const QList<QByteArray> a = plain.split('\n'), b = hostile.split('\n');
    if (a.size() != b.size())
        return QStringLiteral("%1 lines, where the plain names give %2").arg(b.size()).arg(a.size());
    const QByteArray marker = language == CodeLanguage::C ? "//" : "#";
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QByteArray &x = a[i], &y = b[i];
        for (const char c : y)
            if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7F)
                return QStringLiteral("line %1 holds the raw byte 0x%2")
                    .arg(i + 1)
                    .arg(int(uchar(c)), 2, 16, QChar(u'0'));
        for (const char* separator : {"\u0085", "\u2028", "\u2029"})  // NEL, LINE and PARAGRAPH SEPARATOR
            if (y.contains(separator))
                return QStringLiteral("line %1 holds a raw line separator").arg(i + 1);
        if (language == CodeLanguage::C && (y.endsWith('\\') || y.contains("?\?/")))
            return QStringLiteral("line %1 would continue onto the next: %2").arg(i + 1).arg(QString::fromUtf8(y));
        if (x == y || (!literalLine.isEmpty() && x.startsWith(literalLine) && y.startsWith(literalLine)))
            continue;
        qsizetype same = 0;
        while (same < x.size() && same < y.size() && x[same] == y[same])
            ++same;
        if (!x.left(same).contains(marker))
            return QStringLiteral("line %1 differs outside a comment: %2").arg(i + 1).arg(QString::fromUtf8(y));
    }
    return QString();
}

/// The str values of the Python line `NAME = ("a", "b", )` in `text`, decoded by Python's escapes (\\ \" \' \n
/// \r \t \xNN \uNNNN \UNNNNNNNN); nullopt when the line is missing or does not read as that.
inline std::optional<QStringList> pythonStrings(const QByteArray& text, const QByteArray& name)
{
    const qsizetype at = text.indexOf('\n' + name + " = (");
    if (at < 0)
        return std::nullopt;
    const QString line = QString::fromUtf8(text.mid(at + 1, text.indexOf('\n', at + 1) - at - 1));
    QStringList out;
    qsizetype i = line.indexOf(u'(') + 1;
    const auto hexAt = [&](qsizetype from, int digits) -> std::optional<char32_t> {
        bool ok = false;
        const uint v = line.mid(from, digits).toUInt(&ok, 16);
        return ok && line.mid(from, digits).size() == digits ? std::optional<char32_t>(v) : std::nullopt;
    };
    while (true) {
        while (i < line.size() && (line[i] == u' ' || line[i] == u','))
            ++i;
        if (i < line.size() && line[i] == u')' && i == line.size() - 1)
            return out;
        if (i >= line.size() || line[i] != u'"')
            return std::nullopt;
        QString s;
        for (++i; i < line.size() && line[i] != u'"'; ++i) {
            if (line[i] != u'\\') {
                s += line[i];
                continue;
            }
            const QChar e = i + 1 < line.size() ? line[i + 1] : QChar();
            const int digits = e == u'x' ? 2 : e == u'u' ? 4 : e == u'U' ? 8 : 0;
            if (digits > 0) {
                const auto c = hexAt(i + 2, digits);
                if (!c)
                    return std::nullopt;
                s += c <= 0xFFFF ? QString(QChar(char16_t(*c))) : QString::fromUcs4(&*c, 1);
                i += 1 + digits;
                continue;
            }
            static const QString simple = QStringLiteral("\\\"'nrt"), value = QStringLiteral("\\\"'\n\r\t");
            if (const qsizetype k = simple.indexOf(e); k >= 0)
                s += value[k];
            else
                return std::nullopt;
            ++i;
        }
        if (i >= line.size())
            return std::nullopt;
        out << s;
        ++i;
    }
}

}  // namespace gs::test
