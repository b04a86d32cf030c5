// The designer window, driven as a user drives it: real widgets, real mouse events (offscreen), the real solver.

#include "fieldform.h"
#include "io/gaitfile.h"
#include "jointlimitsmodel.h"
#include "mainwindow.h"
#include "projectpanel.h"
#include "pso/psopresets.h"
#include "qcustomplotinclude.h"
#include "robotview.h"
#include "support/designerparts.h"
#include "torqueplot.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QDebug>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QWheelEvent>

#include <cmath>
#include <ctime>

using namespace gs;

namespace {

/// Presses the left button at `from`, moves with it held through `steps` points to `to`, releases there. QTest's
/// mouseMove only moves the cursor under offscreen: the moves are sent as events with the button held.
void drag(QWidget* w, QPointF from, QPointF to, int steps = 10, const std::function<void()>& between = {})
{
    QTest::mousePress(w, Qt::LeftButton, {}, from.toPoint());
    for (int i = 1; i <= steps; ++i) {
        const QPointF p = from + (to - from) * (double(i) / steps);
        QMouseEvent move(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(w, &move);
        if (between)
            between();
    }
    QTest::mouseRelease(w, Qt::LeftButton, {}, to.toPoint());
}

/// Waits until the document has no solve and no walk in flight, and the last results arrived.
bool settle(const DesignerParts& doc, int ms = 10000)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) {
        QApplication::processEvents(QEventLoop::AllEvents, 10);
        if (!doc.ik->solving() && !doc.walk->generating()) {
            QApplication::processEvents();
            if (!doc.ik->solving() && !doc.walk->generating())
                return true;
        }
    }
    return false;
}

/// The achieved point of the document's goal, recomputed by forward kinematics from the solver's angles.
Eigen::Vector2d footOf(const DesignerParts& doc)
{
    const auto model = doc.ik->model();
    const auto pose = model->pose(doc.ik->result()->angles);
    return pose.point(*model, doc.ik->point());
}

int countColour(const QImage& img, QRgb c)
{
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            n += (img.pixel(x, y) & 0xffffff) == (c & 0xffffff);
    return n;
}

}  // namespace

