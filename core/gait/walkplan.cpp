#include "gait/walkplan.h"

#include <algorithm>
#include <cmath>

namespace gs {

QString phaseName(GaitPhase p)
{
    switch (p) {
    case GaitPhase::DoubleSupport: return QStringLiteral("double");
    case GaitPhase::SingleLeft: return QStringLiteral("single_left");
    case GaitPhase::SingleRight: return QStringLiteral("single_right");
    }
    return QString();
}

namespace {
/// Cubic Hermite over [0, D]: position, velocity and acceleration at s in [0, D].
lipm::State hermite(double x0, double v0, double x1, double v1, double D, double s)
{
    const double u = s / D;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    const double d00 = 6 * u * u - 6 * u, d10 = 3 * u * u - 4 * u + 1, d01 = -6 * u * u + 6 * u,
                 d11 = 3 * u * u - 2 * u;
    const double a00 = 12 * u - 6, a10 = 6 * u - 4, a01 = -12 * u + 6, a11 = 6 * u - 2;
    return {h00 * x0 + h10 * D * v0 + h01 * x1 + h11 * D * v1, (d00 * x0 + d10 * D * v0 + d01 * x1 + d11 * D * v1) / D,
            (a00 * x0 + a10 * D * v0 + a01 * x1 + a11 * D * v1) / (D * D)};
}
/// A step's footprints: the stance foot's x, the swing foot's lift-off and landing x.
struct Step {
    Side stance;
    double p, from, to;
};

/// The N steps of length L from feet side by side at x = 0, the right foot first; the last step closes the feet.
std::vector<Step> footprints(int N, double L)
{
    std::vector<Step> steps;
    double left = 0.0, right = 0.0;
    for (int k = 1; k <= N; ++k) {
        const Side swing = (k % 2 == 1) ? Side::Right : Side::Left;
        double& sw = swing == Side::Right ? right : left;
        const double st = swing == Side::Right ? left : right;
        const double landing = (k < N) ? k * L : st;  // the last step closes the feet
        steps.push_back({other(swing), st, sw, landing});
        sw = landing;
    }
    return steps;
}

/// Swing offsets: one curve for the keyframes of every step, shared by the steps without their own, and one per
/// step that has keyframes of its own; `offsetOf[k]` says which curve step k + 1 takes ([0] is the empty one).
void swingOffsets(const std::vector<SwingKeyframe>& keyframes, int N, std::vector<SwingOffset>& offsets,
                  std::vector<int>& offsetOf)
{
    const auto count = static_cast<size_t>(N);
    offsets.emplace_back();
    offsetOf.assign(count, 0);
    std::vector<bool> own(count, false);
    bool every = false;
    for (const SwingKeyframe& k : keyframes) {
        if (k.step == SwingKeyframe::kEveryStep)
            every = true;
        else if (k.step >= 1 && k.step <= N)
            own[size_t(k.step - 1)] = true;
    }
    if (every) {
        offsets.emplace_back(SwingOffset::ofStep(keyframes, -1));  // -1: no step's own, only every step's
        offsetOf.assign(count, 1);
    }
    for (size_t k = 0; k < count; ++k)
        if (own[k]) {
            offsetOf[k] = int(offsets.size());
            offsets.emplace_back(SwingOffset::ofStep(keyframes, int(k + 1)));
        }
}

}  // namespace

WalkPlan::WalkPlan(const PlanInputs& in)
    : m_in(in)
    , m_tc(lipm::timeConstant(in.comHeight, in.gravity))
{
    const int N = std::max(1, in.steps);
    const double L = in.stepLength;
    const double tss = (1.0 - in.doubleSupportRatio) * in.period;
    const double tds = in.doubleSupportRatio * in.period;

    const std::vector<Step> steps = footprints(N, L);

    // Single-support COM boundaries. Between the stance feet of consecutive single supports (a gap g) the COM
    // travels a in the first, the double support's share in between, and a in the second. With the symmetric walk
    // primitive's boundary speed v(a) = a (1 + C) / (Tc S) (C, S = cosh, sinh of Tss / Tc), the double support
    // carries v(a) Tds, so g = 2a + v(a) Tds gives a in closed form; 0 <= a < g / 2 for any timing. The walk
    // starts from rest over the first stance foot and the closing step ends over the last.
    // (1 + C) / S = coth(Tss / (2 Tc)): finite for any timing.
    const double cothHalf = 1.0 / std::tanh(tss / (2.0 * m_tc));
    const auto share = [&](double gap) { return gap / (2.0 + cothHalf * tds / m_tc); };
    const auto count = static_cast<size_t>(N);
    std::vector<double> xs(count), xe(count), vs(count), ve(count);
    for (size_t k = 0; k < count; ++k) {
        const double p = steps[k].p;
        xs[k] = k == 0 ? p : p - share(p - steps[k - 1].p);
        xe[k] = k + 1 == count ? p : p + share(steps[k + 1].p - p);
        vs[k] = lipm::between(xs[k], xe[k], p, m_tc, tss, 0.0).v;
        ve[k] = lipm::between(xs[k], xe[k], p, m_tc, tss, tss).v;
    }

    // The timeline.
    double t = 0.0;
    auto push = [&](PhaseSpan ps, double duration) {
        ps.t0 = t;
        ps.t1 = t + duration;
        t = ps.t1;
        m_phases.push_back(ps);
    };
    {
        PhaseSpan start;
        start.stance = steps[0].stance;
        start.stanceX = steps[0].p;
        start.swingFrom = start.swingTo = steps[0].from;
        start.x0 = 0.0;
        start.v0 = 0.0;
        start.x1 = xs[0];
        start.v1 = vs[0];
        push(start, in.settle);
    }
    for (int k = 0; k < N; ++k) {
        const Step& s = steps[size_t(k)];
        PhaseSpan ss;
        ss.phase = s.stance == Side::Left ? GaitPhase::SingleLeft : GaitPhase::SingleRight;
        ss.step = k + 1;
        ss.stance = s.stance;
        ss.stanceX = s.p;
        ss.swingFrom = s.from;
        ss.swingTo = s.to;
        ss.x0 = xs[size_t(k)];
        ss.v0 = vs[size_t(k)];
        ss.x1 = xe[size_t(k)];
        ss.v1 = ve[size_t(k)];
        push(ss, tss);
        PhaseSpan ds;
        ds.step = k + 1;
        ds.stance = s.stance;
        ds.stanceX = s.p;
        ds.swingFrom = ds.swingTo = s.to;
        ds.x0 = xe[size_t(k)];
        ds.v0 = ve[size_t(k)];
        const bool last = k == N - 1;
        ds.x1 = last ? s.p : xs[size_t(k + 1)];
        ds.v1 = last ? 0.0 : vs[size_t(k + 1)];
        push(ds, last ? in.settle : tds);
    }

    swingOffsets(in.keyframes, N, m_offsets, m_offsetOf);
}

const PhaseSpan& WalkPlan::phaseAt(double t) const
{
    for (const PhaseSpan& p : m_phases)
        if (t < p.t1)
            return p;
    return m_phases.back();
}

lipm::State WalkPlan::comX(double t) const
{
    const PhaseSpan& p = phaseAt(t);
    const double s = std::clamp(t, p.t0, p.t1) - p.t0;
    if (p.phase == GaitPhase::DoubleSupport)
        return hermite(p.x0, p.v0, p.x1, p.v1, p.t1 - p.t0, s);
    return lipm::between(p.x0, p.x1, p.stanceX, m_tc, p.t1 - p.t0, s);
}

double WalkPlan::zmp(double t) const
{
    const lipm::State c = comX(t);
    return lipm::zmp(c.x, c.a, m_in.comHeight, m_in.gravity);
}

Eigen::Vector2d WalkPlan::pathAt(const PhaseSpan& p, double s) const
{
    const double x = p.swingFrom + (p.swingTo - p.swingFrom) * minimumJerk(s);
    const double a = m_in.apexPhase;
    const double y = m_in.liftHeight * (s <= a ? minimumJerk(s / a) : minimumJerk((1.0 - s) / (1.0 - a)));
    return {x, y};
}

Eigen::Vector2d WalkPlan::swingFoot(double t) const
{
    const PhaseSpan& p = phaseAt(t);
    if (p.phase == GaitPhase::DoubleSupport)
        return {p.swingTo, 0.0};
    const double s = std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0);
    const SwingOffset& offset = swingOffsetOf(p.step);
    if (offset.empty())
        return pathAt(p, s);  // no keyframes: the path alone, not the path + 0 (which would turn -0 into +0)
    return pathAt(p, s) + offset.at(s).p;  // at a keyframe's own phase, its offset exactly
}

