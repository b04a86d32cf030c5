#pragma once
// Names are data: what a name from a file may hold, and how a text from input is shown where a control character
// would act (a terminal, a message, a line of generated code). The code generators' own escapings
// (export/codetext.h) and the CLI's terminal (app/cli/terminal.h) build on these.

#include <QString>
#include <QStringView>

namespace gs {

/// The longest name a robot, project or gait file may give (characters); longer names are refused.
inline constexpr qsizetype kMaxNameLength = 256;

/// True for a code point that is not plain printable text: a control character (C0, DEL, C1), a format character
/// (soft hyphen, zero-width and bidirectional controls), a line or paragraph separator (U+2028, U+2029), a surrogate
/// or a noncharacter.
bool isUnprintable(char32_t c);
/// The index (in UTF-16 units) of the first unprintable code point of `s` (see isUnprintable; a lone surrogate
/// counts), or -1.
qsizetype firstUnprintable(QStringView s);
/// `s` with every unprintable code point written as an escape: \n, \r, \t, \xNN below U+0100, \uNNNN, \UNNNNNNNN
/// (a lone surrogate as \uNNNN); every backslash doubled, so the escaped text reads back unambiguously. Printable
/// text, non-ASCII letters included, is kept as it is.
QString escapeUnprintable(QStringView s);
/// Why `name` cannot be a name, or empty: an unprintable character (named with its escape and position) or more than
/// kMaxNameLength characters.
QString nameProblem(QStringView name);

}  // namespace gs