class TestDesigner : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void dragTheSwingFootAndUndo()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        RobotView* view = w.view();
        const Eigen::Vector2d start = doc.ik->target();
        const QPointF from = view->toScreen(start);
        const QPointF to = from + QPointF(40, -30);  // forward and up
        const Eigen::Vector2d drop = view->toWorld(to);
        const int before = doc.model->undoStack()->count();
        drag(view, from, to);
        QVERIFY(settle(doc));
        QVERIFY(doc.ik->result() && doc.ik->result()->converged());
        QVERIFY((doc.ik->target() - drop).norm() < 1e-12);  // the target is where it was dropped
        QVERIFY((footOf(doc) - drop).norm() <= 1e-6);       // and the foot on it, by FK of the angles
        QVERIFY(QLineF(view->toScreen(doc.ik->target()), to).length() < 0.5);  // the handle sits at the drop point
        QCOMPARE(doc.model->undoStack()->count(), before + 1);                 // a whole drag is one undo step
        doc.model->undoStack()->undo();
        QVERIFY(settle(doc));
        QVERIFY((doc.ik->target() - start).norm() < 1e-12);
        QVERIFY((footOf(doc) - start).norm() <= 1e-6);
    }

    void dragTheSwingFootInTheWalkMakesAKeyframe()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        doc.model->setMode(DesignMode::Gait);
        QVERIFY(settle(doc));
        // A frame in the middle of step 2's single support.
        const std::vector<GaitFrame>& frames = doc.walk->gait()->frames;
        std::vector<int> step2;
        for (size_t i = 0; i < frames.size(); ++i)
            if (frames[i].step == 2 && frames[i].phase != GaitPhase::DoubleSupport)
                step2.push_back(int(i));
        QVERIFY(!step2.empty());
        const int f = step2[step2.size() / 2];
        doc.walk->setCurrentFrame(f);
        QApplication::processEvents();
        const Eigen::Vector2d before = doc.walk->gait()->frames[size_t(f)].swing;
        RobotView* view = w.view();
        const QPointF from = view->toScreen(before);
        const QPointF to = from + QPointF(6, -12);  // forward and up
        const Eigen::Vector2d drop = view->toWorld(to);
        const int undoBefore = doc.model->undoStack()->count();
        drag(view, from, to, 6, [&] { QApplication::processEvents(); });
        QVERIFY(settle(doc));
        QCOMPARE(doc.model->project().gait.keyframes.size(), size_t(1));  // a whole drag: one keyframe, one undo step
        QCOMPARE(doc.model->project().gait.keyframes[0].step, 2);
        QCOMPARE(doc.model->undoStack()->count(), undoBefore + 1);
        QVERIFY(doc.model->isModified());
        const GaitFrame& after = doc.walk->gait()->frames[size_t(f)];
        QCOMPARE(after.status, StopReason::Converged);
        QVERIFY2((after.swing - drop).norm() <= 1e-5, qPrintable(QString::number((after.swing - drop).norm())));
        // The keyframe is a diamond on the timeline at that frame.
        QCOMPARE(doc.walk->keyframeFrames().size(), size_t(1));
        QVERIFY(std::abs(doc.walk->keyframeFrames()[0].first - f) <= 1);
        doc.model->undoStack()->undo();
        QVERIFY(settle(doc));
        QVERIFY(doc.model->project().gait.keyframes.empty());
        QVERIFY((doc.walk->gait()->frames[size_t(f)].swing - before).norm() < 1e-9);
        QVERIFY(!doc.model->isModified());
    }

    void aLiveDragNeverStallsTheEventLoop()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        // A 1 ms timer records the longest gap between its ticks while 100 moves each start a solve, and how much
        // of it the UI thread spent running (what our code costs; the rest is other processes' turns on the CPU).
        QElapsedTimer clock;
        clock.start();
        qint64 last = 0, lastCpu = 0, worst = 0, worstCpu = 0;
        const auto cpuNs = [] {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return qint64(t.tv_sec) * 1000000000 + t.tv_nsec;
        };
        QTimer probe;
        probe.setInterval(1);
        connect(&probe, &QTimer::timeout, [&] {
            const qint64 now = clock.nsecsElapsed(), cpu = cpuNs();
            if (last && now - last > worst) {
                worst = now - last;
                worstCpu = cpu - lastCpu;
            }
            if (last)
                worstCpu = std::max(worstCpu, cpu - lastCpu);
            last = now;
            lastCpu = cpu;
        });
        probe.start();
        const QPointF from = w.view()->toScreen(doc.ik->target());
        QTest::mousePress(w.view(), Qt::LeftButton, {}, from.toPoint());
        for (int i = 1; i <= 100; ++i) {
            const QPointF p = from + QPointF(i * 0.6, -i * 0.3);
            QMouseEvent move(QEvent::MouseMove, p, w.view()->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                             Qt::NoModifier);
            QApplication::sendEvent(w.view(), &move);
            QTest::qWait(2);  // the event loop runs between moves, as with a real mouse
        }
        QTest::mouseRelease(w.view(), Qt::LeftButton, {}, (from + QPointF(60, -30)).toPoint());
        QVERIFY(settle(doc));
        probe.stop();
        double load = 0;
        QFile loadavg(QStringLiteral("/proc/loadavg"));
        if (loadavg.open(QIODevice::ReadOnly))
            load = loadavg.readAll().split(' ').value(0).toDouble();
        qInfo("100 live moves: longest event-loop gap %.2f ms wall, longest UI-thread work in one gap %.2f ms "
              "(load average %.1f)",
              worst / 1e6, worstCpu / 1e6, load);
        // Our code never blocks: 50 ms. In the sanitizer tree every line runs instrumented, several times slower: this
        // drag's longest UI-thread work there was 9.7-13.9 ms alone, and 112 ms once inside a full ctest -j2 run (a
        // walk or plot update landing mid-drag); bench_designer measures 5-6 ms for the whole gap in Release. So the
        // sanitizer tree asserts 400 ms: it still catches work on the UI thread that belongs on a worker.
#ifdef GAITSWARM_SANITIZED
        constexpr qint64 kBound = 400'000'000;
#else
        constexpr qint64 kBound = 50'000'000;
