// The project model and the two controllers that observe it: each change says what it touched (the robot, the
// walk's inputs, the IK playground's problem), the revisions advance with exactly those, each controller re-solves
// only what depends on the change (and the playground only while it is shown), and the edits that used to live in
// the window (joint limits, the COM-height drag) are one undo step each or a refusal that names the field.

#include "gesture.h"
#include "support/designerparts.h"

#include <QSignalSpy>
#include <QTest>

using namespace gs;

Q_DECLARE_METATYPE(gs::ProjectChange)

namespace {

const ProjectField& field(const QString& path)
{
    const ProjectField* f = findProjectField(path);
    if (!f)
        qFatal("no field %s", qPrintable(path));
    return *f;
}

bool settle(const DesignerParts& doc)
{
    return QTest::qWaitFor([&] { return !doc.ik->solving() && !doc.walk->generating(); }, 20000);
}

}  // namespace

class TestProjectModel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void eachChangeSaysWhatItTouched_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<double>("value");  // internal units
        QTest::addColumn<bool>("robot");
        QTest::addColumn<bool>("walk");
        QTest::addColumn<bool>("ik");
        QTest::addRow("a period: the walk alone") << "gait.period" << 0.6 << false << true << false;
        QTest::addRow("a step length: the walk alone") << "gait.step_length" << 0.03 << false << true << false;
        QTest::addRow("the torso pitch: the walk and the goal")
            << "gait.torso_pitch_deg" << 0.05 << false << true << true;
        QTest::addRow("a swarm setting: the IK and the walk it solves") << "pso.c1" << 1.2 << false << true << true;
        QTest::addRow("a thigh: everything") << "robot.thigh.length" << 0.08 << true << true << true;
    }
    void eachChangeSaysWhatItTouched()
    {
        QFETCH(QString, path);
        QFETCH(double, value);
        QFETCH(bool, robot);
        QFETCH(bool, walk);
        QFETCH(bool, ik);
        DesignerSession doc;
        doc.ik->solve();  // as the window starts
        doc.walk->regenerate();
        QVERIFY(settle(doc));
        QVERIFY(doc.ik->result() && doc.walk->gait());
        const Revision before = doc.model->revision();
        const quint64 problem = doc.ik->problemRevision();
        QSignalSpy changed(doc.model, &ProjectModel::projectChanged);
        QSignalSpy solves(doc.ik, &IkController::solveStarted);
        QSignalSpy walks(doc.walk, &WalkController::gaitStarted);
        doc.model->editField(field(path), value);
        QCOMPARE(changed.size(), 1);
        const auto c = changed.at(0).at(0).value<ProjectChange>();
        QCOMPARE(c.robot, robot);
        QCOMPARE(c.walk, walk);
        QCOMPARE(c.ik, ik);
        QCOMPARE(doc.model->revision().project, before.project + 1);
        QCOMPARE(doc.model->revision().walk, before.walk + (walk ? 1 : 0));
        QCOMPARE(doc.ik->problemRevision() > problem, ik);  // the playground's problem is new exactly when touched
        QCOMPARE(solves.size(), ik ? 1 : 0);                // the playground is shown (the default mode)
        QCOMPARE(walks.size(), walk ? 1 : 0);
        QVERIFY(settle(doc));
        QCOMPARE(doc.ik->resultRevision(), doc.ik->problemRevision());
        QCOMPARE(doc.walk->gaitRevision(), doc.model->revision().walk);
    }

    void thePlaygroundIsSolvedWhenShownNotBefore()
    {
        DesignerSession doc;
        QVERIFY(settle(doc));
        doc.model->setMode(DesignMode::Gait);
        QVERIFY(settle(doc));
        QSignalSpy solves(doc.ik, &IkController::solveStarted);
        doc.model->editField(field(QStringLiteral("robot.thigh.length")), 0.08);
        QCOMPARE(solves.size(), 0);              // the gait designer is shown: no solve for a hidden playground
        QVERIFY(!doc.ik->result().has_value());  // and the old robot's result is gone
        doc.model->setMode(DesignMode::Ik);
        QCOMPARE(solves.size(), 1);
        QVERIFY(settle(doc));
        QCOMPARE(doc.ik->resultRevision(), doc.ik->problemRevision());
    }

    void jointLimitsAreOneStepPerLimit()
    {
        DesignerSession doc;
        const Project start = doc.model->project();
        RobotDescription r = start.robot;
        r.biped.knee.minRad -= 0.1;
        r.biped.hip.maxRad -= 0.2;
        QCOMPARE(doc.model->editJointLimits(r), QString());
        QVERIFY(doc.model->project().robot == r);
        QUndoStack* undo = doc.model->undoStack();
        QCOMPARE(undo->count(), 2);
        QVERIFY(undo->text(0).startsWith(QLatin1String("robot.joints.hip.max_deg")));
        QVERIFY(undo->text(1).startsWith(QLatin1String("robot.joints.knee.min_deg")));
        undo->undo();
        undo->undo();
        QVERIFY(doc.model->project() == start);
        // Nothing changed: no step.
        QCOMPARE(doc.model->editJointLimits(start.robot), QString());
        QCOMPARE(undo->index(), 0);
    }

    void aComHeightTheLegsCannotReachIsRefusedByName()
    {
        DesignerSession doc;
        QVERIFY(settle(doc));
        const Project start = doc.model->project();
        const quint64 g = newGesture();
        QCOMPARE(doc.walk->dragComHeight(0.14, g), QString());
        QCOMPARE(doc.walk->dragComHeight(0.13, g), QString());
        QCOMPARE(doc.model->undoStack()->count(), 1);  // one drag, one step
        QCOMPARE(doc.model->project().gait.comHeight, 0.13);
        const QString e = doc.walk->dragComHeight(0.5, g);  // above the standing COM
        QVERIFY2(e.contains(QLatin1String("gait.com_height")) && e.contains(QLatin1String("0.5")), qPrintable(e));
        QCOMPARE(doc.model->project().gait.comHeight, 0.13);
        QCOMPARE(doc.model->undoStack()->count(), 1);
        doc.model->undoStack()->undo();
        QVERIFY(doc.model->project() == start);
    }
};

QTEST_MAIN(TestProjectModel)
#include "tst_projectmodel.moc"
