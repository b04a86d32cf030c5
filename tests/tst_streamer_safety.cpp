// The link as a safety supervisor, on real pseudo-terminals (issue 18): the emergency stop ahead of a backlog, the
// bandwidth budget, the speed rule after held frames and in wire units, a port failing inside its own readyRead, a
// stalled line, disconnect while moving, the watchdog's sizing, reads (timeouts, the alert bit, impossible values,
// a reading half a count past a limit). Frames are decoded without core/link's encoders (support/linktest.h).

#include "link/linksafety.h"
#include "support/linktest.h"
#include "support/streambench.h"

#include <fcntl.h>

using namespace gs;
using namespace gs::test;

namespace {
const QByteArray kDxl2TorqueOff = QByteArray::fromHex("FFFFFD00FE0600034000002E16");  // e-manual: Write 64 = 0

/// Goal frames (Sync Writes) in the chunks that arrived at or after `from`, counted up to the first `stop` pattern.
int goalFramesBefore(const FakeServo& fake, Clock::time_point from, const QByteArray& stop, bool* sawStop)
{
    std::vector<FakeServo::Chunk> after;
    for (const FakeServo::Chunk& c : fake.chunks())
        if (c.at >= from)
            after.push_back(c);
    QByteArray all;
    for (const auto& c : after)
        all += c.bytes;
    const qsizetype at = all.indexOf(stop);
    *sawStop = at >= 0;
    std::vector<FakeServo::Chunk> upTo{{from, at >= 0 ? all.left(at) : all}};
    return int(decodeFrames(upTo, LinkProtocol::Dxl2).size());
}

/// The built-in biped on AX-12s: offset 150 deg, its own directions and ranges (left knee [-130, 0] deg).
RobotDescription axRobot() { return robotFor(ServoFamily::DxlAx); }
}  // namespace

