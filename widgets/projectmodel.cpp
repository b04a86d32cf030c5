#include "projectmodel.h"

#include "jointlimitsmodel.h"
#include "undocommands.h"

#include <QFileInfo>

namespace gs {

namespace {

/// Whether the IK playground's problem differs between two walks' parameters: its solver settings, and the goal's
/// torso pitch and weights (a walk-only edit, a step length or a period, leaves the playground as it is).
bool ikInputsDiffer(const GaitParameters& a, const GaitParameters& b)
{
    return !(a.ik == b.ik) || !(a.weights == b.weights) || a.torsoPitch != b.torsoPitch;
}

}  // namespace

ProjectModel::ProjectModel(QObject* parent)
    : QObject(parent)
    , m_project(defaultProject())
    , m_saved(m_project)
{
    connect(&m_undo, &QUndoStack::indexChanged, this, &ProjectModel::notifyModified);
}

QString ProjectModel::displayName() const
{
    if (!m_project.name.trimmed().isEmpty())
        return m_project.name;
    if (!m_path.isEmpty())
        return QFileInfo(m_path).fileName();
    return tr("untitled");
}

void ProjectModel::notifyModified()
{
    const bool modified = isModified();
    if (modified != m_wasModified) {
        m_wasModified = modified;
        Q_EMIT modifiedChanged(modified);
    }
}

void ProjectModel::setProject(const Project& project)
{
    ProjectChange c;
    c.robot = !(project.robot == m_project.robot);
    c.walk = c.robot || !(project.gait == m_project.gait);
    c.ik = c.robot || ikInputsDiffer(project.gait, m_project.gait);
    m_project = project;
    ++m_rev.project;
    if (c.walk)
        ++m_rev.walk;
    Q_EMIT projectChanged(c);
    notifyModified();
}

void ProjectModel::editField(const ProjectField& field, double value, quint64 gesture)
{
    const double before = field.get(m_project);
    if (value == before)
        return;
    m_undo.push(new FieldEdit(this, {{field, before, value}}, gesture));
}

QString ProjectModel::editFieldChecked(const ProjectField& field, double value, quint64 gesture, const Check& check)
{
    Project p = m_project;
    field.set(p, value);
    if (const FieldErrors e = check ? check(p) : p.gait.validateFor(p.robot); !e.empty())
        return formatErrors(e);
    editField(field, value, gesture);
    return QString();
}

void ProjectModel::addKeyframe(const SwingKeyframe& keyframe, quint64 gesture)
{
    m_undo.push(new KeyframeEdit(this, int(m_project.gait.keyframes.size()), std::nullopt, keyframe, gesture));
}

void ProjectModel::setKeyframe(int index, const SwingKeyframe& keyframe, quint64 gesture)
{
    m_undo.push(new KeyframeEdit(this, index, m_project.gait.keyframes.at(size_t(index)), keyframe, gesture));
}

void ProjectModel::deleteKeyframe(int index)
{
    m_undo.push(new KeyframeEdit(this, index, m_project.gait.keyframes.at(size_t(index)), std::nullopt, 0));
}

QString ProjectModel::editJointLimits(const RobotDescription& robot)
{
    Project p = m_project;
    p.robot = robot;
    if (const FieldErrors e = p.gait.validateFor(robot); !e.empty())
        return formatErrors(e);
    for (int row = 0; row < JointLimitsModel::robotRowCount(robot); ++row)  // each limit that changed: its command
        for (const bool max : {false, true})
            if (const ProjectField f = jointLimitField(robot, row, max); f.get(p) != f.get(m_project))
                editField(f, f.get(p));
    return QString();
}

void ProjectModel::editProject(const Project& after, const QString& text)
{
    if (after == m_project)
        return;
    std::vector<FieldEdit::Change> changes;
    Project p = m_project;
    for (const ProjectField& f : projectFields())
        if (const double a = f.get(after), b = f.get(m_project); a != b) {
            changes.push_back({f, b, a});
            f.set(p, a);
        }
    if (p == after) {  // fields alone: each one's old and new value, nothing else
        const QString own = changes.size() == 1 ? QString() : text;  // one field: the History says the change
        m_undo.push(new FieldEdit(this, std::move(changes), 0, own));
    } else {
        m_undo.push(new ProjectReplace(this, m_project, after, text));
    }
}

void ProjectModel::newProject()
{
    m_undo.clear();
    m_path.clear();
    m_saved = defaultProject();
    setProject(m_saved);
    Q_EMIT filePathChanged(m_path);
}

QString ProjectModel::open(const QString& path)
{
    const ProjectLoad l = loadProjectFile(path);
    if (!l.project)
        return l.error;
    m_undo.clear();
    m_path = path;
    m_saved = *l.project;
    setProject(*l.project);
    Q_EMIT filePathChanged(m_path);
    return QString();
}

QString ProjectModel::save(const QString& path)
{
    if (const QString e = saveProjectFile(m_project, path); !e.isEmpty())
        return e;
    m_path = path;
    m_saved = m_project;
    m_undo.setClean();
    notifyModified();
    Q_EMIT filePathChanged(m_path);
    return QString();
}

void ProjectModel::setMode(DesignMode mode)
{
    if (mode == m_mode)
        return;
    m_mode = mode;
    Q_EMIT modeChanged(mode);
}

}  // namespace gs
