#include "fieldform.h"
#include "gesture.h"
#include "plaintext.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QHash>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>
#include <cstring>
#include <limits>

namespace gs {

NumberBox::NumberBox(QWidget* parent)
    : QDoubleSpinBox(parent)
{
    setDecimals(15);        // the value keeps full precision; the text is shortest
    setRange(-1e15, 1e15);  // anything can be typed: the form refuses what the field does not allow, and says why
    setKeyboardTracking(false);
    setAccelerated(true);
}

QString NumberBox::textFromValue(double value) const
{
    const QString shortest = QString::number(value, 'g', QLocale::FloatingPointShortest);
    qsizetype digits = 0;  // significant digits of the shortest form
    bool leading = true;
    for (const QChar c : shortest) {
        if (c == u'e' || c == u'E')
            break;
        if (c.isDigit() && !(leading && c == u'0')) {
            leading = false;
            ++digits;
        }
    }
    if (digits <= 6 || std::abs(value) >= 1e6)  // as written; and whole numbers (seeds) whatever their length
        return shortest;
    return QString::number(value, 'g', 4);
}

double NumberBox::valueFromText(const QString& text) const
{
    if (text == prefix() + textFromValue(value()) + suffix())
        return value();  // the value shown, rounded for reading: kept exact
    QString t = text;
    if (!suffix().isEmpty() && t.endsWith(suffix()))
        t.chop(suffix().size());
    return t.trimmed().toDouble();
}

QValidator::State NumberBox::validate(QString& text, int&) const
{
    QString t = text;
    if (!suffix().isEmpty() && t.endsWith(suffix()))
        t.chop(suffix().size());
    t = t.trimmed();
    if (t.isEmpty() || t == QLatin1String("-") || t == QLatin1String("+") || t.endsWith(u'e') || t.endsWith(u'E') ||
        t.endsWith(QLatin1String("e-")) || t.endsWith(QLatin1String("e+")))
        return QValidator::Intermediate;
    bool ok = false;
    t.toDouble(&ok);
    return ok ? QValidator::Acceptable : QValidator::Invalid;
}

bool NumberBox::committed() const { return lineEdit()->text() == prefix() + textFromValue(value()) + suffix(); }

bool NumberBox::event(QEvent* e)
{
    if (e->type() == QEvent::ShortcutOverride) {
        const auto* key = static_cast<QKeyEvent*>(e);
        if ((key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo)) && committed()) {
            e->ignore();  // not overridden: the window's Undo or Redo takes it
            return true;
        }
    }
    return QDoubleSpinBox::event(e);
}

QString fieldLabel(const QString& key)
{
    static const QHash<QString, QString> special{
        {QStringLiteral("w"), QStringLiteral("Inertia weight w")},
        {QStringLiteral("chi"), QStringLiteral("Constriction factor χ")},
        {QStringLiteral("c1"), QStringLiteral("Own best pull c1")},
        {QStringLiteral("c2"), QStringLiteral("Swarm best pull c2")},
        {QStringLiteral("vmax"), QStringLiteral("Max velocity")},
        {QStringLiteral("rate"), QStringLiteral("Frame rate")},
        {QStringLiteral("settle"), QStringLiteral("Settle time")},
    };
    if (const auto it = special.constFind(key); it != special.constEnd())
        return *it;
    QStringList parts = key.split(u'.');
    for (const char* unit : {"_deg_s", "_deg", "_ms", "_us", "_nm", "_m"})  // the unit is the box's suffix
        if (parts.last().endsWith(QLatin1String(unit)))
            parts.last().chop(qsizetype(std::strlen(unit)));
    if (parts.size() == 2 && parts.first() == QLatin1String("weights"))
        parts = {parts.last(), QStringLiteral("weight")};
    else if (parts.size() == 2 && parts.last() == QLatin1String("com"))
        parts.last() = QStringLiteral("COM offset");
    QStringList words = parts.join(u'_').split(u'_');
    for (QString& w : words)
        if (w == QLatin1String("com") || w == QLatin1String("zmp"))
            w = w.toUpper();
    QString label = words.join(u' ');
    if (!label.isEmpty())
        label[0] = label[0].toUpper();
    return label;
}

