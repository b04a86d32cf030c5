#pragma once
// Names are data in the code GaitSwarm writes: every text taken from input (a robot's or joint's name, a file name)
// enters a generated program only through one of these, one for each language and place. Each returns UTF-8 that
// cannot end the comment or the literal it stands in, nor start a line of its own: a name reads as the characters
// it holds, escaped where a character would act (base/plaintext.h's escapes), and the program is the same program
// for every name.

#include <QByteArray>
#include <QString>

namespace gs {

/// For the text of a C/C++ `//` comment: unprintable characters escaped (a line break cannot end the comment);
/// a backslash written "\x5c" (a backslash before the end of a line would continue the comment onto the next
/// line), and "??" written "?\x3f" (no trigraph).
QByteArray cLineComment(const QString& text);
/// For the text of a Python `#` comment: unprintable characters escaped (a line break cannot end the comment).
/// Python reads an encoding declaration from a comment on the first two lines: a generated module starts with
/// its own (kPythonEncodingLine).
QByteArray pythonComment(const QString& text);
/// The first line of every generated Python module: its encoding, so no comment after it can declare another.
inline constexpr const char* kPythonEncodingLine = "# -*- coding: utf-8 -*-\n";
/// A Python str literal, quotes included, whose value is `text` exactly (escapes \\, \", \n, \xNN, \uNNNN,
/// \UNNNNNNNN, which MicroPython reads too).
QByteArray pythonString(const QString& text);
/// For the text of a Maestro script `#` comment: unprintable characters and everything outside ASCII escaped
/// (the Maestro Control Center's script is ASCII).
QByteArray maestroComment(const QString& text);

}  // namespace gs
