// The exporter (core/export): every format's values are the dry run's (decoded here from the link's bytes), the
// ramps start at home and end at the first frame and the exit pose within the servos' speed, and every refusal
// names what it refuses.

#include "export-support/exportsupport.h"
#include "export-support/maestrointerpreter.h"
#include "export/exporter.h"
#include "export/maestroscript.h"

#include "base/units.h"

#include <QTest>

#include <cmath>

using namespace gs;
using gs::test::Rows;

Q_DECLARE_METATYPE(gs::ExportProtocol)
Q_DECLARE_METATYPE(gs::ExportFormat)
Q_DECLARE_METATYPE(gs::RobotDescription)
Q_DECLARE_METATYPE(gs::ExportRequest)
Q_DECLARE_METATYPE(gs::Gait)
Q_DECLARE_METATYPE(gs::ExportBoard)

namespace {

/// Units per servo degree of each protocol (robot-link.md's formulas, typed anew).
double unitsPerDeg(ExportProtocol p, const ServoCalibration& c)
{
    switch (p) {
    case ExportProtocol::Pwm:
    case ExportProtocol::Ssc32: return (c.pulseAt180Us - c.pulseAt0Us) / 180.0;
    case ExportProtocol::Maestro: return 4.0 * (c.pulseAt180Us - c.pulseAt0Us) / 180.0;
    case ExportProtocol::Dxl1: return 1023.0 / 300.0;
    case ExportProtocol::Dxl2: return 4096.0 / 360.0;
    }
    return 0.0;
}

/// Each row one period of max speed (+1 count of rounding) from the one before, starting at `from`.
bool withinSpeed(const Rows& rows, std::vector<int> from, const RobotDescription& robot, ExportProtocol p,
                 double rateHz, QString* why)
{
    for (size_t k = 0; k < rows.size(); ++k) {
        for (size_t i = 0; i < from.size(); ++i) {
            const ServoCalibration& c = robot.calibration[i];
            const double limit = c.maxSpeed / kRadPerDeg / rateHz * unitsPerDeg(p, c) + 1.0;
            if (std::abs(rows[k][i] - from[i]) > limit) {
                *why = QStringLiteral("row %1 servo %2: %3 -> %4, limit %5")
                           .arg(k)
                           .arg(i)
                           .arg(from[i])
                           .arg(rows[k][i])
                           .arg(limit);
                return false;
            }
        }
        from = rows[k];
    }
    return true;
}

ExportRequest header(ExportProtocol p)
{
    ExportRequest r;
    r.format = ExportFormat::CHeader;
    r.protocol = p;
    return r;
}

}  // namespace

