#include "exportdialog.h"

#include "base/enumnames.h"
#include "io/fileio.h"
#include "io/gaitfile.h"
#include "plaintext.h"

#include <QComboBox>
#include <QCryptographicHash>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace gs {

namespace {

template <std::size_t N>
QComboBox* namesBox(const char* const (&names)[N], QWidget* parent, const QString& first = QString())
{
    auto* box = new QComboBox(parent);
    if (!first.isEmpty())
        box->addItem(first, -1);
    for (std::size_t i = 0; i < N; ++i)
        box->addItem(QString::fromLatin1(names[i]), int(i));
    return box;
}

QString suffixOf(ExportFormat f)
{
    switch (f) {
    case ExportFormat::CHeader: return QStringLiteral("h");
    case ExportFormat::Arduino: return QStringLiteral("ino");
    case ExportFormat::MaestroScript: return QStringLiteral("txt");
    case ExportFormat::MicroPython: return QStringLiteral("py");
    }
    return QStringLiteral("txt");
}

}  // namespace

ExportDialog::ExportDialog(const Gait& gait, const QString& name, QWidget* parent)
    : QDialog(parent)
    , m_gait(gait)
    , m_name(name)
    , m_checksum(QString::fromLatin1(
          QCryptographicHash::hash(QJsonDocument(gaitToJson(gait)).toJson(), QCryptographicHash::Sha256).toHex()))
{
    setWindowTitle(tr("Export for the controller"));
    m_format = namesBox(kExportFormatNames, this);
    m_protocol = namesBox(kExportProtocolNames, this);
    // The protocol of the robot's servos: Dynamixel AX (1.0), X (2.0), else PWM pulses.
    ExportProtocol p = ExportProtocol::Pwm;
    if (!gait.robot.calibration.empty() && gait.robot.calibration.front().family == ServoFamily::DxlAx)
        p = ExportProtocol::Dxl1;
    else if (!gait.robot.calibration.empty() && gait.robot.calibration.front().family == ServoFamily::DxlX)
        p = ExportProtocol::Dxl2;
    m_protocol->setCurrentIndex(int(p));
    m_board = namesBox(kExportBoardNames, this, tr("(the format's default)"));
    m_driver = namesBox(kPwmDriverNames, this);
    m_loops = new QSpinBox(this);
    m_loops->setRange(1, 65535);
    m_every = new QSpinBox(this);
    m_every->setRange(1, 1000);
    m_every->setToolTip(tr("Maestro script: keep every Nth frame, each held N frame periods"));
    m_path = new QLineEdit(this);
    m_path->setObjectName(QStringLiteral("exportPath"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path);
    pathRow->addWidget(browse);
    auto* form = new QFormLayout;
    form->addRow(tr("Format"), m_format);
    form->addRow(tr("Protocol"), m_protocol);
    form->addRow(tr("Board"), m_board);
    form->addRow(tr("PWM driver"), m_driver);
    form->addRow(tr("Loops"), m_loops);
    form->addRow(tr("Every Nth frame"), m_every);
    form->addRow(tr("File"), pathRow);
    m_preview = new QPlainTextEdit(this);
    m_preview->setReadOnly(true);
    m_preview->setLineWrapMode(QPlainTextEdit::NoWrap);
    m_preview->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_status = plainLabel({}, this);
    m_status->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_export = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("The first %1 lines:").arg(kPreviewLines), this));
    layout->addWidget(m_preview, 1);
    layout->addWidget(m_status);
    layout->addWidget(buttons);
    resize(760, 620);

    for (QComboBox* box : {m_format, m_protocol, m_board, m_driver})
        connect(box, &QComboBox::currentIndexChanged, this, &ExportDialog::refresh);
    for (QSpinBox* spin : {m_loops, m_every})
        connect(spin, &QSpinBox::valueChanged, this, &ExportDialog::refresh);
    connect(m_path, &QLineEdit::textChanged, this,
            [this] { m_export->setEnabled(m_result.ok() && !m_path->text().isEmpty()); });
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_export, &QPushButton::clicked, this, [this] {
        if (write())
            accept();
    });
    refresh();
}

