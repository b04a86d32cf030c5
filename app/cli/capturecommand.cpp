#include "cli/capturecommand.h"

#include "cli/linkoptions.h"
#include "link/servotable.h"
#include "terminal/terminal.h"

#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <QTimer>

#include <numbers>

namespace gs::cli {

int runCapture(const QStringList& arguments)
{
    const QStringList protocols = {QStringLiteral("dxl1"), QStringLiteral("dxl2"), QStringLiteral("maestro")};
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Read the robot's present pose (Dynamixel Present Position, Maestro Get Position) and print it in joint "
        "degrees, through the robot file's calibration. Nothing is moved. A Maestro reports the pulse it sends, not "
        "where a hobby servo is.\nExit codes: 0 read, 1 the read failed, 2 bad input."));
    p.addPositionalArgument(QStringLiteral("capture"), QStringLiteral("The command."));
    addRobotOptions(p);
    addLinkOptions(p, protocols);
    p.addOption({QStringLiteral("json"), QStringLiteral("Print one JSON object: joints and angles_deg.")});
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    if (!p.isSet(QStringLiteral("port")))
        throw BadInput{QStringLiteral("--port PATH is required")};
    const RobotDescription robot = robotFrom(p);
    const LinkSettings s = linkSettingsFrom(
        p, protocols, robot, p.isSet(QStringLiteral("robot")) ? p.value(QStringLiteral("robot")) : robot.name);
    QTextStream err(terminal(stderr));
    GaitStreamer link;
    if (const QString e = connectAndWait(link, s); !e.isEmpty()) {
        err << "gaitswarm-cli: " << e << '\n';
        return ExitNotConverged;
    }
    QEventLoop loop;
    std::optional<Eigen::VectorXd> pose;
    QString failure;
    QObject::connect(&link, &GaitStreamer::captured, &loop, [&](const Eigen::VectorXd& q) {
        pose = q;
        loop.quit();
    });
    const auto fail = [&](const QString& e) {
        failure = e;
        loop.quit();
    };
    QObject::connect(&link, &GaitStreamer::captureFailed, &loop, fail);
    QObject::connect(&link, &GaitStreamer::linkError, &loop, fail);
    link.capture();
    loop.exec();
    if (!pose) {
        err << "gaitswarm-cli: capture failed: " << failure << '\n';
        return ExitNotConverged;
    }
    const QStringList names = ServoTable::build(robot, s.protocol).table->jointNames();
    constexpr double kDeg = std::numbers::pi / 180.0;
    QTextStream out(terminal(stdout));
    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray joints, angles;
        for (int j = 0; j < pose->size(); ++j) {
            joints.append(names[j]);
            angles.append((*pose)[j] / kDeg);
        }
        out << QJsonDocument(QJsonObject{{QStringLiteral("joints"), joints}, {QStringLiteral("angles_deg"), angles}})
                   .toJson(QJsonDocument::Compact)
            << '\n';
    } else {
        for (int j = 0; j < pose->size(); ++j)
            out << QStringLiteral("%1 %2\n").arg(names[j], -12).arg((*pose)[j] / kDeg, 9, 'f', 3);
    }
    return ExitConverged;
}

}  // namespace gs::cli
