#pragma once
// The open project: what is saved (the project, its file, its undo stack) and the counters of what changed
// (core/jobs/revision.h). Every edit goes through here as an undo command; every change, whether an edit, an undo or
// a load, goes out as projectChanged with what it touched, and the controllers beside the model (the IK
// playground's, the walk's) re-solve what depends on it. The model itself computes nothing in the background.

#include "io/projectfile.h"
#include "jobs/revision.h"
#include "projectfield.h"

#include <QObject>
#include <QUndoStack>

#include <functional>
#include <optional>

namespace gs {

/// What the window designs: one IK problem (the playground) or the project's walk. The controllers re-solve live
/// only for the mode shown; the other catches up when it is shown.
enum class DesignMode { Ik, Gait };

/// What a change of the project touched, for those that depend on part of it.
struct ProjectChange {
    bool robot = false;  ///< the robot (its geometry, masses, limits, type)
    bool walk = false;   ///< the walk's inputs: the robot or the gait parameters
    bool ik = false;     ///< the IK playground's problem: the robot, the solver settings, the goal's pitch and weights
};

class ProjectModel : public QObject {
    Q_OBJECT
public:
    explicit ProjectModel(QObject* parent = nullptr);

    const Project& project() const { return m_project; }
    /// Applies a project (an undo command's redo/undo, or a load): the revision advances, then projectChanged.
    void setProject(const Project& project);
    /// An edit of one field by the user (`value` in internal units), pushed as a FieldEdit; edits of the same field
    /// with the same non-zero `gesture` (gesture.h) merge into one undo step. Nothing when the value is the same.
    void editField(const ProjectField& field, double value, quint64 gesture = 0);
    using Check = std::function<FieldErrors(const Project&)>;
    /// editField() of a value checked first: `check` (none: the walk's rules for the robot) on the project as it
    /// would be. Empty when done, else the core's message (the project stays as it was).
    QString editFieldChecked(const ProjectField& field, double value, quint64 gesture = 0, const Check& check = {});
    /// Swing keyframes: added at the end, set at `index` (a drag: the moves of one gesture merge), or deleted, as one
    /// KeyframeEdit each.
    void addKeyframe(const SwingKeyframe& keyframe, quint64 gesture = 0);
    void setKeyframe(int index, const SwingKeyframe& keyframe, quint64 gesture);
    void deleteKeyframe(int index);
    /// The joint limits of `robot` (the robot with only its limits edited) as one FieldEdit per limit that differs.
    /// Empty when done, else why not (the walk's parameters refuse the new limits): nothing is changed.
    QString editJointLimits(const RobotDescription& robot);
    /// Any other edit, as one undo step: a FieldEdit of every field that differs when only fields of the panels
    /// differ (a preset), else (a keyframe list, the robot's type) the whole project before and after.
    void editProject(const Project& after, const QString& text);
    QUndoStack* undoStack() { return &m_undo; }
    const QString& filePath() const { return m_path; }
    bool isModified() const { return !(m_project == m_saved); }
    /// The project's name, else its file's name, else "untitled".
    QString displayName() const;

    void newProject();
    /// Opens a project file; on failure the open project is untouched and the message names the file and field.
    QString open(const QString& path);
    QString save(const QString& path);

    DesignMode mode() const { return m_mode; }
    void setMode(DesignMode mode);

    /// The counters of what results are computed from: `project` advances with every change, `walk` with every
    /// change of the walk's inputs. (`ikModel` is the IK controller's own: 0 here.)
    const Revision& revision() const { return m_rev; }

Q_SIGNALS:
    void projectChanged(const gs::ProjectChange& change);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);
    void modeChanged(gs::DesignMode mode);

private:
    void notifyModified();

    Project m_project, m_saved;
    QString m_path;
    QUndoStack m_undo;
    DesignMode m_mode = DesignMode::Ik;
    bool m_wasModified = false;
    Revision m_rev;
};

}  // namespace gs
