#pragma once
// Solve ▸ Tune the walk…: the tuner (core/tune) on the open project, in its own job lane (TuneJobs). The objective,
// the fields to vary (ticked, with their ranges), robustness and budget; while it runs, a progress bar, the best
// score against the walks judged, and the best walk so far drawn and played; Cancel keeps the best so far; Apply
// changes the project in one undo step, regenerates the walk and runs it in physics. A run belongs to the project
// revision it started from: after an edit of the project its result can no longer be applied.

#include "jobs/gaitjobs.h"
#include "jobs/tunejobs.h"

#include <QDialog>

#include <optional>

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace gs {

class ProjectModel;
class WalkController;
class TuneWalkView;

class TuneDialog : public QDialog {
    Q_OBJECT
public:
    /// Tunes the walk of `walk`'s project; Apply edits it through its model and tries the result in physics.
    explicit TuneDialog(WalkController* walk, QWidget* parent = nullptr);
    ~TuneDialog() override;

    /// The settings the widgets say (the fields ticked in the table, with their ranges).
    TuneSettings settings() const;
    bool running() const;
    const std::optional<TuneResult>& result() const { return m_result; }
    TuneJobs& jobs() { return m_jobs; }

    void start();
    /// Stops the run and keeps the best so far (the Cancel button).
    void stopRun();
    /// The tuned gait into the project, one undo step; the walk regenerates and is simulated.
    void apply();

Q_SIGNALS:
    void runFinished();

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void buildForm();
    QWidget* buildSettings();  ///< what to tune: the objective, the budget, the parameters and their ranges
    QWidget* buildResults();   ///< the progress, the best score's plot, the best walk, the report
    QWidget* buildButtons();
    void fillParameters();
    void onProgress(const JobTicket& t, const TuneProgress& p);
    void onBestWalk(const JobTicket& t, const Gait& gait, double score, bool feasible);
    void onFinished(const JobTicket& t, const TuneOutcome& o);
    /// The progress bar at the run's end: full when it ran to its end, the share judged when stopped.
    void showEnd(const TuneResult& r);
    /// The walk view shows the result's best walk, with the report's score (generated in its own lane when the
    /// run ended before that walk was drawn).
    void showBestWalk(const TuneResult& r);
    void fillReport(const TuneResult& r);
    void updateButtons();
    /// Whether a report of ticket `t` belongs to the project as it is now.
    bool current(const JobTicket& t) const;

    ProjectModel* m_model;
    WalkController* m_walkController;
    TuneJobs m_jobs;
    GaitJobs m_finalWalk;       ///< the result's best walk, when the run ended before it was drawn
    quint64 m_startedFrom = 0;  ///< the project revision the run (or the shown result) came from
    std::optional<TuneResult> m_result;
    QComboBox* m_objective = nullptr;
    QSpinBox *m_steps = nullptr, *m_robust = nullptr, *m_evaluations = nullptr, *m_threads = nullptr, *m_seed = nullptr;
    QDoubleSpinBox* m_timeBudget = nullptr;
    QTableWidget* m_parameters = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QCustomPlot* m_plot = nullptr;
    TuneWalkView* m_walk = nullptr;
    QTableWidget* m_report = nullptr;
    QPushButton *m_start = nullptr, *m_cancel = nullptr, *m_apply = nullptr;
};

}  // namespace gs