QString ExportDialog::openFor(const std::optional<Gait>& gait, const QString& documentPath, QWidget* parent)
{
    if (!gait) {
        QMessageBox::information(parent, tr("Export for the controller"),
                                 tr("No walk yet: the gait designer (Ctrl+2) makes one."));
        return {};
    }
    const QString name = documentPath.isEmpty() ? tr("The designer's walk") : QFileInfo(documentPath).fileName();
    ExportDialog dialog(*gait, name, parent);
    return dialog.exec() == QDialog::Accepted ? dialog.status()->text() : QString();  // "Written ..." once closed
}

ExportRequest ExportDialog::request() const
{
    ExportRequest r;
    r.format = ExportFormat(m_format->currentData().toInt());
    r.protocol = ExportProtocol(m_protocol->currentData().toInt());
    if (const int b = m_board->currentData().toInt(); b >= 0)
        r.board = ExportBoard(b);
    r.pwmDriver = PwmDriver(m_driver->currentData().toInt());
    r.loops = m_loops->value();
    r.every = m_every->value();
    r.gaitName = m_name;
    r.gaitChecksum = m_checksum;
    return r;
}

void ExportDialog::refresh()
{
    const ExportRequest r = request();
    m_driver->setEnabled(r.format == ExportFormat::Arduino && r.protocol == ExportProtocol::Pwm);
    m_every->setEnabled(r.format == ExportFormat::MaestroScript);
    m_result = exportWalk(m_gait, m_gait.robot, r);
    if (m_result.ok()) {
        QStringList lines = QString::fromUtf8(m_result.text).split(u'\n');
        lines = lines.mid(0, kPreviewLines);
        m_preview->setPlainText(lines.join(u'\n'));
        QStringList notes = m_result.notes;
        if (const QualityReport& q = m_gait.quality; !q.ok())
            notes << tr("This walk is flagged (%1 frames not converged, %2 unstable): Export asks before it writes.")
                         .arg(q.framesNotConverged)
                         .arg(q.framesUnstable);
        m_status->setText(notes.join(u'\n'));
    } else {
        m_preview->setPlainText(tr("Nothing can be written:\n%1").arg(m_result.error));
        m_status->setText(m_result.error);
    }
    const QString path = m_path->text();
    const QString suffix = suffixOf(r.format);
    if (!path.isEmpty() && QFileInfo(path).suffix() != suffix)
        m_path->setText(QFileInfo(path).path() + u'/' + QFileInfo(path).completeBaseName() + u'.' + suffix);
    m_export->setEnabled(m_result.ok() && !m_path->text().isEmpty());
}

bool ExportDialog::write()
{
    if (!m_result.ok() || m_path->text().isEmpty()) {
        m_status->setText(m_result.ok() ? tr("Choose a file to write") : m_result.error);
        return false;
    }
    // What `stream` refuses, the export refuses (exportStreamRefusal): a walk the line cannot carry, always; a
    // flagged walk unless the user says so, as Robot link > Play asks.
    const ExportRequest r = request();
    if (const QString e = exportStreamRefusal(m_gait, m_gait.robot, r, true, m_name); !e.isEmpty()) {
        m_status->setText(e);
        return false;
    }
    if (!exportStreamRefusal(m_gait, m_gait.robot, r, false, m_name).isEmpty()) {
        const QualityReport& q = m_gait.quality;
        const auto answer = QMessageBox::warning(
            this, tr("Flagged walk"),
            tr("This walk is flagged: %1 of %2 frames did not converge, %3 are unstable (the centre of mass leaves "
               "the support polygon): the robot may fall. Export it anyway?")
                .arg(q.framesNotConverged)
                .arg(m_gait.frames.size())
                .arg(q.framesUnstable),
            QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer != QMessageBox::Yes) {
            m_status->setText(tr("Not written: the walk is flagged (%1 frames not converged, %2 unstable)")
                                  .arg(q.framesNotConverged)
                                  .arg(q.framesUnstable));
            return false;
        }
    }
    if (const QString e = writeFileAtomically(m_path->text(), m_result.text); !e.isEmpty()) {
        m_status->setText(e);
        return false;
    }
    m_status->setText(tr("Written %1 (%2 bytes)").arg(m_path->text()).arg(m_result.text.size()));
    return true;
}

void ExportDialog::browse()
{
    const QString suffix = suffixOf(request().format);
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export for the controller"), m_path->text(), tr("*.%1").arg(suffix));
    if (!path.isEmpty())
        m_path->setText(QFileInfo(path).suffix().isEmpty() ? path + u'.' + suffix : path);
}

}  // namespace gs
