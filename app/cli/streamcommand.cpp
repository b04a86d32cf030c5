#include "cli/streamcommand.h"

#include "cli/interrupt.h"
#include "cli/linkoptions.h"
#include "io/gaitfile.h"
#include "link/dryrun.h"
#include "link/linksafety.h"
#include "link/servotable.h"
#include "link/streamrefusal.h"
#include "terminal/terminal.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QTextStream>

namespace gs::cli {

namespace {

const QStringList kProtocols = {QStringLiteral("ssc32"), QStringLiteral("dxl1"), QStringLiteral("dxl2"),
                                QStringLiteral("maestro"), QStringLiteral("text")};

int dumpFrames(const LinkSettings& s, const ServoTable& table, const LinkTrack& track, const PlayOptions& o)
{
    QTextStream out(terminal(stdout));
    QTextStream err(terminal(stderr));
    long long k = 0;
    // Printed as made: a --loop of a million keeps nothing per frame.
    const DryRun d = dryRun(table, track, o, s.maestroMultipleTargets, [&](const DryRunFrame& f) {
        out << QString::number(f.timeS, 'f', 4) << ' ' << f.bytes.toHex(' ').toUpper() << '\n';
        if (f.verdict != MotionGuard::Verdict::Sent)
            err << "frame " << k << ": " << f.reason << '\n';
        ++k;
    });
    out.flush();
    if (!d.error.isEmpty())
        throw BadInput{d.error};
    err << QStringLiteral("dry run: %1 frames, %2 held, %3 slowed (%4, no port opened)\n")
               .arg(k)
               .arg(d.held)
               .arg(d.slowed)
               .arg(protocolName(s.protocol));
    if (d.held > 0) {
        err << QStringLiteral("gaitswarm-cli: %1 frames held (outside a calibrated range): not every frame would be "
                              "sent\n")
                   .arg(d.held);
        return ExitNotConverged;
    }
    return ExitConverged;
}
/// --speed and --loop.
PlayOptions playOptionsFrom(const QCommandLineParser& p)
{
    PlayOptions o;
    if (p.isSet(QStringLiteral("speed"))) {
        o.speed = parseNumber(QStringLiteral("speed"), p.value(QStringLiteral("speed")));
        if (!(o.speed > 0.0 && o.speed <= 10.0))
            throw BadInput{QStringLiteral("--speed %1: must lie in (0, 10]").arg(p.value(QStringLiteral("speed")))};
    }
    if (p.isSet(QStringLiteral("loop")))
        o.loops = int(parseInteger(QStringLiteral("loop"), p.value(QStringLiteral("loop")), 1, 1000000));
    return o;
}

/// Streams `track` on the port of `s`, Ctrl-C an emergency stop; the exit code (`q`: the gait's report, for the
/// --force line).
int playLive(const LinkSettings& s, const LinkTrack& track, const PlayOptions& o, const QualityReport& q)
{
    if (!q.ok())
        QTextStream(terminal(stderr)) << QStringLiteral(
                                             "--force: streaming a flagged gait (%1 frames not converged, %2 "
                                             "unstable)\n")
                                             .arg(q.framesNotConverged)
                                             .arg(q.framesUnstable);

    QTextStream err(terminal(stderr));
    GaitStreamer link;
    QObject::connect(&link, &GaitStreamer::logLine, &link, [&err](const QString& l) {
        err << l << '\n';
        err.flush();
    });
    if (const QString e = connectAndWait(link, s); !e.isEmpty()) {
        err << "gaitswarm-cli: " << e << '\n';
        return ExitNotConverged;
    }
    // Ctrl-C: an emergency stop, posted to the event loop (cli/interrupt.h).
    bool interrupted = false;
    const Interrupt ctrlC(QStringLiteral("Ctrl-C is an emergency stop"), [&] {
        QMetaObject::invokeMethod(
            &link,
            [&] {
                if (!interrupted) {
                    interrupted = true;
                    err << "Ctrl-C: emergency stop\n";
                    link.emergencyStop();
                }
            },
            Qt::QueuedConnection);
    });

    QEventLoop loop;
    StreamReport report;
    QObject::connect(&link, &GaitStreamer::finished, &loop, [&](const StreamReport& r) {
        report = r;
        loop.quit();
    });
    link.play(track, o);
    loop.exec();

    err << QStringLiteral("streamed %1 of %2 frames: %3 late, %4 skipped, %5 held, %6 slowed; lateness p50 %7 ms, "
                          "p99 %8 ms, max %9 ms\n")
               .arg(report.framesSent)
               .arg(report.framesTotal)
               .arg(report.framesLate)
               .arg(report.framesSkipped)
               .arg(report.framesHeld)
               .arg(report.framesSlowed)
               .arg(report.latenessP50Ms, 0, 'f', 3)
               .arg(report.latenessP99Ms, 0, 'f', 3)
               .arg(report.latenessMaxMs, 0, 'f', 3);
    if (report.everyFrameStreamed())
        return ExitConverged;
    QString why = report.reason;
    if (why.isEmpty())
        why = QStringLiteral("%1 frames held, %2 skipped").arg(report.framesHeld).arg(report.framesSkipped);
    err << "gaitswarm-cli: stopped early or incomplete: " << why << '\n';
    return ExitNotConverged;
}

}  // namespace

int runStream(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Stream a gait to a servo controller: a ramp from the present pose (read where the protocol can, else the "
        "home pose: every joint at 0) to the first frame, every frame at the gait's rate x --speed, --loop times, then "
        "a ramp to the first frame's pose. A frame outside a calibrated range is held (never sent), a step faster "
        "than a joint's max speed slowed; both are reported. Ctrl-C is an emergency stop (torque off on "
        "Dynamixels, else the last pose held). A gait that does not fit the line (more than 80% of what the baud rate "
        "carries) is refused, naming the rate that would fit; a flagged gait needs --force. docs/robot-link.md.\n"
        "Exit codes: 0 every frame streamed (or dumped), 1 stopped early (error, emergency stop, Ctrl-C) or frames "
        "held or skipped, with the reason on stderr, 2 bad input."));
    p.addPositionalArgument(QStringLiteral("stream"), QStringLiteral("The command."));
    p.addOptions({
        {QStringLiteral("gait"), QStringLiteral("Gait file (.json, written by `gaitswarm-cli gait --out`)."),
         QStringLiteral("FILE")},
        {QStringLiteral("robot"),
         QStringLiteral("Robot file (calibration: docs/robot-file.md). Default: the robot stored in the gait file."),
         QStringLiteral("FILE")},
        {QStringLiteral("speed"), QStringLiteral("Frame rate factor, (0, 10] (default 1)."), QStringLiteral("F")},
        {QStringLiteral("loop"), QStringLiteral("Play the gait N times back to back (default 1)."),
         QStringLiteral("N")},
        {QStringLiteral("dry-run"),
         QStringLiteral("Open no port: print every frame's bytes in hex, one line per frame, after its time (s).")},
        {QStringLiteral("force"),
         QStringLiteral("Stream a flagged gait (frames that did not converge or are unstable: the robot may fall).")},
    });
    addLinkOptions(p, kProtocols);
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    if (!p.isSet(QStringLiteral("gait")))
        throw BadInput{QStringLiteral("--gait FILE.json is required")};
    const bool dry = p.isSet(QStringLiteral("dry-run"));
    if (!dry && !p.isSet(QStringLiteral("port")))
        throw BadInput{QStringLiteral("--port PATH is required (or --dry-run)")};
    const GaitLoad g = loadGaitJson(p.value(QStringLiteral("gait")));
    if (!g.gait)
        throw BadInput{g.error};
    RobotDescription robot = g.gait->robot;
    QString robotLabel = p.value(QStringLiteral("gait"));
    if (p.isSet(QStringLiteral("robot"))) {
        robot = robotFrom(p);
        robotLabel = p.value(QStringLiteral("robot"));
    }
    const LinkSettings s = linkSettingsFrom(p, kProtocols, robot, robotLabel);
    const PlayOptions o = playOptionsFrom(p);
    const LinkTrack track = trackFromGait(*g.gait);
    const ServoTableBuild table = ServoTable::build(robot, s.protocol);  // linkSettingsFrom() checked that it builds
    for (size_t k = 0; k < track.poses.size(); ++k)
        if (track.poses[k].size() != table.table->dof())
            throw BadInput{QStringLiteral("%1: frame %2 has %3 angles, the robot %4 has a different joint count")
                               .arg(p.value(QStringLiteral("gait")))
                               .arg(k)
                               .arg(track.poses[k].size())
                               .arg(robotLabel)};
    // A dry run makes the same refusals as the stream (a flagged gait without --force, a gait the baud rate cannot
    // carry), so that it says what the stream would do; `export` asks the same function.
    const QualityReport& q = g.gait->quality;
    const StreamCheck check{p.isSet(QStringLiteral("force")), s.baud > 0 ? s.baud : protocolDefaultBaud(s.protocol),
                            s.maestroMultipleTargets};
    if (const QString e = streamRefusal(*g.gait, track, *table.table, o, check, p.value(QStringLiteral("gait")));
        !e.isEmpty())
        throw BadInput{e};
    if (dry)
        return dumpFrames(s, *table.table, track, o);
    return playLive(s, track, o, q);
}

}  // namespace gs::cli