class TestStreamerSafety : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { registerLinkTypes(); }

    void emergencyStopGetsOutFirstAfterAStall()
    {
        // A 200 Hz Dynamixel 2.0 stream (44 bytes a frame, 8800 bytes/s: fits 115200 baud's 80%); the line stops for
        // 2 s; the emergency stop is asked 300 ms into the stall. When the line moves again, at most one goal frame
        // may reach the servos before the torque-off, and the torque-off must come within 2 frame periods.
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        const LinkTrack track = swayTrack(200.0, 2000);  // 10 s
        StreamBench bench(LinkProtocol::Dxl2, robot, track.poses.front());
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot, 115200));
        link.play(track);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Playing, 3000);
        QTest::qWait(200);
        QVERIFY(pty.stallLine(true));
        QTest::qWait(300);
        const Clock::time_point asked = Clock::now();
        link.emergencyStop();
        QVERIFY(done.wait(2000));
        QCOMPARE(reportOf(done).end, StreamReport::End::EmergencyStop);
        QTest::qWait(1700);  // the line is still stopped: past the 500 ms write timeout, the stop must not be dropped
        QCOMPARE(link.state(), LinkState::EmergencyStopped);
        const Clock::time_point resumed = Clock::now();
        QVERIFY(pty.stallLine(false));
        QTest::qWait(200);
        fake.stop();
        bool sawStop = false;
        const int goals = goalFramesBefore(fake, resumed, kDxl2TorqueOff, &sawStop);
        QVERIFY(sawStop);
        const std::optional<Clock::time_point> at = fake.arrival(kDxl2TorqueOff, resumed);
        QVERIFY(at);
        const double outMs = std::chrono::duration<double, std::milli>(*at - resumed).count();
        qInfo("stop asked %.0f ms into a 2 s stall; after the line moved: %d goal frame(s) before the torque off, "
              "which arrived %.3f ms after the line moved",
              std::chrono::duration<double, std::milli>(asked - resumed).count() + 2000.0, goals, outMs);
        QVERIFY2(goals <= 1, qPrintable(QString::number(goals)));
        QVERIFY2(outMs < 10.0, qPrintable(QString::number(outMs)));  // 2 frame periods at 200 Hz
    }

    void aStalledLineFailsWithinTheWriteTimeoutWithALastTorqueOff()
    {
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        const LinkTrack track = swayTrack(100.0, 1000);
        StreamBench bench(LinkProtocol::Dxl2, robot, track.poses.front());
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot, 115200));
        QSignalSpy errors(&link, &GaitStreamer::linkError);
        link.play(track);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Playing, 3000);
        QTest::qWait(100);
        QElapsedTimer t;
        t.start();
        QVERIFY(pty.stallLine(true));
        QVERIFY(errors.wait(2000));
        const qint64 detectedMs = t.elapsed();
        // The line moves again while the last attempt waits (up to writeTimeoutMs): the torque off goes out.
        const Clock::time_point resumed = Clock::now();
        QVERIFY(pty.stallLine(false));
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Failed, 2000);
        QTest::qWait(100);
        fake.stop();
        qInfo("stall detected %lld ms after the line stopped: %s", detectedMs,
              qPrintable(errors.at(0).at(0).toString()));
        QVERIFY2(detectedMs <= 500 + 100, qPrintable(QString::number(detectedMs)));
        QVERIFY(errors.at(0).at(0).toString().contains(QLatin1String("write timeout")));
        QCOMPARE(reportOf(done).end, StreamReport::End::Error);
        bool sawStop = false;
        QVERIFY(goalFramesBefore(fake, resumed, kDxl2TorqueOff, &sawStop) <= 1);
        QVERIFY(sawStop);
    }

    void theLineMustCarryTheGait()
    {
        // 200 Hz x 44 bytes = 8800 bytes/s; 9600 baud carries 960 (768 at 80%); 8800 / 0.8 = 11000 bytes/s, so
        // 110000 baud: the first common rate above is 115200. Nothing at all is written.
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        StreamBench bench(LinkProtocol::Dxl2, robot, swayTrack(200, 1).poses[0]);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot, 9600));
        QVERIFY(bench.playToTheEnd(swayTrack(200.0, 100), {}, 2000, 50));
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Refused);
        for (const char* want :
             {"8800 bytes/s", "44 bytes a frame x 200 frames/s", "9600 baud", "960 bytes/s", "use 115200 baud"})
            QVERIFY2(r.reason.contains(QLatin1String(want)), qPrintable(r.reason));
        QVERIFY(fake.all().isEmpty());
        // At 57600 (5760 bytes/s, 4608 at 80%) 100 Hz fits (4400) and 2x speed does not (8800): speed 1.047 would.
        LinkCodec codec(*ServoTable::build(robot, LinkProtocol::Dxl2).table);
        PlayOptions o;
        QVERIFY(LinkSafety::budget(codec, swayTrack(100.0, 10), o, 57600).fits);
        o.speed = 2.0;
        const BandwidthBudget b = LinkSafety::budget(codec, swayTrack(100.0, 10), o, 57600);
        QVERIFY(!b.fits);
        QCOMPARE(b.fittingSpeed, 1.047);
        QCOMPARE(b.fittingBaud, 115200);
    }

    void moreFramesThanAReportCountsAreRefused()
    {
        // 3000 frames x a million loops (both allowed on their own: `stream --loop` takes up to 1000000) is 3e9
        // frames: StreamReport's int counts would overflow (undefined), and the play would run for 8 hours.
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        const LinkTrack track = swayTrack(100.0, 3000);
        StreamBench bench(LinkProtocol::Dxl2, robot, track.poses.front());
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot, 1000000));
        PlayOptions o;
        o.loops = 1000000;
        QVERIFY(bench.playToTheEnd(track, o, 2000));
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Refused);
        QCOMPARE(r.reason, QStringLiteral("3000 frames x 1000000 loops: more frames than a stream counts "
                                          "(2147483647); fewer loops"));
        QCOMPARE(r.framesTotal, std::numeric_limits<int>::max());
        QCOMPARE(link.state(), LinkState::Idle);
    }

    void noFrameMovesFasterAfterHeldFrames()
    {
        // Frames 10-14 out of range (held: the last pose re-sent each period), then the hip 40 deg away. Every frame
        // goes out a period after the one before, so each may move 300 deg/s x 10 ms = 3 deg = 33.3 us, after
        // rounding at most 33 us: never the 6 x 3 deg the held frames used to allow.
        const RobotDescription robot = robotFor(ServoFamily::Pwm);
        LinkTrack track = swayTrack(100.0, 40);
        for (int k = 10; k < 15; ++k)
            track.poses[size_t(k)][1] = 5 * kDeg;
        for (int k = 15; k < 40; ++k)
            track.poses[size_t(k)][0] += 40 * kDeg;
        StreamBench bench(LinkProtocol::Ssc32, robot);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        PlayOptions o;
        o.homePose = track.poses.front();
        QVERIFY(bench.playToTheEnd(track, o));
        QCOMPARE(reportOf(done).framesHeld, 5);
        const std::vector<Frame> frames = decodeFrames(fake.chunks(), LinkProtocol::Ssc32);
        double biggest = 0;
        for (size_t k = 1; k < frames.size(); ++k)
            for (size_t j = 0; j < 6; ++j)
                biggest = std::max(biggest, std::abs(frames[k].values[j] - frames[k - 1].values[j]));
        QVERIFY2(biggest <= 33.0, qPrintable(QString::number(biggest)));
        QVERIFY(biggest >= 30.0);  // the hip did catch up at the servo's speed
    }

    void theSpeedLimitHoldsInWireUnits()
    {
        // AX-12 at 354 deg/s, 20 ms frames: 7.08 deg = 24.14 counts; rounded, a step may be 24 counts (351.9 deg/s),
        // never the 25 (366 deg/s) that rounding each end separately gave.
        RobotDescription robot = axRobot();
        for (ServoCalibration& c : robot.calibration)
            c.maxSpeed = 354 * kDeg;
        const ServoTable table = *ServoTable::build(robot, LinkProtocol::Dxl1).table;
        MotionGuard guard(table);
        Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
        q[1] = -60 * kDeg;
        q[4] = -60 * kDeg;
        guard.reset(q);
        Eigen::VectorXd target = q;
        target[0] = 80 * kDeg;  // far away: the first 11 steps are slowed
        double previous = std::round((150.0 + q[0] / kDeg) * 1023.0 / 300.0);
        for (int k = 0; k < 10; ++k) {
            QCOMPARE(guard.step(target, 0.02), MotionGuard::Verdict::Slowed);
            const double counts = std::round((150.0 + guard.last()[0] / kDeg) * 1023.0 / 300.0);
            QCOMPARE(counts - previous, 24.0);
            previous = counts;
        }
        // The ramp to the same target keeps to it too: floor(24.14) - 1 = 23 counts a frame at most.
        const std::vector<Eigen::VectorXd> ramp = rampPoses(table, q, target, 50.0, 1.0);
        previous = std::round((150.0 + q[0] / kDeg) * 1023.0 / 300.0);
        for (const Eigen::VectorXd& p : ramp) {
            const double counts = std::round((150.0 + p[0] / kDeg) * 1023.0 / 300.0);
            QVERIFY(counts - previous <= 24.0);
            previous = counts;
        }
    }

    void aWriteFailingInsideReadyReadDoesNotFreeThePort()
    {
        // The last read's reply arrives on a line that has just stopped: the writes it triggers (watchdog, start
        // pose, torque on), made from inside the port's readyRead, find the line taking nothing, and with
        // writeTimeoutMs 0 the second one fails the link there, deterministically. The port is released with
        // deleteLater; the failure is reported and the link reconnects. (Tried: with a synchronous delete instead,
        // Qt 6.4's read notification touched nothing of the port after readyRead, so ASan stayed quiet; the test
        // pins the path and the outcome, and runs in the sanitizer tree for any Qt that does touch it.)
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        StreamBench bench(LinkProtocol::Dxl2, robot, swayTrack(100, 1).poses[0]);
        auto& [pty, fake, link, done] = bench;
        fake.stallBeforeReply(6);
        fake.start();  // connected below with a write timeout of its own
        QStringList log;
        connect(&link, &GaitStreamer::logLine, this, [&](const QString& l) { log << l; });
        LinkSettings s;
        s.portName = pty.slavePath();
        s.protocol = LinkProtocol::Dxl2;
        s.robot = robot;
        s.writeTimeoutMs = 0;
        link.connectPort(s);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Idle, 2000);
        link.play(swayTrack(100.0, 10));
        QVERIFY(done.wait(3000));
        QTRY_COMPARE(link.state(), LinkState::Failed);
        fake.stop();
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Error);
        QVERIFY2(r.reason.contains(QLatin1String("write timeout")), qPrintable(r.reason));
        QCOMPARE(fake.readsAnswered(), 6);
        QVERIFY(!log.filter(QStringLiteral("present pose")).isEmpty());  // failed after the last read, in readyRead
        // Still usable.
        Pty again;
        FakeServo fake2(again, LinkProtocol::Dxl2);
        presentAt(fake2, robot, LinkProtocol::Dxl2, swayTrack(100, 1).poses[0]);
        fake2.start();
        QVERIFY(connectTo(link, again, LinkProtocol::Dxl2, robot));
    }

    void captureOfAVanishedControllerSaysSo()
    {
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        StreamBench bench(LinkProtocol::Dxl2, robot, swayTrack(100, 1).poses[0]);
        auto& [pty, fake, link, done] = bench;
        fake.closeAfterReplies(2);
        QVERIFY(bench.start(robot));
        QSignalSpy failed(&link, &GaitStreamer::captureFailed);
        link.capture();
        QVERIFY(failed.wait(2000));
        fake.stop();
        const QString why = failed.at(0).at(0).toString();
        QVERIFY2(why.contains(QLatin1String("the port vanished")) &&
                     !why.startsWith(QLatin1String("Inappropriate ioctl")),
                 qPrintable(why));
    }

    void disconnectWhilePlayingRampsToTheExitPoseAndKeepsTorque()
    {
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        const LinkTrack track = swayTrack(100.0, 1000);
        Eigen::VectorXd exit = Eigen::VectorXd::Zero(6);
        exit[1] = -20 * kDeg;
        exit[4] = -20 * kDeg;
        StreamBench bench(LinkProtocol::Dxl2, robot, track.poses.front());
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        PlayOptions o;
        o.exitPose = exit;
        link.play(track, o);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Playing, 3000);
        QTest::qWait(200);
        link.disconnectPort();
        QVERIFY(done.wait(5000));
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Closed, 5000);
        QTest::qWait(30);
        fake.stop();
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Stopped);
        QVERIFY(r.rampOutFrames > 0);
        const std::vector<Frame> frames = decodeFrames(fake.chunks(), LinkProtocol::Dxl2);
        QVERIFY(sameValues(frames.back().values, expectedWire(robot, LinkProtocol::Dxl2, exit), 0.0));
        QVERIFY(!fake.all().contains(kDxl2TorqueOff));  // only the emergency stop cuts torque
        // The watchdog is disarmed at the end (Write 98 = 0), as after any normal stop.
        QVERIFY(fake.all().contains(QByteArray::fromHex("FFFFFD00FE060003620000")));
    }

    void watchdogIsSizedFromTheSlowestPhase_data()
    {
        QTest::addColumn<double>("intervalS");
        QTest::addColumn<int>("requested");
        QTest::addColumn<int>("ms");
        QTest::addColumn<bool>("ok");
        // 5 Hz at speed 10: gait frames every 20 ms, but ramps and holds every 200 ms: 5 x 200 = 1000 ms.
        QTest::addRow("5 Hz, ramps at 200 ms") << 0.2 << 0 << 1000 << true;
        QTest::addRow("100 Hz: at least 100 ms") << 0.01 << 0 << 100 << true;
        QTest::addRow("1 Hz: capped at 2540 ms") << 1.0 << 0 << 2540 << true;
        QTest::addRow("0.3 Hz: refused") << 1.0 / 0.3 << 0 << 0 << false;
        QTest::addRow("asked 100 ms at 5 Hz: raised") << 0.2 << 100 << 400 << true;
        QTest::addRow("asked 130 ms: rounded up to 20 ms") << 0.01 << 130 << 140 << true;
    }
    void watchdogIsSizedFromTheSlowestPhase()
    {
        QFETCH(double, intervalS);
        QFETCH(int, requested);
        QFETCH(int, ms);
        QFETCH(bool, ok);
        const WatchdogPlan w = LinkSafety::watchdog(intervalS, requested);
        QCOMPARE(w.ok(), ok);
        QCOMPARE(w.ms, ms);
        if (ms == 2540)
            QVERIFY(w.note.contains(QLatin1String("capped")));
    }

    void aDynamixelPlayAtLowRateArmsALongEnoughWatchdog()
    {
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        StreamBench bench(LinkProtocol::Dxl2, robot, swayTrack(5, 1).poses[0]);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        PlayOptions o;
        o.speed = 10.0;
        link.play(swayTrack(5.0, 10), o);
        QVERIFY(done.wait(5000));
        fake.stop();
        QCOMPARE(reportOf(done).end, StreamReport::End::Completed);
        // Write 98 = 50 (50 x 20 ms = 1000 ms), broadcast: FF FF FD 00 FE 06 00 03 62 00 32 + CRC.
        QVERIFY(fake.all().contains(QByteArray::fromHex("FFFFFD00FE06000362003"
                                                        "2")));
    }

    void theAlertBitRefusesThePlayNamingServoAndBit()
    {
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        StreamBench bench(LinkProtocol::Dxl2, robot, swayTrack(100, 1).poses[0]);
        auto& [pty, fake, link, done] = bench;
        fake.setErrorByte(0x80);
        QVERIFY(bench.start(robot));
        link.play(swayTrack(100.0, 10));
        QVERIFY(done.wait(3000));
        fake.stop();
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Refused);
        QVERIFY2(r.reason.contains(QLatin1String("servo 1")) && r.reason.contains(QLatin1String("0x80")) &&
                     r.reason.contains(QLatin1String("hardware alert")),
                 qPrintable(r.reason));
        QCOMPARE(fake.readsAnswered(), 1);  // the servo said it: not asked again
        QVERIFY(decodeFrames(fake.chunks(), LinkProtocol::Dxl2).empty());
    }

    void captureFlagsImpossibleValues_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addColumn<int>("value");
        QTest::addColumn<QString>("says");
        QTest::addRow("dxl2 0xFFFFFFFF") << int(LinkProtocol::Dxl2) << int(0xFFFFFFFF) << "position -1";
        QTest::addRow("dxl2 4096") << int(LinkProtocol::Dxl2) << 4096 << "position 4096";
        QTest::addRow("maestro off") << int(LinkProtocol::Maestro) << 0 << "is off";
    }
    void captureFlagsImpossibleValues()
    {
        QFETCH(int, protocol);
        QFETCH(int, value);
        QFETCH(QString, says);
        const auto p = LinkProtocol(protocol);
        const RobotDescription robot = robotFor(familyOf(p));
        StreamBench bench(p, robot, swayTrack(100, 1).poses[0]);
        auto& [pty, fake, link, done] = bench;
        fake.setPosition(robot.calibration[0].servoId, value);
        QVERIFY(bench.start(robot));
        QSignalSpy got(&link, &GaitStreamer::captured);
        QSignalSpy failed(&link, &GaitStreamer::captureFailed);
        link.capture();
        QVERIFY(failed.wait(2000));
        fake.stop();
        QVERIFY(got.isEmpty());
        QVERIFY2(failed.at(0).at(0).toString().contains(says), qPrintable(failed.at(0).at(0).toString()));
    }

    void aReadingWithinOneCountOfALimitIsTheLimit_data()
    {
        QTest::addColumn<int>("kneeCounts");
        QTest::addColumn<bool>("accepted");
        // AX-12, offset 150 deg, left knee range [-130, 0]: 512 is 150.147 deg, 0.147 deg past the limit, half a
        // count (0.293 deg); 513 is 0.440 deg past it, more than a count.
        QTest::addRow("512: half a count") << 512 << true;
        QTest::addRow("513: a count and a half") << 513 << false;
    }
    void aReadingWithinOneCountOfALimitIsTheLimit()
    {
        QFETCH(int, kneeCounts);
        QFETCH(bool, accepted);
        const RobotDescription robot = axRobot();
        LinkTrack track = swayTrack(100.0, 10);
        StreamBench bench(LinkProtocol::Dxl1, robot, track.poses.front());
        auto& [pty, fake, link, done] = bench;
        fake.setPosition(robot.calibration[1].servoId, kneeCounts);
        QVERIFY(bench.start(robot));
        link.play(track);
        QVERIFY(done.wait(5000));
        fake.stop();
        const StreamReport r = reportOf(done);
        if (accepted) {
            QCOMPARE(r.end, StreamReport::End::Completed);
            QCOMPARE(r.startPose[1], 0.0);  // the ramp starts from the limit itself
        } else {
            QCOMPARE(r.end, StreamReport::End::Refused);
            QVERIFY2(r.reason.contains(QLatin1String("left_knee at 0.440 deg")), qPrintable(r.reason));
        }
    }
};

QTEST_GUILESS_MAIN(TestStreamerSafety)
#include "tst_streamer_safety.moc"