std::optional<WalkPlan::SwingPhase> WalkPlan::swingPhaseAt(double t) const
{
    const PhaseSpan& p = phaseAt(t);
    if (p.phase == GaitPhase::DoubleSupport)
        return std::nullopt;
    return SwingPhase{p.step, std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0)};
}

const PhaseSpan* WalkPlan::singleSupport(int step) const
{
    // The timeline is: settle, then per step its single support and the double support after it.
    if (step < 1 || size_t(2 * step) >= m_phases.size())
        return nullptr;
    return &m_phases[size_t(2 * step - 1)];
}

double WalkPlan::timeAt(int step, double phase) const
{
    const PhaseSpan* p = singleSupport(step);
    return p ? p->t0 + phase * (p->t1 - p->t0) : std::nan("");
}

Eigen::Vector2d WalkPlan::swingPath(double t) const
{
    const PhaseSpan& p = phaseAt(t);
    if (p.phase == GaitPhase::DoubleSupport)
        return {p.swingTo, 0.0};
    return pathAt(p, std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0));
}

Eigen::Vector2d WalkPlan::swingOffset(double t) const
{
    const std::optional<SwingPhase> s = swingPhaseAt(t);
    return s ? swingOffsetOf(s->step).at(s->phase).p : Eigen::Vector2d::Zero();
}