#endif
        QVERIFY2(worstCpu < kBound, qPrintable(QString::number(worstCpu / 1e6)));
        if (load < QThread::idealThreadCount())  // on a machine shared with other work, wall time says little
            QVERIFY2(worst < kBound, qPrintable(QString::number(worst / 1e6)));
        else
            qWarning("machine loaded (load average %.1f): the 50 ms wall-clock bound was not asserted", load);
    }

    void jointLimitsTableEditsReachTheSolver()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        JointLimitsModel* m = w.jointLimits();
        QAbstractItemModelTester tester(m, QAbstractItemModelTester::FailureReportingMode::QtTest);
        // Knee at most -20 degrees: the next solve keeps both knees there.
        QVERIFY(m->setData(m->index(1, JointLimitsModel::MaxDeg), -20.0));
        QVERIFY(settle(doc));
        QVERIFY(std::abs(doc.model->project().robot.biped.knee.maxRad - (-20 * M_PI / 180)) < 1e-12);
        QVERIFY(doc.ik->result()->converged());
        for (int j : {1, 4})
            QVERIFY(doc.ik->result()->angles[j] <= -20 * M_PI / 180 + 1e-12);
        QVERIFY(doc.model->isModified());
        // Refused: min above max, a limit outside the calibrated servo range, not a number. The model is unchanged.
        const RobotDescription kept = m->robot();
        QVERIFY(!m->setData(m->index(1, JointLimitsModel::MinDeg), 10.0));
        QVERIFY2(w.limitsMessage().contains(QStringLiteral("Knee min 10°: must be <= max")),
                 qPrintable(w.limitsMessage()));
        QVERIFY(!m->setData(m->index(0, JointLimitsModel::MaxDeg), 120.0));
        QVERIFY2(w.limitsMessage().contains(QLatin1String("must contain the joint limits")),
                 qPrintable(w.limitsMessage()));
        QVERIFY(!m->setData(m->index(2, JointLimitsModel::MinDeg), QStringLiteral("steep")));
        QVERIFY(w.limitsMessage().contains(QLatin1String("Ankle min = steep: not a number")));
        QVERIFY(m->robot() == kept);
        QVERIFY(doc.model->project().robot == kept);
        doc.model->undoStack()->undo();
        QVERIFY(doc.model->project().robot == defaultProject().robot);
        QVERIFY(!doc.model->isModified());
    }

    void psoEditsReachTheSolverAndPresetsSetEveryField()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        FieldForm* form = w.psoPanel()->form();
        auto* particles = qobject_cast<NumberBox*>(form->editor(form->indexOf(QStringLiteral("pso.particles"))));
        QVERIFY(particles);
        particles->setValue(40);  // as typing 40 and pressing Enter does
        QVERIFY(settle(doc));
        QCOMPARE(doc.model->project().gait.ik.pso.particles, 40);
        // The re-solve starts from the last pose and its refinement alone converges (a swarm of one is drawn); the
        // paper's swarm, stepped, shows the new size.
        QVERIFY(doc.ik->result() && doc.ik->result()->converged());
        QSignalSpy snaps(doc.ik, &IkController::snapshotChanged);
        doc.ik->startStepping();
        QTRY_VERIFY_WITH_TIMEOUT(snaps.size() >= 1 && doc.ik->snapshot() && doc.ik->snapshot()->iteration == 0, 5000);
        QCOMPARE(doc.ik->snapshot()->positions.cols(), 40);  // the solver's swarm has 40 particles
        doc.cancel();
        QVERIFY(settle(doc));
        // Out of range: refused with the limit named, the old value kept.
        auto* c1 = qobject_cast<NumberBox*>(form->editor(form->indexOf(QStringLiteral("pso.c1"))));
        c1->setValue(9);
        QVERIFY2(form->message().contains(QLatin1String("pso.c1 = 9: must lie in [0, 4.5]")),
                 qPrintable(form->message()));
        QCOMPARE(c1->value(), 1.49618);
        QCOMPARE(doc.model->project().gait.ik.pso.c1, 1.49618);
        // A preset sets every field of the algorithm, keeping the budget and the seed.
        // (The paper's pure swarm takes seconds over the walk, 121 of 465 frames unconverged: the next edit
        // supersedes it, so no settle here.)
        QVERIFY(w.psoPanel()->applyPreset(QStringLiteral("paper")));
        const PsoSettings want = *withPsoPreset(QStringLiteral("paper"), doc.model->project().gait.ik.pso);
        QVERIFY(doc.model->project().gait.ik.pso == want);
        QCOMPARE(doc.model->project().gait.ik.pso.particles, 40);
        QCOMPARE(c1->value(), 2.0);                     // the panel shows it
        QVERIFY(!doc.model->project().gait.ik.refine);  // the paper's method: the swarm alone
        QVERIFY(w.psoPanel()->applyPreset(QStringLiteral("gaitswarm")));
        QVERIFY(settle(doc));
        QVERIFY(doc.model->project().gait.ik.pso == *withPsoPreset(QStringLiteral("gaitswarm"), want));
        QVERIFY(doc.model->project().gait.ik.refine);
        QCOMPARE(c1->value(), 1.49618);
        doc.model->undoStack()->undo();  // one undo step a preset
        QVERIFY(doc.model->project().gait.ik.pso == want && !doc.model->project().gait.ik.refine);
    }

    void scrollingThePanelNeverEditsAField()
    {
        // A wheel turned over the PSO panel scrolls it, even where the pointer passes over a number or a choice
        // box: a box takes the wheel only when it has the focus (a click or Tab). (QTest's wheel events are not
        // spontaneous, so Qt does not hand them on to the scroll area: that part was tried under Xvfb with
        // xdotool. What is checked here is that no field changes.)
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        FieldForm* form = w.psoPanel()->form();
        const PsoSettings before = doc.model->project().gait.ik.pso;
        const int undoSteps = doc.model->undoStack()->count();
        const auto wheel = [](QWidget* target) {
            const QPointF at(target->width() / 2.0, target->height() / 2.0);
            QWheelEvent e(at, target->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
            QApplication::sendEvent(target, &e);
        };
        for (const char* path : {"pso.c1", "pso.topology", "pso.time_budget_ms", "pso.local_search"}) {
            QWidget* box = form->editor(form->indexOf(QLatin1String(path)));
            QVERIFY(box && !box->hasFocus());
            wheel(box);
        }
        QVERIFY(doc.model->project().gait.ik.pso == before);
        QCOMPARE(doc.model->undoStack()->count(), undoSteps);
        QVERIFY2(form->message().isEmpty(), qPrintable(form->message()));  // nor a refused one (a time below 0)
        // With the focus, the box takes the wheel: c1 one step down.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        auto* c1 = qobject_cast<NumberBox*>(form->editor(form->indexOf(QStringLiteral("pso.c1"))));
        c1->setFocus();
        QTRY_VERIFY(c1->hasFocus());
        wheel(c1);
        QCOMPARE(doc.model->project().gait.ik.pso.c1, before.c1 - c1->singleStep());
        QVERIFY(settle(doc));
    }

    void stepOneIteration()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        doc.ik->setChain(IkChain::FreeArm);  // the paper's Fig. 5: the teaching view of eq. 9-10
        QVERIFY(settle(doc));
        QSignalSpy snaps(doc.ik, &IkController::snapshotChanged);
        doc.ik->startStepping();
        QTRY_VERIFY_WITH_TIMEOUT(doc.ik->snapshot() && doc.ik->snapshot()->iteration == 0 && snaps.size() >= 1, 5000);
        for (int k = 1; k <= 3; ++k) {
            const Eigen::MatrixXd before = doc.ik->snapshot()->positions;
            doc.ik->step();
            QTRY_VERIFY_WITH_TIMEOUT(doc.ik->snapshot()->iteration == k, 5000);
            QVERIFY(doc.ik->snapshot()->positions != before);
            QVERIFY(w.statusLine()->text().contains(QStringLiteral("iteration %1").arg(k)));
        }
        doc.ik->run();
        QVERIFY(settle(doc));
        QVERIFY(doc.ik->result()->converged());
    }

    void saveOpenExportAndABrokenFile()
    {
        QTemporaryDir dir;
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        Project p = doc.model->project();
        p.gait.steps = 3;
        p.gait.ik.pso.seed = 11;
        p.robot.biped.thigh.length = 0.08;
        doc.model->editProject(p, QStringLiteral("test edit"));
        QVERIFY(settle(doc));
        QVERIFY(w.windowTitle().contains(u'*') || w.isWindowModified());
        const QString path = dir.filePath(QStringLiteral("mine.json"));
        QVERIFY(w.saveTo(path));
        QVERIFY(!doc.model->isModified());
        QVERIFY(!w.isWindowModified());
        // Export: the same bytes as the CLI's file for the same project (time fields aside).
        const QString mine = dir.filePath(QStringLiteral("mine.csv")), cli = dir.filePath(QStringLiteral("cli.csv"));
        QCOMPARE(doc.walk->exportGait(mine), QString());
        QProcess run;
        run.start(QStringLiteral(GAITSWARM_CLI),
                  {QStringLiteral("gait"), QStringLiteral("--project"), path, QStringLiteral("--out"), cli});
        QVERIFY(run.waitForFinished(60000));
        QCOMPARE(run.exitCode(), 0);
        QFile a(mine), b(cli);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readAll(), b.readAll());  // the CSV has no time field
        // Open reproduces the project.
        MainWindow other(false);
        QVERIFY(other.openFile(path, false));
        QVERIFY(other.model()->project() == doc.model->project());
        QVERIFY(!other.model()->isModified());
        QVERIFY(other.windowTitle().contains(QLatin1String("GaitSwarm")));
        // A broken file: the message names the file and the field, and the open project is untouched.
        const QString broken = dir.filePath(QStringLiteral("broken.json"));
        QFile f(broken);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format":"gaitswarm-project","version":1,"robot":"default","gait":{"rate":900}})");
        f.close();
        const Project kept = other.model()->project();
        const QString e = other.model()->open(broken);
        QVERIFY2(e.contains(broken + QStringLiteral(": gait.rate = 900: must lie in [50, 200] Hz")), qPrintable(e));
        QVERIFY(other.model()->project() == kept);
        QCOMPARE(other.model()->filePath(), path);
    }

    void tryInPhysics()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        QSignalSpy done(doc.walk, &WalkController::simulationFinished);
        doc.model->setMode(DesignMode::Gait);
        doc.walk->simulate();  // off the UI thread
        QVERIFY(doc.walk->simulating());
        QVERIFY(done.wait(60000));
        QVERIFY(doc.walk->simulation());
        QCOMPARE(doc.walk->simulation()->frames.size(), doc.walk->gait()->frames.size());
        QVERIFY2(w.physicsReport().contains(QLatin1String("walked: stayed up to the end")),
                 qPrintable(w.physicsReport()));
        // The torque plot holds each joint's simulated torques, frame by frame, and the stall lines.
        auto* torques = w.findChild<TorquePlot*>();
        QVERIFY(torques);
        QCOMPARE(torques->customPlot()->graphCount(), 8);
        QCOMPARE(torques->customPlot()->graph(1)->data()->size(), int(doc.walk->simulation()->frames.size()));
        QCOMPARE(torques->customPlot()->graph(1)->data()->at(100)->value,
                 doc.walk->simulation()->frames[100].torques[1]);
        if (const QByteArray dir = qgetenv("GAITSWARM_DESIGNER_IMAGES"); !dir.isEmpty())
            QVERIFY(
                torques->customPlot()->savePng(QString::fromLocal8Bit(dir) + QStringLiteral("/torques.png"), 700, 300));
        // A new walk makes the old simulation stale: it is dropped, never shown against the wrong plan.
        Project p = doc.model->project();
        p.gait.stepLength = 0.03;
        doc.model->editProject(p, QStringLiteral("shorter steps"));
        QVERIFY(settle(doc));
        QVERIFY(!doc.walk->simulation());
        // Cancellable: a cancelled run is shown as cancelled, never as a result (tst_provenance holds runs in flight).
        doc.walk->simulate();
        doc.walk->cancelSimulation();
        QTRY_VERIFY_WITH_TIMEOUT(!doc.walk->simulating(), 10000);
        QVERIFY(!doc.walk->simulation());
        QVERIFY2(w.physicsReport().contains(QLatin1String("cancelled")), qPrintable(w.physicsReport()));
    }

    void screenshotsOfBothModes_data()
    {
        QTest::addColumn<QString>("mode");
        QTest::addRow("ik") << "ik";
        QTest::addRow("gait") << "gait";
    }
    void screenshotsOfBothModes()
    {
        QFETCH(QString, mode);
        QTemporaryDir dir;
        const QString png = dir.filePath(QStringLiteral("shot.png"));
        QProcess run;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));  // it must work with no display at all
        run.setProcessEnvironment(env);
        run.start(QStringLiteral(GAITSWARM_DESIGNER), {QStringLiteral("--screenshot"), png, QStringLiteral("--mode"),
                                                       mode, QStringLiteral("--size"), QStringLiteral("900x640")});
        QVERIFY(run.waitForFinished(60000));
        QVERIFY2(run.exitCode() == 0, run.readAllStandardError().constData());
        const QImage img(png);
        QCOMPARE(img.size(), QSize(900, 640));
        QVERIFY(countColour(img, qRgb(30, 90, 200)) > 50);   // the stance leg
        QVERIFY(countColour(img, qRgb(240, 140, 20)) > 50);  // the swing leg
        // Bad input exits 2.
        QProcess bad;
        bad.setProcessEnvironment(env);
        bad.start(QStringLiteral(GAITSWARM_DESIGNER),
                  {QStringLiteral("--screenshot"), png, QStringLiteral("--mode"), QStringLiteral("walk")});
        QVERIFY(bad.waitForFinished(60000));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(bad.readAllStandardError().contains("--mode walk"));
    }

    void screenshotsWaitForWhatTheyShow()
    {
        // The harness moves on the controllers' signals: the stepped swarm is drawn after its iterations (its best in
        // red, the view alone filling the window's width), and --physics draws the simulated robot over the plan.
        QTemporaryDir dir;
        const auto shoot = [&](const QString& name, QStringList args) {
            const QString png = dir.filePath(name);
            QProcess run;
            run.start(QStringLiteral(GAITSWARM_DESIGNER), QStringList{QStringLiteral("--screenshot"), png} + args);
            if (!run.waitForFinished(60000) || run.exitCode() != 0)
                qWarning() << run.readAllStandardError();
            return QImage(png);
        };
        const QImage swarm =
            shoot(QStringLiteral("swarm.png"),
                  {QStringLiteral("--chain"), QStringLiteral("free-arm"), QStringLiteral("--target"),
                   QStringLiteral("0.09,0.12"), QStringLiteral("--swarm"), QStringLiteral("8"),
                   QStringLiteral("--view-only"), QStringLiteral("--size"), QStringLiteral("900x700")});
        QCOMPARE(swarm.width(), 900);  // no dock beside the view
        QVERIFY2(swarm.height() >= 550, qPrintable(QString::number(swarm.height())));
        QVERIFY(countColour(swarm, qRgb(215, 40, 40)) > 50);  // the swarm's best
        const QStringList walk = {QStringLiteral("--mode"), QStringLiteral("gait"), QStringLiteral("--frame"),
                                  QStringLiteral("150"), QStringLiteral("--view-only")};
        const QImage plan = shoot(QStringLiteral("plan.png"), walk);
        const QImage physics = shoot(QStringLiteral("physics.png"), walk + QStringList{QStringLiteral("--physics")});
        QVERIFY(!plan.isNull() && plan.size() == physics.size());
        int differ = 0;
        for (int y = 0; y < plan.height(); ++y)
            for (int x = 0; x < plan.width(); ++x)
                differ += plan.pixel(x, y) != physics.pixel(x, y);
        QVERIFY2(differ > 1000, qPrintable(QString::number(differ)));  // the green ghost of the simulated robot
    }

    void withoutADisplayItSaysSo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addRow("no options") << QStringList{};
        // Options that only begin like -h, --help or --screenshot are not they (the window needs a display).
        QTest::addRow("-hx") << QStringList{QStringLiteral("-hx")};
        QTest::addRow("--helpful") << QStringList{QStringLiteral("--helpful")};
        QTest::addRow("--screenshots") << QStringList{QStringLiteral("--screenshots")};
    }
    void withoutADisplayItSaysSo()
    {
        QFETCH(QStringList, args);
        QProcess run;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(QLatin1String(v));
        run.setProcessEnvironment(env);
        run.start(QStringLiteral(GAITSWARM_DESIGNER), args);
        QVERIFY(run.waitForFinished(30000));
        QCOMPARE(run.exitStatus(), QProcess::NormalExit);
        QCOMPARE(run.exitCode(), 2);
        const QByteArray err = run.readAllStandardError();
        QCOMPARE(err.count('\n'), 1);
        QVERIFY(err.contains("--screenshot") && err.contains("gaitswarm-cli"));
    }
};

QTEST_MAIN(TestDesigner)
#include "tst_designer.moc"
