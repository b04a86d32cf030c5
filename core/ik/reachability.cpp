#include "ik/reachability.h"

#include "base/units.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/chainmodel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kLimitSlack = 1e-9;  ///< rad: a joint this close to its range counts as inside it
constexpr double kMargin = 1e-12;     ///< of the length scale: rounding a proof must beat

bool fullTurn(double lo, double hi) { return hi - lo >= kTwoPi - 1e-12; }

/// `a` or a turn of it inside [lo, hi] (with the slack), clamped into it; false when no turn of it is inside.
bool angleIn(double a, double lo, double hi, double& shifted)
{
    if (fullTurn(lo, hi)) {
        shifted = wrapInto(a, lo, kTwoPi);
        return true;
    }
    const double x = lo + wrapInto(a - lo + kLimitSlack, 0.0, kTwoPi) - kLimitSlack;  // the first turn at or above lo
    if (x > hi + kLimitSlack)
        return false;
    shifted = std::clamp(x, lo, hi);
    return true;
}

/// |a e(0) + b e(x)|, written so that no subtraction loses the short span when a = b and x = pi.
double pairSpan(double a, double b, double x)
{
    const double c = std::cos(0.5 * x);
    return std::sqrt((a - b) * (a - b) + 4.0 * a * b * c * c);
}

/// The values in [lo, hi] closest to 0 and to pi (modulo a turn): where a pair is longest and shortest.
void pairExtremes(double lo, double hi, double& nearZero, double& nearPi)
{
    double s;
    if (angleIn(0.0, lo, hi, s))
        nearZero = 0.0;
    else
        nearZero = std::abs(wrapToPi(lo)) < std::abs(wrapToPi(hi)) ? lo : hi;
    if (angleIn(kPi, lo, hi, s))
        nearPi = kPi;
    else
        nearPi = std::abs(wrapToPi(lo - kPi)) < std::abs(wrapToPi(hi - kPi)) ? lo : hi;
}

/// The closest point to `t` on the arc c + r e(theta), theta in [from, from + span] (span >= 2 pi: a circle).
/// Returns the distance and sets theta.
double closestOnArc(const Eigen::Vector2d& c, double r, double from, double span, const Eigen::Vector2d& t,
                    double& theta)
{
    const Eigen::Vector2d d = t - c;
    const double alpha = d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : from;
    if (span >= kTwoPi - 1e-12) {
        theta = alpha;
        return std::abs(d.norm() - r);
    }
    const double offset = wrapInto(alpha - from, 0.0, kTwoPi);
    if (offset <= span) {
        theta = from + offset;
        return std::abs(d.norm() - r);
    }
    const auto at = [&](double th) { return (c + r * Eigen::Vector2d(std::cos(th), std::sin(th)) - t).norm(); };
    const double a = at(from), b = at(from + span);
    theta = a <= b ? from : from + span;
    return std::min(a, b);
}
}  // namespace

