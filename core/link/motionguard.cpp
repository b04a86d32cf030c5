#include "link/motionguard.h"
#include "base/units.h"

#include <algorithm>
#include <cmath>

namespace gs {

namespace {
/// Wire units a channel may move in one frame without exceeding `limitUnits` after rounding, for a ramp's straight
/// line: |round(x + d) - round(x)| <= floor(d) + 1, so d <= floor(L) - 1 keeps every rounded step within floor(L).
double rampUnitsPerFrame(double limitUnits)
{
    const double f = std::floor(limitUnits + 1e-9);
    return f >= 2.0 ? f - 1.0 : std::min(limitUnits, 1.0 - 1e-6);
}
}  // namespace

MotionGuard::MotionGuard(const ServoTable& table)
    : m_table(table)
    , m_last(Eigen::VectorXd::Zero(table.dof()))
    , m_previous(Eigen::VectorXd::Zero(table.dof()))
{
}

void MotionGuard::reset(const Eigen::Ref<const Eigen::VectorXd>& pose) { m_last = pose; }

double commandedMoveS(LinkProtocol protocol, double sinceLastS, double periodS)
{
    if (protocol == LinkProtocol::Ssc32)
        return std::min(sinceLastS, std::round(periodS * 1000.0) / 1000.0);
    return sinceLastS;
}

bool MotionGuard::limitOnWire(double dt, int& worst, double& worstRatio)
{
    bool slowed = false;
    const Eigen::VectorXd& vmax = m_table.maxSpeed();
    for (int i = 0; i < m_table.size(); ++i) {
        const double perRad = m_table.wirePerRad(i);
        const int j = m_table.channel(i).joint;
        const double limitUnits = vmax[j] * std::max(dt, 0.0) * perRad;
        if (!(perRad > 0.0) || !std::isfinite(limitUnits))
            continue;
        const WireValue from = m_table.wire(i, m_previous[j]);
        const WireValue to = m_table.wire(i, m_last[j]);
        if (!from.ok() || !to.ok())
            continue;
        const long long allowed = std::max<long long>(1, (long long)std::floor(limitUnits + 1e-9));
        const long long step = (long long)to.value - from.value;
        if (std::llabs(step) <= allowed)
            continue;
        // Strictly between the two numbers sent and asked, so inside the calibrated range as both ends are.
        m_last[j] = m_table.jointFromWire(i, from.value + (step > 0 ? allowed : -allowed));
        slowed = true;
        const double ratio = double(std::llabs(step)) / std::max(limitUnits, 1e-300);
        if (ratio > worstRatio) {
            worstRatio = ratio;
            worst = j;
        }
    }
    return slowed;
}

MotionGuard::Verdict MotionGuard::step(const Eigen::Ref<const Eigen::VectorXd>& target, double dt, QString* reason)
{
    if (const int j = m_table.outOfRange(target); j >= 0) {
        if (reason)
            *reason = m_table.rangeMessage(target, j) + QStringLiteral(": frame held");
        return Verdict::Held;
    }
    bool slowed = false;
    int worst = -1;
    double worstRatio = 1.0;
    const Eigen::VectorXd& vmax = m_table.maxSpeed();
    m_previous = m_last;
    for (int j = 0; j < m_table.dof(); ++j) {
        const double step = target[j] - m_last[j];
        const double limit = vmax[j] * std::max(dt, 0.0);
        if (std::abs(step) > limit * (1.0 + 1e-9) + 1e-12) {
            const double ratio = std::abs(step) / std::max(limit, 1e-300);
            if (ratio > worstRatio) {
                worstRatio = ratio;
                worst = j;
            }
            m_last[j] += std::copysign(limit, step);
            slowed = true;
        } else {
            m_last[j] = target[j];
        }
    }
    slowed = limitOnWire(dt, worst, worstRatio) || slowed;
    if (slowed && reason && worst >= 0) {
        *reason = QStringLiteral("%1 asked %2 deg/s, its servo does %3 deg/s: step slowed")
                      .arg(m_table.jointNames()[worst])
                      .arg(worstRatio * vmax[worst] / kRadPerDeg, 0, 'f', 1)
                      .arg(vmax[worst] / kRadPerDeg, 0, 'f', 1);
    }
    return slowed ? Verdict::Slowed : Verdict::Sent;
}

std::vector<Eigen::VectorXd> rampPoses(const ServoTable& table, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                       double rateHz, double speedScale, double speedCap)
{
    double duration = 0.0;  // s: the slowest joint sets it
    const double frameS = commandedMoveS(table.protocol(), 1.0 / rateHz, 1.0 / rateHz);
    for (int j = 0; j < table.dof(); ++j) {
        const double vmax = speedScale * std::min(table.maxSpeed()[j], speedCap);
        if (!std::isfinite(vmax))
            continue;
        const int i = table.channelOfJoint(j);
        const double perRad = i >= 0 ? table.wirePerRad(i) : 0.0;
        if (perRad > 0.0)  // frames of at most rampUnitsPerFrame units, one every 1 / rate
            duration = std::max(duration, std::abs(to[j] - from[j]) * perRad /
                                              (rampUnitsPerFrame(vmax * frameS * perRad) * rateHz));
        else
            duration = std::max(duration, std::abs(to[j] - from[j]) / vmax);
    }
    const int steps = int(std::ceil(duration * rateHz - 1e-9));
    std::vector<Eigen::VectorXd> poses;
    poses.reserve(size_t(std::max(steps, 0)));
    for (int k = 1; k <= steps; ++k)
        poses.push_back(from + (to - from) * (double(k) / steps));
    return poses;
}

}  // namespace gs
