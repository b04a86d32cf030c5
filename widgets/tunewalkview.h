#pragma once
// The tuner's best walk so far, drawn and played in a loop (the tuning dialog): the robot at one frame at a time,
// the floor, and a caption with the walk's score. Click to pause or play.

#include "gait/gaitgenerator.h"

#include <QTimer>
#include <QWidget>

#include <optional>

namespace gs {

class TuneWalkView : public QWidget {
    Q_OBJECT
public:
    explicit TuneWalkView(QWidget* parent = nullptr);
    /// Shows `gait` from its first frame; `caption` under it.
    void setWalk(const Gait& gait, const QString& caption);
    void clear();
    bool hasWalk() const { return m_gait.has_value(); }
    /// The parameters of the walk shown (none: no walk).
    std::optional<GaitParameters> parameters() const;
    const QString& caption() const { return m_caption; }
    void setCaption(const QString& caption);
    int frame() const { return m_frame; }
    bool playing() const { return m_timer.isActive(); }
    void setPlaying(bool on);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;

private:
    void advance();

    std::optional<Gait> m_gait;
    QString m_caption;
    int m_frame = 0;
    QTimer m_timer;
};

}  // namespace gs
