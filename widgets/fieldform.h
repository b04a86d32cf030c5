#pragma once
// A form made from field tables (core/base/fieldtable.h): a number box, combo box or check box per field, with the
// field's unit, range and description as suffix and tooltip. A value the table refuses is refused here too, with
// a visible message naming the limit, and the old value stays; an allowed one is handed to the owner (edited()).

#include "base/fieldtable.h"

#include <QDoubleSpinBox>
#include <QWidget>

class QFormLayout;
class QLabel;

namespace gs {

/// A spin box that shows and takes any number in shortest form (1e-06, 0.7298, 5000), not a fixed count of
/// decimals, so tolerances and seeds read as written; a value that takes more than 6 significant digits to write
/// (one computed: a COM drag's 0.126536401857985 m) shows 4 (0.1265 m), and is kept exact until edited.
class NumberBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    explicit NumberBox(QWidget* parent = nullptr);
    QString textFromValue(double value) const override;
    double valueFromText(const QString& text) const override;
    QValidator::State validate(QString& text, int& pos) const override;
    /// Whether the text shown is the value's (nothing typed since the last Enter, arrow step or focus change).
    bool committed() const;

protected:
    /// Undo and Redo are the project's once the box's edit is committed: the box's own text undo would otherwise
    /// take Ctrl+Z, since the focus stays in the box after Enter. While a number is being typed, they are the text's.
    bool event(QEvent* e) override;
};

/// A field's name as a person reads it: words, not its file key ("max_joint_speed_deg_s" reads "Max joint speed",
/// "weights.continuity" "Continuity weight"); the unit is the box's suffix, the key the tool tip's.
QString fieldLabel(const QString& key);

class FieldForm : public QWidget {
    Q_OBJECT
public:
    explicit FieldForm(QWidget* parent = nullptr);

    /// Adds a row for `info`; `path` names it in messages ("pso.c1"). Returns its index.
    int addField(const FieldInfo& info, const QString& path);
    int count() const { return int(m_rows.size()); }
    int indexOf(const QString& path) const;
    const QString& path(int index) const { return m_rows[size_t(index)].path; }
    /// Shows a value (file units) without emitting edited().
    void setValue(int index, double fileValue);
    double value(int index) const;
    QWidget* editor(int index) const { return m_rows[size_t(index)].editor; }
    /// The refusal line under the form (empty hides it).
    void showMessage(const QString& text);
    QString message() const;

Q_SIGNALS:
    /// A value the field's own range allows (the owner may still refuse it: showMessage() and setValue()).
    /// `gesture`: the edits of one box from focus in to focus out share one (gesture.h); 0 for a box without the
    /// focus (a check box, a value set by a program), whose edits merge with nothing.
    void edited(int index, double fileValue, quint64 gesture);

protected:
    /// A number or choice box takes the mouse wheel only when it has the keyboard focus (clicked or tabbed to):
    /// otherwise the wheel scrolls the panel, as over any other part of it, and never edits a field by passing.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Row {
        FieldInfo info;
        QString path;
        QWidget* editor = nullptr;
        double shown = 0.0;
    };
    void commit(int index, double v);
    QFormLayout* m_form;
    QLabel* m_message;
    std::vector<Row> m_rows;
    bool m_updating = false;
    quint64 m_gesture = 0;
};

}  // namespace gs
