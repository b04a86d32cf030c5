#include "io/gaitcheck.h"

#include "base/fielderror.h"
#include "base/units.h"
#include "gait/walkplan.h"
#include "kinematics/modelfactory.h"

#include <QStringList>

#include <cmath>

namespace gs {

namespace {

constexpr int kMaxReported = 8;  ///< problems listed before "and N more"
/// What "the same" means between a stored and a recomputed value: far below anything physical, far above the
/// last-bit drift of a degree/radian round trip through the forward kinematics.
constexpr double kTolerance = 1e-9;

bool same(double stored, double recomputed)
{
    return std::abs(stored - recomputed) <= kTolerance * (1.0 + std::abs(recomputed));
}
bool same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return same(a.x(), b.x()) && same(a.y(), b.y()); }
QString pair(const Eigen::Vector2d& v)
{
    return QStringLiteral("[%1, %2]").arg(formatValue(v.x()), formatValue(v.y()));
}

class Problems {
public:
    explicit Problems(QString file)
        : m_file(std::move(file))
    {
    }
    void add(const QString& path, const QString& value, const QString& reason)
    {
        if (int(m_lines.size()) < kMaxReported)
            m_lines << QStringLiteral("%1: %2 = %3: %4").arg(m_file, path, value, reason);
        ++m_count;
    }
    bool full() const { return m_count >= kMaxReported; }
    QString text() const
    {
        QStringList lines = m_lines;
        if (m_count > kMaxReported)
            lines << QStringLiteral("%1: and %2 more contradictions").arg(m_file).arg(m_count - kMaxReported);
        return lines.join(u'\n');
    }

private:
    QString m_file;
    QStringList m_lines;
    int m_count = 0;
};

QString frame(size_t i, const char* key) { return QStringLiteral("frames[%1].%2").arg(i).arg(QLatin1String(key)); }

void checkReport(const QualityReport& s, const QualityReport& r, Problems& p)
{
    const auto count = [&](const char* key, long long stored, long long recomputed) {
        if (stored != recomputed)
            p.add(QStringLiteral("quality.") + QLatin1String(key), QString::number(stored),
                  QStringLiteral("the frames give %1").arg(recomputed));
    };
    const auto value = [&](const char* key, double stored, double recomputed, double scale = 1.0) {
        if (!same(stored, recomputed))
            p.add(QStringLiteral("quality.") + QLatin1String(key), formatValue(stored / scale),
                  QStringLiteral("the frames give %1").arg(formatValue(recomputed / scale)));
    };
    count("frames", s.frames, r.frames);
    count("frames_not_converged", s.framesNotConverged, r.framesNotConverged);
    count("frames_unstable", s.framesUnstable, r.framesUnstable);
    count("frames_zmp_outside", s.framesZmpOutside, r.framesZmpOutside);
    count("frames_over_speed", s.framesOverSpeed, r.framesOverSpeed);
    count("evaluations", s.evaluations, r.evaluations);
    value("max_com_error_m", s.maxComError, r.maxComError);
    value("max_swing_error_m", s.maxSwingError, r.maxSwingError);
    value("min_com_margin_m", s.minComMargin, r.minComMargin);
    value("min_zmp_margin_m", s.minZmpMargin, r.minZmpMargin);
    value("max_joint_step_deg", s.maxJointStep, r.maxJointStep, kRadPerDeg);
    value("max_joint_speed_deg_s", s.maxJointSpeed, r.maxJointSpeed, kRadPerDeg);
    value("max_reroot_jump_m", s.maxRerootJump, r.maxRerootJump);
    for (size_t j = 0; j < r.limitHits.size(); ++j) {
        const int stored = j < s.limitHits.size() ? s.limitHits[j] : 0;
        if (stored != r.limitHits[j])
            p.add(QStringLiteral("quality.not_converged_at_limit[%1]").arg(j), QString::number(stored),
                  QStringLiteral("the frames give %1").arg(r.limitHits[j]));
    }
}

}  // namespace

long long gaitFrameCount(const RobotDescription& robot, const GaitParameters& parameters)
{
    const WalkPlan plan(planInputs(robot, parameters));
    return (long long)std::floor(plan.duration() * parameters.rate + 1e-9) + 1;
}

