#pragma once
// A report as a two-column table that reads at a dock's width: the verdict first (its row coloured by how it
// went), then one row per line of the report text, the value wrapped, never a horizontal scrollbar. Made from the
// same text the CLI prints (the physics check's "simulate ... result" lines), so the two never disagree.

#include <QTableWidget>

namespace gs {

class ReportTable : public QTableWidget {
    Q_OBJECT
public:
    explicit ReportTable(QWidget* parent = nullptr);

    /// `text`: lines "key  value" (a continuation line starts with spaces and adds a row without a key). The row
    /// whose key is `verdictKey` comes first; `good` colours it (green, else red).
    void setReport(const QString& text, const QString& verdictKey, bool good);
    /// One line instead of a report (a placeholder, a cancelled run, an error).
    void setMessage(const QString& text);
    /// The text shown (the report as given, or the message).
    const QString& text() const { return m_text; }

protected:
    bool viewportEvent(QEvent* event) override;

private:
    /// The keys' column as wide as its widest key, the values' the rest of the viewport; the rows as high as their
    /// wrapped values need.
    void fitColumns();
    void addRow(const QString& key, const QString& value);
    QString m_text;
    int m_sizedForWidth = -1;  ///< the viewport width the columns and rows were last sized for
};

}  // namespace gs
