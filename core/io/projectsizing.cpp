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

QString sizingHint(const RobotDescription& robot, const GaitParameters& gait)
{
    const RobotDescription reference = defaultRobot();
    if (robot.type != RobotType::Biped || !(legLength(robot.biped) > 0.0))
        return QString();
    const GaitParameters built = defaultProject().gait;
    const double leg = legLength(robot.biped), leg0 = legLength(reference.biped);
    const double standing = standingComHeight(robot), standing0 = standingComHeight(reference);
    struct Proportion {
        const char* field;
        double value, of, builtValue, builtOf;
        const char* what;
    };
    const Proportion all[] = {
        {"com_height", gait.comHeight, standing, built.comHeight, standing0, "the standing COM height"},
        {"step_length", gait.stepLength, leg, built.stepLength, leg0, "the leg length"},
        {"lift_height", gait.liftHeight, leg, built.liftHeight, leg0, "the leg length"},
        {"period", gait.period, std::sqrt(leg / gait.gravity), built.period, std::sqrt(leg0 / built.gravity),
         "sqrt(leg length / g)"},
    };
    QStringList out;
    for (const Proportion& p : all) {
        const double mine = p.value / p.of, theirs = p.builtValue / p.builtOf;
        if (mine > 1.5 * theirs || mine < theirs / 1.5)
            out << QStringLiteral("%1 %2 is %3 x %4, the built-in walk's %5 x (likely too %6)")
                       .arg(QLatin1String(p.field))
                       .arg(p.value, 0, 'g', 4)
                       .arg(mine, 0, 'g', 3)
                       .arg(QLatin1String(p.what))
                       .arg(theirs, 0, 'g', 3)
                       .arg(mine > theirs ? QStringLiteral("large") : QStringLiteral("small"));
    }
    if (out.isEmpty())
        return QString();
    return QStringLiteral("settings far from the built-in walk's proportions for this robot (leg length %1 m, "
                          "standing COM height %2 m): %3; without those options `gait --robot` sizes them to the "
                          "robot (docs/project-file.md)")
        .arg(leg, 0, 'g', 4)
        .arg(standing, 0, 'g', 4)
        .arg(out.join(QStringLiteral("; ")));
}

}  // namespace gs
