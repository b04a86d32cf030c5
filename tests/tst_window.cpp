// The window as a person uses it (issue 31), driven through the real MainWindow with keys and clicks (offscreen):
// what is drawn is what the status line describes, Undo is the project's wherever the focus is once an edit is
// committed, numbers and labels read as words and sensible numbers, and names are shown as the characters they are.

#include "base/units.h"
#include "exportdialog.h"
#include "fieldform.h"
#include "jointlimitsmodel.h"
#include "kinematics/robotvalidation.h"
#include "mainwindow.h"
#include "projectpanel.h"
#include "qualitypanel.h"
#include "robotview.h"
#include "support/designerparts.h"
#include "timeline.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHelpEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

using namespace gs;

namespace {

/// Waits until the document has no solve and no walk in flight, and the last results arrived.
bool settle(const DesignerParts& doc, int ms = 20000)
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

QAction* toolBarAction(const MainWindow& w, const char* bar, const QString& text)
{
    for (QAction* a : w.findChild<QToolBar*>(QLatin1String(bar))->actions())
        if (a->text() == text)
            return a;
    return nullptr;
}

/// The status line and the view agree: a status that says "converged" has the result's pose drawn, its foot on the
/// target by forward kinematics; any other status claims no solution.
/// The tool tip shown (Qt's own label, a window of its own), if any.
QLabel* visibleToolTip()
{
    for (QWidget* top : QApplication::topLevelWidgets())
        if (top->isVisible() && top->inherits("QTipLabel"))
            return qobject_cast<QLabel*>(top);
    return nullptr;
}

QString drawnAgainstStatus(const MainWindow& w)
{
    const QString status = w.statusLine()->text();
    const auto& r = w.ik()->result();
    if (!status.startsWith(QLatin1String("converged")))
        return status.contains(QLatin1String("converged")) ? QStringLiteral("status: ") + status : QString();
    if (!r || !r->converged())
        return QStringLiteral("\"%1\" without a converged result").arg(status);
    if (w.view()->pose() != r->angles)
        return QStringLiteral("\"%1\", but another pose drawn").arg(status);
    const auto model = w.view()->model();
    const Eigen::Vector2d foot = model->pose(w.view()->pose()).point(*model, w.ik()->point());
    if ((foot - w.ik()->target()).norm() > 1e-6)
        return QStringLiteral("\"%1\", the drawn foot %2 mm off the target")
            .arg(status)
            .arg((foot - w.ik()->target()).norm() * 1000);
    return {};
}

}  // namespace

