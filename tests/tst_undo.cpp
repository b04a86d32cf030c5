// Undo as actions: each command holds only what its action changed (a field's old and new value, a keyframe
// before and after), the History reads as the action, edits merge only within one gesture, and undoing and redoing
// 1000 random edits returns the project to each earlier state exactly.

#include "fieldform.h"
#include "gait/gaitfields.h"
#include "gesture.h"
#include "projectpanel.h"
#include "support/designerparts.h"
#include "undocommands.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTest>

#include <random>

using namespace gs;

namespace {

const ProjectField& field(const char* path)
{
    const ProjectField* f = findProjectField(QLatin1String(path));
    if (!f)
        qFatal("no field %s", path);
    return *f;
}

QString topText(const DesignerParts& doc) { return doc.model->undoStack()->text(doc.model->undoStack()->index() - 1); }

/// A random value for `f` inside its range (file units), as an internal value.
double randomValue(const ProjectField& f, const Project& p, std::mt19937& rng)
{
    const FieldInfo& i = f.info;
    if (i.type == FieldType::Boolean)
        return double(rng() % 2);
    if (i.type == FieldType::Choice)
        return double(rng() % unsigned(i.nameCount));
    const double now = f.fileValue(p);
    double lo = std::isfinite(i.min) ? i.min : now - 1.0 - std::abs(now);
    double hi = std::isfinite(i.max) ? i.max : now + 1.0 + std::abs(now);
    if (i.type == FieldType::Integer)  // a short walk, a small swarm: the test is about undo, not about work
        hi = std::min(hi, lo + 50.0);
    double v = std::uniform_real_distribution<double>(lo, hi)(rng);
    if (i.type == FieldType::Integer)
        v = std::round(v);
    return v * i.scale;
}

}  // namespace

