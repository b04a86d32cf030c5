#include "io/projectsizing.h"

#include "io/robotfile.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/modelfactory.h"

#include <cmath>

namespace gs {

namespace {

/// The robot's standing COM height (m): the most a walk's COM height may approach.
double standingComHeight(const RobotDescription& robot)
{
    return makeModel(robot)->pose(Eigen::VectorXd::Zero(BipedModel::kDof)).com().y();
}

}  // namespace

double legLength(const BipedDescription& b) { return b.thigh.length + b.shank.length + b.foot.ankleHeight; }

SizedProject projectSizedTo(const RobotDescription& robot)
{
    SizedProject out;
    out.project = defaultProject();
    out.project.robot = robot;
    const RobotDescription reference = defaultRobot();
    if (robot.type != RobotType::Biped || !(legLength(robot.biped) > 0.0))
        return out;
    const double l = legLength(robot.biped) / legLength(reference.biped);
    if (l == 1.0)
        return out;
    GaitParameters& g = out.project.gait;
    const GaitParameters built = g;
    out.lengthScale = l;
    out.timeScale = std::sqrt(l);
    g.stepLength = built.stepLength * l;
    g.liftHeight = built.liftHeight * l;
    g.comHeight = built.comHeight * l;
    for (SwingKeyframe& k : g.keyframes) {
        k.forward *= l;
        k.up *= l;
    }
    g.period = built.period * out.timeScale;
    g.settle = built.settle * out.timeScale;
    // A robot whose mass sits lower on its legs than the built-in one's: the COM height by the standing COM instead,
    // as far below it as the built-in walk's is below the built-in robot's.
    const double standing = standingComHeight(robot), share = built.comHeight / standingComHeight(reference);
    QString com = QStringLiteral("com_height %1 m").arg(g.comHeight, 0, 'g', 4);
    if (g.comHeight >= standing) {
        g.comHeight = share * standing;
        com = QStringLiteral("com_height %1 m (%2 of the standing COM height %3 m: the leg length's %4 m would not "
                             "be below it)")
                  .arg(g.comHeight, 0, 'g', 4)
                  .arg(share, 0, 'g', 3)
                  .arg(standing, 0, 'g', 4)
                  .arg(built.comHeight * l, 0, 'g', 4);
    }
    out.note = QStringLiteral("gait settings sized to the robot (dynamic similarity, the built-in walk's Froude "
                              "number): leg length %1 m against the built-in robot's %2 m, lengths x %3, times x %4: "
                              "step_length %5 m, lift_height %6 m, %7, period %8 s, settle %9 s")
                   .arg(legLength(robot.biped), 0, 'g', 4)
                   .arg(legLength(reference.biped), 0, 'g', 4)
                   .arg(l, 0, 'g', 4)
                   .arg(out.timeScale, 0, 'g', 4)
                   .arg(g.stepLength, 0, 'g', 4)
                   .arg(g.liftHeight, 0, 'g', 4)
                   .arg(com)
                   .arg(g.period, 0, 'g', 4)
                   .arg(g.settle, 0, 'g', 4);
    return out;
}

}  // namespace gs
