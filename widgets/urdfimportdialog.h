#pragma once
// File > Import URDF...: the import of one URDF file (core/urdf/urdfimport.h) shown before it is taken: a row per
// GaitSwarm joint with a combo of the URDF's revolute joints (the detected one chosen; another choice re-imports
// with it as --map would), the projected robot beside the URDF's zero-pose skeleton, the report and the warnings.
// Import is enabled only when the import succeeded; a refusal is shown in the report, never applied.

#include "io/projectfile.h"
#include "urdf/urdfimport.h"

#include <QDialog>

#include <array>

class QComboBox;
class QPlainTextEdit;
class QPushButton;

namespace gs {

class UrdfPreview;

class UrdfImportDialog : public QDialog {
    Q_OBJECT
public:
    explicit UrdfImportDialog(const QString& urdfPath, QWidget* parent = nullptr);

    /// The last import (with the combos' choices).
    const UrdfImport& result() const { return m_result; }
    /// The joint combos in robot order (left_hip ... right_ankle).
    QComboBox* jointBox(int index) const { return m_boxes[size_t(index)]; }
    QPlainTextEdit* report() const { return m_report; }
    QPushButton* importButton() const { return m_import; }

    /// The project to open on an imported robot: `current` with its robot replaced when `current`'s robot was
    /// imported from the same URDF file (re-importing a changed URDF keeps the gait settings), else empty (the
    /// caller opens a new project on the robot).
    static std::optional<Project> reimported(const Project& current, const RobotDescription& robot);

    /// What an import opens: the reimported project, or else (`isNew`) the built-in project on the robot, its walk
    /// sized to it by dynamic similarity (core/io/projectsizing.h), `note` saying how.
    struct ImportedProject {
        Project project;
        bool isNew = false;
        QString note;  ///< empty when nothing was scaled
    };
    static ImportedProject importedProject(const Project& current, const RobotDescription& robot);

private:
    void runImport(const JointMap& map);
    void fillBoxes();

    QString m_path;
    UrdfImport m_result;
    std::array<QComboBox*, 6> m_boxes{};
    QPlainTextEdit* m_report = nullptr;
    UrdfPreview* m_preview = nullptr;
    QPushButton* m_import = nullptr;
};

}  // namespace gs