class TestUndo : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void historyReadsAsActions()
    {
        DesignerSession doc;
        doc.model->editField(field("gait.period"), 0.6);
        QCOMPARE(topText(doc), QStringLiteral("gait.period 0.8 s -> 0.6 s"));
        doc.model->editField(field("robot.thigh.length"), 0.08);
        QCOMPARE(topText(doc), QStringLiteral("robot.thigh.length 0.075 m -> 0.08 m"));
        const ProjectField hipMax = jointLimitField(doc.model->project().robot, 0, true);
        doc.model->editField(hipMax, 80.0 * hipMax.info.scale);
        QCOMPARE(topText(doc), QStringLiteral("robot.joints.hip.max_deg 90 degrees -> 80 degrees"));
        QCOMPARE(doc.model->project().robot.biped.hip.maxRad, 80.0 * hipMax.info.scale);
        doc.model->addKeyframe({0.4, 0.01, 0.02, 2});
        QCOMPARE(topText(doc), QStringLiteral("Add keyframe 0 (step 2, phase 0.40, 10.0 mm forward, 20.0 mm up)"));
        const auto keyTable = swingKeyframeFields();
        const int phase = int(findField(keyTable, QStringLiteral("phase")) - keyTable.data());
        doc.model->editField(keyframeField(0, phase), 0.6);
        QCOMPARE(topText(doc), QStringLiteral("gait.keyframes[0].phase 0.4 -> 0.6"));
        doc.model->deleteKeyframe(0);
        QCOMPARE(topText(doc), QStringLiteral("Delete keyframe 0 (step 2, phase 0.60, 10.0 mm forward, 20.0 mm up)"));
        doc.ik->moveTarget({0.05, 0.02}, {0.06, 0.03});
        QCOMPARE(topText(doc), QStringLiteral("target (50.0, 20.0) mm -> (60.0, 30.0) mm"));
        QCOMPARE(doc.model->undoStack()->count(), 7);
    }

    /// Two edits of one field merge only when they are of one gesture; minutes apart they are two steps.
    void editsMergeOnlyWithinOneGesture()
    {
        DesignerSession doc;
        const ProjectField& period = field("gait.period");
        const quint64 g = newGesture();
        doc.model->editField(period, 0.7, g);
        doc.model->editField(period, 0.6, g);
        QCOMPARE(doc.model->undoStack()->count(), 1);
        QCOMPARE(topText(doc), QStringLiteral("gait.period 0.8 s -> 0.6 s"));
        doc.model->editField(period, 0.5, newGesture());  // the same field, another gesture
        doc.model->editField(period, 0.55);               // no gesture: merges with nothing
        doc.model->editField(period, 0.56);
        QCOMPARE(doc.model->undoStack()->count(), 4);
        const quint64 h = newGesture();
        doc.model->editField(field("gait.step_length"), 0.03, h);
        doc.model->editField(period, 0.6, h);  // one gesture, another field: a step of its own
        QCOMPARE(doc.model->undoStack()->count(), 6);
        const quint64 back = newGesture();
        doc.model->editField(period, 0.9, back);
        doc.model->editField(period, 0.6, back);  // edited back where it was within the gesture: no step at all
        QCOMPARE(doc.model->undoStack()->count(), 6);
        doc.model->undoStack()->undo();
        doc.model->undoStack()->undo();
        QCOMPARE(doc.model->project().gait.period, 0.56);
    }

    /// The same through the panel: one box's edits from focus in to focus out are one step; after the focus
    /// left and came back, the next edit is a new step.
    void aBoxEditIsOneStepFromFocusInToFocusOut()
    {
        DesignerSession doc;
        ProjectPanel* panel = makeGaitPanel(doc.model);
        panel->resize(400, 800);
        panel->show();
        QVERIFY(QTest::qWaitForWindowActive(panel));
        FieldForm* form = panel->form();
        auto* period = qobject_cast<QDoubleSpinBox*>(form->editor(form->indexOf(QStringLiteral("gait.period"))));
        auto* steps = form->editor(form->indexOf(QStringLiteral("gait.steps")));
        QVERIFY(period && steps);
        period->setFocus();
        QTRY_VERIFY(period->hasFocus());
        QTest::keyClick(period, Qt::Key_Up);  // three arrow steps, one gesture
        QTest::keyClick(period, Qt::Key_Up);
        QTest::keyClick(period, Qt::Key_Up);
        QCOMPARE(doc.model->undoStack()->count(), 1);
        const double up = doc.model->project().gait.period;
        QVERIFY(up > 0.8);
        steps->setFocus();
        QTRY_VERIFY(steps->hasFocus());
        period->setFocus();
        QTRY_VERIFY(period->hasFocus());
        QTest::keyClick(period, Qt::Key_Down);
        QCOMPARE(doc.model->undoStack()->count(), 2);
        doc.model->undoStack()->undo();
        QCOMPARE(doc.model->project().gait.period, up);
        doc.model->undoStack()->undo();
        QCOMPARE(doc.model->project().gait.period, 0.8);
        delete panel;
    }

    /// A drag of the swing foot is one keyframe command: added, then moved, merged; undo takes it away whole.
    void aSwingFootDragIsOneKeyframeCommand()
    {
        DesignerSession doc;
        doc.model->setMode(DesignMode::Gait);
        QTRY_VERIFY_WITH_TIMEOUT(doc.walk->gait().has_value(), 10000);
        const Gait& g = *doc.walk->gait();
        int frame = 0;
        while (g.frames[size_t(frame)].phase == GaitPhase::DoubleSupport)
            ++frame;
        frame += 20;
        const Eigen::Vector2d at = g.frames[size_t(frame)].swing;
        const quint64 drag = newGesture();
        for (int k = 1; k <= 5; ++k)
            QCOMPARE(doc.walk->dragSwingFoot(frame, at + Eigen::Vector2d(0.002 * k, 0.003 * k), drag), QString());
        QCOMPARE(doc.model->undoStack()->count(), 1);
        QVERIFY(topText(doc).startsWith(QLatin1String("Add keyframe 0")));
        QCOMPARE(doc.model->project().gait.keyframes.size(), size_t(1));
        const SwingKeyframe last = doc.model->project().gait.keyframes[0];
        QVERIFY(doc.walk->dragSwingFoot(frame, at + Eigen::Vector2d(0.0, 0.02), newGesture()).isEmpty());
        QCOMPARE(doc.model->undoStack()->count(), 2);  // a second drag of the same keyframe: a move of its own
        QVERIFY(topText(doc).startsWith(QLatin1String("Move keyframe 0")));
        doc.model->undoStack()->undo();
        QCOMPARE(doc.model->project().gait.keyframes[0], last);
        doc.model->undoStack()->undo();
        QVERIFY(doc.model->project().gait.keyframes.empty());
    }

    /// 1000 random actions (field edits of every panel's fields, joint limits, keyframes added, set and deleted,
    /// some within a gesture), then undo to the start and redo to the end: each state exactly as it was.
    void undoAndRedoOfRandomEditsRestoreEachState()
    {
        DesignerSession doc;
        doc.model->setMode(DesignMode::Gait);
        QUndoStack& stack = *doc.model->undoStack();
        stack.setUndoLimit(0);
        std::mt19937 rng(1000);
        std::vector<Project> states{doc.model->project()};
        quint64 gesture = 0;
        const std::vector<ProjectField>& fields = projectFields();
        for (int i = 0; i < 1000; ++i) {
            const Project& p = doc.model->project();
            const int keys = int(p.gait.keyframes.size());
            const unsigned kind = rng() % 10;
            if (rng() % 4 == 0)  // now and then a new gesture; the rest continue the last one or have none
                gesture = rng() % 2 ? newGesture() : 0;
            if (kind < 6) {
                const ProjectField& f = fields[rng() % fields.size()];
                doc.model->editField(f, randomValue(f, p, rng), gesture);
            } else if (kind == 6) {
                const ProjectField f = jointLimitField(p.robot, int(rng() % 3), rng() % 2);
                doc.model->editField(f, f.get(p) + std::uniform_real_distribution<double>(-0.2, 0.2)(rng), gesture);
            } else if (kind == 7 || keys == 0) {
                doc.model->addKeyframe({std::uniform_real_distribution<double>(0.05, 0.95)(rng), 0.001 * (rng() % 20),
                                        0.001 * (rng() % 20), int(rng() % 5)});
            } else if (kind == 8) {
                const ProjectField f = keyframeField(int(rng() % unsigned(keys)), int(rng() % 4));
                doc.model->editField(f, randomValue(f, p, rng), gesture);
            } else {
                doc.model->deleteKeyframe(int(rng() % unsigned(keys)));
            }
            states.resize(size_t(stack.index()) + 1);  // a merge replaces the top state; an obsolete one drops it
            states.back() = doc.model->project();
        }
        QVERIFY2(stack.count() > 700, qPrintable(QString::number(stack.count())));  // most edits are steps
        QCOMPARE(size_t(stack.count()) + 1, states.size());
        for (int k = stack.index(); k > 0; --k) {
            stack.undo();
            QVERIFY2(doc.model->project() == states[size_t(k) - 1],
                     qPrintable(QStringLiteral("undo to %1").arg(k - 1)));
        }
        QVERIFY(doc.model->project() == defaultProject());
        for (size_t k = 1; k < states.size(); ++k) {
            stack.redo();
            QVERIFY2(doc.model->project() == states[k], qPrintable(QStringLiteral("redo to %1").arg(k)));
        }
    }
};

QTEST_MAIN(TestUndo)
#include "tst_undo.moc"
