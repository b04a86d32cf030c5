#pragma once
// Shared by the streamer's pty tests (tst_streamer, tst_streamer_safety): the built-in biped calibrated for each
// servo family, a gentle sway to stream, the wire numbers by the formulas retyped here (not core/link's), and a
// decoder of every frame a FakeServo recorded, written without core/link's encoders.

#include "io/robotfile.h"
#include "link/gaitstreamer.h"
#include "support/fakeservo.h"

#include <QElapsedTimer>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <numbers>

namespace gs::test {

using Clock = std::chrono::steady_clock;

inline constexpr double kDeg = std::numbers::pi / 180.0;

/// The built-in biped with a calibration for the family: pwm on channels 0-5 (offsets chosen so every joint range
/// fits 0-180 deg), AX-12 (150 deg neutral) or X series (180 deg neutral) on IDs 1-6.
inline RobotDescription robotFor(ServoFamily f, double maxSpeedDegS = 300.0)
{
    RobotDescription r = defaultRobot();
    const double pwmOffset[6] = {90, 135, 90, 90, 45, 90};
    for (size_t i = 0; i < r.calibration.size(); ++i) {
        ServoCalibration& c = r.calibration[i];
        c.family = f;
        c.servoId = f == ServoFamily::Pwm ? int(i) : int(i) + 1;
        c.offsetRad = (f == ServoFamily::Pwm ? pwmOffset[i] : f == ServoFamily::DxlAx ? 150.0 : 180.0) * kDeg;
        c.maxSpeed = maxSpeedDegS * kDeg;
    }
    return r;
}

/// A gentle sway: joint j at centre_j + 5 deg sin(2 pi k / frames + j), one cycle over the track (so it loops
/// smoothly), well inside every range; at most 31.4 x rateHz / frames deg/s.
inline LinkTrack swayTrack(double rateHz, int frames)
{
    const double centre[6] = {10, -40, 10, 10, -40, 10};
    LinkTrack t;
    t.rateHz = rateHz;
    for (int k = 0; k < frames; ++k) {
        Eigen::VectorXd q(6);
        for (int j = 0; j < 6; ++j)
            q[j] = (centre[j] + 5.0 * std::sin(2 * std::numbers::pi * k / frames + j)) * kDeg;
        t.poses.push_back(q);
    }
    return t;
}

/// The wire numbers of pose q, per calibrated joint in order: the formulas, rounded half away from zero
/// (std::round), typed independently of core/link.
inline std::vector<double> expectedWire(const RobotDescription& r, LinkProtocol p, const Eigen::VectorXd& q)
{
    std::vector<double> out;
    for (size_t i = 0; i < r.calibration.size(); ++i) {
        const ServoCalibration& c = r.calibration[i];
        const double servo = c.offsetRad / kDeg + c.direction * q[long(i)] / kDeg;
        switch (p) {
        case LinkProtocol::Ssc32: out.push_back(std::round(500.0 + servo * 2000.0 / 180.0)); break;
        case LinkProtocol::Maestro: out.push_back(std::round(4.0 * (500.0 + servo * 2000.0 / 180.0))); break;
        case LinkProtocol::Dxl1: out.push_back(std::round(servo * 1023.0 / 300.0)); break;
        case LinkProtocol::Dxl2: out.push_back(std::min(4095.0, std::round(servo * 4096.0 / 360.0))); break;
        case LinkProtocol::Text: out.push_back(q[long(i)] / kDeg); break;
        }
    }
    return out;
}

struct Frame {
    std::vector<double> values;  ///< per channel / ID in order (text: joint degrees)
    Clock::time_point at;
    bool hasTime = true;  ///< SSC-32: the group move had a T
    double t = 0.0;       ///< text: the line's t
};

/// Every frame (goal-position write) in the recorded bytes, decoded without core/link's encoders.
inline std::vector<Frame> decodeFrames(const std::vector<FakeServo::Chunk>& chunks, LinkProtocol p)
{
    QByteArray all;
    std::vector<std::pair<qsizetype, Clock::time_point>> ends;
    for (const auto& c : chunks) {
        all += c.bytes;
        ends.push_back({all.size(), c.at});
    }
    const auto timeAt = [&](qsizetype lastByte) {
        for (const auto& e : ends)
            if (lastByte < e.first)
                return e.second;
        return ends.back().second;
    };
    std::vector<Frame> frames;
    qsizetype i = 0;
    while (i < all.size()) {
        Frame f;
        if (p == LinkProtocol::Ssc32 || p == LinkProtocol::Text) {
            const qsizetype e = all.indexOf(p == LinkProtocol::Ssc32 ? '\r' : '\n', i);
            if (e < 0)
                break;
            const QString line = QString::fromLatin1(all.mid(i, e - i));
            if (p == LinkProtocol::Ssc32) {
                QRegularExpressionMatchIterator m =
                    QRegularExpression(QStringLiteral("#(\\d+)P(\\d+)")).globalMatch(line);
                while (m.hasNext())
                    f.values.push_back(m.next().captured(2).toDouble());
                f.hasTime = line.contains(u'T');
            } else {
                const QStringList parts = line.split(u',');
                f.t = parts[0].toDouble();
                for (int k = 1; k < parts.size(); ++k)
                    f.values.push_back(parts[k].toDouble());
            }
            f.at = timeAt(e);
            frames.push_back(f);
            i = e + 1;
            continue;
        }
        const quint8 b = quint8(all[i]);
        if (p == LinkProtocol::Maestro) {
            if (b == 0x9F && i + 3 <= all.size()) {
                const int n = quint8(all[i + 1]);
                for (int k = 0; k < n; ++k)
                    f.values.push_back(quint8(all[i + 3 + 2 * k]) | (quint8(all[i + 4 + 2 * k]) << 7));
                f.at = timeAt(i + 2 + 2 * n);
                frames.push_back(f);
                i += 3 + 2 * n;
            } else {
                i += b == 0x90 ? 2 : b == 0x84 ? 4 : 1;
            }
            continue;
        }
        // Dynamixel: FF FF (FD 00) ID LEN ...; frames are Sync Writes (0x83) of goal positions.
        const bool v2 = p == LinkProtocol::Dxl2;
        const int head = v2 ? 7 : 4;
        if (i + head > all.size())
            break;
        const int len = v2 ? quint8(all[i + 5]) | (quint8(all[i + 6]) << 8) : quint8(all[i + 3]);
        const qsizetype total = head + len;
        const quint8 inst = quint8(all[i + head]);
        if (inst == 0x83) {
            const int item = v2 ? 5 : 3;
            const qsizetype first = i + head + (v2 ? 5 : 3);
            for (qsizetype k = first; k + item <= i + total - (v2 ? 2 : 1); k += item) {
                long long v = 0;
                for (int byte = item - 1; byte >= 1; --byte)
                    v = (v << 8) | quint8(all[k + byte]);
                f.values.push_back(double(v));
            }
            f.at = timeAt(i + total - 1);
            frames.push_back(f);
        }
        i += total;
    }
    return frames;
}

inline bool sameValues(const std::vector<double>& a, const std::vector<double>& b, double tol)
{
    if (a.size() != b.size())
        return false;
    for (size_t k = 0; k < a.size(); ++k)
        if (std::abs(a[k] - b[k]) > tol)
            return false;
    return true;
}

/// What the link's queued signals carry, for QSignalSpy (a suite's initTestCase).
inline void registerLinkTypes()
{
    qRegisterMetaType<StreamReport>();
    qRegisterMetaType<LinkState>();
}

inline StreamReport reportOf(const QSignalSpy& spy) { return spy.at(0).at(0).value<StreamReport>(); }

inline ServoFamily familyOf(LinkProtocol p) { return protocolFamily(p).value_or(ServoFamily::Pwm); }

/// Connects `link` to the pty and waits until it is idle.
inline bool connectTo(GaitStreamer& link, const Pty& pty, LinkProtocol p, const RobotDescription& robot,
                      qint32 baud = 0)
{
    LinkSettings s;
    s.baud = baud;
    s.portName = pty.slavePath();
    s.protocol = p;
    s.robot = robot;
    if (p == LinkProtocol::Maestro && baud == 0)
        s.baud = 115200;  // 9600 (the default) carries 768 bytes/s at 80%: a 100 Hz Maestro frame needs 1500
    link.connectPort(s);
    QElapsedTimer t;
    t.start();
    while (link.state() != LinkState::Idle && t.elapsed() < 2000)
        QTest::qWait(5);
    return link.state() == LinkState::Idle;
}

/// Sets the fake's present positions to pose q (wire numbers by the independent formulas).
inline void presentAt(FakeServo& fake, const RobotDescription& r, LinkProtocol p, const Eigen::VectorXd& q)
{
    const std::vector<double> w = expectedWire(r, p, q);
    for (size_t i = 0; i < w.size(); ++i)
        fake.setPosition(r.calibration[i].servoId, int(w[i]));
}

}  // namespace gs::test
