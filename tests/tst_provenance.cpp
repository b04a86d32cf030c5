// Results with provenance, in the designer: a solve, a walk or a physics run held in flight (the lanes' result
// gate) while the user edits, captures, cancels or undoes, and what is shown afterwards. Every result the window
// shows must be of the current robot, walk and IK problem; a cancelled or superseded physics run is never shown as
// a result. Ends with 200 random edits, drags, cancels and physics runs interleaved.

#include "kinematics/modelfactory.h"
#include "mainwindow.h"
#include "support/designerparts.h"
#include "timeline.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <random>

using namespace gs;

namespace {

/// Waits until nothing is pending or running in any lane and everything posted has been processed.
bool settle(const DesignerParts& doc, int ms = 30000)
{
    const auto idle = [doc] {
        return !doc.ik->solving() && !doc.walk->generating() && !doc.walk->simulating() &&
               !doc.ik->solveJobs().busy() && !doc.walk->gaitJobs().busy() && !doc.walk->simJobs().busy();
    };
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) {
        QApplication::processEvents(QEventLoop::AllEvents, 10);
        if (idle()) {
            QApplication::processEvents();
            if (idle())
                return true;
        }
    }
    return false;
}

/// The robot's swing foot for `q`, by a model built here from the project's robot (not the document's model).
Eigen::Vector2d swingFoot(const RobotDescription& robot, const Eigen::VectorXd& q)
{
    const auto model = makeModel(robot, Side::Left);
    return model->pose(q).point(*model, QStringLiteral("swing_foot"));
}

}  // namespace

