#pragma once
// The robot's joint limits as a table (a biped's hip, knee and ankle are shared by both legs; a chain has one row
// per joint): name, min and max in degrees. An edit that the core's validate() refuses (min > max, a limit outside
// the joint's calibrated servo range, a value that is not a number) is refused with its message, and the model
// keeps what it had; an accepted one is handed to the owner as a whole robot (for one undo step).

#include "base/fielderror.h"
#include "kinematics/robotdescription.h"

#include <QAbstractTableModel>

namespace gs {

class JointLimitsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Name, MinDeg, MaxDeg, ColumnCount };
    explicit JointLimitsModel(QObject* parent = nullptr);

    void setRobot(const RobotDescription& robot);
    const RobotDescription& robot() const { return m_robot; }
    /// Which joints the table lists (the IK playground's chain): the robot's rows `robotRows` (empty: all of
    /// them), or, when `fixed` is not empty, those joints instead, read-only (a chain that is not the robot's,
    /// such as the paper's free arm).
    void showJoints(std::vector<int> robotRows = {}, std::vector<JointSpec> fixed = {});
    /// The robot's number of joint rows (a biped's hip, knee, ankle; a chain's links), whatever is shown.
    static int robotRowCount(const RobotDescription& robot);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

Q_SIGNALS:
    /// An accepted edit: the robot with the new limit (the model already shows it).
    void edited(const gs::RobotDescription& robot, const QString& what);
    /// A refused edit, with the reason (the model is unchanged).
    void refused(const QString& message);

private:
    /// The core's reasons without file keys, each once (the servos of a joint both legs share named together).
    static QString reasonsInWords(const FieldErrors& errors);
    JointSpec* joint(RobotDescription& r, int row) const;
    const JointSpec* joint(const RobotDescription& r, int row) const;
    QString rowName(int row) const;
    int robotRow(int row) const { return m_rows.empty() ? row : m_rows[size_t(row)]; }
    RobotDescription m_robot;
    std::vector<int> m_rows;
    std::vector<JointSpec> m_fixed;
};

}  // namespace gs
