// Benchmarks of the designer window (QBENCHMARK; not a test): the robot view's repaint with the whole swarm drawn,
// the time from a drop to the solved pose drawn, the longest UI stall during a scripted live drag (idle, and while
// the walk is being tuned on every core), and the walk's
// regeneration after one edit. Run offscreen:
//   QT_QPA_PLATFORM=offscreen ./build-bench/bench/bench_designer -iterations 200

#include "ik/iksolver.h"
#include "mainwindow.h"
#include "robotview.h"
#include "support/designerparts.h"
#include "tunedialog.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QProgressBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

using namespace gs;

namespace {
bool settle(const DesignerParts& doc)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 20000) {
        QApplication::processEvents(QEventLoop::AllEvents, 5);
        if (!doc.ik->solving() && !doc.walk->generating())
            return true;
    }
    return false;
}
}  // namespace

class BenchDesigner : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void repaintWithTheSwarm_data()
    {
        QTest::addColumn<int>("particles");
        QTest::addRow("24 particles") << 24;
        QTest::addRow("200 particles") << 200;
    }
    void repaintWithTheSwarm()
    {
        QFETCH(int, particles);
        // A real snapshot of the robot leg's swarm, drawn into an 800x600 image, as paintEvent draws the widget.
        DesignerSession doc;
        QVERIFY(settle(doc));
        IkSettings s = doc.model->project().gait.ik;
        s.pso.particles = particles;
        s.refine = false;
        s.pso.maxIterations = 3;
        std::optional<SwarmSnapshot> snap;
        PsoControl c;
        c.snapshotIntervalMs = 0;
        c.onSnapshot = [&](const SwarmSnapshot& x) { snap = x; };
        IkSolver(doc.ik->model(), s).solve(doc.ik->goal(), c);
        QVERIFY(snap && snap->pointsX.cols() == particles);
        RobotView view;
        view.resize(800, 600);
        view.setModel(doc.ik->model());
        view.setPose(doc.ik->pose());
        view.setSwarm(snap);
        view.setTarget(doc.ik->target());
        view.fit();
        QImage image(view.size() * view.devicePixelRatio(), QImage::Format_ARGB32_Premultiplied);
        QBENCHMARK { view.render(&image); }
    }

    void dropToSolvedPoseDrawn()
    {
        // From the release of a drag to the solved pose on screen: the undo command, the solve on the pool, the
        // result back on the UI thread, the view repainted. Median of 51 drops.
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        std::vector<double> ms;
        for (int i = 0; i < 51; ++i) {
            const Eigen::Vector2d from = doc.ik->target(), to = from + Eigen::Vector2d(i % 2 ? 0.01 : -0.01, 0.005);
            QSignalSpy done(doc.ik, &IkController::solveFinished);
            QElapsedTimer t;
            t.start();
            doc.ik->moveTarget(from, to);
            QVERIFY(done.wait(5000));
            w.view()->repaint();
            ms.push_back(t.nsecsElapsed() / 1e6);
        }
        std::sort(ms.begin(), ms.end());
        qInfo("drop to solved pose drawn: median %.2f ms, max %.2f ms (51 drops)", ms[ms.size() / 2], ms.back());
    }

    void longestStallDuringALiveDrag_data()
    {
        QTest::addColumn<bool>("tuning");
        QTest::addRow("idle") << false;
        QTest::addRow("while tuning the walk") << true;  // Solve > Tune the walk... running on every core
    }
    void longestStallDuringALiveDrag()
    {
        QFETCH(bool, tuning);
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        TuneDialog tuner(doc.walk, &w);
        if (tuning) {
            tuner.show();
            tuner.start();
            QTRY_VERIFY_WITH_TIMEOUT(tuner.findChild<QProgressBar*>()->value() > 1, 60000);  // into the swarm
        }
        QElapsedTimer clock;
        clock.start();
        qint64 last = 0, worst = 0;
        QTimer probe;
        probe.setInterval(1);
        connect(&probe, &QTimer::timeout, [&] {
            const qint64 now = clock.nsecsElapsed();
            if (last)
                worst = std::max(worst, now - last);
            last = now;
        });
        probe.start();
        RobotView* view = w.view();
        const QPointF from = view->toScreen(doc.ik->target());
        QTest::mousePress(view, Qt::LeftButton, {}, from.toPoint());
        for (int i = 1; i <= 100; ++i) {
            const QPointF p = from + QPointF(i * 0.6, -i * 0.3);
            QMouseEvent move(QEvent::MouseMove, p, view->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
            QTest::qWait(4);
        }
        QTest::mouseRelease(view, Qt::LeftButton, {}, (from + QPointF(60, -30)).toPoint());
        QVERIFY(settle(doc));
        qInfo("longest UI stall during a live drag of 100 moves%s: %.2f ms", tuning ? " while tuning" : "",
              worst / 1e6);
        if (tuning)
            QVERIFY(tuner.running());  // the run went on throughout
        tuner.stopRun();
    }

    void walkAfterOneEdit()
    {
        // An edit to the walk (the step length), to the regenerated walk back on the UI thread. Median of 21.
        DesignerSession doc;
        QVERIFY(settle(doc));
        std::vector<double> ms;
        for (int i = 0; i < 21; ++i) {
            Project p = doc.model->project();
            p.gait.stepLength = 0.04 + 0.001 * ((i + 1) % 2);  // every edit changes the walk
            QSignalSpy done(doc.walk, &WalkController::gaitFinished);
            QElapsedTimer t;
            t.start();
            doc.model->editProject(p, QStringLiteral("step length"));
            QVERIFY(done.wait(10000));
            ms.push_back(t.nsecsElapsed() / 1e6);
        }
        std::sort(ms.begin(), ms.end());
        qInfo("walk regenerated after one edit: median %.2f ms, max %.2f ms (21 edits, %zu frames)", ms[ms.size() / 2],
              ms.back(), doc.walk->gait()->frames.size());
    }
};

QTEST_MAIN(BenchDesigner)
#include "bench_designer.moc"
