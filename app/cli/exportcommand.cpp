#include "cli/exportcommand.h"

#include "base/enumnames.h"
#include "cli/clioptions.h"
#include "export/exporter.h"
#include "io/fileio.h"
#include "io/gaitfile.h"
#include "terminal/terminal.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QTextStream>

namespace gs::cli {

namespace {

template <typename E, std::size_t N>
E choice(const QCommandLineParser& p, const QString& option, const char* const (&names)[N])
{
    const QString v = p.value(option);
    if (const std::optional<E> e = enumFromName<E>(v, names))
        return *e;
    QStringList all;
    for (const char* n : names)
        all << QString::fromLatin1(n);
    throw BadInput{QStringLiteral("--%1 %2: must be one of %3").arg(option, v, all.join(QStringLiteral(", ")))};
}

QString names(const char* const* begin, const char* const* end)
{
    QStringList l;
    for (auto n = begin; n != end; ++n)
        l << QString::fromLatin1(*n);
    return l.join(u'|');
}

void addExportOptions(QCommandLineParser& p)
{
    p.setApplicationDescription(QStringLiteral(
        "Export a gait as code for the robot's controller: a C header of servo values, an Arduino sketch, a Pololu "
        "Maestro script or a MicroPython module. The values are exactly `stream --dry-run`'s for the same gait, "
        "robot and protocol: a ramp from the home pose to the first frame, the walk --loop times, a ramp to the exit "
        "pose (docs/export.md).\n"
        "The export refuses what `stream` refuses, with its messages: a flagged gait without --force, a walk the "
        "sketch's Dynamixel line cannot carry.\n"
        "Exit codes: 0 written, 2 bad input (a flagged gait without --force, a walk the line cannot carry, a value "
        "outside a servo's range, a walk too large for the board, options that do not go together; nothing "
        "written)."));
    p.addPositionalArgument(QStringLiteral("export"), QStringLiteral("The command."));
    p.addOptions({
        {QStringLiteral("gait"), QStringLiteral("Gait file (.json, written by `gaitswarm-cli gait --out`)."),
         QStringLiteral("FILE")},
        {QStringLiteral("robot"),
         QStringLiteral("Robot file (calibration: docs/robot-file.md). Default: the robot stored in the gait file."),
         QStringLiteral("FILE")},
        {QStringLiteral("format"),
         QStringLiteral("What to write: %1.").arg(names(std::begin(kExportFormatNames), std::end(kExportFormatNames))),
         QStringLiteral("NAME")},
        {QStringLiteral("protocol"),
         QStringLiteral("The servos' numbers: %1 (pwm: pulse microseconds on a board's pins or a PCA9685).")
             .arg(names(std::begin(kExportProtocolNames), std::end(kExportProtocolNames))),
         QStringLiteral("NAME")},
        {QStringLiteral("board"),
         QStringLiteral("The controller: %1. Default: uno (pwm sketch), mega (Dynamixel sketch), mini-maestro-24, "
                        "esp32 (MicroPython); none for c-header.")
             .arg(names(std::begin(kExportBoardNames), std::end(kExportBoardNames))),
         QStringLiteral("NAME")},
        {QStringLiteral("pwm-driver"),
         QStringLiteral("Arduino pwm servos: servo (the Servo library on the board's "
                        "pins, default) or pca9685 (a PCA9685 board over I2C)."),
         QStringLiteral("NAME")},
        {QStringLiteral("loop"), QStringLiteral("Play the walk N times between the ramps (default 1)."),
         QStringLiteral("N")},
        {QStringLiteral("every"),
         QStringLiteral("maestro-script: keep every Nth frame, each held N frame periods (default 1)."),
         QStringLiteral("N")},
        {QStringLiteral("force"),
         QStringLiteral("Export a flagged gait (frames that did not converge or are unstable: the robot may fall), "
                        "as `stream --force` streams it.")},
        {QStringLiteral("out"), QStringLiteral("The file to write."), QStringLiteral("FILE")},
    });
}

/// The request the options make (the gait's name and checksum not yet).
ExportRequest requestFrom(const QCommandLineParser& p)
{
    ExportRequest r;
    r.format = choice<ExportFormat>(p, QStringLiteral("format"), kExportFormatNames);
    r.protocol = choice<ExportProtocol>(p, QStringLiteral("protocol"), kExportProtocolNames);
    if (p.isSet(QStringLiteral("board")))
        r.board = choice<ExportBoard>(p, QStringLiteral("board"), kExportBoardNames);
    if (p.isSet(QStringLiteral("pwm-driver")))
        r.pwmDriver = choice<PwmDriver>(p, QStringLiteral("pwm-driver"), kPwmDriverNames);
    if (p.isSet(QStringLiteral("loop")))
        r.loops = int(parseInteger(QStringLiteral("loop"), p.value(QStringLiteral("loop")), 1, 65535));
    if (p.isSet(QStringLiteral("every")))
        r.every = int(parseInteger(QStringLiteral("every"), p.value(QStringLiteral("every")), 1, 1000000));
    return r;
}

}  // namespace

int runExport(const QStringList& arguments)
{
    QCommandLineParser p;
    addExportOptions(p);
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    for (const char* required : {"gait", "format", "protocol", "out"})
        if (!p.isSet(QString::fromLatin1(required)))
            throw BadInput{QStringLiteral("--%1 is required").arg(QString::fromLatin1(required))};
    ExportRequest r = requestFrom(p);

    const QString gaitPath = p.value(QStringLiteral("gait"));
    const QString out = p.value(QStringLiteral("out"));
    std::vector<LabelledPath> inputs{{QStringLiteral("--gait"), gaitPath}};
    if (p.isSet(QStringLiteral("robot")))
        inputs.push_back({QStringLiteral("--robot"), p.value(QStringLiteral("robot"))});
    if (const QString e = checkOutputs(inputs, {{QStringLiteral("--out"), out}}); !e.isEmpty())
        throw BadInput{e};
    QByteArray bytes;
    if (const QString e = readWholeFile(gaitPath, bytes); !e.isEmpty())
        throw BadInput{e};
    const GaitLoad g = parseGaitJson(bytes, gaitPath);
    if (!g.gait)
        throw BadInput{g.error};
    const RobotDescription robot = p.isSet(QStringLiteral("robot")) ? robotFrom(p) : g.gait->robot;
    r.gaitName = QFileInfo(gaitPath).fileName();
    r.gaitChecksum = QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());

    // What the stream refuses, the export refuses, with the same message (a flagged gait without --force, a walk the
    // sketch's Dynamixel line cannot carry): code that plays a walk is no safer than streaming it.
    const bool force = p.isSet(QStringLiteral("force"));
    if (const QString e = exportStreamRefusal(*g.gait, robot, r, force, gaitPath); !e.isEmpty())
        throw BadInput{e};
    const ExportResult x = exportWalk(*g.gait, robot, r);
    if (!x.ok()) {
        // As `stream` does: a calibration problem is the --robot file's when one is given, else the gait file's.
        const bool robotFile = x.robotProblem && p.isSet(QStringLiteral("robot"));
        throw BadInput{QStringLiteral("%1: %2").arg(robotFile ? p.value(QStringLiteral("robot")) : gaitPath, x.error)};
    }
    if (const QString e = writeFileAtomically(out, x.text); !e.isEmpty())
        throw BadInput{e};
    QTextStream err(terminal(stderr));
    for (const QString& n : x.notes)
        err << n << '\n';
    err << "written " << out << " (" << x.text.size() << " bytes)\n";
    return ExitConverged;
}

}  // namespace gs::cli