FieldForm::FieldForm(QWidget* parent)
    : QWidget(parent)
    , m_form(new QFormLayout)
    , m_message(plainLabel())
{
    auto* box = new QVBoxLayout(this);
    m_form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    box->addLayout(m_form);
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: #d02020;"));
    m_message->setVisible(false);
    box->addWidget(m_message);
    box->addStretch();
}

int FieldForm::addField(const FieldInfo& info, const QString& path)
{
    const int index = int(m_rows.size());
    Row row{info, path, nullptr, 0.0};
    const QString tip =
        QStringLiteral("%1\n%2: %3%4")
            .arg(QLatin1String(info.description), path, info.rangeText(),
                 *info.unit && info.type != FieldType::Choice ? u' ' + QLatin1String(info.unit) : QString());
    switch (info.type) {
    case FieldType::Boolean: {
        auto* c = new QCheckBox;
        connect(c, &QCheckBox::toggled, this, [this, index](bool on) { commit(index, on ? 1.0 : 0.0); });
        row.editor = c;
        break;
    }
    case FieldType::Choice: {
        auto* c = new QComboBox;
        c->addItems(info.choices());
        connect(c, &QComboBox::currentIndexChanged, this, [this, index](int i) { commit(index, double(i)); });
        row.editor = c;
        break;
    }
    case FieldType::Real:
    case FieldType::Integer: {
        auto* n = new NumberBox;
        if (*info.unit)
            n->setSuffix(u' ' + QLatin1String(info.unit));
        // A step of about a hundredth of the range, rounded to 1, 2 or 5 (integers: at least 1).
        const double span = std::isfinite(info.max - info.min) ? info.max - info.min : 1.0;
        double step = std::pow(10.0, std::floor(std::log10(std::max(span, 1e-12) / 100)));
        if (info.type == FieldType::Integer)
            step = std::max(1.0, step);
        n->setSingleStep(step);
        connect(n, &QDoubleSpinBox::valueChanged, this, [this, index](double v) { commit(index, v); });
        row.editor = n;
        break;
    }
    }
    row.editor->setToolTip(tip);
    row.editor->setObjectName(path);
    if (info.type != FieldType::Boolean) {
        row.editor->setFocusPolicy(Qt::StrongFocus);  // not Qt::WheelFocus: a wheel over it does not take focus
        row.editor->installEventFilter(this);
    }
    auto* label = new QLabel(fieldLabel(QLatin1String(info.key)));
    label->setToolTip(tip);
    m_form->addRow(label, row.editor);
    m_rows.push_back(row);
    return index;
}

bool FieldForm::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::FocusIn || event->type() == QEvent::FocusOut)
        m_gesture = newGesture();  // a box's edits while it has the focus are one gesture
    if (event->type() == QEvent::Wheel) {
        auto* w = qobject_cast<QWidget*>(watched);
        if (w && !w->hasFocus()) {
            event->ignore();  // handled here, not accepted: QApplication hands it on to the scroll area
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

int FieldForm::indexOf(const QString& path) const
{
    for (size_t i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].path == path)
            return int(i);
    return -1;
}

void FieldForm::setValue(int index, double v)
{
    Row& row = m_rows[size_t(index)];
    row.shown = v;
    m_updating = true;
    if (auto* c = qobject_cast<QCheckBox*>(row.editor))
        c->setChecked(v != 0.0);
    else if (auto* b = qobject_cast<QComboBox*>(row.editor))
        b->setCurrentIndex(int(v));
    else if (auto* n = qobject_cast<NumberBox*>(row.editor))
        n->setValue(v);
    m_updating = false;
}

double FieldForm::value(int index) const { return m_rows[size_t(index)].shown; }

void FieldForm::showMessage(const QString& text)
{
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

QString FieldForm::message() const { return m_message->isVisible() ? m_message->text() : QString(); }

void FieldForm::commit(int index, double v)
{
    if (m_updating)
        return;
    Row& row = m_rows[size_t(index)];
    if (v == row.shown)
        return;
    if (const auto why = row.info.refusal(v)) {
        showMessage(QStringLiteral("%1 = %2: %3").arg(row.path, row.info.valueText(v), *why));
        setValue(index, row.shown);  // the old value stays
        return;
    }
    showMessage(QString());
    Q_EMIT edited(index, v, row.editor->hasFocus() ? m_gesture : 0);
}

}  // namespace gs
