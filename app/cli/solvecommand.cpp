#include "cli/solvecommand.h"

#include "base/units.h"
#include "cli/clioptions.h"
#include "cli/interrupt.h"
#include "ik/ikreport.h"
#include "ik/iksolver.h"
#include "kinematics/modelfactory.h"
#include "terminal/terminal.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cmath>
#include <numbers>

namespace gs::cli {

namespace {

QTextStream& out()
{
    static QTextStream s(terminal(stdout));
    return s;
}

Side parseStance(const QCommandLineParser& p)
{
    const QString v = p.value(QStringLiteral("stance"));
    if (v == QLatin1String("left"))
        return Side::Left;
    if (v == QLatin1String("right"))
        return Side::Right;
    throw BadInput{QStringLiteral("--stance %1: expected left or right").arg(v)};
}

/// The goal the options give: --target (of --point), --com and every --angle.
IkGoal goalFrom(const QCommandLineParser& p, const RobotDescription& robot)
{
    IkGoal goal;
    QString pointName;
    if (p.isSet(QStringLiteral("target"))) {
        pointName = p.isSet(QStringLiteral("point")) ? p.value(QStringLiteral("point"))
                    : robot.type == RobotType::Biped ? QStringLiteral("swing_foot")
                                                     : QStringLiteral("tip");
        goal.points.push_back({pointName, parsePoint(QStringLiteral("target"), p.value(QStringLiteral("target")))});
    } else if (p.isSet(QStringLiteral("point"))) {
        throw BadInput{QStringLiteral("--point %1 needs --target X,Y").arg(p.value(QStringLiteral("point")))};
    }
    if (p.isSet(QStringLiteral("com")))
        goal.points.push_back(
            {QStringLiteral("com"), parsePoint(QStringLiteral("com"), p.value(QStringLiteral("com")))});
    for (const QString& a : p.values(QStringLiteral("angle"))) {
        const qsizetype eq = a.indexOf(u'=');
        if (eq <= 0)
            throw BadInput{QStringLiteral("--angle %1: expected NAME=DEG, e.g. torso_pitch=0").arg(a)};
        bool ok = false;
        const double deg = a.mid(eq + 1).trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(deg))
            throw BadInput{QStringLiteral("--angle %1: the angle is not a finite number of degrees").arg(a)};
        goal.angles.push_back({a.left(eq), degToRad(deg)});
    }
    if (goal.points.empty() && goal.angles.empty())
        throw BadInput{
            QStringLiteral("nothing to solve: give --target X,Y (and --point NAME), --com X,Y or --angle NAME=DEG")};
    return goal;
}

}  // namespace

int runSolve(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Solve inverse kinematics with IK-PSO: move a named point of the robot (and/or its centre of mass) to a "
        "target, inside the joint limits.\nExit codes: 0 converged, 1 not converged or proven unreachable (the "
        "best effort is still printed, with its true residual), 2 bad input."));
    p.addPositionalArgument(QStringLiteral("solve"), QStringLiteral("The command."));
    addRobotOptions(p);
    p.addOptions({
        {QStringLiteral("point"),
         QStringLiteral(
             "The point to move (default: swing_foot for a biped, tip for a chain). Names: see docs/conventions.md."),
         QStringLiteral("NAME")},
        {QStringLiteral("target"), QStringLiteral("Target of --point in the world frame, metres."),
         QStringLiteral("X,Y")},
        {QStringLiteral("com"),
         QStringLiteral("Target of the centre of mass, metres (eq. 15); with or without --target."),
         QStringLiteral("X,Y")},
        {QStringLiteral("stance"),
         QStringLiteral("Biped: the stance foot, left (default) or right; its sole is at x = 0."),
         QStringLiteral("SIDE"), QStringLiteral("left")},
        {QStringLiteral("angle"),
         QStringLiteral("An angle goal, NAME=DEG, repeatable: e.g. torso_pitch=0 or swing_sole=0 for a biped, "
                        "<joint>_abs for a chain link's absolute direction."),
         QStringLiteral("NAME=DEG")},
        {QStringLiteral("json"), QStringLiteral("Print one JSON object instead of text.")},
    });
    addPsoOptions(p);
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);

    const RobotDescription robot = robotFrom(p);
    const IkSettings settings = ikSettingsFrom(p);
    const Side stance = parseStance(p);
    const auto model = makeModel(robot, stance);

    const IkGoal goal = goalFrom(p, robot);

    IkSolver solver(model, settings);
    // A solve at the bounds (1000 particles, 100000 iterations) takes minutes: progress on stderr, Ctrl-C stops it
    // and the best so far is printed, flagged cancelled.
    Interrupt interrupt(QStringLiteral("Ctrl-C stops it and prints the best so far"));
    PsoControl control;
    control.stop = interrupt.token();
    const int budget = settings.pso.maxIterations;
    control.onIteration = [&](int iteration, double best) {
        interrupt.progress(QStringLiteral("solve: iteration %1 of at most %2, best cost %3, %4 s")
                               .arg(iteration)
                               .arg(budget)
                               .arg(best, 0, 'g', 6)
                               .arg(interrupt.elapsedSeconds(), 0, 'f', 0));
    };
    const IkResult r = solver.solve(goal, control);
    if (r.status == StopReason::InvalidInput)
        throw BadInput{r.message};

    IkReportContext context{
        robot.name, robot.type == RobotType::Biped ? QStringLiteral("(stance %1)").arg(sideName(stance)) : QString(),
        &settings};
    if (p.isSet(QStringLiteral("json")))
        out() << QJsonDocument(ikResultToJson(r, goal, *model, context)).toJson(QJsonDocument::Compact) << '\n';
    else
        out() << ikResultText(r, goal, *model, context);
    out().flush();
    return r.converged() ? ExitConverged : ExitNotConverged;
}

}  // namespace gs::cli
