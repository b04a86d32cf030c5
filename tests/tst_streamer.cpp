// The streamer on real pseudo-terminals: a fake servo bus on the master side records every byte (and answers
// reads); the tests decode the frames independently (the unit formulas retyped here, not called) and check count,
// order, values, timing, ramps, safety, failures and the emergency stop.

#include "support/linktest.h"
#include "support/streambench.h"

#include <sys/resource.h>

#include <cmath>
#include <numbers>

using namespace gs;
using gs::test::FakeServo;
using gs::test::Pty;

namespace {
using namespace gs::test;

/// 10 ms frames between received frames k - 1 and k, at least 1: more when frames were skipped under load.
double elapsedFrames(const std::vector<Frame>& f, size_t k)
{
    return std::max(1.0, std::round(std::chrono::duration<double>(f[k].at - f[k - 1].at).count() / 0.01));
}

double cpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}
}  // namespace

class TestStreamer : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { registerLinkTypes(); }

    void streamsEveryFrameInOrderOnTime_data()
    {
        QTest::addColumn<int>("protocol");
        for (LinkProtocol p :
             {LinkProtocol::Ssc32, LinkProtocol::Maestro, LinkProtocol::Dxl1, LinkProtocol::Dxl2, LinkProtocol::Text})
            QTest::addRow("%s", qPrintable(protocolName(p))) << int(p);
    }
    void streamsEveryFrameInOrderOnTime()
    {
        QFETCH(int, protocol);
        const auto p = LinkProtocol(protocol);
        const RobotDescription robot = robotFor(familyOf(p));
        const LinkTrack track = swayTrack(50.0, 30);
        StreamBench bench(p, robot, track.poses.front());  // the robot already stands at the first frame
        auto& [pty, fake, link, done] = bench;
        QVERIFY(pty.ok());
        QVERIFY(bench.start(robot));
        QVERIFY(bench.playToTheEnd(track));
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Completed);
        QCOMPARE(r.framesHeld, 0);
        QCOMPARE(r.framesSent + r.framesSkipped, 30);
        QCOMPARE(r.startPoseRead, protocolCanRead(p));
        // A frame is only ever skipped when the machine stalls the link thread for more than a period (it happens
        // on a loaded 2-core box); then it is counted, and the stream goes on with the frame due, never a burst.
        QVERIFY2(r.framesSkipped <= 10, qPrintable(QStringLiteral("%1 late, %2 skipped, max %3 ms")
                                                       .arg(r.framesLate)
                                                       .arg(r.framesSkipped)
                                                       .arg(r.latenessMaxMs)));
        if (r.framesSkipped > 0)
            qWarning("%d frames skipped (machine load): %d late, lateness max %.3f ms", r.framesSkipped, r.framesLate,
                     r.latenessMaxMs);

        const std::vector<Frame> frames = decodeFrames(fake.chunks(), p);
        const double tol = p == LinkProtocol::Text ? 0.0006 : 0.0;
        std::vector<std::vector<double>> want;
        for (const Eigen::VectorXd& q : track.poses)
            want.push_back(expectedWire(robot, p, q));
        // The gait starts at the last of the frames at its first pose (the start pose and the ramp end there too).
        size_t first = 0;
        while (first < frames.size() && !sameValues(frames[first].values, want[0], tol))
            ++first;
        while (first + 1 < frames.size() && sameValues(frames[first + 1].values, want[0], tol))
            ++first;
        QVERIFY2(first < frames.size(), "the first frame never arrived");
        // Then every frame in order, each the gait's angles through the calibration and the unit formulas; a skipped
        // frame leaves a gap, never a repeat or a swap.
        std::vector<std::pair<int, Clock::time_point>> got;
        size_t i = first;
        for (int k = 0; k < 30 && i < frames.size(); ++k)
            if (sameValues(frames[i].values, want[size_t(k)], tol)) {
                if (p == LinkProtocol::Text)
                    QVERIFY(std::abs(frames[i].t - k * 0.02) < 1e-4);
                got.push_back({k, frames[i].at});
                ++i;
            }
        // (When the gait's first frame itself was skipped, the ramp-in's last frame, at the same pose, stands in for
        // it: one match more than sent.)
        QVERIFY2(int(got.size()) == r.framesSent || (r.framesSkipped > 0 && int(got.size()) == r.framesSent + 1),
                 qPrintable(QStringLiteral("%1 frames matched, %2 sent").arg(got.size()).arg(r.framesSent)));
        QCOMPARE(got.back().first, 29);
        QVERIFY(i < frames.size());  // the ramp out follows
        // Timing on the receiving side: the mean period within 5% of 20 ms.
        // The slope of arrival time against frame index (least squares): one frame the pty delivered late moves it
        // little, where the first-to-last difference would take all of its delay.
        double sk = 0, st = 0, skk = 0, skt = 0;
        for (const auto& [k, at] : got) {
            const double t = std::chrono::duration<double>(at - got.front().second).count();
            sk += k;
            st += t;
            skk += double(k) * k;
            skt += k * t;
        }
        const double n = double(got.size());
        const double meanPeriod = (n * skt - sk * st) / (n * skk - sk * sk);
        QVERIFY2(std::abs(meanPeriod - 0.02) < 0.05 * 0.02, qPrintable(QString::number(meanPeriod * 1000) + " ms"));
        if (p == LinkProtocol::Ssc32) {
            QVERIFY(!frames.front().hasTime);  // the first move after connecting has no T
            QVERIFY(frames[first].hasTime);
        }
    }

    void speedAndLoops()
    {
        // Text at 50 Hz x 2, three loops: 60 frames, t advancing 10 ms a frame.
        const RobotDescription robot = robotFor(ServoFamily::Pwm);
        LinkTrack track = swayTrack(50.0, 20);
        StreamBench bench(LinkProtocol::Text, robot);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        PlayOptions o;
        o.speed = 2.0;
        o.loops = 3;
        o.homePose = track.poses.front();
        QVERIFY(bench.playToTheEnd(track, o));
        const StreamReport r = reportOf(done);
        QCOMPARE(r.framesTotal, 60);
        QCOMPARE(r.rampInFrames, 0);
        QCOMPARE(r.framesSent + r.framesSkipped, 60);
        // Each gait line's t says which frame it is (k x 10 ms); its angles are frame k mod 20's. Frames in order; a
        // frame skipped under load (counted) leaves a gap, never a repeat.
        const std::vector<Frame> frames = decodeFrames(fake.chunks(), LinkProtocol::Text);
        long long previous = -1;
        int gaitLines = 0;
        for (size_t i = 1; i + r.rampOutFrames < frames.size(); ++i) {
            const long long k = std::llround(frames[i].t / 0.01);
            QVERIFY(std::abs(frames[i].t - k * 0.01) < 1e-4);
            QVERIFY2(k > previous, qPrintable(QString::number(k)));
            previous = k;
            ++gaitLines;
            QVERIFY(sameValues(frames[i].values, expectedWire(robot, LinkProtocol::Text, track.poses[size_t(k % 20)]),
                               0.0006));
        }
        QCOMPARE(gaitLines, r.framesSent);
        QCOMPARE(previous, 59LL);
        QVERIFY(std::abs(r.meanPeriodMs - 10.0) < 0.5);
    }

    void rampsInFromTheReadPoseWithinMaxSpeed_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addColumn<bool>("walkRule");
        QTest::addRow("dxl2") << int(LinkProtocol::Dxl2) << false;
        QTest::addRow("dxl1") << int(LinkProtocol::Dxl1) << false;
        QTest::addRow("maestro") << int(LinkProtocol::Maestro) << false;
        // Servos ten times faster than the walk's own rule (the track's max joint speed): the ramp obeys the rule.
        QTest::addRow("dxl2, the walk's rule") << int(LinkProtocol::Dxl2) << true;
    }
    void rampsInFromTheReadPoseWithinMaxSpeed()
    {
        QFETCH(int, protocol);
        QFETCH(bool, walkRule);
        const auto p = LinkProtocol(protocol);
        const double vmaxDeg = 120.0;  // deg/s: 1.2 deg a frame at 100 Hz
        const RobotDescription robot = robotFor(familyOf(p), walkRule ? 10 * vmaxDeg : vmaxDeg);
        LinkTrack track = swayTrack(100.0, 10);
        if (walkRule)
            track.maxJointSpeed = vmaxDeg * kDeg;
        Eigen::VectorXd read = track.poses.front();
        read[0] += 30 * kDeg;  // left hip 30 deg ahead of the first frame
        read[4] -= 20 * kDeg;  // right knee 20 deg more bent
        StreamBench bench(p, robot, read);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        QVERIFY(bench.playToTheEnd(track));
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Completed);
        QCOMPARE(r.framesSent + r.framesSkipped, 10);
        QVERIFY(r.startPoseRead);
        QCOMPARE(fake.readsAnswered(), 6);
        // The read pose came back through the calibration (to within a count).
        const double countDeg = p == LinkProtocol::Dxl1 ? 300.0 / 1023 : p == LinkProtocol::Dxl2 ? 360.0 / 4096 : 0.05;
        for (int j = 0; j < 6; ++j)
            QVERIFY2(std::abs(r.startPose[j] - read[j]) / kDeg <= countDeg, qPrintable(QString::number(j)));
        // 30 deg at 120 deg/s is 1.2 deg a 10 ms frame; on the wire, after rounding, a step may be at most
        // floor(1.2 deg x units per deg) units, so the ramp moves floor(...) - 1 units a frame (rounding adds at most
        // one): dxl2 12 counts (29 frames), dxl1 3 counts (35), maestro 52 quarter-us (26); one more when the read
        // rounded the hip a count further.
        const double unitsPerDeg = p == LinkProtocol::Dxl1   ? 1023.0 / 300
                                   : p == LinkProtocol::Dxl2 ? 4096.0 / 360
                                                             : 4 * 2000.0 / 180;
        const int rampFrames = int(std::ceil(30.0 * unitsPerDeg / (std::floor(1.2 * unitsPerDeg) - 1)));
        QVERIFY2(r.rampInFrames == rampFrames || r.rampInFrames == rampFrames + 1,
                 qPrintable(QStringLiteral("%1, expected %2").arg(r.rampInFrames).arg(rampFrames)));
        const std::vector<Frame> frames = decodeFrames(fake.chunks(), p);
        // Frame 0 is the read pose itself (no jump at connect), then the ramp: every step within the max speed.
        QVERIFY(sameValues(frames[0].values, expectedWire(robot, p, r.startPose), 0.0));
        const std::vector<double> perDeg = [&] {
            std::vector<double> d(6);
            for (int j = 0; j < 6; ++j)
                d[size_t(j)] = p == LinkProtocol::Dxl1   ? 1023.0 / 300
                               : p == LinkProtocol::Dxl2 ? 4096.0 / 360
                                                         : 4 * 2000.0 / 180;
            return d;
        }();
        // With the walk's rule the servos may follow the gait's own frames faster: the ramp's are checked, up to the
        // first frame at the gait's first pose (found by its values: a loaded machine skips frames).
        int checked = int(frames.size());
        for (int k = 0; walkRule && k < int(frames.size()); ++k)
            if (sameValues(frames[size_t(k)].values, expectedWire(robot, p, track.poses.front()), 0.0)) {
                checked = k + 1;
                break;
            }
        for (int k = 1; k < checked; ++k)
            for (int j = 0; j < 6; ++j) {
                const double stepDeg =
                    std::abs(frames[size_t(k)].values[size_t(j)] - frames[size_t(k - 1)].values[size_t(j)]) /
                    perDeg[size_t(j)];
                // Within the max speed over the time that passed (one period, or more if the machine stalled
                // the thread and frames were skipped), plus one count of rounding.
                // An arrival is the wire's time, not the schedule's: a frame the pty delivered late makes the next gap
                // look short, so the window over two gaps counts too.
                const auto secs = [&](int a, int b) {
                    return std::chrono::duration<double>(frames[size_t(a)].at - frames[size_t(b)].at).count();
                };
                const double dt = std::max({0.01, secs(k, k - 1) - 0.002, k >= 2 ? secs(k, k - 2) - 0.012 : 0.0});
                QVERIFY2(
                    stepDeg <= vmaxDeg * dt * 1.05 + 1.0 / perDeg[size_t(j)],
                    qPrintable(QStringLiteral("step %1 joint %2: %3 deg in %4 s").arg(k).arg(j).arg(stepDeg).arg(dt)));
            }
        // The ramp ends on the gait's first frame.
        bool reached = false;
        for (const Frame& f : frames)
            reached = reached || sameValues(f.values, expectedWire(robot, p, track.poses.front()), 0.0);
        QVERIFY(reached);
    }

    void holdsOutOfRangeFramesAndSlowsFastSteps()
    {
        const RobotDescription robot = robotFor(ServoFamily::Pwm);
        LinkTrack track = swayTrack(100.0, 40);
        for (int k = 10; k <= 12; ++k)
            track.poses[size_t(k)][1] = 5 * kDeg;  // left knee beyond its 0 deg limit
        for (int k = 25; k < 40; ++k)
            track.poses[size_t(k)][0] += 40 * kDeg;  // left hip: a 40 deg jump, then it stays there
        StreamBench bench(LinkProtocol::Ssc32, robot);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        QStringList log;
        connect(&link, &GaitStreamer::logLine, this, [&](const QString& l) { log << l; });
        PlayOptions o;
        o.homePose = track.poses.front();
        QVERIFY(bench.playToTheEnd(track, o));
        const StreamReport r = reportOf(done);
        QCOMPARE(r.framesHeld, 3);
        // 40 deg at 300 deg/s: 3 deg a frame, about 14 frames to get there, give or take what the sway (under
        // 0.8 deg a frame) adds or takes.
        QVERIFY2(r.framesSlowed >= 10 && r.framesSlowed <= 17, qPrintable(QString::number(r.framesSlowed)));
        QVERIFY(!r.everyFrameStreamed());
        QVERIFY(log.filter(QStringLiteral("left_knee at 5.000 deg is outside its calibrated range")).size() == 3);
        QVERIFY(!log.filter(QStringLiteral("slowed")).isEmpty());
        const std::vector<Frame> frames = decodeFrames(fake.chunks(), LinkProtocol::Ssc32);
        // Never a knee pulse beyond 0 deg (servo 135 deg = 2000 us); held frames repeat frame 9.
        for (const Frame& f : frames)
            QVERIFY(f.values[1] <= 2000.0);
        if (r.framesSkipped == 0)  // frame k is then received frame 1 + k (the home pose first, no ramp)
            for (int k = 10; k <= 12; ++k)
                QVERIFY(sameValues(frames[size_t(1 + k)].values,
                                   expectedWire(robot, LinkProtocol::Ssc32, track.poses[9]), 0.0));
        else
            qWarning("%d frames skipped (machine load): the held frames' positions are not checked", r.framesSkipped);
        for (size_t k = 1; k < frames.size(); ++k)  // no hip step over 300 deg/s (33.3 us per 10 ms), +1 frame of
                                                    // arrival-time slack
            QVERIFY2(std::abs(frames[k].values[0] - frames[k - 1].values[0]) <= 34.0 * (elapsedFrames(frames, k) + 1),
                     qPrintable(QString::number(k)));
    }

    void otherEndClosingFailsFastWithoutBusyLoop()
    {
        const RobotDescription robot = robotFor(ServoFamily::Pwm);
        LinkTrack track = swayTrack(100.0, 1000);  // 10 s
        auto pty = std::make_unique<Pty>();
        auto fake = std::make_unique<FakeServo>(*pty, LinkProtocol::Ssc32);
        fake->start();
        GaitStreamer link;
        QVERIFY(connectTo(link, *pty, LinkProtocol::Ssc32, robot));
        QSignalSpy done(&link, &GaitStreamer::finished);
        QSignalSpy errors(&link, &GaitStreamer::linkError);
        PlayOptions o;
        o.homePose = track.poses.front();
        link.play(track, o);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Playing, 2000);
        QTest::qWait(200);
        fake->stop();
        const double cpu0 = cpuSeconds();
        QElapsedTimer t;
        t.start();
        pty->closeMaster();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Failed, 1000);
        const qint64 failedAfterMs = t.elapsed();
        while (t.elapsed() < 1000)
            QTest::qWait(50);
        const double cpu = cpuSeconds() - cpu0;
        qInfo("failed %lld ms after the close; CPU %.3f s over the next second", failedAfterMs, cpu);
        QVERIFY(failedAfterMs < 1000);
        QVERIFY2(cpu < 0.25, qPrintable(QString::number(cpu)));  // a ReadError loop burns a whole core
        QCOMPARE(done.size(), 1);
        QCOMPARE(reportOf(done).end, StreamReport::End::Error);
        QVERIFY(!errors.isEmpty());
        // Still usable: connect again (a new pty) and stream.
        Pty again;
        FakeServo fake2(again, LinkProtocol::Ssc32);
        fake2.start();
        QVERIFY(connectTo(link, again, LinkProtocol::Ssc32, robot));
        QSignalSpy done2(&link, &GaitStreamer::finished);
        link.play(swayTrack(100.0, 5), o);
        QVERIFY(done2.wait(3000));
        QCOMPARE(reportOf(done2).end, StreamReport::End::Completed);
    }

    void emergencyStopBytesLeaveWithinOneFrame_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addRow("dxl2 torque off") << int(LinkProtocol::Dxl2);
        QTest::addRow("dxl1 torque off") << int(LinkProtocol::Dxl1);
        QTest::addRow("ssc32 hold") << int(LinkProtocol::Ssc32);
    }
    void emergencyStopBytesLeaveWithinOneFrame()
    {
        QFETCH(int, protocol);
        const auto p = LinkProtocol(protocol);
        const RobotDescription robot = robotFor(familyOf(p));
        const LinkTrack track = swayTrack(50.0, 500);  // 20 ms frames, 10 s
        StreamBench bench(p, robot, track.poses.front());
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        PlayOptions o;
        o.homePose = track.poses.front();
        link.play(track, o);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Playing, 2000);
        QTest::qWait(235);  // somewhere between two frames
        const Clock::time_point t0 = Clock::now();
        link.emergencyStop();
        QVERIFY(done.wait(2000));
        QTest::qWait(50);
        fake.stop();
        QCOMPARE(reportOf(done).end, StreamReport::End::EmergencyStop);
        QTRY_COMPARE(link.state(), LinkState::EmergencyStopped);
        std::optional<Clock::time_point> at;
        if (p == LinkProtocol::Dxl2)
            at = fake.arrival(QByteArray::fromHex("FFFFFD00FE0600034000002E16"), t0);
        else if (p == LinkProtocol::Dxl1)
            at = fake.arrival(QByteArray::fromHex("FFFFFE04031800E2"), t0);
        else
            for (const Frame& f : decodeFrames(fake.chunks(), p))
                if (f.at >= t0 && !f.hasTime) {
                    at = f.at;
                    break;
                }
        QVERIFY(at);
        const double latencyMs = std::chrono::duration<double, std::milli>(*at - t0).count();
        qInfo("emergency stop bytes arrived %.3f ms after the call", latencyMs);
        QVERIFY2(latencyMs < 20.0, qPrintable(QString::number(latencyMs)));
        // Nothing more after it.
        const auto chunks = fake.chunks();
        QVERIFY(chunks.back().at <= *at + std::chrono::milliseconds(1));
    }

    void capturesThePresentPose_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addRow("dxl1") << int(LinkProtocol::Dxl1);
        QTest::addRow("dxl2") << int(LinkProtocol::Dxl2);
        QTest::addRow("maestro") << int(LinkProtocol::Maestro);
    }
    void capturesThePresentPose()
    {
        QFETCH(int, protocol);
        const auto p = LinkProtocol(protocol);
        const RobotDescription robot = robotFor(familyOf(p));
        Eigen::VectorXd pose(6);
        pose << 20, -75, 12, -30, -5, -44;
        pose *= kDeg;
        StreamBench bench(p, robot, pose);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        QSignalSpy got(&link, &GaitStreamer::captured);
        link.capture();
        QVERIFY(got.wait(2000));
        const Eigen::VectorXd q = got.at(0).at(0).value<Eigen::VectorXd>();
        const double countDeg = p == LinkProtocol::Dxl1 ? 300.0 / 1023 : p == LinkProtocol::Dxl2 ? 360.0 / 4096 : 0.05;
        for (int j = 0; j < 6; ++j)
            QVERIFY2(std::abs(q[j] - pose[j]) / kDeg <= countDeg / 2 + 1e-9, qPrintable(QString::number(j)));
        QCOMPARE(link.state(), LinkState::Idle);
    }

    void badRepliesAreNotTrusted_data()
    {
        QTest::addColumn<int>("answer");
        QTest::addRow("bad CRC") << int(FakeServo::Answer::BadChecksum);
        QTest::addRow("wrong ID") << int(FakeServo::Answer::WrongId);
        QTest::addRow("no reply: timeout, retried") << int(FakeServo::Answer::Silent);
    }
    void badRepliesAreNotTrusted()
    {
        QFETCH(int, answer);
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        StreamBench bench(LinkProtocol::Dxl2, robot, swayTrack(100, 1).poses[0]);
        auto& [pty, fake, link, done] = bench;
        fake.setAnswer(FakeServo::Answer(answer));
        QVERIFY(bench.start(robot));
        link.play(swayTrack(100.0, 10));
        QVERIFY(done.wait(3000));
        fake.stop();
        const StreamReport r = reportOf(done);
        QCOMPARE(r.framesSent, 0);
        // Asked 1 + readRetries (2) times, then refused; the port stays open (a timeout is retried like a bad reply).
        QCOMPARE(r.end, StreamReport::End::Refused);
        QTRY_COMPARE(link.state(), LinkState::Idle);
        // The e-manual's Read example: ID 1, Present Position (132), 4 bytes.
        QCOMPARE(fake.all().count(QByteArray::fromHex("FFFFFD0001070002840004001D15")), 3);
        QVERIFY(decodeFrames(fake.chunks(), LinkProtocol::Dxl2).empty());  // not one goal written
    }

    void refusesWhatCannotBeSent()
    {
        GaitStreamer link;
        QSignalSpy done(&link, &GaitStreamer::finished);
        link.play(swayTrack(100, 5));
        QVERIFY(done.wait(1000));
        QCOMPARE(reportOf(done).end, StreamReport::End::Refused);
        QVERIFY(reportOf(done).reason.contains(QLatin1String("connect first")));
        // A Dynamixel 1.0 robot on a protocol 2.0 link: the calibration does not fit.
        Pty pty;
        QSignalSpy errors(&link, &GaitStreamer::linkError);
        LinkSettings s;
        s.portName = pty.slavePath();
        s.protocol = LinkProtocol::Dxl2;
        s.robot = robotFor(ServoFamily::DxlAx);
        link.connectPort(s);
        QVERIFY(errors.wait(1000));
        QVERIFY2(errors.at(0).at(0).toString().contains(QLatin1String("dxl2 drives dxl_x servos")),
                 qPrintable(errors.at(0).at(0).toString()));
        // A present pose outside the calibrated range: nothing but the reads is sent.
        const RobotDescription robot = robotFor(ServoFamily::DxlX);
        FakeServo fake(pty, LinkProtocol::Dxl2);
        Eigen::VectorXd bad = swayTrack(100, 1).poses[0];
        bad[1] = 10 * kDeg;  // left knee bent backwards
        presentAt(fake, robot, LinkProtocol::Dxl2, bad);
        fake.start();
        QVERIFY(connectTo(link, pty, LinkProtocol::Dxl2, robot));
        QSignalSpy done2(&link, &GaitStreamer::finished);
        link.play(swayTrack(100, 5));
        QVERIFY(done2.wait(2000));
        fake.stop();
        QCOMPARE(reportOf(done2).end, StreamReport::End::Refused);
        QVERIFY2(reportOf(done2).reason.contains(QLatin1String("the present pose: left_knee")),
                 qPrintable(reportOf(done2).reason));
        QVERIFY(decodeFrames(fake.chunks(), LinkProtocol::Dxl2).empty());
    }

    void pausesAndResumesWithoutSkipping()
    {
        const RobotDescription robot = robotFor(ServoFamily::Pwm);
        const LinkTrack track = swayTrack(100.0, 30);
        StreamBench bench(LinkProtocol::Ssc32, robot);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        PlayOptions o;
        o.homePose = track.poses.front();
        link.play(track, o);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Playing, 2000);
        QTest::qWait(100);
        link.pause();
        QTRY_COMPARE(link.state(), LinkState::Paused);
        QTest::qWait(200);
        link.resume();
        QVERIFY(done.wait(3000));
        fake.stop();
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Completed);
        QCOMPARE(r.framesHeld, 0);
        QCOMPARE(r.framesSent + r.framesSkipped, r.framesTotal);
        // Paused and resumed, nothing is lost; a frame skipped when the machine stalled the thread is counted, not
        // hidden (a quiet machine skips none).
        if (r.framesSkipped > 0)
            qWarning("%d of %d frames skipped under machine load", r.framesSkipped, r.framesTotal);
        QVERIFY(r.framesSkipped <= 3);
        QVERIFY(r.durationS > 0.48);  // 0.3 s of frames plus the 0.2 s pause
    }

    void stopRampsToTheExitPose()
    {
        const RobotDescription robot = robotFor(ServoFamily::Pwm);
        const LinkTrack track = swayTrack(100.0, 500);
        StreamBench bench(LinkProtocol::Ssc32, robot);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        PlayOptions o;
        o.homePose = track.poses.front();
        Eigen::VectorXd exit = Eigen::VectorXd::Zero(6);
        exit[1] = -20 * kDeg;
        exit[4] = -20 * kDeg;
        o.exitPose = exit;
        link.play(track, o);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Playing, 2000);
        QTest::qWait(200);
        link.stop();
        QVERIFY(done.wait(3000));
        QTest::qWait(30);
        fake.stop();
        const StreamReport r = reportOf(done);
        QCOMPARE(r.end, StreamReport::End::Stopped);
        QVERIFY(r.framesSent < 500 && r.rampOutFrames > 0);
        const std::vector<Frame> frames = decodeFrames(fake.chunks(), LinkProtocol::Ssc32);
        QVERIFY(sameValues(frames.back().values, expectedWire(robot, LinkProtocol::Ssc32, exit), 0.0));
        for (size_t k = 1; k < frames.size(); ++k)  // 3 deg a 10 ms frame at most
            for (size_t j = 0; j < 6; ++j)
                QVERIFY(std::abs(frames[k].values[j] - frames[k - 1].values[j]) <= 34.0 * elapsedFrames(frames, k));
    }

    void liveModeIsRateLimitedAndSafe()
    {
        const RobotDescription robot = robotFor(ServoFamily::Pwm);
        StreamBench bench(LinkProtocol::Ssc32, robot);
        auto& [pty, fake, link, done] = bench;
        QVERIFY(bench.start(robot));
        const Eigen::VectorXd home = swayTrack(100, 1).poses[0];
        PlayOptions o;
        o.homePose = home;
        link.startLive(o);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), LinkState::Live, 2000);
        QElapsedTimer t;
        t.start();
        int sent = 0;
        while (t.elapsed() < 400) {  // a drag: far more poses than 50 a second
            Eigen::VectorXd q = home;
            q[0] += 5 * kDeg * std::sin(t.elapsed() / 100.0);
            if (sent % 50 == 25)
                q[1] = 30 * kDeg;  // out of range now and then: held
            link.setLivePose(q);
            ++sent;
            QTest::qWait(1);
        }
        link.stopLive();
        QTRY_COMPARE(link.state(), LinkState::Idle);
        QTest::qWait(30);
        fake.stop();
        const std::vector<Frame> frames = decodeFrames(fake.chunks(), LinkProtocol::Ssc32);
        qInfo("%d live poses asked, %d frames sent in %lld ms", sent, int(frames.size()), t.elapsed());
        QVERIFY(sent > 100);
        QVERIFY2(frames.size() <= size_t(0.45 * 50 + 3), qPrintable(QString::number(frames.size())));
        for (const Frame& f : frames)
            QVERIFY(f.values[1] <= 2000.0);  // the knee never past 0 deg
    }
};

QTEST_GUILESS_MAIN(TestStreamer)
#include "tst_streamer.moc"
