#include "undocommands.h"

#include "ikcontroller.h"
#include "projectmodel.h"

namespace gs {

FieldEdit::FieldEdit(ProjectModel* model, std::vector<Change> changes, quint64 gesture, const QString& text)
    : m_model(model)
    , m_changes(std::move(changes))
    , m_gesture(gesture)
    , m_ownText(text.isEmpty())
{
    setText(m_ownText ? describe() : text);
}

QString FieldEdit::describe() const
{
    QStringList parts;
    for (const Change& c : m_changes)
        parts << QStringLiteral("%1 %2 -> %3").arg(c.field.path, c.field.text(c.before), c.field.text(c.after));
    return parts.join(QStringLiteral(", "));
}

void FieldEdit::apply(bool after)
{
    Project p = m_model->project();
    if (after)
        for (const Change& c : m_changes)
            c.field.set(p, c.after);
    else
        for (auto c = m_changes.rbegin(); c != m_changes.rend(); ++c)
            c->field.set(p, c->before);
    m_model->setProject(p);
}

void FieldEdit::undo() { apply(false); }
void FieldEdit::redo() { apply(true); }

bool FieldEdit::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const FieldEdit*>(other);  // id() is FieldEdit's alone
    if (m_gesture == 0 || o->m_gesture != m_gesture || m_changes.size() != 1 || o->m_changes.size() != 1 ||
        o->m_changes[0].field.path != m_changes[0].field.path)
        return false;
    m_changes[0].after = o->m_changes[0].after;
    if (m_ownText)
        setText(describe());
    setObsolete(m_changes[0].after == m_changes[0].before);  // edited back to where it was: no step at all
    return true;
}

KeyframeEdit::KeyframeEdit(ProjectModel* model, int index, std::optional<SwingKeyframe> before,
                           std::optional<SwingKeyframe> after, quint64 gesture)
    : m_model(model)
    , m_index(index)
    , m_before(std::move(before))
    , m_after(std::move(after))
    , m_gesture(gesture)
{
    setText(describe());
}

QString KeyframeEdit::describe() const
{
    const auto where = [](const SwingKeyframe& k) {
        return QObject::tr("%1, phase %2, %3 mm forward, %4 mm up")
            .arg(k.step == SwingKeyframe::kEveryStep ? QObject::tr("every step") : QObject::tr("step %1").arg(k.step))
            .arg(k.phase, 0, 'f', 2)
            .arg(k.forward * 1000, 0, 'f', 1)
            .arg(k.up * 1000, 0, 'f', 1);
    };
    if (!m_before)
        return QObject::tr("Add keyframe %1 (%2)").arg(m_index).arg(where(*m_after));
    if (!m_after)
        return QObject::tr("Delete keyframe %1 (%2)").arg(m_index).arg(where(*m_before));
    return QObject::tr("Move keyframe %1 (%2) -> (%3)").arg(m_index).arg(where(*m_before), where(*m_after));
}

void KeyframeEdit::apply(const std::optional<SwingKeyframe>& from, const std::optional<SwingKeyframe>& to)
{
    Project p = m_model->project();
    std::vector<SwingKeyframe>& keys = p.gait.keyframes;
    const auto at = keys.begin() + m_index;
    if (from && to)
        *at = *to;
    else if (to)
        keys.insert(at, *to);
    else
        keys.erase(at);
    m_model->setProject(p);
}

void KeyframeEdit::undo() { apply(m_after, m_before); }
void KeyframeEdit::redo() { apply(m_before, m_after); }

bool KeyframeEdit::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const KeyframeEdit*>(other);  // id() is KeyframeEdit's alone
    if (m_gesture == 0 || o->m_gesture != m_gesture || o->m_index != m_index || !m_after || !o->m_before || !o->m_after)
        return false;
    m_after = o->m_after;
    setText(describe());
    setObsolete(m_before == m_after);
    return true;
}

ProjectReplace::ProjectReplace(ProjectModel* model, Project before, Project after, const QString& text)
    : QUndoCommand(text)
    , m_model(model)
    , m_before(std::move(before))
    , m_after(std::move(after))
{
}

void ProjectReplace::undo() { m_model->setProject(m_before); }
void ProjectReplace::redo() { m_model->setProject(m_after); }

TargetMoveCommand::TargetMoveCommand(IkController* ik, Which which, Eigen::Vector2d from, Eigen::Vector2d to)
    : QUndoCommand(QObject::tr("%1 (%2, %3) mm -> (%4, %5) mm")
                       .arg(which == Point ? QObject::tr("target") : QObject::tr("COM target"))
                       .arg(from.x() * 1000, 0, 'f', 1)
                       .arg(from.y() * 1000, 0, 'f', 1)
                       .arg(to.x() * 1000, 0, 'f', 1)
                       .arg(to.y() * 1000, 0, 'f', 1))
    , m_ik(ik)
    , m_which(which)
    , m_from(from)
    , m_to(to)
{
}

void TargetMoveCommand::apply(const Eigen::Vector2d& v)
{
    if (m_which == Point)
        m_ik->setTarget(v);
    else
        m_ik->setComTarget(v);
}

void TargetMoveCommand::undo() { apply(m_from); }
void TargetMoveCommand::redo() { apply(m_to); }

}  // namespace gs
