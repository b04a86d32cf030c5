#pragma once
// The walk's swing keyframes: the list, the selected one's numbers (step, phase, forward and up offsets, from the
// field table) and Delete. Every edit is one undo step, checked by the core's validate() first.

#include <QWidget>

class QListWidget;
class QPushButton;

namespace gs {

class ProjectModel;
class WalkController;
class FieldForm;

class KeyframePanel : public QWidget {
    Q_OBJECT
public:
    /// The keyframes of `walk`'s project, edited through its model.
    explicit KeyframePanel(WalkController* walk, QWidget* parent = nullptr);
    QListWidget* list() const { return m_list; }
    FieldForm* form() const { return m_form; }
    int selected() const;
    void select(int index);
    /// Deletes the selected keyframe (one undo step).
    void removeSelected();

Q_SIGNALS:
    /// The selected keyframe falls on this frame (its first step): the timeline goes there.
    void frameWanted(int frame);

private:
    void refresh();
    void showSelected();
    void apply(int field, double fileValue, quint64 gesture);
    ProjectModel* m_model;
    WalkController* m_walk;
    QListWidget* m_list;
    FieldForm* m_form;
    QPushButton* m_delete;
};

}  // namespace gs
