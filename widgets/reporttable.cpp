#include "reporttable.h"

#include <QEvent>
#include <QHeaderView>

#include <QRegularExpression>
#include <algorithm>

namespace gs {

ReportTable::ReportTable(QWidget* parent)
    : QTableWidget(0, 2, parent)
{
    setHorizontalHeaderLabels({tr("check"), tr("value")});
    // Both columns sized here, at once, not on the header's later passes: the rows' heights are computed for the
    // widths they are shown at (else a row sized before the key column widened is cut short with "...").
    horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    horizontalHeader()->hide();
    verticalHeader()->hide();
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setWordWrap(true);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionMode(QAbstractItemView::NoSelection);
    setShowGrid(false);
    setAlternatingRowColors(true);
}

void ReportTable::addRow(const QString& key, const QString& value)
{
    const int row = rowCount();
    insertRow(row);
    auto* k = new QTableWidgetItem(key);
    QFont bold = k->font();
    bold.setBold(true);
    k->setFont(bold);
    k->setTextAlignment(Qt::AlignLeft | Qt::AlignTop);
    auto* v = new QTableWidgetItem(value);
    v->setTextAlignment(Qt::AlignLeft | Qt::AlignTop);
    setItem(row, 0, k);
    setItem(row, 1, v);
}

void ReportTable::setReport(const QString& text, const QString& verdictKey, bool good)
{
    m_text = text;
    setColumnHidden(0, false);
    setRowCount(0);
    static const QRegularExpression keyed(QStringLiteral("^(\\S+)\\s+(.*)$"));
    int verdict = -1;
    for (const QString& line : text.split(u'\n', Qt::SkipEmptyParts)) {
        const QRegularExpressionMatch m = keyed.match(line);
        if (!line.front().isSpace() && m.hasMatch()) {
            addRow(m.captured(1), m.captured(2));
            if (m.captured(1) == verdictKey)
                verdict = rowCount() - 1;
        } else {
            addRow(QString(), line.simplified());
        }
    }
    if (verdict > 0) {  // the verdict first: what a user looks for
        const QString key = item(verdict, 0)->text(), value = item(verdict, 1)->text();
        removeRow(verdict);
        insertRow(0);
        setItem(0, 0, new QTableWidgetItem(key));
        setItem(0, 1, new QTableWidgetItem(value));
        verdict = 0;
    }
    if (verdict == 0)
        for (int c = 0; c < 2; ++c) {
            QTableWidgetItem* i = item(0, c);
            QFont f = i->font();
            f.setBold(true);
            i->setFont(f);
            i->setBackground(good ? QColor(210, 240, 210) : QColor(250, 215, 210));
            i->setForeground(QColor(20, 20, 20));
            i->setTextAlignment(Qt::AlignLeft | Qt::AlignTop);
        }
    fitColumns();
}

void ReportTable::setMessage(const QString& text)
{
    m_text = text;
    setRowCount(0);
    addRow(QString(), text);
    setColumnHidden(0, true);  // no key: the message takes the whole width
    fitColumns();
}

void ReportTable::fitColumns()
{
    const int key = isColumnHidden(0) ? 0 : sizeHintForColumn(0);
    setColumnWidth(0, key);
    setColumnWidth(1, std::max(40, viewport()->width() - key));
    m_sizedForWidth = viewport()->width();
    resizeRowsToContents();
}

bool ReportTable::viewportEvent(QEvent* event)
{
    // The viewport narrowed or widened (the window, the dock, the vertical scroll bar that taller rows bring): the
    // values wrap to the new width. It settles: narrower rows are never shorter.
    if (event->type() == QEvent::Resize && viewport()->width() != m_sizedForWidth)
        fitColumns();
    return QTableWidget::viewportEvent(event);
}

}  // namespace gs
