#include "cli/projectoptions.h"

#include "cli/clioptions.h"
#include "io/projectsizing.h"

namespace gs::cli {

void addProjectOption(QCommandLineParser& p)
{
    p.addOption({QStringLiteral("project"),
                 QStringLiteral("Project file (docs/project-file.md). Default: the built-in project."),
                 QStringLiteral("FILE")});
}

Project projectOptionFrom(const QCommandLineParser& p, QString* sizedNote)
{
    if (!p.isSet(QStringLiteral("project"))) {
        if (!p.isSet(QStringLiteral("robot")))
            return defaultProject();
        // A project that starts from a robot: the built-in walk sized to it (a 0.3 m robot's walk does not fit a
        // full-size one).
        SizedProject s = projectSizedTo(robotFrom(p));
        if (sizedNote)
            *sizedNote = s.note;
        return s.project;
    }
    const ProjectLoad l = loadProjectFile(p.value(QStringLiteral("project")));
    if (!l.project)
        throw BadInput{l.error};
    Project pr = *l.project;
    if (p.isSet(QStringLiteral("robot")))
        pr.robot = robotFrom(p);
    return pr;
}

void checkGaitFor(const QCommandLineParser& p, const GaitParameters& gait, const RobotDescription& robot)
{
    const FieldErrors e = gait.validateFor(robot);
    if (e.empty())
        return;
    // Name where each bad value lives: the --robot file, the project's robot, or the gait parameters.
    QStringList lines;
    for (const FieldError& x : e) {
        if (x.path.startsWith(QLatin1String("robot.")) && p.isSet(QStringLiteral("robot")))
            lines << formatErrors({{x.path.mid(6), x.value, x.reason}}, p.value(QStringLiteral("robot")));
        else if (x.path.startsWith(QLatin1String("robot.")) && p.isSet(QStringLiteral("project")))
            lines << formatErrors({x}, p.value(QStringLiteral("project")));
        else if (p.isSet(QStringLiteral("robot")) || p.isSet(QStringLiteral("project")))
            // A gait value refused for the robot's sake: name where the value and the robot come from.
            lines << QStringLiteral("%1: %2 (robot from %3)")
                         .arg(p.isSet(QStringLiteral("project")) ? p.value(QStringLiteral("project"))
                                                                 : QStringLiteral("the built-in project"),
                              formatError(x),
                              p.isSet(QStringLiteral("robot")) ? p.value(QStringLiteral("robot"))
                                                               : QStringLiteral("the project"));
        else
            lines << formatError(x);
    }
    throw BadInput{lines.join(u'\n')};
}

}  // namespace gs::cli
