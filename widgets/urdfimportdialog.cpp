#include "urdfimportdialog.h"

#include "io/projectsizing.h"
#include "urdf/urdfimportreport.h"
#include "urdfpreview.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace gs {

namespace {

/// The first part of an imported robot's source: "Imported from the URDF NAME (robot ...".
QString urdfOf(const RobotDescription& robot)
{
    static const QLatin1String prefix("Imported from the URDF ");
    if (!robot.source.startsWith(prefix))
        return QString();
    return robot.source.mid(prefix.size()).section(QLatin1String(" (robot "), 0, 0);
}

}  // namespace

UrdfImportDialog::UrdfImportDialog(const QString& urdfPath, QWidget* parent)
    : QDialog(parent)
    , m_path(urdfPath)
{
    setWindowTitle(tr("Import URDF: %1").arg(QFileInfo(urdfPath).fileName()));
    auto* form = new QFormLayout;
    for (size_t i = 0; i < m_boxes.size(); ++i) {
        m_boxes[i] = new QComboBox(this);
        m_boxes[i]->setObjectName(QLatin1String(kBipedJointNames[i]));
        form->addRow(QLatin1String(kBipedJointNames[i]), m_boxes[i]);
        connect(m_boxes[i], &QComboBox::activated, this, [this] {
            JointMap map;
            for (size_t k = 0; k < m_boxes.size(); ++k)
                if (!m_boxes[k]->currentText().isEmpty())
                    map.insert(QLatin1String(kBipedJointNames[k]), m_boxes[k]->currentText());
            runImport(map);
        });
    }
    m_preview = new UrdfPreview(this);
    m_report = new QPlainTextEdit(this);
    m_report->setReadOnly(true);
    m_report->setLineWrapMode(QPlainTextEdit::NoWrap);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    m_import = buttons->addButton(tr("&Import"), QDialogButtonBox::AcceptRole);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* top = new QHBoxLayout;
    top->addLayout(form);
    top->addWidget(m_preview, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top, 1);
    layout->addWidget(m_report, 1);
    layout->addWidget(buttons);
    runImport({});
    fillBoxes();
}

void UrdfImportDialog::runImport(const JointMap& map)
{
    UrdfImportOptions options;
    options.map = map;
    m_result = importUrdf(m_path, options);
    m_report->setPlainText(importReportText(m_result));
    m_preview->setImport(m_result);
    m_import->setEnabled(m_result.robot.has_value());
    for (size_t i = 0; i < m_boxes.size() && m_result.robot; ++i) {
        const QSignalBlocker block(m_boxes[i]);
        m_boxes[i]->setCurrentText(m_result.projection.joints[i].urdfJoint);
    }
}

void UrdfImportDialog::fillBoxes()
{
    QStringList revolute;
    if (m_result.urdf)
        for (const UrdfJoint& j : m_result.urdf->joints)
            if (j.type == UrdfJointType::Revolute)
                revolute << j.name;
    for (size_t i = 0; i < m_boxes.size(); ++i) {
        const QSignalBlocker block(m_boxes[i]);
        m_boxes[i]->addItems(revolute);
        m_boxes[i]->setEnabled(!revolute.isEmpty());
        m_boxes[i]->setCurrentIndex(m_result.robot ? int(revolute.indexOf(m_result.projection.joints[i].urdfJoint))
                                                   : -1);
    }
}

UrdfImportDialog::ImportedProject UrdfImportDialog::importedProject(const Project& current,
                                                                    const RobotDescription& robot)
{
    if (std::optional<Project> again = reimported(current, robot))
        return {std::move(*again), false, QString()};
    SizedProject sized = projectSizedTo(robot);
    return {std::move(sized.project), true, sized.note};
}

std::optional<Project> UrdfImportDialog::reimported(const Project& current, const RobotDescription& robot)
{
    const QString was = urdfOf(current.robot);
    if (was.isEmpty() || was != urdfOf(robot))
        return std::nullopt;
    Project p = current;
    p.robot = robot;
    return p;
}

}  // namespace gs
