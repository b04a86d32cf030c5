// The tuner (core/tune): a synthetic objective with a known optimum is found, the result does not depend on the
// number of threads, every constraint reported as met holds when the tuned walk is generated and simulated again
// independently of the tuner's numbers, and cancel and the time budget end early with the best so far.

#include "gait/gaitgenerator.h"
#include "io/projectfile.h"
#include "jobs/tunejobs.h"
#include "kinematics/modelfactory.h"
#include "sim/servomodel.h"
#include "sim/simulator.h"
#include "tune/tuner.h"
#include "tune/tunereport.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace gs;

namespace {

/// A bowl over step_length and period with its minimum at (0.05 m, 0.5 s) and fitness 0, feasible everywhere
/// (score: the negative squared distance, maximised), so the optimum is known exactly.
CandidateEvaluation bowl(const RobotDescription&, const GaitParameters& g, const TuneSettings&, std::stop_token)
{
    CandidateEvaluation e;
    e.generated = true;
    const double d = std::pow((g.stepLength - 0.05) / 0.1, 2) + std::pow((g.period - 0.5) / 1.0, 2);
    e.score = -d;
    e.fitness = d;
    e.feasible = true;
    return e;
}

TuneSettings bowlSettings()
{
    TuneSettings s;
    s.parameters = {{QStringLiteral("gait.step_length"), 0.0, 0.1}, {QStringLiteral("gait.period"), 0.3, 1.0}};
    s.evaluations = 400;
    s.seed = 7;
    return s;
}

/// A small real tuning problem: a short walk in the plain world, a few candidates.
TuneSettings smallReal(int threads)
{
    TuneSettings s;
    s.steps = 2;
    s.robustness.worlds = 1;
    s.evaluations = 13;
    s.particles = 6;
    s.threads = threads;
    s.seed = 3;
    s.parameters = {{QStringLiteral("gait.step_length"), 0.03, 0.06}, {QStringLiteral("gait.period"), 0.5, 0.9}};
    return s;
}

}  // namespace

class TuneTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void knownOptimumIsFound()
    {
        const Project pr = defaultProject();
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, bowlSettings(), {}, bowl);
        QVERIFY2(o.result, qPrintable(o.error));
        const TuneResult& r = *o.result;
        QVERIFY(r.ok());
        QCOMPARE(r.after.size(), size_t(2));
        QVERIFY2(std::abs(r.after[0] - 0.05) < 1e-3, qPrintable(QString::number(r.after[0])));
        QVERIFY2(std::abs(r.after[1] - 0.5) < 1e-2, qPrintable(QString::number(r.after[1])));
        QCOMPARE(r.tunedGait.steps, 8);  // the run's steps, not the project's 4
        QVERIFY(r.evaluations <= 400);
        QVERIFY(r.evaluations > 300);
        // The history is the best so far: never worse, from the start's to the end's.
        for (size_t i = 1; i < r.history.size(); ++i)
            QVERIFY(r.history[i].fitness <= r.history[i - 1].fitness);
        QCOMPARE(r.history.back().fitness, r.best.fitness);
    }

    void theTunedWalkIsInsideTheBoundsAsked_data()
    {
        QTest::addColumn<int>("evaluations");
        QTest::addRow("a swarm") << 60;
        QTest::addRow("no swarm: the walk moved into the bounds") << 2;
    }
    void theTunedWalkIsInsideTheBoundsAsked()
    {
        // A bowl whose minimum is the project's own walk (step 0.04 m, period 0.8 s), and a --vary range that leaves
        // its step length out: the project's walk is judged for the report, but the tuned walk is the best inside
        // the range (its edge, 0.05 m), not the project handed back outside it.
        QFETCH(int, evaluations);
        const Project pr = defaultProject();
        const auto atTheProject = [](const RobotDescription&, const GaitParameters& g, const TuneSettings&,
                                     std::stop_token) {
            CandidateEvaluation e;
            e.generated = e.feasible = true;
            e.fitness = std::pow((g.stepLength - 0.04) / 0.1, 2) + std::pow(g.period - 0.8, 2);
            e.score = -e.fitness;
            return e;
        };
        TuneSettings s;
        s.parameters = {{QStringLiteral("gait.step_length"), 0.05, 0.08}, {QStringLiteral("gait.period"), 0.5, 1.0}};
        s.evaluations = evaluations;
        s.seed = 5;
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, s, {}, atTheProject);
        QVERIFY2(o.result, qPrintable(o.error));
        const TuneResult& r = *o.result;
        QCOMPARE(r.before[0], 0.04);
        QCOMPARE(r.baseline.fitness, 0.0);  // the project's walk, judged: the best of all, but outside
        for (size_t d = 0; d < r.after.size(); ++d)
            QVERIFY2(r.after[d] >= s.parameters[d].lo && r.after[d] <= s.parameters[d].hi,
                     qPrintable(QStringLiteral("%1 = %2").arg(s.parameters[d].path).arg(r.after[d])));
        QVERIFY2(std::abs(r.after[0] - 0.05) < 2e-3, qPrintable(QString::number(r.after[0])));
        QCOMPARE(r.tunedGait.stepLength, r.after[0]);
        QVERIFY(r.evaluations <= evaluations);
    }

    void theDesignersLaneShowsTheWalkItTuned()
    {
        // TuneJobs (the designer's lane) draws each new best walk: the last one drawn is the tuned walk's gait.
        const Project pr = defaultProject();
        TuneJobs jobs;
        QSignalSpy walks(&jobs, &TuneJobs::bestWalk);
        QSignalSpy done(&jobs, &TuneJobs::finished);
        jobs.start(Revision{}, pr.robot, pr.gait, smallReal(2));
        QVERIFY(done.wait(120000));
        const auto o = done.at(0).at(1).value<TuneOutcome>();
        QVERIFY2(o.result, qPrintable(o.error));
        QVERIFY(!walks.isEmpty());
        QCOMPARE(walks.first().at(1).value<Gait>().parameters, o.result->startGait);  // the walk it starts from
        QCOMPARE(walks.last().at(1).value<Gait>().parameters, o.result->tunedGait);
    }

    void sameResultOnOneAndTwoThreads()
    {
        const Project pr = defaultProject();
        TuneSettings one = bowlSettings(), two = bowlSettings();
        one.threads = 1;
        two.threads = 2;
        const TuneOutcome a = tuneWalk(pr.robot, pr.gait, one, {}, bowl);
        const TuneOutcome b = tuneWalk(pr.robot, pr.gait, two, {}, bowl);
        QVERIFY(a.result && b.result);
        QCOMPARE(a.result->after, b.result->after);
        QCOMPARE(a.result->threads, 1);
        QCOMPARE(b.result->threads, 2);
        // And the real thing: generated walks simulated in physics, bit for bit.
        const TuneOutcome c = tuneWalk(pr.robot, pr.gait, smallReal(1));
        const TuneOutcome d = tuneWalk(pr.robot, pr.gait, smallReal(2));
        QVERIFY2(c.result && d.result, qPrintable(c.error + d.error));
        QCOMPARE(c.result->after, d.result->after);
        QVERIFY(c.result->best.sameResult(d.result->best));
        QCOMPARE(c.result->evaluations, d.result->evaluations);
    }

    /// Every constraint the tuner reports as met is checked again here: the tuned gait generated anew and simulated
    /// in each world, built from the settings by this test, with the limits applied to the simulator's own report.
    void metConstraintsHoldWhenSimulatedAgain()
    {
        const Project pr = defaultProject();
        TuneSettings s = smallReal(2);
        s.robustness.worlds = 2;
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, s);
        QVERIFY2(o.result, qPrintable(o.error));
        const TuneResult& r = *o.result;
        QVERIFY(r.ok());
        const GaitOutcome g = generateGait(pr.robot, r.tunedGait);
        QVERIFY(g.gait);
        QCOMPARE(g.gait->quality.framesNotConverged, 0);
        QVERIFY(g.gait->quality.minZmpMargin >= s.limits.zmpMargin);
        const std::vector<ServoSpec> specs = servoSpecs(pr.robot, SimSettings().servo);
        for (size_t i = 1; i < g.gait->frames.size(); ++i) {
            const GaitFrame &a = g.gait->frames[i - 1], &b = g.gait->frames[i];
            for (int j = 0; j < 6; ++j)
                QVERIFY(std::abs(b.angles[j] - a.angles[j]) / (b.time - a.time) <=
                        s.limits.speedShare * specs[size_t(j)].maxSpeed);
        }
        // World 1: friction x0.6, masses x1.1, stall torque x0.8; world 2: friction x1.4, masses x0.9.
        const struct {
            double friction, mass, stall;
        } worlds[] = {{0.6, 1.1, 0.8}, {1.4, 0.9, 1.0}};
        for (const auto& w : worlds) {
            Gait walk = *g.gait;
            walk.robot.biped.torso.mass *= w.mass;
            walk.robot.biped.thigh.mass *= w.mass;
            walk.robot.biped.shank.mass *= w.mass;
            walk.robot.biped.foot.mass *= w.mass;
            for (PointMass& m : walk.robot.biped.pointMasses)
                m.mass *= w.mass;
            SimSettings sim;
            sim.friction = 0.8 * w.friction;
            for (size_t j = 0; j < 6; ++j)
                sim.servo.stallTorqueOverride[j] = specs[j].stallTorque * w.stall;
            const SimOutcome so = simulateGait(walk, sim);
            QVERIFY(so.result);
            const SimReport& rep = so.result->report;
            QVERIFY(!rep.fell);
            QVERIFY(rep.maxSlip <= s.limits.slip);
            for (const SimJointReport& j : rep.joints) {
                QVERIFY(!j.overStall());
                QVERIFY2(j.maxTorque <= s.limits.stallShare * j.servo.stallTorque,
                         qPrintable(QStringLiteral("%1: %2 N m").arg(j.servo.joint).arg(j.maxTorque)));
            }
            // The tuner's speed is the distance over the walking time, in its worst world.
            QVERIFY(rep.distance / (r.tunedGait.steps * r.tunedGait.period) >= r.best.score - 1e-12);
        }
    }

    void impossibleConstraintIsNamed()
    {
        const Project pr = defaultProject();
        TuneSettings s = smallReal(2);
        s.evaluations = 7;
        s.limits.stallShare = 0.01;  // no servo holds a walking robot at 1% of its stall torque
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, s);
        QVERIFY(o.result);
        const TuneResult& r = *o.result;
        QVERIFY(!r.ok());
        QVERIFY(r.best.fitness >= kTuneInfeasibleFitness);
        bool named = false;
        for (const TuneConstraint& c : r.best.constraints)
            if (c.name == QLatin1String("stall_torque"))
                named = !c.met && c.value > c.limit;
        QVERIFY(named);
        QVERIFY(tuneReportText(r).contains(QLatin1String("stall_torque")));
        QVERIFY(tuneReportText(r).contains(QLatin1String("FAILS")));
        QCOMPARE(tuneReportToJson(r).value(QStringLiteral("ok")).toBool(), false);
    }

    void cancelEndsEarlyWithTheBestSoFar()
    {
        const Project pr = defaultProject();
        std::stop_source stop;
        TuneControl c;
        c.stop = stop.get_token();
        int batches = 0;
        c.progress = [&](const TuneProgress& p) {
            if (++batches == 2)  // the baseline, then the swarm's first batch
                stop.request_stop();
            QVERIFY(p.evaluations <= p.budget);
        };
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, bowlSettings(), c, bowl);
        QVERIFY(o.result);
        QVERIFY(o.result->cancelled);
        QVERIFY(o.result->evaluations < 400);
        QVERIFY(o.result->best.fitness <= o.result->baseline.fitness);
    }

    void timeBudgetEndsEarly()
    {
        const Project pr = defaultProject();
        TuneSettings s = bowlSettings();
        s.evaluations = 10000000;
        s.timeBudget = 0.3;
        const auto slowBowl = [](const RobotDescription& r, const GaitParameters& g, const TuneSettings& t,
                                 std::stop_token st) {
            QThread::msleep(2);
            return bowl(r, g, t, st);
        };
        QElapsedTimer clock;
        clock.start();
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, s, {}, slowBowl);
        QVERIFY(o.result);
        QVERIFY2(clock.elapsed() < 3000, qPrintable(QString::number(clock.elapsed())));
        QCOMPARE(o.result->reason, StopReason::TimeBudget);
        QVERIFY(o.result->evaluations > 1);
        QVERIFY(o.result->best.fitness < o.result->baseline.fitness);
    }

    void badSettingsAreNamed_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addRow("unknown field") << QStringLiteral("tune.vary");
        QTest::addRow("steps cannot vary") << QStringLiteral("tune.vary");
        QTest::addRow("reversed") << QStringLiteral("gait.period");
        QTest::addRow("outside the field") << QStringLiteral("gait.period.lo");
        QTest::addRow("no worlds") << QStringLiteral("tune.robust");
        QTest::addRow("no budget") << QStringLiteral("tune.evaluations");
        QTest::addRow("no preset") << QStringLiteral("tune.preset");
    }
    void badSettingsAreNamed()
    {
        QFETCH(QString, path);
        TuneSettings s;
        const QString row = QString::fromLatin1(QTest::currentDataTag());
        if (row == QLatin1String("unknown field"))
            s.parameters = {{QStringLiteral("gait.nonsense"), 0, 1}};
        else if (row == QLatin1String("steps cannot vary"))
            s.parameters = {{QStringLiteral("gait.steps"), 1, 4}};
        else if (row == QLatin1String("reversed"))
            s.parameters = {{QStringLiteral("gait.period"), 0.9, 0.5}};
        else if (row == QLatin1String("outside the field"))
            s.parameters = {{QStringLiteral("gait.period"), 0.01, 0.5}};
        else if (row == QLatin1String("no worlds"))
            s.robustness.worlds = 0;
        else if (row == QLatin1String("no budget"))
            s.evaluations = 0;
        else
            s.preset = QStringLiteral("nope");
        const Project pr = defaultProject();
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, s);
        QVERIFY(!o.result);
        QVERIFY(!o.errors.empty());
        QCOMPARE(o.errors.front().path, path);
        QVERIFY(o.error.contains(path));
    }

    void worldsAreTheDocumentedOnes()
    {
        TuneRobustness r;
        const std::vector<TuneWorld> w = r.expand();
        QCOMPARE(w.size(), size_t(3));
        QCOMPARE(w[0], (TuneWorld{0.6, 1.1, 0.8}));
        QCOMPARE(w[1], (TuneWorld{1.0, 1.0, 1.0}));
        QCOMPARE(w[2], (TuneWorld{1.4, 0.9, 1.0}));
        r.worlds = 1;
        QCOMPARE(r.expand(), std::vector<TuneWorld>{TuneWorld{}});
    }

    void defaultRangesHoldTheProjectAndTheFieldRange()
    {
        const Project pr = defaultProject();
        const std::vector<TuneParameter> ps = defaultTuneParameters(TuneObjective::Speed, pr.robot, pr.gait);
        QCOMPARE(ps.size(), size_t(7));
        for (const TuneParameter& p : ps) {
            const double now = tuneFieldValue(pr.gait, p.path);
            QVERIFY2(p.lo <= now && now <= p.hi, qPrintable(p.path));
            QVERIFY2(p.lo < p.hi, qPrintable(p.path));
        }
        // The cost of transport is tuned at the user's step length.
        for (const TuneParameter& p : defaultTuneParameters(TuneObjective::CostOfTransport, pr.robot, pr.gait))
            QVERIFY(p.path != QLatin1String("gait.step_length"));
        QCOMPARE(canonicalTunePath(QStringLiteral("torso_pitch")).value_or(QString()),
                 QStringLiteral("gait.torso_pitch_deg"));
        QVERIFY(!canonicalTunePath(QStringLiteral("gait.gravity")));
    }

    void tunedProjectRoundTrips()
    {
        const Project pr = defaultProject();
        const TuneOutcome o = tuneWalk(pr.robot, pr.gait, bowlSettings(), {}, bowl);
        QVERIFY(o.result);
        Project tuned = pr;
        tuned.gait = o.result->tunedGait;
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("tuned.project.json"));
        QCOMPARE(saveProjectFile(tuned, path), QString());
        const ProjectLoad back = loadProjectFile(path);
        QVERIFY2(back.project, qPrintable(back.error));
        QCOMPARE(back.project->gait, tuned.gait);
        QCOMPARE(back.project->robot, tuned.robot);
    }
};

QTEST_GUILESS_MAIN(TuneTest)
#include "tst_tune.moc"
