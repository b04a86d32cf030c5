// The job layer: results and progress as signals on the caller's thread, cancellation, stepping, and a newer
// job's start dropping every older job's late reports.

#include "io/projectfile.h"
#include "jobs/gaitjobs.h"
#include "jobs/solvejobs.h"
#include "kinematics/chainmodel.h"

#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <numbers>

using namespace gs;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

std::shared_ptr<const ChainModel> arm()
{
    ChainDescription c;
    c.links.push_back({0.3, 0.1, 0.15, {QStringLiteral("shoulder"), -180 * kDeg, 180 * kDeg}});
    c.links.push_back({0.2, 0.1, 0.10, {QStringLiteral("elbow"), -150 * kDeg, 150 * kDeg}});
    return std::make_shared<ChainModel>(c);
}

SolveRequest request(const Eigen::Vector2d& target)
{
    SolveRequest r;
    r.model = arm();
    r.goal.points.push_back({QStringLiteral("tip"), target});
    return r;
}

/// A solve that runs until cancelled: a goal no pose meets (the tip out along +x with the upper arm straight up)
/// that no proof catches (each target alone is reachable), no stall, no budget.
SolveRequest endless()
{
    SolveRequest r = request({0.45, 0.0});
    r.goal.angles.push_back({QStringLiteral("shoulder_abs"), 90 * kDeg});
    r.settings.pso.stallIterations = 0;
    r.settings.pso.maxIterations = 100000;  // the bound: seconds of work, cancelled long before
    r.settings.refine = false;
    return r;
}
}  // namespace

class TestJobs : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aSupersededSolveNeverReports()
    {
        SolveJobs jobs;
        QSignalSpy finished(&jobs, &SolveJobs::finished);
        QSignalSpy snapshots(&jobs, &SolveJobs::snapshot);
        const quint64 old = jobs.start(endless());
        QThread::msleep(30);  // let it run and post snapshots that are now waiting in the event queue
        const quint64 now = jobs.start(request({0.3, 0.2}));
        QVERIFY(now != old);
        QCOMPARE(jobs.currentId(), now);
        QVERIFY(finished.wait(5000));
        QTRY_VERIFY_WITH_TIMEOUT(!jobs.busy(), 5000);  // the old one stopped too
        QTest::qWait(50);                              // anything it posted late has been processed
        QCOMPARE(finished.size(), 1);
        QCOMPARE(finished.at(0).at(0).value<quint64>(), now);
        const IkResult r = finished.at(0).at(1).value<IkResult>();
        QVERIFY(r.converged());
        QVERIFY(!snapshots.isEmpty());
        for (const QList<QVariant>& s : snapshots)
            QCOMPARE(s.at(0).value<quint64>(), now);  // none of the superseded solve's swarm is drawn
    }

    void cancelReportsTheCancelledResult()
    {
        SolveJobs jobs;
        QSignalSpy finished(&jobs, &SolveJobs::finished);
        const quint64 id = jobs.start(endless());
        QThread::msleep(20);
        jobs.cancel();
        QVERIFY(finished.wait(5000));
        QCOMPARE(finished.at(0).at(0).value<quint64>(), id);
        QCOMPARE(finished.at(0).at(1).value<IkResult>().status, StopReason::Cancelled);
    }

    void steppedSolveMovesOneIterationPerStep()
    {
        SolveJobs jobs;
        QSignalSpy snapshots(&jobs, &SolveJobs::snapshot);
        QSignalSpy finished(&jobs, &SolveJobs::finished);
        SolveRequest r = request({0.3, 0.2});
        r.settings.refine = false;
        r.stepped = true;
        jobs.start(r);
        QVERIFY(snapshots.wait(5000));  // the initial swarm, at once
        QCOMPARE(snapshots.last().at(1).value<SwarmSnapshot>().iteration, 0);
        QTest::qWait(50);
        QCOMPARE(snapshots.size(), 1);  // and nothing more until asked
        for (int k = 1; k <= 3; ++k) {
            const Eigen::MatrixXd before = snapshots.last().at(1).value<SwarmSnapshot>().positions;
            jobs.step();
            QTRY_COMPARE_WITH_TIMEOUT(snapshots.size(), k + 1, 5000);
            const SwarmSnapshot s = snapshots.last().at(1).value<SwarmSnapshot>();
            QCOMPARE(s.iteration, k);
            QVERIFY(s.positions != before);  // the swarm moved (eq. 9-10)
        }
        QVERIFY(finished.isEmpty());
        jobs.runFreely();
        QVERIFY(finished.wait(5000));
        QVERIFY(finished.at(0).at(1).value<IkResult>().converged());
    }

    void gaitJobsReportProgressAndSupersede()
    {
        const Project p = defaultProject();
        GaitJobs jobs;
        QSignalSpy finished(&jobs, &GaitJobs::finished);
        QSignalSpy progress(&jobs, &GaitJobs::progress);
        GaitParameters longWalk = p.gait;
        longWalk.steps = 200;
        const quint64 old = jobs.start(p.robot, longWalk, 0.0);
        const quint64 now = jobs.start(p.robot, p.gait, 0.0);
        QVERIFY(finished.wait(10000));
        QTRY_VERIFY_WITH_TIMEOUT(!jobs.busy(), 10000);
        QTest::qWait(50);
        QCOMPARE(finished.size(), 1);
        QCOMPARE(finished.at(0).at(0).value<quint64>(), now);
        const GaitOutcome o = finished.at(0).at(1).value<GaitOutcome>();
        QVERIFY(o.gait && !o.gait->cancelled);
        QVERIFY(o.gait->quality.ok());
        QVERIFY(!progress.isEmpty());
        for (const QList<QVariant>& s : progress)
            QVERIFY(s.at(0).value<quint64>() != old);
        QCOMPARE(progress.last().at(1).toInt(), int(o.gait->frames.size()));  // the last report always comes
    }

    void destroyingTheLaneStopsItsJobs()
    {
        QElapsedTimer t;
        t.start();
        {
            SolveJobs jobs;
            jobs.start(endless());
            QThread::msleep(20);
        }  // the destructor cancels and waits
        QVERIFY(t.elapsed() < 2000);
    }
};

QTEST_GUILESS_MAIN(TestJobs)
#include "tst_jobs.moc"