namespace {

/// What a stored frame is checked against: the joints' limits and the solver's tolerances.
struct FrameCheck {
    Eigen::VectorXd lower, upper;  ///< rad
    double tol = 0.0;              ///< m
    double angleTol = 0.0;         ///< rad
};

/// Stored frame `s` (index i) against `r`, the same frame recomputed from its time and angles.
void checkFrame(Problems& p, size_t i, const GaitFrame& s, const GaitFrame& r, const FrameCheck& c)
{
    for (int j = 0; j < s.angles.size(); ++j)
        if (!(s.angles[j] >= c.lower[j] - kTolerance && s.angles[j] <= c.upper[j] + kTolerance))
            p.add(QStringLiteral("frames[%1].angles_deg[%2]").arg(i).arg(j), formatConverted(s.angles[j] / kRadPerDeg),
                  QStringLiteral("outside the joint's limits [%1, %2] degrees")
                      .arg(formatConverted(c.lower[j] / kRadPerDeg), formatConverted(c.upper[j] / kRadPerDeg)));
    if (s.phase != r.phase || s.step != r.step || s.stance != r.stance || !same(s.stanceX, r.stanceX))
        p.add(frame(i, "phase"),
              QStringLiteral("%1, step %2, %3 stance at %4 m")
                  .arg(phaseName(s.phase))
                  .arg(s.step)
                  .arg(sideName(s.stance), formatValue(s.stanceX)),
              QStringLiteral("the walk plan has %1, step %2, %3 stance at %4 m at %5 s")
                  .arg(phaseName(r.phase))
                  .arg(r.step)
                  .arg(sideName(r.stance), formatValue(r.stanceX), formatValue(s.time)));
    const auto point = [&](const char* key, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* what) {
        if (!same(a, b))
            p.add(frame(i, key), pair(a), QStringLiteral("%1 %2").arg(QLatin1String(what), pair(b)));
    };
    point("com", s.com, r.com, "the angles put the COM at");
    point("swing", s.swing, r.swing, "the angles put the swing foot at");
    point("com_ref", s.comRef, r.comRef, "the walk plan has");
    point("swing_ref", s.swingRef, r.swingRef, "the walk plan has");
    const auto value = [&](const char* key, double a, double b) {
        if (!same(a, b))
            p.add(frame(i, key), formatValue(a), QStringLiteral("recomputed: %1").arg(formatValue(b)));
    };
    value("zmp_ref_x", s.zmpRef, r.zmpRef);
    value("zmp_x", s.zmp, r.zmp);
    value("support_x[0]", s.supportMin, r.supportMin);
    value("support_x[1]", s.supportMax, r.supportMax);
    value("com_margin_m", s.comMargin, r.comMargin);
    value("zmp_margin_m", s.zmpMargin, r.zmpMargin);
    value("ankle_torque_nm", s.ankleTorque, r.ankleTorque);
    // The solver's status against its own tolerance: the point errors recomputed, the angle error as stored.
    const double pointError = std::max((r.com - r.comRef).norm(), (r.swing - r.swingRef).norm());
    if (!same(s.residual, pointError))
        p.add(frame(i, "residual_m"), formatValue(s.residual),
              QStringLiteral("the angles are %1 m from the targets").arg(formatValue(pointError)));
    if (s.status == StopReason::Converged && pointError > c.tol * (1.0 + kTolerance))
        p.add(frame(i, "status"), QStringLiteral("\"converged\""),
              QStringLiteral("the angles are %1 m from the targets, more than the tolerance %2 m")
                  .arg(formatValue(pointError), formatValue(c.tol)));
    if (s.status == StopReason::Converged && !(s.angleResidual <= c.angleTol * (1.0 + kTolerance)))
        p.add(frame(i, "status"), QStringLiteral("\"converged\""),
              QStringLiteral("angle_residual_deg %1 is more than the angle tolerance %2 degrees")
                  .arg(formatConverted(s.angleResidual / kRadPerDeg), formatConverted(c.angleTol / kRadPerDeg)));
    if (s.angleResidual < 0.0 || s.residual < 0.0)
        p.add(frame(i, "residual_m"), formatValue(s.residual), QStringLiteral("a residual is never negative"));
}

/// The frame count against the parameters' walk, and frame i at i / rate (the last one at the plan's end).
void checkCountAndTimes(const Gait& g, Problems& p)
{
    const size_t n = g.frames.size();
    const long long expected = gaitFrameCount(g.robot, g.parameters);
    if (n > size_t(kMaxGaitFrames))
        p.add(QStringLiteral("frames"), QStringLiteral("[array of %1]").arg(n),
              QStringLiteral("a gait may have at most %1 frames").arg(kMaxGaitFrames));
    else if (g.cancelled ? (long long)n > expected : (long long)n != expected)
        p.add(QStringLiteral("frames"), QStringLiteral("[array of %1]").arg(n),
              QStringLiteral("the walk of these gait parameters has %1 frames%2")
                  .arg(expected)
                  .arg(g.cancelled ? QStringLiteral(" (a cancelled walk holds at most as many)") : QString()));
    if (!p.text().isEmpty())
        return;
    // Times: frame i at i / rate (the last one at the plan's end), so in order and evenly spaced.
    const WalkPlan plan(planInputs(g.robot, g.parameters));
    for (size_t i = 0; i < n && !p.full(); ++i) {
        const double t = std::min(double(i) / g.parameters.rate, plan.duration());
        if (!same(g.frames[i].time, t))
            p.add(frame(i, "time_s"), formatValue(g.frames[i].time),
                  QStringLiteral("frame %1 of a walk at %2 Hz is at %3 s (times rise by 1/rate from 0)")
                      .arg(i)
                      .arg(formatValue(g.parameters.rate), formatValue(t)));
    }
}

}  // namespace

QString checkGait(const Gait& g, const QString& fileLabel)
{
    Problems p(fileLabel);
    checkCountAndTimes(g, p);
    if (!p.text().isEmpty())
        return p.text();
    const size_t n = g.frames.size();

    // Everything derived, recomputed from the times and angles.
    std::vector<GaitFrame> again = g.frames;
    QualityReport report;
    evaluateFrames(g.robot, g.parameters, again, report);
    const auto model = makeModel(g.robot);
    const FrameCheck check{model->lowerLimits(), model->upperLimits(), g.parameters.ik.tolerance,
                           g.parameters.ik.angleTolerance};
    for (size_t i = 0; i < n && !p.full(); ++i)
        checkFrame(p, i, g.frames[i], again[i], check);
    if (!p.text().isEmpty())
        return p.text();
    checkReport(g.quality, report, p);
    return p.text();
}

}  // namespace gs
