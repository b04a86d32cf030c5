#include "export/exporter.h"

#include "base/enumnames.h"
#include "export/arduinosketch.h"
#include "export/cheader.h"
#include "export/exportplan.h"
#include "export/maestroscript.h"
#include "export/micropythonmodule.h"
#include "link/gaitstreamer.h"
#include "link/streamrefusal.h"

namespace gs {

namespace {

QString name(ExportFormat f) { return enumName(f, kExportFormatNames); }
QString name(ExportProtocol p) { return enumName(p, kExportProtocolNames); }
QString name(ExportBoard b) { return enumName(b, kExportBoardNames); }

/// Empty when the format, protocol, board and driver go together.
QString combinationProblem(const ExportRequest& r, ExportBoard board)
{
    const auto refuse = [&](const QString& why) {
        return QStringLiteral("--format %1 --protocol %2 --board %3: %4")
            .arg(name(r.format), name(r.protocol), name(board), why);
    };
    const bool dxl = r.protocol == ExportProtocol::Dxl1 || r.protocol == ExportProtocol::Dxl2;
    switch (r.format) {
    case ExportFormat::CHeader: break;
    case ExportFormat::Arduino:
        if (!boardIsAvr(board))
            return refuse(QStringLiteral("the sketch is for the Arduino uno or mega"));
        if (r.protocol != ExportProtocol::Pwm && !dxl)
            return refuse(QStringLiteral("the sketch drives pwm, dxl1 or dxl2 servos (stream ssc32 and maestro, or "
                                         "--format maestro-script for a Maestro)"));
        break;
    case ExportFormat::MaestroScript:
        if (!boardIsMaestro(board))
            return refuse(QStringLiteral("a Maestro script needs a Maestro board: micro-maestro, mini-maestro-12, "
                                         "mini-maestro-18 or mini-maestro-24"));
        if (r.protocol != ExportProtocol::Maestro)
            return refuse(QStringLiteral("a Maestro script commands Maestro targets: --protocol maestro"));
        break;
    case ExportFormat::MicroPython:
        if (board != ExportBoard::Esp32 && board != ExportBoard::Rp2040)
            return refuse(QStringLiteral("the MicroPython module is for esp32 or rp2040 boards"));
        if (r.protocol != ExportProtocol::Pwm)
            return refuse(QStringLiteral("the MicroPython module drives pwm servos: --protocol pwm"));
        break;
    }
    if (r.every != 1 && r.format != ExportFormat::MaestroScript)
        return QStringLiteral("--every %1: only a Maestro script keeps every Nth frame").arg(r.every);
    if (r.every < 1)
        return QStringLiteral("--every %1: must be 1 or more").arg(r.every);
    if (r.loops < 1 || r.loops > 65535)
        return QStringLiteral("--loop %1: must lie in 1-65535").arg(r.loops);
    return QString();
}

/// Espressif's ESP32 output GPIO mask (SOC_GPIO_VALID_OUTPUT_GPIO_MASK): 0-33 but 20, 24 and 28-31, which the chip
/// does not have; 34-39 are inputs only.
bool esp32CanOutput(int gpio)
{
    return gpio >= 0 && gpio <= 33 && gpio != 20 && gpio != 24 && !(gpio >= 28 && gpio <= 31);
}

/// Empty when every servo id fits the board or driver (pins, PCA9685 channels, Maestro channels).
QString idProblem(const ExportRequest& r, ExportBoard board, const ExportPlan& p)
{
    int maxId = 255;
    QString what;
    if (r.format == ExportFormat::Arduino && r.protocol == ExportProtocol::Pwm && r.pwmDriver == PwmDriver::Pca9685) {
        maxId = 15;
        what = QStringLiteral("a PCA9685 has channels 0-15");
    } else if (r.format == ExportFormat::Arduino && r.protocol == ExportProtocol::Pwm) {
        maxId = board == ExportBoard::Mega ? 69 : 19;
        what = QStringLiteral("the %1 has pins 0-%2").arg(name(board)).arg(maxId);
    } else if (r.format == ExportFormat::MaestroScript) {
        maxId = maestroChannels(board) - 1;
        what = QStringLiteral("the %1 has channels 0-%2").arg(name(board)).arg(maxId);
    } else if (r.format == ExportFormat::MicroPython) {
        maxId = board == ExportBoard::Esp32 ? 39 : 29;
        what = QStringLiteral("the %1 has GPIO 0-%2").arg(name(board)).arg(maxId);
    }
    for (int i = 0; i < p.servoCount(); ++i) {
        const int id = p.servoIds[size_t(i)];
        if (id > maxId)
            return QStringLiteral("%1: servo_id %2: %3").arg(p.jointNames[i]).arg(id).arg(what);
        if (r.format == ExportFormat::MicroPython && board == ExportBoard::Esp32 && !esp32CanOutput(id))
            return QStringLiteral("%1: servo_id %2: the esp32's GPIO %2 cannot drive a servo (GPIO 34-39 are inputs "
                                  "only, 20, 24 and 28-31 do not exist)")
                .arg(p.jointNames[i])
                .arg(id);
    }
    return QString();
}

/// The sketch's or header's tables against the AVR board's flash: empty when they fit.
QString avrMemoryProblem(const ExportPlan& p, ExportBoard board, bool sketch, QStringList& notes)
{
    const long long data = cHeaderDataBytes(p);
    const long long frames = 2LL * (long long)p.frames.values.size();
    const int flash = boardMemory(board).flashBytes;
    const long long need = data + (sketch ? kSketchCodeReserveBytes : 0);
    notes << QStringLiteral("tables: %1 bytes of flash (PROGMEM) of the %2's %3").arg(data).arg(name(board)).arg(flash);
    if (need > flash)
        return QStringLiteral("the walk needs %1 bytes of flash (%2 of tables%3), the %4 has %5: fewer frames (a "
                              "lower --rate when generating) or a larger board")
            .arg(need)
            .arg(data)
            .arg(sketch ? QStringLiteral(" + %1 of code").arg(kSketchCodeReserveBytes) : QString())
            .arg(name(board))
            .arg(flash);
    if (frames > kAvrMaxArrayBytes)
        return QStringLiteral("the walk's table is %1 bytes, an AVR array holds at most %2: fewer frames (a lower "
                              "--rate when generating)")
            .arg(frames)
            .arg(kAvrMaxArrayBytes);
    return QString();
}

/// The Maestro script into `out`, or why it does not fit the model's script memory (then the --every that would).
QString maestroText(const ExportPlan& p, ExportBoard board, int every, ExportResult& out)
{
    const int memory = boardMemory(board).scriptBytes;
    const MaestroScript s = maestroScript(p, every);
    if (s.bytes > memory) {
        QString hint = QStringLiteral("no --every fits: fewer frames (a lower --rate when generating)");
        for (int n = every + 1; n <= p.frames.rows(); ++n)
            if (const MaestroScript t = maestroScript(p, n); t.bytes <= memory) {
                hint = QStringLiteral("--every %1 keeps one frame in %1 (each held %2 ms) and takes %3 bytes")
                           .arg(n)
                           .arg(n * 1000.0 / p.rateHz, 0, 'f', 1)
                           .arg(t.bytes);
                break;
            }
        return QStringLiteral("the script takes %1 bytes, the %2 has %3 bytes of script memory (Pololu's Maestro "
                              "user's guide, 6.d): %4")
            .arg(s.bytes)
            .arg(name(board))
            .arg(memory)
            .arg(hint);
    }
    out.text = s.text;
    out.notes << QStringLiteral("script: %1 of the %2's %3 bytes").arg(s.bytes).arg(name(board)).arg(memory);
    if (every > 1)
        out.notes << QStringLiteral("--every %1: %2 of %3 frames kept, each held %4 ms instead of %5 ms; the walk "
                                    "lasts as long, its poses coarser")
                         .arg(every)
                         .arg(s.keptFrames)
                         .arg(p.frames.rows())
                         .arg(every * 1000.0 / p.rateHz, 0, 'f', 1)
                         .arg(1000.0 / p.rateHz, 0, 'f', 1);
    return QString();
}

}  // namespace

ExportResult exportWalk(const Gait& gait, const RobotDescription& robot, const ExportRequest& r)
{
    ExportResult out;
    const ExportBoard board = exportBoard(r);
    if (const QString e = combinationProblem(r, board); !e.isEmpty())
        return {{}, e, {}};
    ExportPlanBuild b = buildExportPlan(gait, robot, r.protocol, r.loops, r.gaitName, r.gaitChecksum);
    if (!b.plan)
        return {{}, b.error, {}, b.robotProblem};
    const ExportPlan& p = *b.plan;
    if (const QString e = idProblem(r, board, p); !e.isEmpty())
        return {{}, e, {}, true};
    if (p.slowed > 0)
        out.notes << QStringLiteral("%1 frames slowed to the servos' max speed (as the link slows them)").arg(p.slowed);
    QString e;
    switch (r.format) {
    case ExportFormat::CHeader:
        if (r.board && boardIsAvr(board))
            e = avrMemoryProblem(p, board, false, out.notes);
        out.text = cHeaderText(p);
        break;
    case ExportFormat::Arduino:
        e = avrMemoryProblem(p, board, true, out.notes);
        out.text = arduinoSketchText(p, board, r.pwmDriver, &e);
        break;
    case ExportFormat::MaestroScript: e = maestroText(p, board, r.every, out); break;
    case ExportFormat::MicroPython:
        out.text = microPythonText(p, board);
        out.notes << QStringLiteral("module: %1 bytes of source; its tables take about %2 bytes of the heap")
                         .arg(out.text.size())
                         .arg(microPythonTableBytes(p));
        break;
    }
    if (!e.isEmpty())
        return {{}, e, {}};
    return out;
}

qint32 exportLineBaud(const ExportRequest& r)
{
    const bool dxl = r.protocol == ExportProtocol::Dxl1 || r.protocol == ExportProtocol::Dxl2;
    return r.format == ExportFormat::Arduino && dxl ? protocolDefaultBaud(linkProtocolOf(r.protocol)) : 0;
}

QString exportStreamRefusal(const Gait& gait, const RobotDescription& robot, const ExportRequest& r, bool force,
                            const QString& gaitLabel)
{
    const ServoTableBuild b = ServoTable::build(robot, linkProtocolOf(r.protocol));
    if (!b.table)  // the export refuses the calibration itself, naming the robot's file
        return QString();
    PlayOptions o;
    o.loops = r.loops;
    return streamRefusal(gait, trackFromGait(gait), *b.table, o, StreamCheck{force, exportLineBaud(r), false},
                         gaitLabel);
}

}  // namespace gs
