#pragma once
// Text that carries data (a robot's or a joint's name, a file's path, a message that quotes them) is shown as the
// characters it is: a label, a message box or a tool tip never takes a name such as "<b>x</b>" or "<img src=x>"
// for rich text (issue 32). Labels of data are made with Qt::PlainText; tool tips, which have no such switch, get
// the text escaped.

#include <QLabel>
#include <QMessageBox>
#include <QString>

class QWidget;

namespace gs {

/// A label that shows `text`, and whatever is set later, as plain text.
QLabel* plainLabel(const QString& text = {}, QWidget* parent = nullptr);

/// As QMessageBox::warning() and its kind, with `text` shown as plain text; the button pressed.
QMessageBox::StandardButton plainMessage(QWidget* parent, QMessageBox::Icon icon, const QString& title,
                                         const QString& text, QMessageBox::StandardButtons buttons = QMessageBox::Ok,
                                         QMessageBox::StandardButton defaultButton = QMessageBox::NoButton);

/// A tool tip's text that shows `text` as written (escaped, its line breaks kept).
QString plainToolTip(const QString& text);

}  // namespace gs