Eigen::Vector2d WalkPlan::swingFootAt(int step, double phase) const
{
    const PhaseSpan* p = singleSupport(step);
    if (!p)
        return Eigen::Vector2d::Zero();
    const double s = std::clamp(phase, 0.0, 1.0);
    const SwingOffset& offset = swingOffsetOf(step);
    return offset.empty() ? pathAt(*p, s) : Eigen::Vector2d(pathAt(*p, s) + offset.at(s).p);
}

std::optional<SwingKeyframe> WalkPlan::keyframeThrough(double t, const Eigen::Vector2d& point, bool everyStep) const
{
    const std::optional<SwingPhase> s = swingPhaseAt(t);
    if (!s)
        return std::nullopt;
    const Eigen::Vector2d offset = point - swingPath(t);
    return SwingKeyframe{.phase = s->phase,
                         .forward = offset.x(),
                         .up = offset.y(),
                         .step = everyStep ? SwingKeyframe::kEveryStep : s->step};
}

const SwingOffset& WalkPlan::swingOffsetOf(int step) const
{
    if (step < 1 || size_t(step) > m_offsetOf.size())
        return m_offsets.front();
    return m_offsets[size_t(m_offsetOf[size_t(step - 1)])];
}

double WalkPlan::footX(Side side, double t) const
{
    const PhaseSpan& p = phaseAt(t);
    return side == p.stance ? p.stanceX : swingFoot(t).x();
}

std::pair<double, double> WalkPlan::supportPolygon(double t) const
{
    const PhaseSpan& p = phaseAt(t);
    if (p.phase != GaitPhase::DoubleSupport)
        return {p.stanceX - m_in.heel, p.stanceX + m_in.toe};
    const double a = p.stanceX, b = p.swingTo;
    return {std::min(a, b) - m_in.heel, std::max(a, b) + m_in.toe};
}

}  // namespace gs
