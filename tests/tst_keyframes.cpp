// Swing keyframes: the offset spline against independently computed minimum-jerk splines, the swing path through
// every keyframe (the plan exactly, the solved walk within the IK tolerance), its end conditions and smoothness,
// the sole over the ground, every bad keyframe refused as data, and walks without keyframes bit for bit the walks
// of the build before keyframes.

#include "gait/gaitfields.h"
#include "gait/gaitgenerator.h"
#include "gait/swingoffset.h"
#include "io/projectfile.h"
#include "support/walkhash.h"

#include <QFile>
#include <QRegularExpression>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <numbers>

using namespace gs;

namespace {

Project keyframedProject()
{
    Project p = defaultProject();
    // Each lands on a frame (single supports start on the 10 ms grid and last 0.64 s).
    p.gait.keyframes = {{.phase = 0.5, .forward = 0.0, .up = 0.004, .step = SwingKeyframe::kEveryStep},
                        {.phase = 0.25, .forward = 0.01, .up = 0.002, .step = 2},
                        {.phase = 0.75, .forward = -0.005, .up = -0.003, .step = 3}};
    return p;
}

/// The swing path as the plan computed it before keyframes (core/gait/walkplan.cpp at 34404bf), written out again.
Eigen::Vector2d oldSwingFoot(const WalkPlan& plan, double t)
{
    const PhaseSpan& p = plan.phaseAt(t);
    if (p.phase == GaitPhase::DoubleSupport)
        return {p.swingTo, 0.0};
    const double s = std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0);
    const auto mj = [](double u) { return u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); };
    const double x = p.swingFrom + (p.swingTo - p.swingFrom) * mj(s);
    const double a = plan.inputs().apexPhase;
    const double y = plan.inputs().liftHeight * (s <= a ? mj(s / a) : mj((1.0 - s) / (1.0 - a)));
    return {x, y};
}

/// Velocity and acceleration of f at t seen from one side (side -1: before t, +1: after): central differences at
/// t + 2 side dt and t + 4 side dt, whose stencils stay on that side, extrapolated linearly to t (error O(dt^2)).
std::pair<Eigen::Vector2d, Eigen::Vector2d> sideLimits(const std::function<Eigen::Vector2d(double)>& f, double t,
                                                       double side, double dt = 2e-5)
{
    Eigen::Vector2d v[2], a[2];
    for (int k = 0; k < 2; ++k) {
        const double c = t + side * (2 + 2 * k) * dt;
        const Eigen::Vector2d x0 = f(c - dt), x1 = f(c), x2 = f(c + dt);
        v[k] = (x2 - x0) / (2 * dt);
        a[k] = (x2 - 2 * x1 + x0) / (dt * dt);
    }
    return {2 * v[0] - v[1], 2 * a[0] - a[1]};
}

QString text(const FieldErrors& errors) { return formatErrors(errors); }

}  // namespace

