#pragma once
// One undo command per kind of user action (Qt's undoframework pattern), each holding only what the action changed:
// a field edit its field's old and new value, a keyframe command the keyframe before and after, a target drag its
// two ends. Undo puts back exactly the old values, so undoing a stack of them returns the project to each earlier
// state. Edits merge only within one gesture (one drag, one edit of one box from focus in to focus out): two edits
// of the same field minutes apart are two steps. The History reads as actions: "gait.period 0.8 s -> 0.6 s".

#include "gesture.h"
#include "projectfield.h"

#include <Eigen/Core>
#include <QUndoCommand>

#include <optional>

namespace gs {

class IkController;
class ProjectModel;

/// One or more fields of the project set to new values (internal units), applied as one change.
class FieldEdit : public QUndoCommand {
public:
    struct Change {
        ProjectField field;
        double before = 0.0, after = 0.0;
    };
    /// `text` empty: the History says the change itself ("gait.period 0.8 s -> 0.6 s", several joined by ", ").
    FieldEdit(ProjectModel* model, std::vector<Change> changes, quint64 gesture, const QString& text = QString());
    void undo() override;
    void redo() override;
    int id() const override { return 1; }
    /// Only a one-field edit of the same field within the same (non-zero) gesture.
    bool mergeWith(const QUndoCommand* other) override;
    const std::vector<Change>& changes() const { return m_changes; }

private:
    void apply(bool after);
    QString describe() const;
    ProjectModel* m_model;
    std::vector<Change> m_changes;
    quint64 m_gesture;
    bool m_ownText;
};

/// A swing keyframe added (no `before`), moved or set (both) or deleted (no `after`) at `index` of the list.
class KeyframeEdit : public QUndoCommand {
public:
    KeyframeEdit(ProjectModel* model, int index, std::optional<SwingKeyframe> before,
                 std::optional<SwingKeyframe> after, quint64 gesture);
    void undo() override;
    void redo() override;
    int id() const override { return 2; }
    /// A drag's later moves of the same keyframe (same gesture) into its first command.
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const std::optional<SwingKeyframe>& from, const std::optional<SwingKeyframe>& to);
    QString describe() const;
    ProjectModel* m_model;
    int m_index;
    std::optional<SwingKeyframe> m_before, m_after;
    quint64 m_gesture;
};

/// What no field table holds (the robot's type or its chain, the name): the whole project before and after, for
/// edits no panel makes (a script, a test). Never merges.
class ProjectReplace : public QUndoCommand {
public:
    ProjectReplace(ProjectModel* model, Project before, Project after, const QString& text);
    void undo() override;
    void redo() override;

private:
    ProjectModel* m_model;
    Project m_before, m_after;
};

/// A drag of an IK target handle (the swing foot or the COM), from press to release: one step.
class TargetMoveCommand : public QUndoCommand {
public:
    enum Which { Point, Com };
    TargetMoveCommand(IkController* ik, Which which, Eigen::Vector2d from, Eigen::Vector2d to);
    void undo() override;
    void redo() override;

private:
    void apply(const Eigen::Vector2d& v);
    IkController* m_ik;
    Which m_which;
    Eigen::Vector2d m_from, m_to;
};

}  // namespace gs
