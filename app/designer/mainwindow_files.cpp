// The main window's file handling: new, open (also recent files and drag and drop), save, save as, export, and
// the unsaved-changes prompt on close and open.

#include "mainwindow.h"

#include "plaintext.h"
#include "robotlinkpanel.h"
#include "settings.h"
#include "urdfimportdialog.h"

#include <QCloseEvent>
#include <QDir>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>

namespace gs {

bool MainWindow::maybeSave()
{
    if (!m_model->isModified())
        return true;
    const auto answer = plainMessage(this, QMessageBox::Warning, tr("Unsaved changes"),
                                     tr("%1 has unsaved changes. Save them?").arg(m_model->displayName()),
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newProject()
{
    if (maybeSave())
        m_model->newProject();
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a project"), m_settings->lastFolder(),
                                                      tr("GaitSwarm projects (*.json);;All files (*)"));
    if (!path.isEmpty())
        openFile(path, false);
}

bool MainWindow::openFile(const QString& path, bool ask)
{
    if (ask && !maybeSave())
        return false;
    if (const QString e = m_model->open(path); !e.isEmpty()) {
        // The message names the file and the field; the open project is untouched.
        plainMessage(this, QMessageBox::Warning, tr("Cannot open %1").arg(QFileInfo(path).fileName()), e);
        return false;
    }
    m_settings->addRecentFile(path);
    m_settings->setLastFolder(QFileInfo(path).absolutePath());
    statusBar()->showMessage(tr("Opened %1").arg(path), 4000);
    return true;
}

/// File > Import URDF...: a new project on the imported robot, its walk sized to it (the status line says how), or,
/// re-importing the project's own URDF, the project with its robot replaced (its gait settings kept). One undo step
/// either way; the walk regenerates at once.
void MainWindow::importUrdf()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import URDF"), m_settings->lastFolder(),
                                                      tr("URDF (*.urdf);;All files (*)"));
    if (path.isEmpty())
        return;
    UrdfImportDialog dialog(path, this);
    if (dialog.exec() != QDialog::Accepted || !dialog.result().robot)
        return;
    const UrdfImportDialog::ImportedProject next =
        UrdfImportDialog::importedProject(m_model->project(), *dialog.result().robot);
    if (next.isNew) {
        if (!maybeSave())
            return;
        m_model->newProject();
    }
    m_model->editProject(next.project, tr("Import URDF"));
    if (!next.note.isEmpty())
        statusBar()->showMessage(tr("The walk sized to the robot: %1").arg(next.note), 10000);
}

bool MainWindow::save() { return m_model->filePath().isEmpty() ? saveAs() : saveTo(m_model->filePath()); }

QString MainWindow::suggestedPath(const QString& suffix) const
{
    // Where the project's file is, else the folder last used; named after the file, else after the project (its
    // name as data: only letters, digits, spaces, dots, dashes and underscores kept).
    const QFileInfo file(m_model->filePath());
    const QString folder = m_model->filePath().isEmpty() ? m_settings->lastFolder() : file.absolutePath();
    QString name = m_model->filePath().isEmpty() ? m_model->displayName() : file.completeBaseName();
    for (QChar& c : name)
        if (!c.isLetterOrNumber() && c != u' ' && c != u'.' && c != u'-' && c != u'_')
            c = u'_';
    return QDir(folder).filePath(QStringLiteral("%1.%2").arg(name.trimmed().isEmpty() ? tr("untitled") : name, suffix));
}

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save the project"), suggestedPath(QStringLiteral("json")),
                                                tr("GaitSwarm projects (*.json)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".json");
    return saveTo(path);
}

bool MainWindow::saveTo(const QString& path)
{
    if (const QString e = m_model->save(path); !e.isEmpty()) {
        plainMessage(this, QMessageBox::Warning, tr("Cannot save"), e);
        return false;
    }
    m_settings->addRecentFile(path);
    m_settings->setLastFolder(QFileInfo(path).absolutePath());
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
}

void MainWindow::exportGait()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Export the walk"), suggestedPath(QStringLiteral("csv")),
                                                tr("CSV, with its quality report (*.csv);;GaitSwarm gait (*.json)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".csv");
    if (const QString e = m_walk->exportGait(path); !e.isEmpty()) {
        plainMessage(this, QMessageBox::Warning, tr("Cannot export"), e);
        return;
    }
    statusBar()->showMessage(tr("Exported %1").arg(path), 4000);
}

void MainWindow::syncRecent()
{
    m_recentMenu->clear();
    const QStringList recent = m_settings->recentFiles();
    for (const QString& path : recent)
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path] {
                            if (!QFileInfo::exists(path)) {
                                m_settings->removeRecentFile(path);
                                plainMessage(this, QMessageBox::Warning, tr("Cannot open"),
                                             tr("%1: the file no longer exists").arg(path));
                                return;
                            }
                            openFile(path);
                        })
            ->setToolTip(path);
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (!m_link->confirmClose()) {  // the robot moves: it asks, stops it normally, and closes the window after
        e->ignore();
        return;
    }
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    m_settings->setWindowGeometry(saveGeometry());
    saveLayouts();
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
    if (e->mimeData()->hasUrls() && e->mimeData()->urls().size() == 1 && e->mimeData()->urls().first().isLocalFile())
        e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e)
{
    const QString path = e->mimeData()->urls().first().toLocalFile();
    e->acceptProposedAction();
    openFile(path);
}

}  // namespace gs
