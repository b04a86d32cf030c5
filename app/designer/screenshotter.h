#pragma once
// `gaitswarm --screenshot`: waits for what the picture is to show, stage by stage, on the controllers' own signals
// (no polling, no sleeps): the first solve and walk, then the stepped swarm's iterations, then the physics run;
// then the frame, one turn of the event loop for the widgets to lay out and replot, the view fitted, and the window
// (or the view alone) grabbed and written. Each stage has a time limit; a stage that overruns fails, naming it.

#include "designeroptions.h"

#include <QObject>
#include <QTimer>

namespace gs {

class MainWindow;

class Screenshotter : public QObject {
    Q_OBJECT
public:
    Screenshotter(MainWindow* window, const DesignerOptions& options, QObject* parent = nullptr);
    /// Shows the window at the options' size and begins waiting; finished() follows.
    void start();

Q_SIGNALS:
    /// 0 when the PNG is written (a line on stdout says so), 2 on failure (the reason on stderr).
    void finished(int exitCode);

private:
    enum class Stage { FirstResult, Swarm, Physics, Render, Done };
    void enter(Stage stage);
    /// Checks whether the stage in progress is done, and moves on when it is; called on every signal it waits on.
    void advance();
    bool firstResultReady() const;
    void render();
    void fail(const QString& why);

    MainWindow* m_window;
    DesignerOptions m_options;
    Stage m_stage = Stage::FirstResult;
    size_t m_stepsAsked = 0;  ///< the stepped swarm's snapshots seen when the last step was asked for
    QTimer m_limit;
};

}  // namespace gs