class TestWindow : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    /// A joint-limit edit and its undo with Live off, then Live turned on: the leg drawn is always the one the
    /// status line describes.
    void theDrawnPoseIsTheOneTheStatusDescribes()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        QVERIFY(drawnAgainstStatus(w).isEmpty());
        QAction* live = toolBarAction(w, "ikBar", QStringLiteral("Live"));
        QVERIFY(live && live->isChecked());
        live->trigger();  // off
        QVERIFY(!doc.ik->liveSolve());
        JointLimitsModel* m = w.jointLimits();
        QVERIFY(m->setData(m->index(1, JointLimitsModel::MinDeg), -100.0));  // the knee
        QVERIFY(settle(doc));
        QVERIFY2(drawnAgainstStatus(w).isEmpty(), qPrintable(drawnAgainstStatus(w)));
        doc.model->undoStack()->undo();
        QVERIFY(settle(doc));
        QVERIFY2(drawnAgainstStatus(w).isEmpty(), qPrintable(drawnAgainstStatus(w)));
        live->trigger();  // on: the problem as it is now is solved
        QVERIFY(settle(doc));
        QVERIFY2(w.statusLine()->text().startsWith(QLatin1String("converged")), qPrintable(w.statusLine()->text()));
        QVERIFY2(drawnAgainstStatus(w).isEmpty(), qPrintable(drawnAgainstStatus(w)));
        // And with Live on throughout: an edit and its undo.
        QVERIFY(m->setData(m->index(1, JointLimitsModel::MinDeg), -100.0));
        QVERIFY(settle(doc));
        QVERIFY2(drawnAgainstStatus(w).isEmpty(), qPrintable(drawnAgainstStatus(w)));
        doc.model->undoStack()->undo();
        QVERIFY(settle(doc));
        QVERIFY2(w.statusLine()->text().startsWith(QLatin1String("converged")), qPrintable(w.statusLine()->text()));
        QVERIFY2(drawnAgainstStatus(w).isEmpty(), qPrintable(drawnAgainstStatus(w)));
    }

    /// Undo (Ctrl+Z) and Redo with the focus still in the box just edited: once the edit is committed (Enter), they
    /// undo and redo the project (the title's mark, the History); while a number is being typed, they are the text's.
    void undoInAFocusedBoxIsTheProjects()
    {
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        FieldForm* form = w.psoPanel()->form();
        auto* box = qobject_cast<NumberBox*>(form->editor(form->indexOf(QStringLiteral("pso.c1"))));
        QVERIFY(box && box->isVisible());
        const double c1 = doc.model->project().gait.ik.pso.c1;
        box->setFocus();
        QTRY_VERIFY(box->hasFocus());
        box->selectAll();
        QTest::keyClicks(box, QStringLiteral("1.5"));
        QTest::keyClick(box, Qt::Key_Return);
        QCOMPARE(doc.model->project().gait.ik.pso.c1, 1.5);
        QCOMPARE(doc.model->undoStack()->index(), 1);
        QVERIFY(w.isWindowModified());
        QVERIFY(box->hasFocus());
        QTest::keyClick(box, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc.model->undoStack()->index(), 0);
        QCOMPARE(doc.model->project().gait.ik.pso.c1, c1);
        QVERIFY(!w.isWindowModified());
        QCOMPARE(box->value(), c1);  // the box shows the project's value
        const QKeyCombination redo = QKeySequence(QKeySequence::Redo)[0];
        QTest::keyClick(box, redo.key(), redo.keyboardModifiers());
        QCOMPARE(doc.model->undoStack()->index(), 1);
        QCOMPARE(doc.model->project().gait.ik.pso.c1, 1.5);
        QVERIFY(w.isWindowModified());
        // Typing, not committed: Ctrl+Z takes back the typing, the project stays.
        QTest::keyClick(box, Qt::Key_End);
        QTest::keyClicks(box, QStringLiteral("9"));
        QVERIFY(!box->committed());
        QTest::keyClick(box, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc.model->undoStack()->index(), 1);
        QCOMPARE(doc.model->project().gait.ik.pso.c1, 1.5);
        QVERIFY(settle(doc));
    }

    /// The panels' rows read as words with their unit after the number, and a computed value reads as a number a
    /// person reads (4 significant digits) while it stays exact: tabbing through its box edits nothing.
    void numbersAndLabelsReadAsWords()
    {
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        QStringList labels;
        for (ProjectPanel* panel : {static_cast<ProjectPanel*>(w.psoPanel()), w.gaitPanel(), w.robotPanel()})
            for (QLabel* label : panel->form()->findChildren<QLabel*>())
                if (!label->text().isEmpty())  // the rows' labels (the refusal line is empty)
                    labels << label->text();
        QVERIFY(labels.size() > 30);
        for (const QString& label : labels)
            QVERIFY2(!label.contains(u'_') && !label.contains(u'.') && label.at(0).isUpper(), qPrintable(label));
        for (const char* words : {"Max joint speed", "Continuity weight", "COM weight", "COM height", "Torso pitch",
                                  "Angle tolerance", "Thigh length", "Thigh COM offset"})
            QVERIFY2(labels.contains(QLatin1String(words)), words);
        // The angle tolerance (1e-4 rad) in degrees.
        FieldForm* pso = w.psoPanel()->form();
        auto* angle = qobject_cast<NumberBox*>(pso->editor(pso->indexOf(QStringLiteral("pso.angle_tolerance_deg"))));
        QCOMPARE(angle->text(), QStringLiteral("0.00573 degrees"));
        // A computed value (as a COM drag leaves it), shown to 4 digits, kept exact.
        doc.model->setMode(DesignMode::Gait);
        const double height = 0.126536401857985;
        doc.model->editField(*findProjectField(QStringLiteral("gait.com_height")), height);
        QVERIFY(settle(doc));
        FieldForm* gait = w.gaitPanel()->form();
        auto* box = qobject_cast<NumberBox*>(gait->editor(gait->indexOf(QStringLiteral("gait.com_height"))));
        QTRY_VERIFY(box->isVisible());
        QCOMPARE(box->text(), QStringLiteral("0.1265 m"));
        const int steps = doc.model->undoStack()->count();
        box->setFocus();
        QTRY_VERIFY(box->hasFocus());
        QTest::keyClick(box, Qt::Key_Return);
        QTest::keyClick(box, Qt::Key_Tab);
        QCOMPARE(doc.model->project().gait.comHeight, height);
        QCOMPARE(doc.model->undoStack()->count(), steps);
        QVERIFY(settle(doc));
    }

    /// A robot whose names look like markup: the unsaved-changes question, the status line, the joint's tool tip
    /// and every label show the characters, never bold text or an image.
    void namesAreShownAsTheCharactersTheyAre()
    {
        const QString name = QStringLiteral("<b>x</b> <img src=x>");
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        Project p = doc.model->project();
        p.name = name;
        p.robot.type = RobotType::Chain;
        p.robot.name = name;
        p.robot.chain.base = {0.0, 0.15};
        p.robot.calibration.clear();  // the biped's servos: no joint of their names here
        p.robot.chain.links = {{0.075, 0.1, 0.03, {QStringLiteral("<b>hip</b>"), -kPi, kPi}},
                               {0.075, 0.1, 0.03, {QStringLiteral("<img src=knee>"), -kPi, kPi}}};
        doc.model->editProject(p, QStringLiteral("a robot named in markup"));
        QVERIFY(settle(doc));
        QVERIFY(w.windowTitle().startsWith(name));
        // Every label that shows a name shows it as plain text.
        int shown = 0;
        for (QLabel* label : w.findChildren<QLabel*>())
            if (label->text().contains(QLatin1String("<b>")) || label->text().contains(QLatin1String("<img"))) {
                ++shown;
                QVERIFY2(label->textFormat() == Qt::PlainText, qPrintable(label->text()));
            }
        QVERIFY(w.statusLine()->textFormat() == Qt::PlainText);
        // A joint's tool tip: the first point of the drawn pose that is a joint shows its name, escaped.
        QLabel* tip = nullptr;
        const auto model = w.view()->model();
        QVERIFY2(model, qPrintable(formatErrors(validate(p.robot))));
        for (const Eigen::Vector2d& at : model->pose(w.view()->pose()).points) {
            const QPoint p = w.view()->toScreen(at).toPoint();
            QHelpEvent help(QEvent::ToolTip, p, w.view()->mapToGlobal(p));
            QApplication::sendEvent(w.view(), &help);
            if ((tip = visibleToolTip()))
                break;
        }
        QVERIFY(tip);
        QVERIFY2(tip->text().contains(QLatin1String("&lt;b&gt;hip&lt;/b&gt;")) ||
                     tip->text().contains(QLatin1String("&lt;img src=knee&gt;")),
                 qPrintable(tip->text()));
        // Closing with the edit unsaved asks about the project by its name: as the characters.
        QString question;
        Qt::TextFormat format = Qt::RichText;
        QTimer::singleShot(0, this, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                question = box->text();
                format = box->textFormat();
                box->button(QMessageBox::Cancel)->click();
            }
        });
        QVERIFY(!w.close());
        QVERIFY2(question.startsWith(name), qPrintable(question));
        QCOMPARE(format, Qt::PlainText);
    }

    /// Help > Keyboard shortcuts lists every key of the window: the emergency stop's two and Try in physics too.
    void theShortcutListHasEveryKey()
    {
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QString list;
        QTimer::singleShot(0, this, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                list = box->text();
                box->button(QMessageBox::Ok)->click();
            }
        });
        const QKeyCombination help = QKeySequence(QKeySequence::HelpContents)[0];
        QTest::keyClick(&w, help.key(), help.keyboardModifiers());
        for (const char* s : {"Emergency stop", "Shift+Esc", "F12", "Try in physics", "Ctrl+Shift+P", "Undo", "Ctrl+Z"})
            QVERIFY2(list.contains(QLatin1String(s)), qPrintable(QStringLiteral("%1 not in %2").arg(s, list)));
    }

    /// A flagged frame clicked in the Quality panel is the frame the timeline then shows: the same number.
    void aFlaggedFrameIsTheFrameItNames()
    {
        MainWindow w(false);
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const DesignerParts doc = partsOf(w);
        doc.model->setMode(DesignMode::Gait);
        QVERIFY(settle(doc));
        Gait flagged = *doc.walk->gait();
        flagged.frames[131].status = StopReason::MaxIterations;  // one frame that did not converge
        w.qualityPanel()->setGait(flagged, {});
        w.findChild<QDockWidget*>(QStringLiteral("qualityDock"))->raise();
        auto* list = w.qualityPanel()->findChild<QListWidget*>(QStringLiteral("flaggedFrames"));
        QTRY_VERIFY(list->isVisible());
        QCOMPARE(list->count(), 1);
        const QString named = list->item(0)->text().section(u' ', 0, 1);  // "frame N"
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
        QTRY_COMPARE(doc.walk->currentFrame(), 131);
        QString shown;
        for (QLabel* label : w.timeline()->findChildren<QLabel*>())
            if (label->text().contains(QLatin1String("(frame ")))
                shown = label->text().section(QStringLiteral("(frame "), 1).section(u' ', 0, 0);
        QCOMPARE(named, QStringLiteral("frame %1").arg(shown));
    }

    /// File > Export for the controller closes on writing; the status bar then says what was written where.
    void anExportSaysWhereItWrote()
    {
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const DesignerParts doc = partsOf(w);
        doc.model->setMode(DesignMode::Gait);
        QVERIFY(settle(doc));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("walk.h"));
        QTimer::singleShot(0, this, [&] {
            if (auto* d = qobject_cast<ExportDialog*>(QApplication::activeModalWidget())) {
                d->path()->setText(path);
                d->exportButton()->click();
            }
        });
        w.findChild<QAction*>(QStringLiteral("exportForController"))->trigger();
        QVERIFY(QFile::exists(path));
        QVERIFY2(w.statusBar()->currentMessage().contains(path), qPrintable(w.statusBar()->currentMessage()));
    }

    /// "Watch the swarm think" as the README has it (Free arm, Reset swarm, Step): the swarm starts away from the
    /// target, comes closer step by step, and its particles are drawn in a colour of their own.
    void theSteppedSwarmStartsAwayAndIsSeen()
    {
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        doc.ik->setChain(IkChain::FreeArm);
        QVERIFY(settle(doc));
        QVERIFY(doc.ik->result() && doc.ik->result()->converged());  // a solved arm: the start of the README's step
        QSignalSpy shown(doc.ik, &IkController::snapshotChanged);
        toolBarAction(w, "ikBar", QStringLiteral("Reset swarm"))->trigger();
        QVERIFY(shown.wait(10000));
        QCOMPARE(doc.ik->snapshot()->iteration, 0);
        const double start = doc.ik->snapshot()->bestFitness;
        QVERIFY2(start > 1e-6, qPrintable(QString::number(start)));  // the best more than 1 mm from the target
        QAction* step = toolBarAction(w, "ikBar", QStringLiteral("Step"));
        for (int i = 1; i <= 20; ++i) {
            step->trigger();
            QTRY_COMPARE(doc.ik->snapshot()->iteration, i);
        }
        QVERIFY2(doc.ik->snapshot()->bestFitness < start, qPrintable(QString::number(doc.ik->snapshot()->bestFitness)));
        // The particles' ghosts: blue, far from the grid's grey (and from the best's red).
        QApplication::processEvents();
        const QImage view = w.view()->grab().toImage();
        int blue = 0;
        for (int y = 0; y < view.height(); ++y)
            for (int x = 0; x < view.width(); ++x) {
                const QColor c = view.pixelColor(x, y);
                blue += c.blue() - c.red() > 60;
            }
        QVERIFY2(blue > 500, qPrintable(QString::number(blue)));
    }

    /// A refused joint limit is said right under the table, in the table's words, each reason once.
    void aRefusedLimitIsSaidUnderTheCellInWords()
    {
        MainWindow w(false);
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("limitsDock"));
        dock->raise();
        QTableView* view = w.jointLimitsView();
        QTRY_VERIFY(view->isVisible());
        JointLimitsModel* m = w.jointLimits();
        QVERIFY(!m->setData(m->index(0, JointLimitsModel::MaxDeg), 120.0));  // outside both hip servos' range
        const QString message = w.limitsMessage();
        QVERIFY2(message.startsWith(QStringLiteral("Hip max 120°: ")) &&
                     !message.contains(QLatin1String("calibration[")) &&
                     message.count(QLatin1String("must contain")) == 1 &&
                     message.contains(QLatin1String("left_hip, right_hip")),
                 qPrintable(message));
        QLabel* said = nullptr;
        for (QLabel* label : dock->findChildren<QLabel*>())
            if (label->text() == message)
                said = label;
        QVERIFY(said);
        QApplication::processEvents();
        const QRect cell = view->visualRect(m->index(0, JointLimitsModel::MaxDeg));
        const int below = said->mapTo(dock, QPoint(0, 0)).y() - view->viewport()->mapTo(dock, cell.bottomLeft()).y();
        QVERIFY2(below >= 0 && below < 150, qPrintable(QString::number(below)));
    }

    /// File > Save As and File > Export gait suggest a folder and a name: the project's (not the home folder,
    /// nameless).
    void fileDialogsSuggestAName()
    {
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        QStringList suggested;
        const auto answer = [&] {
            QTimer::singleShot(0, this, [&] {
                if (auto* d = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                    suggested << d->selectedFiles().value(0);
                    d->reject();
                }
            });
        };
        for (const QString& text : {QStringLiteral("Save &As…"), QStringLiteral("&Export gait…")})
            for (QAction* a : w.findChildren<QAction*>())
                if (a->text() == text) {
                    answer();
                    a->trigger();
                }
        QCOMPARE(suggested.size(), 2);
        QCOMPARE(QFileInfo(suggested[0]).fileName(), doc.model->displayName() + QStringLiteral(".json"));
        QCOMPARE(QFileInfo(suggested[1]).fileName(), doc.model->displayName() + QStringLiteral(".csv"));
    }

    /// The PSO panel's preset box names the preset the settings are, through a preset, an edit and its undo.
    void thePresetBoxNamesTheActivePreset()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        QComboBox* presets = w.psoPanel()->presets();
        QCOMPARE(presets->currentIndex(), 0);
        QCOMPARE(presets->currentText(), QStringLiteral("Preset: GaitSwarm default (apply another…)"));
        presets->activated(presets->findData(QStringLiteral("paper")));  // as a pick from the list does
        QCOMPARE(presets->currentText(), QStringLiteral("Preset: paper (apply another…)"));
        doc.model->editField(*findProjectField(QStringLiteral("pso.c1")), 1.7);
        QCOMPARE(presets->currentText(), QStringLiteral("Preset: your own settings (apply one…)"));
        doc.model->undoStack()->undo();
        QCOMPARE(presets->currentText(), QStringLiteral("Preset: paper (apply another…)"));
        // Back to the default before waiting: the paper's pure swarm makes every walk frame search 5000 iterations
        // (minutes under the sanitizers); the newer walk supersedes that one.
        presets->activated(presets->findData(QStringLiteral("gaitswarm")));
        QCOMPARE(presets->currentText(), QStringLiteral("Preset: GaitSwarm default (apply another…)"));
        QVERIFY(settle(doc));
    }

    /// A PSO field the chosen model does not use is disabled: w only for the constant inertia, chi only for
    /// constriction, the refinement's numbers only with it on.
    void fieldsTheModelDoesNotUseAreDisabled()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        FieldForm* form = w.psoPanel()->form();
        const auto enabled = [form](const char* path) {
            return form->editor(form->indexOf(QLatin1String(path)))->isEnabled();
        };
        QCOMPARE(doc.model->project().gait.ik.pso.inertia, InertiaMode::Constant);
        QVERIFY(enabled("pso.w") && !enabled("pso.chi") && !enabled("pso.inertia_start") &&
                enabled("pso.refine_below"));
        QVERIFY(w.psoPanel()->applyPreset(QStringLiteral("constriction")));
        QVERIFY(!enabled("pso.w") && enabled("pso.chi"));
        QVERIFY(w.psoPanel()->applyPreset(QStringLiteral("paper")));
        QVERIFY(!doc.model->project().gait.ik.refine);
        QVERIFY(!enabled("pso.refine_below") && !enabled("pso.refine_iterations"));
        doc.model->undoStack()->undo();
        doc.model->undoStack()->undo();
        QVERIFY(enabled("pso.w") && !enabled("pso.chi") && enabled("pso.refine_below"));
        QVERIFY(settle(doc));
    }
};

QTEST_MAIN(TestWindow)
#include "tst_window.moc"
