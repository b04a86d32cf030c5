#include "jointlimitsmodel.h"

#include "base/units.h"
#include "kinematics/robotvalidation.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace gs {

JointLimitsModel::JointLimitsModel(QObject* parent)
    : QAbstractTableModel(parent)
{
}

void JointLimitsModel::setRobot(const RobotDescription& robot)
{
    if (robot == m_robot)
        return;
    beginResetModel();
    m_robot = robot;
    endResetModel();
}

void JointLimitsModel::showJoints(std::vector<int> robotRows, std::vector<JointSpec> fixed)
{
    if (robotRows == m_rows && fixed == m_fixed)
        return;
    beginResetModel();
    m_rows = std::move(robotRows);
    m_fixed = std::move(fixed);
    endResetModel();
}

int JointLimitsModel::robotRowCount(const RobotDescription& robot)
{
    return robot.type == RobotType::Biped ? 3 : int(robot.chain.links.size());
}

int JointLimitsModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid())
        return 0;
    if (!m_fixed.empty())
        return int(m_fixed.size());
    const int all = robotRowCount(m_robot);
    if (m_rows.empty())
        return all;
    return int(std::count_if(m_rows.begin(), m_rows.end(), [all](int r) { return r < all; }));
}

int JointLimitsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

const JointSpec* JointLimitsModel::joint(const RobotDescription& r, int row) const
{
    if (row < 0 || row >= rowCount())
        return nullptr;
    if (!m_fixed.empty())
        return &m_fixed[size_t(row)];
    row = robotRow(row);
    if (r.type == RobotType::Biped)
        return row == 0 ? &r.biped.hip : row == 1 ? &r.biped.knee : &r.biped.ankle;
    return &r.chain.links[size_t(row)].joint;
}

JointSpec* JointLimitsModel::joint(RobotDescription& r, int row) const
{
    return const_cast<JointSpec*>(joint(static_cast<const RobotDescription&>(r), row));
}

QString JointLimitsModel::rowName(int row) const
{
    if (!m_fixed.empty())
        return m_fixed[size_t(row)].name;
    row = robotRow(row);
    if (m_robot.type == RobotType::Biped)
        return row == 0 ? tr("hip") : row == 1 ? tr("knee") : tr("ankle");
    return m_robot.chain.links[size_t(row)].joint.name;
}

QVariant JointLimitsModel::data(const QModelIndex& index, int role) const
{
    const JointSpec* j = index.isValid() ? joint(m_robot, index.row()) : nullptr;
    if (!j)
        return {};
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        switch (index.column()) {
        case Name: return rowName(index.row());
        case MinDeg:
            return role == Qt::EditRole ? radToDeg(j->minRad) : QVariant(QString::number(radToDeg(j->minRad), 'g', 6));
        case MaxDeg:
            return role == Qt::EditRole ? radToDeg(j->maxRad) : QVariant(QString::number(radToDeg(j->maxRad), 'g', 6));
        default: return {};
        }
    }
    if (role == Qt::ToolTipRole && m_robot.type == RobotType::Biped && m_fixed.empty())
        return tr("Both legs' %1 (left_%1 and right_%1), degrees").arg(rowName(index.row()));
    if (role == Qt::TextAlignmentRole && index.column() != Name)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant JointLimitsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Name: return tr("Joint");
    case MinDeg: return tr("Min (°)");
    case MaxDeg: return tr("Max (°)");
    default: return {};
    }
}

Qt::ItemFlags JointLimitsModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if ((index.column() == MinDeg || index.column() == MaxDeg) && m_fixed.empty())
        f |= Qt::ItemIsEditable;
    return f;
}

QString JointLimitsModel::reasonsInWords(const FieldErrors& errors)
{
    // "... deg of left_hip" and "... deg of right_hip" (both servos of a shared joint) read once, with both names.
    static const QRegularExpression ofName(QStringLiteral("^(.*) of (\\S+)$"));
    QStringList reasons;
    QList<QStringList> names;
    for (const FieldError& e : errors) {
        QString reason = e.reason;
        reason.replace(QLatin1String("max_deg"), tr("max")).replace(QLatin1String("min_deg"), tr("min"));
        QString name;
        if (const QRegularExpressionMatch m = ofName.match(reason); m.hasMatch()) {
            reason = m.captured(1);
            name = m.captured(2);
        }
        qsizetype at = reasons.indexOf(reason);
        if (at < 0) {
            reasons << reason;
            names << QStringList();
            at = reasons.size() - 1;
        }
        if (!name.isEmpty())
            names[at] << name;
    }
    for (qsizetype i = 0; i < reasons.size(); ++i)
        if (!names[i].isEmpty())
            reasons[i] += tr(" (%1)").arg(names[i].join(QStringLiteral(", ")));
    return reasons.join(QStringLiteral("; "));
}

bool JointLimitsModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || (index.column() != MinDeg && index.column() != MaxDeg) ||
        !m_fixed.empty())
        return false;
    const QString column = index.column() == MinDeg ? QStringLiteral("min_deg") : QStringLiteral("max_deg");
    const QString what = m_robot.type == RobotType::Biped
                             ? QStringLiteral("joints.%1.%2").arg(rowName(index.row()), column)
                             : QStringLiteral("links[%1].joint.%2").arg(robotRow(index.row())).arg(column);
    bool ok = false;
    const double deg =
        value.typeId() == QMetaType::QString ? value.toString().trimmed().toDouble(&ok) : value.toDouble(&ok);
    // Said in the table's words: the row and column edited, then why (each reason once).
    QString edit = tr("%1 %2").arg(rowName(index.row()), index.column() == MinDeg ? tr("min") : tr("max"));
    if (!edit.isEmpty())
        edit[0] = edit[0].toUpper();
    if (!ok || !std::isfinite(deg)) {
        Q_EMIT refused(tr("%1 = %2: not a number of degrees").arg(edit, value.toString()));
        return false;
    }
    RobotDescription r = m_robot;
    JointSpec* j = joint(r, index.row());
    (index.column() == MinDeg ? j->minRad : j->maxRad) = degToRad(deg);
    if (const FieldErrors e = validate(r); !e.empty()) {
        Q_EMIT refused(tr("%1 %2°: %3").arg(edit).arg(deg).arg(reasonsInWords(e)));
        return false;
    }
    m_robot = r;
    Q_EMIT dataChanged(index, index);
    Q_EMIT edited(r, what);
    return true;
}

}  // namespace gs