class TestExport : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void headerValuesAreTheDryRuns_data()
    {
        QTest::addColumn<ExportProtocol>("protocol");
        QTest::addColumn<RobotDescription>("robot");
        QTest::addRow("pwm") << ExportProtocol::Pwm << test::pwmRobot();
        QTest::addRow("ssc32") << ExportProtocol::Ssc32 << test::pwmRobot();
        QTest::addRow("maestro") << ExportProtocol::Maestro << test::pwmRobot();
        QTest::addRow("dxl1") << ExportProtocol::Dxl1 << defaultRobot();
        QTest::addRow("dxl2") << ExportProtocol::Dxl2 << test::dxlXRobot();
    }
    void headerValuesAreTheDryRuns()
    {
        QFETCH(ExportProtocol, protocol);
        QFETCH(RobotDescription, robot);
        const Gait gait = test::builtInWalk(robot);
        const ExportResult x = exportWalk(gait, robot, header(protocol));
        QVERIFY2(x.ok(), qPrintable(x.error));
        const Rows frames = test::cArray(x.text, QStringLiteral("gs_frames"));
        const Rows dry = test::dryRunRows(gait, robot, linkProtocolOf(protocol));
        QCOMPARE(frames.size(), gait.frames.size());
        QCOMPARE(test::cDefine(x.text, QStringLiteral("GS_FRAMES")), (long long)gait.frames.size());
        QCOMPARE(test::cDefine(x.text, QStringLiteral("GS_SERVOS")), 6LL);
        QCOMPARE(test::cDefine(x.text, QStringLiteral("GS_PERIOD_US")),
                 (long long)std::lround(1e6 / gait.parameters.rate));
        for (size_t k = 0; k < frames.size(); ++k)
            QVERIFY2(frames[k] == dry[k] && !dry[k].empty(), qPrintable(QStringLiteral("frame %1").arg(k)));
        const Rows ids = test::cArray(x.text, QStringLiteral("gs_servo_ids"));
        for (size_t i = 0; i < robot.calibration.size(); ++i)
            QCOMPARE(ids[0][i], robot.calibration[i].servoId);
        QVERIFY(x.text.contains(robot.calibration[1].joint.toLatin1()));

        // The ramps: from home (every joint at 0, in range) to the first frame, and from the last to the exit
        // pose (the first frame), never faster than a servo's max speed.
        const Rows home = test::cArray(x.text, QStringLiteral("gs_home"));
        const Rows exit = test::cArray(x.text, QStringLiteral("gs_exit"));
        const Rows in = test::cArray(x.text, QStringLiteral("gs_ramp_in"));
        const Rows out = test::cArray(x.text, QStringLiteral("gs_ramp_out"));
        const ServoTable table = *ServoTable::build(robot, linkProtocolOf(protocol)).table;
        for (int i = 0; i < 6; ++i) {
            const double q0 = std::clamp(0.0, table.lower()[i], table.upper()[i]);
            const ServoCalibration& c = robot.calibration[size_t(i)];
            const double servoDeg = (c.offsetRad + c.direction * q0) / kRadPerDeg;
            const double expected = protocol == ExportProtocol::Dxl1 || protocol == ExportProtocol::Dxl2
                                        ? servoDeg * unitsPerDeg(protocol, c)
                                        : (protocol == ExportProtocol::Maestro ? 4.0 : 1.0) * c.pulseAt0Us +
                                              servoDeg * unitsPerDeg(protocol, c);
            QVERIFY(std::abs(home[0][size_t(i)] - expected) <= 0.5 + 1e-9);
        }
        QCOMPARE(exit[0], frames[0]);
        QVERIFY(!in.empty());
        QCOMPARE(in.back(), frames[0]);
        QString why;
        QVERIFY2(withinSpeed(in, home[0], robot, protocol, gait.parameters.rate, &why), qPrintable(why));
        if (test::cDefine(x.text, QStringLiteral("GS_RAMP_OUT_FRAMES")) > 0) {
            QCOMPARE(out.back(), exit[0]);
            QVERIFY2(withinSpeed(out, frames.back(), robot, protocol, gait.parameters.rate, &why), qPrintable(why));
        } else {
            QCOMPARE(frames.back(), exit[0]);  // the walk ends where it started: nothing to ramp
        }
        // Where the numbers come from.
        QVERIFY(x.text.contains("stream --dry-run --protocol " + protocolName(linkProtocolOf(protocol)).toLatin1()));
        QVERIFY(x.text.contains("#if defined(__AVR__)"));
        QVERIFY(x.text.contains("GS_PROGMEM"));
    }

    void rampsObeyTheWalksSpeedRule()
    {
        // Servos rated far faster than the walk may move (a URDF's velocity="100" placeholder: 3600 deg/s) ramped
        // from home to the crouch in two frames; the ramps now obey the walk's own rule (max_joint_speed) too.
        RobotDescription fast = test::pwmRobot(), capped = fast;
        const Gait gait = test::builtInWalk(fast);
        for (size_t i = 0; i < fast.calibration.size(); ++i) {
            fast.calibration[i].maxSpeed = 3600 * kRadPerDeg;
            capped.calibration[i].maxSpeed = gait.parameters.maxJointSpeed;
        }
        const ExportResult x = exportWalk(gait, fast, header(ExportProtocol::Pwm));
        const ExportResult y = exportWalk(gait, capped, header(ExportProtocol::Pwm));
        QVERIFY2(x.ok() && y.ok(), qPrintable(x.error + y.error));
        const Rows in = test::cArray(x.text, QStringLiteral("gs_ramp_in"));
        QVERIFY(in.size() > 4);
        QCOMPARE(in, test::cArray(y.text, QStringLiteral("gs_ramp_in")));
        QCOMPARE(test::cArray(x.text, QStringLiteral("gs_ramp_out")),
                 test::cArray(y.text, QStringLiteral("gs_ramp_out")));
        QString why;
        QVERIFY2(withinSpeed(in, test::cArray(x.text, QStringLiteral("gs_home"))[0], capped, ExportProtocol::Pwm,
                             gait.parameters.rate, &why),
                 qPrintable(why));
    }

    void checksumAndNameInTheComments()
    {
        ExportRequest r = header(ExportProtocol::Dxl1);
        r.gaitName = QStringLiteral("walk.json");
        r.gaitChecksum = QStringLiteral("ab12");
        const ExportResult x = exportWalk(test::builtInWalk(defaultRobot()), defaultRobot(), r);
        QVERIFY(x.text.startsWith("// walk.json for the robot \"" + defaultRobot().name.toUtf8()));
        QVERIFY(x.text.contains("// gait SHA-256: ab12\n"));
    }

    void refusals_data()
    {
        QTest::addColumn<Gait>("gait");
        QTest::addColumn<RobotDescription>("robot");
        QTest::addColumn<ExportRequest>("request");
        QTest::addColumn<QString>("message");
        const RobotDescription pwm = test::pwmRobot();
        const Gait walk = test::builtInWalk(pwm);
        Gait bent = walk;
        bent.frames[10].angles[1] = 0.5;  // left_knee bent forwards, beyond its 0 deg limit
        QTest::addRow("frame outside its range")
            << bent << pwm << header(ExportProtocol::Pwm)
            << QStringLiteral("frame 10 (t = 0.100 s): left_knee at 28.648 deg is outside its calibrated range "
                              "[-130, 0] deg: nothing written");
        Gait first = walk;
        first.frames[0].angles[0] = -2.0;
        QTest::addRow("first frame outside")
            << first << pwm << header(ExportProtocol::Maestro)
            << QStringLiteral("the gait's first frame: left_hip at -114.592 deg is outside its calibrated range");
        QTest::addRow("family") << walk << pwm << header(ExportProtocol::Dxl1)
                                << QStringLiteral("dxl1 drives dxl_ax servos");
        RobotDescription narrow = pwm;
        narrow.calibration[0].offsetRad = 0.0;  // hip -60 deg -> servo -60 deg: below pwm's 0-180
        QTest::addRow("family range")
            << walk << narrow << header(ExportProtocol::Pwm)
            << QStringLiteral("calibration[0].offset_deg = 0: maps the calibrated range to servo [-60, 90] deg");
        ExportRequest sketch;
        sketch.format = ExportFormat::Arduino;
        sketch.protocol = ExportProtocol::Ssc32;
        QTest::addRow("arduino ssc32") << walk << pwm << sketch
                                       << QStringLiteral("the sketch drives pwm, dxl1 or dxl2 servos");
        sketch.protocol = ExportProtocol::Pwm;
        sketch.pwmDriver = PwmDriver::Pca9685;
        RobotDescription wide = pwm;
        wide.calibration[5].servoId = 16;
        QTest::addRow("pca9685 channel") << walk << wide << sketch
                                         << QStringLiteral("right_ankle: servo_id 16: a PCA9685 has channels 0-15");
        // Espressif's ESP32 output mask: GPIO 34-39 are inputs only, 24 does not exist.
        ExportRequest module;
        module.format = ExportFormat::MicroPython;
        module.protocol = ExportProtocol::Pwm;
        for (const int gpio : {34, 39, 24}) {
            RobotDescription onInput = pwm;
            onInput.calibration[5].servoId = gpio;
            QTest::addRow("esp32 gpio %d", gpio)
                << walk << onInput << module
                << QStringLiteral("right_ankle: servo_id %1: the esp32's GPIO %1 cannot drive a servo (GPIO 34-39 "
                                  "are inputs only, 20, 24 and 28-31 do not exist)")
                       .arg(gpio);
        }
        Gait longWalk = walk;
        while (longWalk.frames.size() < 3000)
            longWalk.frames.push_back(walk.frames[longWalk.frames.size() % walk.frames.size()]);
        longWalk.frames.resize(3000);
        QTest::addRow("too large for the uno")
            << longWalk << pwm << sketch << QStringLiteral("bytes of flash (36");  // names both sizes (below)
        sketch.every = 2;
        QTest::addRow("every on a sketch")
            << walk << pwm << sketch << QStringLiteral("--every 2: only a Maestro script");
        ExportRequest looped = header(ExportProtocol::Pwm);
        looped.loops = 2;
        Gait jump = walk;
        for (size_t k = jump.frames.size() - 50; k < jump.frames.size(); ++k)
            jump.frames[k].angles[1] = -1.2;  // the walk ends far from its start: the wrap would be slowed
        QTest::addRow("a loop that would not repeat") << jump << pwm << looped << QStringLiteral("loop 2, frame 0");
    }
    void refusals()
    {
        QFETCH(Gait, gait);
        QFETCH(RobotDescription, robot);
        QFETCH(ExportRequest, request);
        QFETCH(QString, message);
        const ExportResult x = exportWalk(gait, robot, request);
        QVERIFY(!x.ok());
        QVERIFY(x.text.isEmpty());
        QVERIFY2(x.error.contains(message), qPrintable(x.error));
        if (QByteArray(QTest::currentDataTag()) == "too large for the uno")
            QVERIFY2(x.error.contains(QStringLiteral("the uno has 32256")), qPrintable(x.error));
    }

    void everyPinTheDocsGiveExports_data()
    {
        // docs/export.md: a pwm servo_id is the pin (Uno 0-19, Mega 0-69), the GPIO (ESP32 0-33 that can output,
        // RP2040 0-29); the SSC-32's channels 0-31 do not apply.
        QTest::addColumn<ExportFormat>("format");
        QTest::addColumn<ExportBoard>("board");
        QTest::addColumn<int>("pin");
        QTest::addRow("mega pin 69") << ExportFormat::Arduino << ExportBoard::Mega << 69;
        QTest::addRow("mega pin 40") << ExportFormat::Arduino << ExportBoard::Mega << 40;
        QTest::addRow("esp32 gpio 33") << ExportFormat::MicroPython << ExportBoard::Esp32 << 33;
        QTest::addRow("header pin 200") << ExportFormat::CHeader << ExportBoard::Mega << 200;
    }
    void everyPinTheDocsGiveExports()
    {
        QFETCH(ExportFormat, format);
        QFETCH(ExportBoard, board);
        QFETCH(int, pin);
        RobotDescription robot = test::pwmRobot();
        robot.calibration[5].servoId = pin;
        ExportRequest r = header(ExportProtocol::Pwm);
        r.format = format;
        r.board = board;
        const ExportResult x = exportWalk(test::builtInWalk(robot), robot, r);
        QVERIFY2(x.ok(), qPrintable(x.error));
        QVERIFY(x.text.contains(QByteArray::number(pin)));
        if (format != ExportFormat::MicroPython)
            QCOMPARE(test::cArray(x.text, QStringLiteral("gs_servo_ids"))[0][5], pin);
    }

    void loopsRepeatTheSameValues()
    {
        const RobotDescription robot = defaultRobot();
        const Gait gait = test::builtInWalk(robot);
        ExportRequest r = header(ExportProtocol::Dxl1);
        r.loops = 3;
        const ExportResult x = exportWalk(gait, robot, r);
        QVERIFY2(x.ok(), qPrintable(x.error));
        const Rows frames = test::cArray(x.text, QStringLiteral("gs_frames"));
        const Rows dry = test::dryRunRows(gait, robot, LinkProtocol::Dxl1, 3);
        QCOMPARE(dry.size(), 3 * frames.size());
        for (size_t k = 0; k < dry.size(); ++k)
            QVERIFY(dry[k] == frames[k % frames.size()]);
        QVERIFY(x.text.contains("3 loop(s)"));
    }

    // ---- maestro-script ----------------------------------------------------------------------------------------

    void maestroInterpreterCountsAsTheGuide()
    {
        // Pololu's Maestro user's guide, 6.c "Compressing the sequence": this script is 31 bytes.
        const test::MaestroRun r = test::runMaestro("begin\n4000 frame 5000 frame 6000 frame 7000 frame 8000 frame\n"
                                                    "repeat\nsub frame\n0 servo\n500 delay\nreturn\n",
                                                    200);
        QCOMPARE(r.bytes, 31);
        QVERIFY(r.error.startsWith(QStringLiteral("no end")));  // begin ... repeat runs forever
        QCOMPARE(r.targets[1].target, 5000);
        QCOMPARE(r.targets[1].ms, 500LL);
        QCOMPARE(maestroLiteralBytes(255), 2);
        QCOMPARE(maestroLiteralBytes(256), 3);
    }

    void maestroScriptPlaysTheDryRun_data()
    {
        QTest::addColumn<ExportBoard>("board");
        QTest::addColumn<int>("every");
        QTest::addColumn<int>("loops");
        QTest::addRow("mini-maestro-24, every 2nd frame") << ExportBoard::MiniMaestro24 << 2 << 1;
        QTest::addRow("mini-maestro-12, every 3rd, 3 loops") << ExportBoard::MiniMaestro12 << 3 << 3;
        QTest::addRow("micro-maestro, every 15th") << ExportBoard::MicroMaestro << 15 << 1;
    }
    void maestroScriptPlaysTheDryRun()
    {
        QFETCH(ExportBoard, board);
        QFETCH(int, every);
        QFETCH(int, loops);
        const RobotDescription robot = test::pwmRobot();
        const Gait gait = test::builtInWalk(robot);
        ExportRequest r;
        r.format = ExportFormat::MaestroScript;
        r.protocol = ExportProtocol::Maestro;
        r.board = board;
        r.every = every;
        r.loops = loops;
        const ExportResult x = exportWalk(gait, robot, r);
        QVERIFY2(x.ok(), qPrintable(x.error));
        const test::MaestroRun run = test::runMaestro(x.text);
        QVERIFY2(run.error.isEmpty(), qPrintable(run.error));
        QVERIFY(run.bytes <= boardMemory(board).scriptBytes);
        QVERIFY(x.text.contains("# compiled size: " + QByteArray::number(run.bytes) + " bytes"));
        QVERIFY(run.maxStack <= (board == ExportBoard::MicroMaestro ? 32 : 126));  // 6.d: the stack sizes

        // The targets set at each moment, as frames in channel order.
        std::vector<std::pair<long long, std::vector<int>>> frames;
        int set = 6;
        for (const test::MaestroTarget& t : run.targets) {
            if (set == 6) {
                frames.push_back({t.ms, std::vector<int>(6, -1)});
                set = 0;
            }
            const auto c = std::find_if(robot.calibration.begin(), robot.calibration.end(),
                                        [&](const ServoCalibration& s) { return s.servoId == t.channel; });
            QVERIFY(c != robot.calibration.end());
            frames.back().second[size_t(c - robot.calibration.begin())] = t.target;
            ++set;
        }
        const Rows dry = test::dryRunRows(gait, robot, LinkProtocol::Maestro, loops);
        const Rows in =
            test::cArray(exportWalk(gait, robot, header(ExportProtocol::Maestro)).text, QStringLiteral("gs_ramp_in"));
        const int n = int(gait.frames.size()), kept = (n + every - 1) / every;
        QCOMPARE(int(frames.size()) - int(in.size()) - kept * loops >= 0, true);
        const double periodMs = 1000.0 / gait.parameters.rate;
        const long long t0 = frames[in.size()].first;
        for (int l = 0; l < loops; ++l)
            for (int k = 0; k < kept; ++k) {
                const auto& [ms, values] = frames[in.size() + size_t(l * kept + k)];
                const int dk = l * n + k * every;  // the dry run's frame this one is
                QVERIFY2(values == dry[size_t(dk)], qPrintable(QStringLiteral("loop %1 frame %2").arg(l).arg(k)));
                QVERIFY2(std::abs(double(ms - t0) - dk * periodMs) < periodMs,
                         qPrintable(QStringLiteral("loop %1 frame %2 at %3 ms").arg(l).arg(k).arg(ms - t0)));
            }
        QVERIFY(frames.back().second == dry.front());  // the ramp out ends at the exit pose
        if (every > 1)
            QVERIFY(x.notes.join(u' ').contains(
                QStringLiteral("--every %1: %2 of %3 frames kept").arg(every).arg(kept).arg(n)));
    }

    void maestroTooLargeNamesBothSizes()
    {
        const RobotDescription robot = test::pwmRobot();
        ExportRequest r;
        r.format = ExportFormat::MaestroScript;
        r.protocol = ExportProtocol::Maestro;
        r.board = ExportBoard::MicroMaestro;
        const ExportResult x = exportWalk(test::builtInWalk(robot), robot, r);
        QVERIFY(!x.ok() && x.text.isEmpty());
        QVERIFY2(x.error.contains(QStringLiteral("bytes, the micro-maestro has 1024 bytes of script memory")),
                 qPrintable(x.error));
        // The --every it proposes fits, and one fewer does not.
        const int every = QRegularExpression(QStringLiteral("--every (\\d+)")).match(x.error).captured(1).toInt();
        QVERIFY(every > 1);
        r.every = every;
        QVERIFY(exportWalk(test::builtInWalk(robot), robot, r).ok());
        r.every = every - 1;
        QVERIFY(!exportWalk(test::builtInWalk(robot), robot, r).ok());
        r.board = ExportBoard::MicroMaestro;
        r.every = every;
        RobotDescription seven = robot;
        seven.calibration[5].servoId = 6;
        QVERIFY(exportWalk(test::builtInWalk(seven), seven, r).error.contains(QStringLiteral("channels 0-5")));
    }
};

QTEST_GUILESS_MAIN(TestExport)
#include "tst_export.moc"