Reachability::Reachability(const KinematicModel& model, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
    : m_rings(size_t(model.pointNames().size()))
    , m_lo(lower)
    , m_hi(upper)
    , m_scale(model.lengthScale())
{
    if (const auto* chain = dynamic_cast<const ChainModel*>(&model))
        chainRings(*chain);
    else if (const auto* biped = dynamic_cast<const BipedModel*>(&model))
        bipedRings(*biped);
}

void Reachability::chainRings(const ChainModel& chain)
{
    // Rows: 0 base, 1..n joints (joint j at the start of link j), n + 1 tip, n + 2 COM (no ring). Row r sits at
    // the end of links 0..r-2, at a distance from the base set by the relative joints 1..r-2.
    m_chain = true;
    m_base = chain.description().base;
    for (const ChainLink& l : chain.description().links)
        m_lengths.push_back(l.length);
    const int n = int(m_lengths.size());
    // in[i][j], out[i][j]: the span from the start of link i to the end of link j, over the relative joints between.
    std::vector<std::vector<double>> in(size_t(n), std::vector<double>(size_t(n), 0.0)), out = in;
    for (int len = 1; len <= n; ++len)
        for (int i = 0; i + len - 1 < n; ++i) {
            const int j = i + len - 1;
            double lo = 0.0, hi = std::numeric_limits<double>::infinity();
            if (len == 1) {
                lo = hi = m_lengths[size_t(i)];
            } else if (len == 2) {  // exact: joint j turns link j against link i
                double nearZero, nearPi;
                pairExtremes(m_lo[j], m_hi[j], nearZero, nearPi);
                lo = pairSpan(m_lengths[size_t(i)], m_lengths[size_t(j)], nearPi);
                hi = pairSpan(m_lengths[size_t(i)], m_lengths[size_t(j)], nearZero);
            }
            for (int k = i; k < j; ++k) {  // two stretches, whatever the angle between them
                const double a0 = in[size_t(i)][size_t(k)], a1 = out[size_t(i)][size_t(k)];
                const double b0 = in[size_t(k + 1)][size_t(j)], b1 = out[size_t(k + 1)][size_t(j)];
                lo = std::max({lo, a0 - b1, b0 - a1});
                hi = std::min(hi, a1 + b1);
            }
            in[size_t(i)][size_t(j)] = std::max(0.0, lo);
            out[size_t(i)][size_t(j)] = hi;
        }
    m_straightReach.assign(m_rings.size(), -1.0);
    double straight = 0.0;
    bool straightAllowed = true;
    for (int r = 0; r <= n + 1; ++r) {
        Ring& ring = m_rings[size_t(r)];
        ring.known = true;
        ring.centre = m_base;
        ring.centreName = "the base";
        if (r >= 2) {
            ring.inner = in[0][size_t(r - 2)];
            ring.outer = out[0][size_t(r - 2)];
            straight += m_lengths[size_t(r - 2)];
            double s;
            if (r >= 3)
                straightAllowed = straightAllowed && angleIn(0.0, m_lo[r - 2], m_hi[r - 2], s);
            if (straightAllowed)
                m_straightReach[size_t(r)] = straight;
        }
    }
}

void Reachability::bipedRings(const BipedModel& biped)
{
    const BipedDescription& d = biped.description();
    const int st = biped.stance() == Side::Left ? 0 : 3, sw = 3 - st;
    const double ha = d.foot.ankleHeight, sh = d.shank.length, th = d.thigh.length;
    const Eigen::Vector2d foot = biped.stanceFoot(), ankle = foot + Eigen::Vector2d(0.0, ha);
    double z, p;
    pairExtremes(m_lo[st + 1], m_hi[st + 1], z, p);  // the stance knee turns the thigh against the shank
    const double hipIn = pairSpan(sh, th, p), hipOut = pairSpan(sh, th, z);
    pairExtremes(m_lo[sw + 1], m_hi[sw + 1], z, p);  // the swing knee, the shank against the thigh
    const double swingIn = pairSpan(th, sh, p), swingOut = pairSpan(th, sh, z);
    const auto set = [&](const QString& part, Eigen::Vector2d centre, double inner, double outer, const char* name) {
        const QString side = biped.stance() == Side::Left ? QStringLiteral("left") : QStringLiteral("right");
        const QString other = biped.stance() == Side::Left ? QStringLiteral("right") : QStringLiteral("left");
        const bool stancePart = part.startsWith(QLatin1String("stance_"));
        const bool swingPart = part.startsWith(QLatin1String("swing_"));
        QStringList names{part};
        if (stancePart)
            names << side + part.mid(6);
        if (swingPart)
            names << other + part.mid(5);
        for (const QString& n : names) {
            const int row = biped.pointIndex(n);
            if (row >= 0)
                m_rings[size_t(row)] = {true, centre, std::max(0.0, inner), outer, name};
        }
    };
    // The stance foot's points are fixed; the rest are rings around the stance ankle.
    set(QStringLiteral("stance_foot"), foot, 0.0, 0.0, "its fixed place");
    set(QStringLiteral("stance_ankle"), ankle, 0.0, 0.0, "its fixed place");
    set(QStringLiteral("stance_toe"), foot + Eigen::Vector2d(d.foot.toe, 0.0), 0.0, 0.0, "its fixed place");
    set(QStringLiteral("stance_heel"), foot - Eigen::Vector2d(d.foot.heel, 0.0), 0.0, 0.0, "its fixed place");
    set(QStringLiteral("stance_knee"), ankle, sh, sh, "the stance ankle");
    set(QStringLiteral("hip"), ankle, hipIn, hipOut, "the stance ankle");
    set(QStringLiteral("torso_top"), ankle, hipIn - d.torso.length, hipOut + d.torso.length, "the stance ankle");
    set(QStringLiteral("swing_knee"), ankle, hipIn - th, hipOut + th, "the stance ankle");
    const double ankleIn = std::max(hipIn - swingOut, swingIn - hipOut), ankleOut = hipOut + swingOut;
    set(QStringLiteral("swing_ankle"), ankle, ankleIn, ankleOut, "the stance ankle");
    const double toe = std::hypot(ha, d.foot.toe), heel = std::hypot(ha, d.foot.heel);
    set(QStringLiteral("swing_foot"), ankle, ankleIn - ha, ankleOut + ha, "the stance ankle");
    set(QStringLiteral("swing_toe"), ankle, ankleIn - toe, ankleOut + toe, "the stance ankle");
    set(QStringLiteral("swing_heel"), ankle, ankleIn - heel, ankleOut + heel, "the stance ankle");
}

double Reachability::exactChain(int row, const Eigen::Vector2d& target, double& q0, double& q1) const
{
    const double lo0 = m_lo[0], hi0 = m_hi[0];
    const double span0 = fullTurn(lo0, hi0) ? kTwoPi : hi0 - lo0;
    const double a = m_lengths[0];
    q1 = 0.0;
    if (row == 2) {  // one link: an arc around the base
        const double d = closestOnArc(m_base, a, lo0, span0, target, q0);
        angleIn(q0, lo0, hi0, q0);
        return d;
    }
    const double b = m_lengths[1], lo1 = m_lo[1], hi1 = m_hi[1];
    const bool full1 = fullTurn(lo1, hi1);
    const Eigen::Vector2d t = target - m_base;
    const double dist = t.norm();
    // Inside the set: a pose (one of the two elbow branches) inside the limits reaches it.
    const double c = (dist * dist - a * a - b * b) / (2.0 * a * b);
    if (std::abs(c) <= 1.0 + 1e-12) {
        const double x = std::acos(std::clamp(c, -1.0, 1.0));
        for (const double elbow : {x, -x}) {
            double e, s;
            if (!angleIn(elbow, lo1, hi1, e))
                continue;
            const double shoulder = std::atan2(t.y(), t.x()) - std::atan2(b * std::sin(e), a + b * std::cos(e));
            if (angleIn(shoulder, lo0, hi0, s)) {
                q0 = s;
                q1 = e;
                return 0.0;
            }
        }
    }
    // Outside it the closest point lies on its boundary: the image of the limits' edges or of the straight and
    // folded arms (where the Jacobian is singular). Every such curve is an arc.
    double best = std::numeric_limits<double>::infinity();
    const auto consider = [&](double d, double shoulder, double elbow) {
        if (d < best) {
            best = d;
            q0 = shoulder;
            q1 = elbow;
        }
    };
    double theta, e;
    for (const double fixed : {0.0, kPi}) {  // straight and folded: arcs around the base
        if (!angleIn(fixed, lo1, hi1, e))
            continue;
        const double r = a + b * std::cos(fixed);  // signed: a folded arm with b > a points backwards
        const double d = closestOnArc(m_base, std::abs(r), lo0 + (r < 0.0 ? kPi : 0.0), span0, target, theta);
        consider(d, theta - (r < 0.0 ? kPi : 0.0), e);
    }
    if (!full1)
        for (const double elbow : {lo1, hi1}) {  // the elbow on a limit: an arc around the base, turned by phi
            const double phi = std::atan2(b * std::sin(elbow), a + b * std::cos(elbow));
            const double d = closestOnArc(m_base, pairSpan(a, b, elbow), lo0 + phi, span0, target, theta);
            consider(d, theta - phi, elbow);
        }
    if (span0 < kTwoPi)
        for (const double shoulder : {lo0, hi0}) {  // the shoulder on a limit: an arc around the elbow
            const Eigen::Vector2d elbowAt = m_base + a * Eigen::Vector2d(std::cos(shoulder), std::sin(shoulder));
            const double d = closestOnArc(elbowAt, b, shoulder + lo1, full1 ? kTwoPi : hi1 - lo1, target, theta);
            consider(d, shoulder, theta - shoulder);
        }
    angleIn(q0, lo0, hi0, q0);
    angleIn(q1, lo1, hi1, q1);
    return best;
}

bool Reachability::straightPose(int row, const Eigen::Vector2d& target, Eigen::Ref<Eigen::VectorXd> pose) const
{
    // The arm stretched toward the target: every relative joint up to the point straight, the first toward it.
    const Eigen::Vector2d t = target - m_base;
    if (row < 2 || m_straightReach[size_t(row)] < 0.0 || !(t.squaredNorm() > 0.0))
        return false;
    for (int j = 0; j < pose.size(); ++j)
        pose[j] = std::clamp(0.0, m_lo[j], m_hi[j]);
    double s;
    if (!angleIn(std::atan2(t.y(), t.x()), m_lo[0], m_hi[0], s))
        return false;
    pose[0] = s;
    for (int j = 1; j <= row - 2; ++j)
        angleIn(0.0, m_lo[j], m_hi[j], pose[j]);
    return true;
}

bool Reachability::hasExact(const IkProblem& problem) const
{
    if (!m_chain)
        return false;
    for (const int row : problem.pointRows())
        if (row == 2 || row == 3)
            return true;
    return false;
}

Reachability::Verdict Reachability::quick(const IkProblem& problem) const { return judge(problem, false, nullptr); }

Reachability::Verdict Reachability::exact(const IkProblem& problem, Eigen::Ref<Eigen::VectorXd> pose) const
{
    return judge(problem, true, &pose);
}

Reachability::Verdict Reachability::judge(const IkProblem& problem, bool exactToo,
                                          Eigen::Ref<Eigen::VectorXd>* pose) const
{
    Verdict v;
    const IkGoal& goal = problem.goal();
    const std::vector<int>& rows = problem.pointRows();
    const bool single = rows.size() == 1 && goal.angles.empty();
    const double threshold = problem.tolerance() + kMargin * m_scale;
    for (size_t k = 0; k < rows.size(); ++k) {
        const Ring& ring = m_rings[size_t(rows[k])];
        if (!ring.known)
            continue;
        const Eigen::Vector2d& target = goal.points[k].target;
        const double d = (target - ring.centre).norm();
        double gap = 0.0, radius = 0.0;
        Kind kind = Kind::None;
        if (d > ring.outer) {
            gap = d - ring.outer;
            radius = ring.outer;
            kind = Kind::Beyond;
        } else if (d < ring.inner) {
            gap = ring.inner - d;
            radius = ring.inner;
            kind = Kind::Inside;
        }
        bool exactPose = false;
        if (exactToo && m_chain && (rows[k] == 2 || rows[k] == 3)) {
            double q0 = 0.0, q1 = 0.0;
            const double e = exactChain(rows[k], target, q0, q1);
            if (e > gap) {  // tighter than the ring (the first joint's range, or the pair's own limits)
                gap = e;
                kind = Kind::Exact;
            }
            if (single && pose && gap > threshold) {
                for (int j = 0; j < pose->size(); ++j)
                    (*pose)[j] = std::clamp(0.0, m_lo[j], m_hi[j]);
                (*pose)[0] = q0;
                if (rows[k] == 3)
                    (*pose)[1] = q1;
                exactPose = true;
            }
        } else if (exactToo && single && pose && kind == Kind::Beyond && m_chain &&
                   std::abs(m_straightReach[size_t(rows[k])] - ring.outer) <= 1e-12 * m_scale) {
            exactPose = straightPose(rows[k], target, *pose);
        }
        v.costBound += goal.points[k].weight * gap * gap;
        if (gap > threshold && gap > v.gap) {
            v.proven = true;
            v.goalPoint = int(k);
            v.kind = kind;
            v.gap = gap;
            v.distance = d;
            v.radius = radius;
            v.optimalPose = exactPose;
        }
    }
    return v;
}

QString Reachability::explain(const IkProblem& problem, const Verdict& v) const
{
    if (!v.proven)
        return QString();
    const int row = problem.pointRows()[size_t(v.goalPoint)];
    const Ring& ring = m_rings[size_t(row)];
    const QString point = problem.goal().points[size_t(v.goalPoint)].point;
    const auto m = [](double x) { return QString::number(x, 'g', 6); };
    switch (v.kind) {
    case Kind::Beyond:
        if (ring.outer == 0.0)
            return QStringLiteral("%1 does not move: the target is %2 m from its fixed place").arg(point, m(v.gap));
        return QStringLiteral("%1: the target is %2 m from %3, beyond the %4 m it can reach inside the joint limits: "
                              "at least %5 m short")
            .arg(point, m(v.distance), QLatin1String(ring.centreName), m(v.radius), m(v.gap));
    case Kind::Inside:
        return QStringLiteral("%1: the target is %2 m from %3, inside the %4 m it cannot come closer than inside the "
                              "joint limits: at least %5 m off")
            .arg(point, m(v.distance), QLatin1String(ring.centreName), m(v.radius), m(v.gap));
    case Kind::Exact:
        return QStringLiteral("%1: no pose inside the joint limits comes closer to the target than %2 m")
            .arg(point, m(v.gap));
    case Kind::None: break;
    }
    return QString();
}

}  // namespace gs