class TestProvenance : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    /// "Try in physics", then the walk changes while the run is in flight: the run is never shown, not its ghost,
    /// not its departed frames, not its report (issue 16, point 4: undo and redo while it runs).
    void aPhysicsRunOfAnOlderWalkIsNeverShown_data()
    {
        QTest::addColumn<QString>("meanwhile");
        QTest::addRow("an edit") << "edit";
        QTest::addRow("undo") << "undo";
        QTest::addRow("undo and redo") << "undo redo";
    }
    void aPhysicsRunOfAnOlderWalkIsNeverShown()
    {
        QFETCH(QString, meanwhile);
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        doc.model->setMode(DesignMode::Gait);
        Project p = doc.model->project();
        p.gait.steps = 6;
        doc.model->editProject(p, QStringLiteral("six steps"));
        QVERIFY(settle(doc));
        auto gate = std::make_shared<StepGate>();
        doc.walk->simJobs().setResultGate(gate);
        doc.walk->simulate();
        QVERIFY(doc.walk->simulating());
        if (meanwhile == QLatin1String("edit")) {
            p.gait.stepLength = 0.03;
            doc.model->editProject(p, QStringLiteral("shorter steps"));
        } else {
            doc.model->undoStack()->undo();
            if (meanwhile.contains(QLatin1String("redo")))
                doc.model->undoStack()->redo();  // the same project as simulated, but a newer walk revision
        }
        gate->setFree(true);  // the old run delivers now, after the change
        QVERIFY(settle(doc));
        QVERIFY(!doc.walk->simulation());
        QCOMPARE(doc.walk->simulationRevision(), quint64(0));
        QVERIFY(!w.view()->hasGhost());
        QVERIFY(w.timeline()->departedFrames().empty());
        QVERIFY2(w.physicsReport().contains(QLatin1String("walk changed")), qPrintable(w.physicsReport()));
        QVERIFY2(!w.physicsReport().contains(QLatin1String("walked")), qPrintable(w.physicsReport()));
        // A run of the walk as it is now is shown, and it is of this walk.
        doc.walk->simJobs().setResultGate(nullptr);
        doc.walk->simulate();
        QVERIFY(settle(doc));
        QVERIFY(doc.walk->simulation());
        QCOMPARE(doc.walk->simulationRevision(), doc.model->revision().walk);
        QVERIFY(doc.walk->simulation()->robot == doc.model->project().robot);
        QCOMPARE(doc.walk->simulation()->frames.size(), doc.walk->gait()->frames.size());
        QCOMPARE(doc.walk->gait()->parameters.steps, meanwhile == QLatin1String("undo") ? 4 : 6);
        QVERIFY(w.view()->hasGhost());
    }

    /// Cancelling a physics run (Esc, or the run's own cancel) shows it as cancelled, never as a result.
    void aCancelledPhysicsRunIsShownAsCancelled_data()
    {
        QTest::addColumn<bool>("escape");
        QTest::addRow("cancelSimulation") << false;
        QTest::addRow("Esc") << true;
    }
    void aCancelledPhysicsRunIsShownAsCancelled()
    {
        QFETCH(bool, escape);
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        doc.model->setMode(DesignMode::Gait);
        auto gate = std::make_shared<StepGate>();
        doc.walk->simJobs().setResultGate(gate);
        QSignalSpy finished(doc.walk, &WalkController::simulationFinished);
        doc.walk->simulate();
        if (escape)  // the key, as a user presses it, in the gait designer (where the playground's tool bar is hidden)
            QTest::keyClick(&w, Qt::Key_Escape);
        else
            doc.walk->cancelSimulation();
        gate->setFree(true);
        QVERIFY(settle(doc));
        QVERIFY(!finished.isEmpty());
        QVERIFY(!doc.walk->simulation());
        QVERIFY2(doc.walk->simulationError().contains(QLatin1String("cancelled")),
                 qPrintable(doc.walk->simulationError()));
        QVERIFY2(w.physicsReport().contains(QLatin1String("cancelled")), qPrintable(w.physicsReport()));
        QVERIFY(!w.physicsReport().contains(QLatin1String("walked")));
        QVERIFY(!w.view()->hasGhost());
    }

    /// Capture installs the robot's pose; the solve that was in flight lands afterwards and must not replace it.
    void aCapturedPoseIsNotOverwrittenByTheSolveInFlight()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        auto gate = std::make_shared<StepGate>();
        doc.ik->solveJobs().setResultGate(gate);
        doc.ik->setTarget({0.06, 0.03});  // a live solve, held in flight
        QVERIFY(doc.ik->solving());
        const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.2, -0.5, 0.3, 0.3, -0.6, 0.3).finished();
        doc.ik->adoptPose(q);
        gate->setFree(true);
        QVERIFY(settle(doc));
        QVERIFY(doc.ik->result());
        QCOMPARE(doc.ik->result()->angles, q);  // exactly the captured pose
        QVERIFY((doc.ik->target() - swingFoot(doc.model->project().robot, q)).norm() < 1e-12);
        QCOMPARE(doc.ik->resultRevision(), doc.ik->problemRevision());
    }

    /// A robot edit in gait mode, or with Live off, supersedes the IK solve in flight; back in the playground (or
    /// on Solve) the new robot is solved, not the old one's result kept.
    void aRobotEditSupersedesTheIkSolveInFlight_data()
    {
        QTest::addColumn<bool>("gaitMode");
        QTest::addRow("in gait mode") << true;
        QTest::addRow("with Live off") << false;
    }
    void aRobotEditSupersedesTheIkSolveInFlight()
    {
        QFETCH(bool, gaitMode);
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        auto gate = std::make_shared<StepGate>();
        doc.ik->solveJobs().setResultGate(gate);
        doc.ik->solve();
        if (gaitMode)
            doc.model->setMode(DesignMode::Gait);
        else
            doc.ik->setLiveSolve(false);
        Project p = doc.model->project();
        p.robot.biped.thigh.length = 0.09;
        QVERIFY(p.gait.validateFor(p.robot).empty());
        doc.model->editProject(p, QStringLiteral("a longer thigh"));
        gate->setFree(true);  // the old robot's solve lands now
        QVERIFY(settle(doc));
        QVERIFY(!doc.ik->result());  // not accepted: it was solved for a thigh that is no longer there
        if (gaitMode)
            doc.model->setMode(DesignMode::Ik);  // which re-solves, since no result of this robot exists
        else
            doc.ik->solve();
        QVERIFY(settle(doc));
        QVERIFY(doc.ik->result() && doc.ik->result()->converged());
        QCOMPARE(doc.ik->resultRevision(), doc.ik->problemRevision());
        QVERIFY((swingFoot(p.robot, doc.ik->result()->angles) - doc.ik->target()).norm() <= 1e-6);
    }

    /// Only what the IK playground solves re-solves it: a walk-only edit (and its undo) leaves it alone.
    void aWalkOnlyEditDoesNotResolveThePlayground()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        const Eigen::VectorXd before = doc.ik->result()->angles;
        QSignalSpy solves(doc.ik, &IkController::solveStarted);
        QSignalSpy walks(doc.walk, &WalkController::gaitStarted);
        Project p = doc.model->project();
        p.gait.period = 0.6;
        doc.model->editProject(p, QStringLiteral("gait.period"));
        QVERIFY(settle(doc));
        doc.model->undoStack()->undo();
        QVERIFY(settle(doc));
        QCOMPARE(solves.size(), 0);
        QCOMPARE(walks.size(), 2);  // the walk did follow both
        QCOMPARE(doc.ik->result()->angles, before);
        p = doc.model->project();
        p.gait.torsoPitch = 0.05;  // part of the playground's goal (as every frame of a walk is posed)
        doc.model->editProject(p, QStringLiteral("gait.torso_pitch"));
        QVERIFY(settle(doc));
        QCOMPARE(solves.size(), 1);
    }

    /// 200 random edits, drags, undos, cancels, mode switches and physics runs, interleaved with the results
    /// landing at random moments. At every step every stored result is of the current revision (and of the
    /// current robot); at the end every result is there, of the project as it is.
    void randomInterleavingsShowOnlyCurrentResults()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        std::mt19937 rng(19);
        const auto uniform = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
        int sims = 0, shown = 0, results = 0;
        for (int i = 0; i < 200; ++i) {
            Project p = doc.model->project();
            int wait = int(rng() % 6);  // ms: some results land, some stay in flight
            switch (rng() % 15) {
            case 0: p.gait.stepLength = uniform(0.02, 0.05); break;
            case 1: p.gait.period = uniform(0.6, 1.0); break;
            case 2: p.robot.biped.thigh.length = uniform(0.065, 0.09); break;
            case 3: {  // a drag: a few live moves, then the one undo step
                const Eigen::Vector2d from = doc.ik->target();
                Eigen::Vector2d to = from;
                for (int k = 0; k < 4; ++k) {
                    to = {uniform(-0.04, 0.07), uniform(0.0, 0.05)};
                    doc.ik->setTarget(to);
                    QApplication::processEvents();
                }
                doc.ik->moveTarget(from, to);
                break;
            }
            case 4:
            case 11:
            case 12:
                doc.walk->simulate();
                ++sims;
                wait = int(rng() % 120);  // long enough, at times, for the run to finish
                break;
            case 5: (rng() % 2 ? doc.cancel() : doc.walk->cancelSimulation()); break;
            case 6: doc.model->undoStack()->undo(); break;
            case 7: doc.model->undoStack()->redo(); break;
            case 8: doc.model->setMode(doc.model->mode() == DesignMode::Ik ? DesignMode::Gait : DesignMode::Ik); break;
            case 9: doc.ik->setLiveSolve(!doc.ik->liveSolve()); break;
            case 10: doc.ik->setChain(IkChain(rng() % 3)); break;
            default: break;  // nothing new: what is in flight lands
            }
            if (!(p == doc.model->project()) && p.gait.validateFor(p.robot).empty())
                doc.model->editProject(p, QStringLiteral("random edit %1").arg(i));
            QTest::qWait(wait);
            const QString at = QStringLiteral("step %1").arg(i);
            if (doc.ik->result()) {
                QVERIFY2(doc.ik->resultRevision() == doc.ik->problemRevision(), qPrintable(at));
                QVERIFY2(doc.ik->result()->angles.size() == doc.ik->model()->dof(), qPrintable(at));
            }
            if (doc.ik->result())
                ++results;
            if (doc.walk->simulation()) {
                ++shown;
                QVERIFY2(doc.walk->simulationRevision() == doc.model->revision().walk, qPrintable(at));
                QVERIFY2(doc.walk->simulation()->robot == doc.model->project().robot, qPrintable(at));
            }
            if (doc.model->mode() == DesignMode::Ik)
                QVERIFY2(!w.view()->hasGhost(), qPrintable(at));
            if (i % 20 == 19) {  // now and then a run left to finish: it is shown, and it is of this walk
                QVERIFY(settle(doc));
                if (doc.walk->gait() &&
                    doc.walk->gait()->cancelled) {  // Esc stopped the walk itself: it is not simulated
                    doc.walk->regenerate();
                    QVERIFY(settle(doc));
                }
                doc.walk->simulate();
                QVERIFY(settle(doc));
                QVERIFY2(doc.walk->simulation(), qPrintable(at + u' ' + doc.walk->simulationError()));
                QCOMPARE(doc.walk->simulationRevision(), doc.model->revision().walk);
                QVERIFY(doc.walk->simulation()->robot == doc.model->project().robot);
                QCOMPARE(doc.walk->simulation()->frames.size(), doc.walk->gait()->frames.size());
            }
        }
        qInfo("%d physics runs asked for, a run shown after %d of the 200 steps, an IK result after %d", sims, shown,
              results);
        QVERIFY(sims > 20);
        QVERIFY(settle(doc));
        // Everything shown is of the project as it is now.
        QVERIFY(doc.walk->gait());
        QCOMPARE(doc.walk->gaitRevision(), doc.model->revision().walk);
        QVERIFY(doc.walk->gait()->robot == doc.model->project().robot);
        QVERIFY(doc.walk->gait()->parameters == doc.model->project().gait);
        if (doc.walk->simulation()) {
            QCOMPARE(doc.walk->simulation()->frames.size(), doc.walk->gait()->frames.size());
            QVERIFY(doc.walk->simulation()->robot == doc.model->project().robot);
        } else {
            QVERIFY(!w.view()->hasGhost());
        }
        doc.model->setMode(DesignMode::Ik);
        doc.ik->setLiveSolve(true);
        doc.ik->setChain(IkChain::RobotLeg);
        doc.ik->solve();
        QVERIFY(settle(doc));
        QVERIFY(doc.ik->result() && doc.ik->result()->converged());
        QCOMPARE(doc.ik->resultRevision(), doc.ik->problemRevision());
        QVERIFY((swingFoot(doc.model->project().robot, doc.ik->result()->angles) - doc.ik->target()).norm() <= 1e-6);
    }
};

QTEST_MAIN(TestProvenance)
#include "tst_provenance.moc"
