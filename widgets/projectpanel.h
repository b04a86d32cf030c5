#pragma once
// A dock panel that edits part of the open project through a FieldForm: every accepted edit is one undo command
// (a FieldEdit: the edits of one box from focus in to focus out merge), checked by the core's own validate() first —
// a refused value keeps the old one and shows the core's message. Three of them: PSO (with presets), gait, and the
// robot's numbers, each made from its field table (projectfield.h).

#include "fieldform.h"
#include "projectfield.h"

#include <functional>

class QComboBox;

namespace gs {

class ProjectModel;

class ProjectPanel : public QWidget {
    Q_OBJECT
public:
    using Check = std::function<FieldErrors(const Project&)>;

    ProjectPanel(ProjectModel* model, Check check, QWidget* parent = nullptr);
    void addField(const ProjectField& field);
    void addFields(const std::vector<ProjectField>& fields);
    FieldForm* form() const { return m_form; }
    /// Re-reads every value from the model's project.
    void refresh();

protected:
    ProjectModel* m_model;

private:
    void apply(int index, double fileValue, quint64 gesture);
    FieldForm* m_form;
    Check m_check;
    std::vector<ProjectField> m_fields;
};

/// The PSO and IK settings (pso section), with the named presets.
class PsoPanel : public ProjectPanel {
    Q_OBJECT
public:
    explicit PsoPanel(ProjectModel* model, QWidget* parent = nullptr);
    QComboBox* presets() const { return m_presets; }
    /// Applies preset `name` (algorithm only: the budget and the seed stay), as one undo step.
    bool applyPreset(const QString& name);
    /// The preset the project's swarm is (its algorithm, and its refinement where the preset sets it), or empty.
    QString activePreset() const;

private:
    /// The box's first line names the active preset ("Preset: paper"), or says the settings are the user's own.
    void showActivePreset();
    /// A field the chosen model does not use (w of the linear inertia, chi without constriction, the ring's
    /// neighbours of another topology, the refinement's numbers with it off) stays shown, disabled.
    void enableUsedFields();
    QComboBox* m_presets;
};

ProjectPanel* makeGaitPanel(ProjectModel* model, QWidget* parent = nullptr);
/// Segment lengths, masses and COM offsets, foot geometry (biped robots).
ProjectPanel* makeRobotPanel(ProjectModel* model, QWidget* parent = nullptr);

}  // namespace gs