class TestKeyframes : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void oldProjectsReproduceTheirOldWalksBitForBit_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<int>("frames");
        QTest::addColumn<qlonglong>("evaluations");
        QTest::addColumn<quint64>("hash");
        QTest::addColumn<int>("frame");
        QTest::addColumn<QList<double>>("angles");
        // walkHash() of the walk and one frame's angles exactly (GCC 12.2 Release, x86-64). First recorded from the
        // build before keyframes (34404bf), which the keyframe code reproduced bit for bit; re-recorded when issue 9's
        // solver (a warm start refined alone first) took the walk from 14236 to 2146 evaluations: the same
        // poses to about 1e-12 rad, other last bits.
        QTest::addRow("built-in project (version 1)")
            << QString::fromLatin1(kDefaultProjectResource) << 465 << 2146LL << quint64(0x48d63752766118abull) << 150
            << QList<double>{0x1.f92e42c3740bap-2, -0x1.1494698e9b6a3p+0, 0x1.2c91c76351b65p-1,
                             0x1.7b16bbfc86d83p-1, -0x1.ed7e3fcf69541p-1, 0x1.c99e5dbf5073ap-3};
        QTest::addRow("tests/data/walk-v1.json")
            << QStringLiteral(GAITSWARM_TEST_DATA "/walk-v1.json") << 490 << 2211LL << quint64(0xaabfdd128f383ed9ull)
            << 200 << QList<double>{0x1.a153c02f2db83p-2, -0x1.0af8da049e173p+0, 0x1.4547e9495f1cap-1,
                                    0x1.5565a9d41650fp-1, -0x1.05edcbf828851p+0, 0x1.6cec03902fa56p-2};
    }
    void oldProjectsReproduceTheirOldWalksBitForBit()
    {
        QFETCH(QString, path);
        QFETCH(int, frames);
        QFETCH(qlonglong, evaluations);
        QFETCH(quint64, hash);
        QFETCH(int, frame);
        QFETCH(QList<double>, angles);
        const ProjectLoad l = loadProjectFile(path);
        QVERIFY2(l.project, qPrintable(l.error));
        QVERIFY(l.project->gait.keyframes.empty());
        const GaitOutcome o = generateGait(l.project->robot, l.project->gait);
        QVERIFY2(o.gait, qPrintable(o.error));
        QString now = QStringLiteral("now: %1 frames, %2 evaluations, hash 0x%3, frame %4:")
                          .arg(o.gait->frames.size())
                          .arg(o.gait->quality.evaluations)
                          .arg(test::walkHash(*o.gait), 16, 16, QChar(u'0'))
                          .arg(frame);
        for (int j = 0; j < 6; ++j) {
            char hex[40];
            std::snprintf(hex, sizeof hex, " %a", o.gait->frames[size_t(frame)].angles[j]);
            now += QLatin1StringView(hex);
        }
        qInfo("%s", qPrintable(now));  // what to record when a deliberate solver change moves the walk
        QCOMPARE(int(o.gait->frames.size()), frames);
        QCOMPARE(o.gait->quality.evaluations, evaluations);
        for (int j = 0; j < 6; ++j)
            QCOMPARE(o.gait->frames[size_t(frame)].angles[j], angles[j]);  // QCOMPARE of doubles: exact here
        QVERIFY2(test::walkHash(*o.gait) == hash,
                 qPrintable(QStringLiteral("hash 0x%1: some value differs in its last bits")
                                .arg(test::walkHash(*o.gait), 16, 16, QChar(u'0'))));
    }

    void withoutKeyframesThePlanIsTheOldFormula_data()
    {
        QTest::addColumn<double>("apex");
        QTest::addColumn<double>("lift");
        QTest::addColumn<double>("step");
        QTest::addRow("default") << 0.5 << 0.015 << 0.04;
        QTest::addRow("early apex, backward") << 0.2 << 0.03 << -0.03;
        QTest::addRow("no lift, in place") << 0.5 << 0.0 << 0.0;  // -0 and +0 must stay as they were
    }
    void withoutKeyframesThePlanIsTheOldFormula()
    {
        QFETCH(double, apex);
        QFETCH(double, lift);
        QFETCH(double, step);
        PlanInputs in;
        in.apexPhase = apex;
        in.liftHeight = lift;
        in.stepLength = step;
        const WalkPlan plan(in);
        for (int i = 0; i <= 5000; ++i) {
            const double t = plan.duration() * i / 5000;
            const Eigen::Vector2d a = plan.swingFoot(t), b = oldSwingFoot(plan, t);
            QVERIFY2(std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0, qPrintable(QString::number(t)));
            QCOMPARE(plan.swingPath(t), b);
            QCOMPARE(plan.swingOffset(t), Eigen::Vector2d(0, 0));
        }
    }

    void offsetIsTheMinimumJerkSpline()
    {
        // References: the piecewise quintic with d, d', d'' = 0 at both ends through the points that minimises the
        // jerk energy, solved exactly in rational arithmetic (sympy, minimising the energy over the knots' free
        // velocities and accelerations; the code solves the continuity of d''' and d'''' instead).
        const SwingOffset one({{.phase = 0.3, .forward = 1.0, .up = -2.0}});
        const std::pair<double, double> oneRef[] = {
            {0.15, 0.24914965986394558}, {0.3, 1.0}, {0.5, 1.3566327081529081}, {0.8, 0.26193671508123820}};
        for (const auto& [s, d] : oneRef) {
            QVERIFY2(std::abs(one.at(s).p.x() - d) < 1e-12, qPrintable(QString::number(one.at(s).p.x(), 'g', 17)));
            QVERIFY(std::abs(one.at(s).p.y() + 2 * d) < 1e-12);
        }
        const SwingOffset two({{.phase = 0.6, .up = -0.5}, {.phase = 0.25, .up = 1.0}});  // any order
        const std::pair<double, double> twoRef[] = {{0.125, 0.29070429637249376},
                                                    {0.25, 1.0},
                                                    {0.4, 0.82299004280628023},
                                                    {0.6, -0.5},
                                                    {0.9, -0.073567542675469087}};
        for (const auto& [s, d] : twoRef) {
            QVERIFY2(std::abs(two.at(s).p.y() - d) < 1e-12, qPrintable(QString::number(two.at(s).p.y(), 'g', 17)));
            QCOMPARE(two.at(s).p.x(), 0.0);
        }
        QCOMPARE(two.knots(), (std::vector<double>{0.0, 0.25, 0.6, 1.0}));
        // At a keyframe's own phase, its offset exactly; at the ends zero, with zero velocity and acceleration.
        QCOMPARE(two.at(0.25).p, Eigen::Vector2d(0.0, 1.0));
        QCOMPARE(two.at(0.6).p, Eigen::Vector2d(0.0, -0.5));
        for (double s : {0.0, 1.0}) {
            QVERIFY(two.at(s).p.norm() < 1e-15 && two.at(s).v.norm() < 1e-12 && two.at(s).a.norm() < 1e-9);
        }
        QVERIFY(SwingOffset().empty() && SwingOffset().at(0.4).p.isZero(0.0));
    }

    void thePlanPassesThroughEveryKeyframe()
    {
        const Project p = keyframedProject();
        const WalkPlan plan(planInputs(p.robot, p.gait));
        int checked = 0;
        for (int step = 1; step <= p.gait.steps; ++step)
            for (const SwingKeyframe& k : SwingOffset::ofStep(p.gait.keyframes, step)) {
                const double t = plan.timeAt(step, k.phase);
                // Exactly, evaluated at the keyframe's phase itself ...
                QCOMPARE(plan.swingOffsetOf(step).at(k.phase).p, Eigen::Vector2d(k.forward, k.up));
                const auto own = [&](double s) {
                    const double a = plan.inputs().apexPhase, h = plan.inputs().liftHeight;
                    const PhaseSpan& ph = *plan.singleSupport(step);
                    return Eigen::Vector2d(ph.swingFrom + (ph.swingTo - ph.swingFrom) * minimumJerk(s),
                                           h * (s <= a ? minimumJerk(s / a) : minimumJerk((1 - s) / (1 - a))));
                };
                QCOMPARE(plan.swingFootAt(step, k.phase),
                         Eigen::Vector2d(own(k.phase) + Eigen::Vector2d(k.forward, k.up)));
                // ... and to rounding at the keyframe's time.
                QVERIFY((plan.swingFoot(t) - own(k.phase) - Eigen::Vector2d(k.forward, k.up)).norm() < 1e-12);
                const auto at = plan.swingPhaseAt(t);
                QVERIFY(at && at->step == step && std::abs(at->phase - k.phase) < 1e-12);
                ++checked;
            }
        QCOMPARE(checked, 4 + 1 + 1);  // every step's, step 2's own, step 3's own
        // A step without keyframes of its own and none for every step keeps the plan's path.
        Project q = p;
        q.gait.keyframes.erase(q.gait.keyframes.begin());
        const WalkPlan onlyOwn(planInputs(q.robot, q.gait));
        const PhaseSpan& first = *onlyOwn.singleSupport(1);
        for (int i = 0; i <= 100; ++i) {
            const double t = first.t0 + (first.t1 - first.t0) * i / 100;
            QCOMPARE(onlyOwn.swingFoot(t), oldSwingFoot(onlyOwn, t));
        }
    }

    void endConditionsAndSmoothness()
    {
        const Project p = keyframedProject();
        const WalkPlan plan(planInputs(p.robot, p.gait));
        const double dt = 1e-4;
        {
            // The estimator below sees a jump where there is one: the COM reference's acceleration at the end of a
            // single support (docs/project-file.md: it jumps at phase boundaries).
            const auto com = [&](double x) { return Eigen::Vector2d(plan.comX(x).x, 0.0); };
            const double t = plan.singleSupport(2)->t1;
            const double jump = (sideLimits(com, t, -1.0).second - sideLimits(com, t, 1.0).second).norm();
            QVERIFY2(jump > 0.05, qPrintable(QString::number(jump)));
        }
        for (int step = 1; step <= p.gait.steps; ++step) {
            const PhaseSpan& ph = *plan.singleSupport(step);
            // Lift-off and touch-down on the footprints, at rest: one-sided differences inside the swing, and the
            // double support on the other side standing still.
            QCOMPARE(plan.swingFoot(ph.t0), Eigen::Vector2d(ph.swingFrom, 0.0));
            QVERIFY((plan.swingFootAt(step, 1.0) - Eigen::Vector2d(ph.swingTo, 0.0)).norm() < 1e-15);
            for (const auto& [t, sign] : {std::pair{ph.t0, 1.0}, std::pair{ph.t1, -1.0}}) {
                const Eigen::Vector2d x0 = plan.swingFootAt(step, sign > 0 ? 0.0 : 1.0);
                const Eigen::Vector2d x1 = plan.swingFoot(t + sign * dt), x2 = plan.swingFoot(t + sign * 2 * dt);
                const Eigen::Vector2d v = (x1 - x0) / dt, a = (x2 - 2 * x1 + x0) / (dt * dt);
                // A rest start gives v ~ jerk dt^2 / 6 and a ~ jerk dt: a non-zero acceleration A would show as A/2
                // and A; a velocity V as V.
                QVERIFY2(
                    v.norm() < 1e-5 && a.norm() < 0.05,
                    qPrintable(
                        QStringLiteral("step %1 at %2 s: v %3, a %4").arg(step).arg(t).arg(v.norm()).arg(a.norm())));
                const SwingOffset::State st = plan.swingOffsetOf(step).at(sign > 0 ? 0.0 : 1.0);
                QVERIFY(st.v.norm() < 1e-12 && st.a.norm() < 1e-9);
            }
            // Velocity and acceleration continuous across each keyframe: each extrapolated to the keyframe's time
            // from differences on one side only (error O(dt^2)), the two sides agree.
            for (const double knot : plan.swingOffsetOf(step).knots()) {
                if (knot <= 0.0 || knot >= 1.0)
                    continue;
                const double t = plan.timeAt(step, knot);
                const auto foot = [&](double x) { return plan.swingFoot(x); };
                const auto [vl, al] = sideLimits(foot, t, -1.0);
                const auto [vr, ar] = sideLimits(foot, t, 1.0);
                QVERIFY2((vl - vr).norm() < 1e-7 && (al - ar).norm() < 1e-3,
                         qPrintable(QStringLiteral("step %1, phase %2: v %3 vs %4, a %5 vs %6")
                                        .arg(step)
                                        .arg(knot)
                                        .arg(vl.y())
                                        .arg(vr.y())
                                        .arg(al.y())
                                        .arg(ar.y())));
                // The offset's own derivatives meet exactly there (C2 by construction), and the jerk too (the
                // minimum-jerk spline is C4): the acceleration's slope from each side.
                const SwingOffset& o = plan.swingOffsetOf(step);
                const double h = 1e-6;
                QVERIFY((o.at(knot - 1e-12).v - o.at(knot).v).norm() < 1e-9);
                QVERIFY((o.at(knot - 1e-12).a - o.at(knot).a).norm() < 1e-6);
                const Eigen::Vector2d jl = (o.at(knot).a - o.at(knot - h).a) / h,
                                      jr = (o.at(knot + h).a - o.at(knot).a) / h;
                QVERIFY2((jl - jr).norm() < 1e-3 * std::max(1.0, jl.norm()),
                         qPrintable(QStringLiteral("jerk %1 vs %2").arg(jl.y()).arg(jr.y())));
            }
        }
    }

    void theSoleStaysOverTheGround()
    {
        // Accepted keyframes keep the plan's sole over the ground, sampled densely.
        Project p = keyframedProject();
        p.gait.keyframes.push_back({.phase = 0.15, .forward = 0.0, .up = -0.001, .step = 4});
        QVERIFY2(p.gait.validate().empty(), qPrintable(text(p.gait.validate())));
        const WalkPlan plan(planInputs(p.robot, p.gait));
        for (int step = 1; step <= p.gait.steps; ++step) {
            for (int i = 0; i <= 20000; ++i) {
                const double s = i / 20000.0, y = plan.swingFootAt(step, s).y();
                QVERIFY2(y >= -SwingKeyframe::kGroundTolerance,
                         qPrintable(QStringLiteral("step %1, s %2: %3").arg(step).arg(s).arg(y)));
            }
            const SwingOffset::Lowest exact = plan.swingOffsetOf(step).lowestSole(p.gait.liftHeight, p.gait.apexPhase);
            QVERIFY(exact.y >= -SwingKeyframe::kGroundTolerance && exact.y <= 1e-15);  // the ends touch the ground
        }
        // The edge: lower that keyframe until validation refuses it. The last value accepted brushes the ground
        // (the sole, sampled every 5e-6 of the phase, comes within 1e-7 m of it and not below); a micrometre lower
        // is refused and dips under it in the samples too. (There the sole starts its lift-off going down: its
        // height's third derivative at lift-off changes sign, and the dip grows as the fourth power of the excess.)
        const auto lowestSampled = [&](double up) {
            Project q = p;
            q.gait.keyframes.back().up = up;
            const WalkPlan w(planInputs(q.robot, q.gait));
            double low = 1.0;
            for (int i = 1; i < 200000; ++i)
                low = std::min(low, w.swingFootAt(4, i / 200000.0).y());
            return low;
        };
        const auto accepted = [&](double up) {
            Project q = p;
            q.gait.keyframes.back().up = up;
            return q.gait.validate().empty();
        };
        double ok = -0.001, bad = -0.002;
        QVERIFY(accepted(ok) && !accepted(bad));
        for (int i = 0; i < 40; ++i)
            (accepted(0.5 * (ok + bad)) ? ok : bad) = 0.5 * (ok + bad);
        const double edge = lowestSampled(ok), under = lowestSampled(ok - 1e-6);
        QVERIFY(!accepted(ok - 1e-6));
        QVERIFY2(edge >= -SwingKeyframe::kGroundTolerance - 1e-15 && edge < 1e-7,  // at the tolerance, to rounding
                 qPrintable(QStringLiteral("up %1: %2").arg(ok, 0, 'g', 12).arg(edge)));
        QVERIFY2(under < -SwingKeyframe::kGroundTolerance,
                 qPrintable(QStringLiteral("up %1: %2").arg(ok - 1e-6, 0, 'g', 12).arg(under)));
        QVERIFY(lowestSampled(ok - 1e-4) < -1e-9);

        // An interior dip: a keyframe under the ground (the path is 0.01413 m high at 0.4) lowers the sole to a
        // minimum near it, found exactly.
        const SwingOffset dip({{.phase = 0.4, .up = -0.016}});
        const SwingOffset::Lowest low = dip.lowestSole(0.015, 0.5);
        double sampled = 1.0;
        for (int i = 0; i <= 200000; ++i) {
            const double s = i / 200000.0;
            const double y = 0.015 * (s <= 0.5 ? minimumJerk(s / 0.5) : minimumJerk((1 - s) / 0.5)) + dip.at(s).p.y();
            sampled = std::min(sampled, y);
        }
        QVERIFY2(low.y < -1e-4 && std::abs(low.y - sampled) < 1e-10 && std::abs(low.phase - 0.4) < 0.1,
                 qPrintable(QStringLiteral("%1 vs %2").arg(low.y, 0, 'g', 12).arg(sampled, 0, 'g', 12)));
    }

    void theSolvedWalkPassesThroughEveryKeyframe()
    {
        const Project p = keyframedProject();
        const GaitOutcome o = generateGait(p.robot, p.gait);
        QVERIFY2(o.gait, qPrintable(o.error));
        const Gait& g = *o.gait;
        QVERIFY(g.quality.ok());
        const WalkPlan plan(planInputs(p.robot, p.gait));
        const double tol = p.gait.ik.tolerance;
        int hits = 0;
        for (int step = 1; step <= p.gait.steps; ++step)
            for (const SwingKeyframe& k : SwingOffset::ofStep(p.gait.keyframes, step)) {
                const double t = plan.timeAt(step, k.phase);
                const auto f = std::find_if(g.frames.begin(), g.frames.end(),
                                            [&](const GaitFrame& x) { return std::abs(x.time - t) < 1e-9; });
                QVERIFY2(f != g.frames.end(), qPrintable(QString::number(t)));
                QCOMPARE(f->status, StopReason::Converged);
                const double miss = (f->swing - plan.swingFootAt(step, k.phase)).norm();
                QVERIFY2(miss <= tol + 1e-12, qPrintable(QStringLiteral("step %1: %2 m").arg(step).arg(miss)));
                ++hits;
            }
        QCOMPARE(hits, 6);
        for (const GaitFrame& f : g.frames) {
            QCOMPARE(f.swingRef, plan.swingFoot(f.time));
            QVERIFY(f.swing.y() >= -tol);
        }
        // The swing references move only inside single supports, and there by the plan's offsets.
        const WalkPlan plain(planInputs(p.robot, defaultProject().gait));
        int moved = 0;
        for (const GaitFrame& f : g.frames) {
            const Eigen::Vector2d shift = f.swingRef - plain.swingFoot(f.time);
            if (f.phase == GaitPhase::DoubleSupport)
                QCOMPARE(shift, Eigen::Vector2d(0, 0));
            else
                QVERIFY((shift - plan.swingOffset(f.time)).norm() < 1e-15);
            moved += shift.norm() > 1e-4;
        }
        QVERIFY(moved > 100);
        // The continuity of the solved walk survives the keyframes.
        QVERIFY2(g.quality.maxJointStep <= 3.0 * std::numbers::pi / 180,
                 qPrintable(QString::number(g.quality.maxJointStep * 180 / std::numbers::pi)));
    }

    void aDragAtAFrameBecomesAKeyframeTheWalkPassesThrough()
    {
        // What the designer does when the swing foot is dropped at a mid-swing frame: a keyframe through the drop
        // point at that frame's time, replacing one already at that phase.
        Project p = defaultProject();
        const WalkPlan before(planInputs(p.robot, p.gait));
        const double t = 2.0;  // frame 200: step 2's single support (1.6 .. 2.24 s), phase 0.625
        QVERIFY(!before.keyframeThrough(1.5, {0.0, 0.0}));  // double support: no swing to shape
        const Eigen::Vector2d drop = before.swingFoot(t) + Eigen::Vector2d(0.006, 0.003);
        const std::optional<SwingKeyframe> k = before.keyframeThrough(t, drop);
        QVERIFY(k);
        QCOMPARE(k->step, 2);
        QVERIFY(std::abs(k->phase - 0.625) < 1e-12);
        QVERIFY(std::abs(k->forward - 0.006) < 1e-15 && std::abs(k->up - 0.003) < 1e-15);
        QCOMPARE(findKeyframe(p.gait.keyframes, k->step, k->phase), -1);
        p.gait.keyframes.push_back(*k);
        QCOMPARE(findKeyframe(p.gait.keyframes, 2, k->phase + 0.015), 0);
        QCOMPARE(findKeyframe(p.gait.keyframes, 2, k->phase + 0.025), -1);
        QCOMPARE(findKeyframe(p.gait.keyframes, SwingKeyframe::kEveryStep, k->phase), -1);
        QVERIFY2(p.gait.validate().empty(), qPrintable(text(p.gait.validate())));
        const WalkPlan after(planInputs(p.robot, p.gait));
        QVERIFY((after.swingFoot(t) - drop).norm() < 1e-15);
        const GaitOutcome o = generateGait(p.robot, p.gait);
        QVERIFY2(o.gait && o.gait->quality.ok(), qPrintable(o.error));
        const GaitFrame& f = o.gait->frames[200];
        QCOMPARE(f.time, t);
        QVERIFY((f.swing - drop).norm() <= p.gait.ik.tolerance);
        // Dragged again at the same frame: the same keyframe changes, and the walk passes through the new point.
        const Eigen::Vector2d again = drop + Eigen::Vector2d(0.0, 0.002);
        const int i = findKeyframe(p.gait.keyframes, 2, before.swingPhaseAt(t)->phase);
        QCOMPARE(i, 0);
        p.gait.keyframes[size_t(i)] = *before.keyframeThrough(t, again);
        QVERIFY((WalkPlan(planInputs(p.robot, p.gait)).swingFoot(t) - again).norm() < 1e-15);
    }

    void badKeyframesAreRefusedWithPathValueAndReason_data()
    {
        QTest::addColumn<std::vector<SwingKeyframe>>("keyframes");
        QTest::addColumn<QString>("expected");
        using K = SwingKeyframe;
        QTest::addRow("phase at lift-off")
            << std::vector<K>{{.phase = 0.0}} << "gait.keyframes[0].phase = 0: must lie in [0.05, 0.95]";
        QTest::addRow("phase too near touch-down") << std::vector<K>{{.phase = 0.5}, {.phase = 0.97}}
                                                   << "gait.keyframes[1].phase = 0.97: must lie in [0.05, 0.95]";
        QTest::addRow("phase NaN") << std::vector<K>{{.phase = std::nan("")}}
                                   << "gait.keyframes[0].phase = nan: must be a number";
        QTest::addRow("forward too far") << std::vector<K>{{.phase = 0.5, .forward = 0.25}}
                                         << "gait.keyframes[0].forward_m = 0.25: must lie in [-0.2, 0.2] m";
        QTest::addRow("up too far") << std::vector<K>{{.phase = 0.5, .up = 0.3}}
                                    << "gait.keyframes[0].up_m = 0.3: must lie in [-0.2, 0.2] m";
        QTest::addRow("negative step") << std::vector<K>{{.phase = 0.5, .step = -1}}
                                       << "gait.keyframes[0].step = -1: must be >= 0";
        QTest::addRow("step past the walk")
            << std::vector<K>{{.phase = 0.5, .step = 5}}
            << "gait.keyframes[0].step = 5: must lie in [0, 4]: the walk has 4 steps (0 shapes every step)";
        QTest::addRow("same phase, same step")
            << std::vector<K>{{.phase = 0.5, .step = 2}, {.phase = 0.3, .step = 2}, {.phase = 0.51, .step = 2}}
            << "gait.keyframes[2].phase = 0.51: within 0.02 of gait.keyframes[0] (phase 0.5), and both shape step 2: "
               "two waypoints of one step need distinct phases";
        QTest::addRow("same phase as every step's")
            << std::vector<K>{{.phase = 0.4, .step = 3}, {.phase = 0.4, .step = 0}}
            << "gait.keyframes[1].phase = 0.4: within 0.02 of gait.keyframes[0] (phase 0.4), and both shape step 3";
        QTest::addRow("two for every step at one phase")
            << std::vector<K>{{.phase = 0.3}, {.phase = 0.6}, {.phase = 0.59}}
            << "gait.keyframes[2].phase = 0.59: within 0.02 of gait.keyframes[1] (phase 0.6), and both shape every "
               "step: two waypoints of one step need distinct phases";
        QTest::addRow("under the ground") << std::vector<K>{{.phase = 0.2, .up = -0.006, .step = 3}}
                                          << "gait.keyframes[0].up_m = -0.006: puts the swing sole 0.00";
        QTest::addRow("under the ground on two steps, named once")
            << std::vector<K>{{.phase = 0.5, .up = -0.016}, {.phase = 0.8, .up = 0.001, .step = 2}}
            << "gait.keyframes[0].up_m = -0.016: puts the swing sole";
        QTest::addRow("under the ground between two keyframes")
            << std::vector<K>{{.phase = 0.3, .up = 0.02}, {.phase = 0.7, .up = -0.02, .step = 2}}
            << "gait.keyframes[1].up_m = -0.02: puts the swing sole";
    }
    void badKeyframesAreRefusedWithPathValueAndReason()
    {
        QFETCH(std::vector<SwingKeyframe>, keyframes);
        QFETCH(QString, expected);
        Project p = defaultProject();
        p.gait.keyframes = keyframes;
        const FieldErrors e = p.gait.validate();
        QCOMPARE(e.size(), size_t(1));
        QVERIFY2(formatError(e.front()).startsWith(expected), qPrintable(formatError(e.front())));
        const GaitOutcome o = generateGait(p.robot, p.gait);
        QVERIFY(!o.gait);
        QCOMPARE(o.errors, e);
    }

    void theDocsTableIsTheFieldTable()
    {
        // docs/project-file.md's keyframe table, row by row, from swingKeyframeFields(): key, type, unit, default
        // ("required" for phase), range (the docs may add the rule after it) and meaning.
        QFile f(QStringLiteral(GAITSWARM_TEST_DATA "/../../docs/project-file.md"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString docs = QString::fromUtf8(f.readAll());
        const qsizetype a = docs.indexOf(QLatin1String("<!-- keyframe-fields")),
                        b = docs.indexOf(QLatin1String("<!-- /keyframe-fields -->"));
        QVERIFY(a > 0 && b > a);
        const QStringList rows = docs.mid(a, b - a).split(u'\n').filter(QRegularExpression(QStringLiteral("^\\| `")));
        QCOMPARE(rows.size(), qsizetype(swingKeyframeFields().size()));
        int i = 0;
        for (const Field<SwingKeyframe>& field : swingKeyframeFields()) {
            const FieldInfo& info = field.info;
            const QString key = QLatin1String(info.key);
            const QString head =
                QStringLiteral("| `%1` | %2 | %3 | %4 | %5")
                    .arg(key, info.type == FieldType::Integer ? QStringLiteral("integer") : QStringLiteral("number"),
                         QLatin1String(info.unit),
                         key == QLatin1String("phase") ? QStringLiteral("required")
                                                       : info.valueText(field.fileValue(SwingKeyframe{})),
                         info.rangeText());
            const QString& row = rows[i++];
            QVERIFY2(row.startsWith(head) &&
                         row.endsWith(QStringLiteral("| %1 |").arg(QLatin1String(info.description))),
                     qPrintable(row + u'\n' + head));
        }
    }

    void groundRefusalSaysWhereAndHowDeep()
    {
        Project p = defaultProject();
        p.gait.keyframes = {{.phase = 0.2, .up = -0.006, .step = 3}};
        const FieldErrors e = p.gait.validate();
        QCOMPARE(e.size(), size_t(1));
        // The plan's height at 0.2 is 0.015 mj(0.4) = 0.004752 m; the keyframe takes it 0.001248 m under, and the
        // spline's lowest point is a little lower and a little later.
        QVERIFY2(e[0].reason.contains(QLatin1String("of step 3")), qPrintable(e[0].reason));
        const SwingOffset::Lowest low = SwingOffset(p.gait.keyframes).lowestSole(0.015, 0.5);
        QVERIFY(low.y < -0.001248 && low.y > -0.004 && low.phase > 0.15 && low.phase < 0.3);
        QVERIFY2(e[0].reason.contains(QString::number(-low.y, 'g', 3)), qPrintable(e[0].reason));
    }
};

QTEST_GUILESS_MAIN(TestKeyframes)
#include "tst_keyframes.moc"
