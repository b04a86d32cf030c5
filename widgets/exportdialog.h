#pragma once
// File > Export for the controller…: the walk as code for the robot's own board (core/export, docs/export.md),
// with the same choices as `gaitswarm-cli export` and a preview of the file's first lines (or the reason nothing
// can be written), refreshed on every change. Export writes the file atomically; nothing is written on a refusal.

#include "export/exporter.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;

namespace gs {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// `gait`: the walk to export, its robot's calibration included; `name` goes into the file's comments.
    ExportDialog(const Gait& gait, const QString& name, QWidget* parent = nullptr);

    static constexpr int kPreviewLines = 40;

    /// The menu's entry: the dialog on `gait` (named after `documentPath`'s file), or a word that there is no walk.
    /// What was written ("Written PATH (N bytes)"), for the window to say once the dialog is closed; else empty.
    static QString openFor(const std::optional<Gait>& gait, const QString& documentPath, QWidget* parent);

    QComboBox* format() const { return m_format; }
    QComboBox* protocol() const { return m_protocol; }
    QComboBox* board() const { return m_board; }
    QComboBox* pwmDriver() const { return m_driver; }
    QSpinBox* loops() const { return m_loops; }
    QSpinBox* every() const { return m_every; }
    QLineEdit* path() const { return m_path; }
    QPlainTextEdit* preview() const { return m_preview; }
    QPushButton* exportButton() const { return m_export; }
    QLabel* status() const { return m_status; }
    /// The request the choices make (the board empty: the format's default).
    ExportRequest request() const;
    /// What the choices export now (the text, or why nothing).
    const ExportResult& result() const { return m_result; }

public Q_SLOTS:
    void refresh();
    /// Writes result() to path(): false, with the reason in status(), when there is nothing to write or it fails.
    bool write();

private:
    void browse();

    Gait m_gait;
    QString m_name, m_checksum;
    ExportResult m_result;
    QComboBox *m_format, *m_protocol, *m_board, *m_driver;
    QSpinBox *m_loops, *m_every;
    QLineEdit* m_path;
    QPlainTextEdit* m_preview;
    QPushButton* m_export;
    QLabel* m_status;
};

}  // namespace gs
