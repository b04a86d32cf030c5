// Solve ▸ Tune the walk…, driven with real widgets (offscreen): start, progress, the best walk drawn, cancel keeping
// the best so far, apply in one undo step, undo; a run of a project edited meanwhile is never applied.

#include "qcustomplotinclude.h"
#include "support/designerparts.h"
#include "tunedialog.h"
#include "tunewalkview.h"

#include <QDoubleSpinBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace gs;

namespace {

/// A small run: `evaluations` walks of two steps in the plain world, varying step length and period only.
void smallRun(TuneDialog& d, int evaluations)
{
    d.findChild<QSpinBox*>(QStringLiteral("steps"))->setValue(2);
    d.findChild<QSpinBox*>(QStringLiteral("robust"))->setValue(1);
    d.findChild<QSpinBox*>(QStringLiteral("evaluations"))->setValue(evaluations);
    auto* table = d.findChild<QTableWidget*>(QStringLiteral("parameters"));
    for (int row = 0; row < table->rowCount(); ++row) {
        const QString path = table->item(row, 0)->data(Qt::UserRole).toString();
        const bool keep = path == QLatin1String("gait.step_length") || path == QLatin1String("gait.period");
        table->item(row, 0)->setCheckState(keep ? Qt::Checked : Qt::Unchecked);
    }
}

QPushButton* button(TuneDialog& d, const char* name) { return d.findChild<QPushButton*>(QLatin1String(name)); }

}  // namespace

class TuneDialogTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void startRunsAndApplyIsOneUndoStep()
    {
        DesignerSession doc;
        TuneDialog d(doc.walk);
        d.show();
        smallRun(d, 9);
        QCOMPARE(d.settings().parameters.size(), size_t(2));
        QVERIFY(!button(d, "apply")->isEnabled());
        QSignalSpy finished(&d, &TuneDialog::runFinished);
        QTest::mouseClick(button(d, "start"), Qt::LeftButton);
        QVERIFY(d.running());
        QVERIFY(!button(d, "start")->isEnabled());
        QVERIFY(button(d, "cancel")->isEnabled());
        QVERIFY(finished.wait(120000));
        QVERIFY(d.result());
        QVERIFY(d.result()->ok());
        QCOMPARE(d.findChild<QProgressBar*>(QStringLiteral("progress"))->value(), 9);
        QVERIFY(d.findChild<TuneWalkView*>(QStringLiteral("bestWalk"))->hasWalk());
        auto* report = d.findChild<QTableWidget*>(QStringLiteral("report"));
        QCOMPARE(report->item(0, 0)->text(), QStringLiteral("verdict"));  // the verdict first
        QCOMPARE(report->item(0, 2)->text(), QStringLiteral("ok"));

        const GaitParameters before = doc.model->project().gait;
        const int steps = doc.model->undoStack()->count();
        QVERIFY(button(d, "apply")->isEnabled());
        QTest::mouseClick(button(d, "apply"), Qt::LeftButton);
        QCOMPARE(doc.model->project().gait, d.result()->tunedGait);
        QCOMPARE(doc.model->undoStack()->count(), steps + 1);
        QVERIFY(!button(d, "apply")->isEnabled());  // it is the project now
        doc.model->undoStack()->undo();
        QCOMPARE(doc.model->project().gait, before);
    }

    void untouchedBoundsAreTheCommandLinesExactly()
    {
        // The boxes show the default ranges rounded to their decimals; a run from the dialog searches the same box
        // as `gaitswarm-cli tune` (the exact defaults), and an edited bound is the value typed.
        DesignerSession doc;
        TuneDialog d(doc.walk);
        const Project& p = doc.model->project();
        const std::vector<TuneParameter> cli = defaultTuneParameters(TuneObjective::Speed, p.robot, p.gait);
        const std::vector<TuneParameter> dialog = d.settings().parameters;
        QCOMPARE(dialog.size(), cli.size());
        bool rounded = false;
        for (const TuneParameter& c : cli) {
            const auto at =
                std::find_if(dialog.begin(), dialog.end(), [&](const TuneParameter& x) { return x.path == c.path; });
            QVERIFY2(at != dialog.end(), qPrintable(c.path));
            QCOMPARE(at->lo, c.lo);  // exactly, not to the box's decimals
            QCOMPARE(at->hi, c.hi);
            for (const double v : {c.lo, c.hi})
                rounded = rounded || std::abs(v * 1000 - std::round(v * 1000)) > 1e-9;
        }
        QVERIFY(rounded);  // some default is finer than the boxes' 3 decimals: the test would see a rounding
        auto* table = d.findChild<QTableWidget*>(QStringLiteral("parameters"));
        int row = 0;
        while (table->item(row, 0)->checkState() != Qt::Checked)
            ++row;
        auto* lo = static_cast<QDoubleSpinBox*>(table->cellWidget(row, 1));
        lo->setValue(lo->value() + lo->singleStep());
        QCOMPARE(d.settings().parameters[0].path, table->item(row, 0)->data(Qt::UserRole).toString());
        QCOMPARE(d.settings().parameters[0].lo, lo->value());
    }

    void cancelKeepsTheBestSoFar()
    {
        DesignerSession doc;
        TuneDialog d(doc.walk);
        d.show();
        smallRun(d, 2000);
        QSignalSpy finished(&d, &TuneDialog::runFinished);
        QTest::mouseClick(button(d, "start"), Qt::LeftButton);
        auto* progress = d.findChild<QProgressBar*>(QStringLiteral("progress"));
        QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 1, 60000);  // the start, then the swarm's first batch
        QTest::mouseClick(button(d, "cancel"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QVERIFY(d.result());
        QVERIFY(d.result()->cancelled);
        QVERIFY(d.result()->evaluations < 2000);
        QVERIFY(d.result()->best.fitness <= d.result()->baseline.fitness);
        QVERIFY(button(d, "start")->isEnabled());
    }

    /// The end of a run reads as its end: the bar full when the run ran to its end (here the swarm's next batch of
    /// 20 no longer fits the budget of 30), the walks judged of those asked for after Cancel; and the best walk's
    /// caption says the report's best.
    void theEndOfARunReadsAsItsEnd()
    {
        DesignerSession doc;
        TuneDialog d(doc.walk);
        d.show();
        auto* progress = d.findChild<QProgressBar*>(QStringLiteral("progress"));
        auto* walk = d.findChild<TuneWalkView*>(QStringLiteral("bestWalk"));
        const auto captionOfTheBest = [&] {
            const TuneResult& r = *d.result();
            return walk->parameters() == r.tunedGait &&
                   walk->caption().startsWith(QStringLiteral("best so far: %1 ").arg(r.best.score, 0, 'g', 4));
        };
        smallRun(d, 30);
        QSignalSpy finished(&d, &TuneDialog::runFinished);
        QTest::mouseClick(button(d, "start"), Qt::LeftButton);
        QVERIFY(finished.wait(120000));
        QVERIFY(!d.result()->cancelled);
        QVERIFY(d.result()->evaluations < 30);  // the swarm ended short of the budget
        QCOMPARE(progress->value(), progress->maximum());
        QTRY_VERIFY(captionOfTheBest());
        // The report's rows and the plot's axis in words, with the unit.
        auto* report = d.findChild<QTableWidget*>(QStringLiteral("report"));
        QStringList rows;
        for (int i = 0; i < report->rowCount(); ++i)
            rows << report->item(i, 0)->text();
        QVERIFY2(rows.contains(QStringLiteral("Step length")) && rows.contains(QStringLiteral("Period")),
                 qPrintable(rows.join(u'|')));
        QCOMPARE(d.findChild<QCustomPlot*>()->yAxis->label(), QStringLiteral("best speed (m/s)"));

        smallRun(d, 2000);
        QTest::mouseClick(button(d, "start"), Qt::LeftButton);
        QCOMPARE(progress->value(), 0);
        QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 1, 60000);
        QTest::mouseClick(button(d, "cancel"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QVERIFY(d.result()->cancelled);
        QCOMPARE(progress->value(), int(d.result()->evaluations));
        QVERIFY2(progress->text().startsWith(QLatin1String("stopped")), qPrintable(progress->text()));
        QTRY_VERIFY_WITH_TIMEOUT(captionOfTheBest(), 30000);
    }

    void aRunOfAnEditedProjectIsNotApplied()
    {
        DesignerSession doc;
        TuneDialog d(doc.walk);
        d.show();
        smallRun(d, 9);
        QTest::mouseClick(button(d, "start"), Qt::LeftButton);
        Project edited = doc.model->project();
        edited.gait.liftHeight = 0.02;  // the user edits the project while it tunes
        doc.model->editProject(edited, QStringLiteral("lift"));
        QTRY_VERIFY_WITH_TIMEOUT(!d.running(), 120000);
        QVERIFY(!d.result());
        QVERIFY(!button(d, "apply")->isEnabled());
        QCOMPARE(doc.model->project().gait.liftHeight, 0.02);
    }
};

QTEST_MAIN(TuneDialogTest)
#include "tst_tunedialog.moc"
