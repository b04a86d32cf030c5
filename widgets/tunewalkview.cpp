#include "tunewalkview.h"

#include "bipedpainter.h"
#include "kinematics/bipedmodel.h"
#include "plotstyle.h"

#include <QPainter>

#include <algorithm>

namespace gs {

TuneWalkView::TuneWalkView(QWidget* parent)
    : QWidget(parent)
{
    setMinimumSize(260, 160);
    setToolTip(tr("The best walk so far, played in a loop: click to pause or play"));
    m_timer.setInterval(33);
    connect(&m_timer, &QTimer::timeout, this, &TuneWalkView::advance);
}

void TuneWalkView::setWalk(const Gait& gait, const QString& caption)
{
    m_gait = gait;
    m_caption = caption;
    m_frame = 0;
    if (!m_timer.isActive())
        m_timer.start();
    update();
}

std::optional<GaitParameters> TuneWalkView::parameters() const
{
    return m_gait ? std::optional(m_gait->parameters) : std::nullopt;
}

void TuneWalkView::setCaption(const QString& caption)
{
    m_caption = caption;
    update();
}

void TuneWalkView::clear()
{
    m_gait.reset();
    m_timer.stop();
    update();
}

void TuneWalkView::setPlaying(bool on)
{
    if (on && m_gait)
        m_timer.start();
    else
        m_timer.stop();
}

void TuneWalkView::advance()
{
    if (!m_gait || m_gait->frames.empty())
        return;
    // Real time: one timer tick is 33 ms of the walk.
    const int step = std::max(1, int(m_gait->parameters.rate * m_timer.interval() / 1000.0 + 0.5));
    m_frame = (m_frame + step) % int(m_gait->frames.size());
    update();
}

void TuneWalkView::mousePressEvent(QMouseEvent*) { setPlaying(!playing()); }

void TuneWalkView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    p.setPen(palette().text().color());
    const int captionHeight = fontMetrics().height() + 6;
    if (!m_gait || m_gait->frames.empty()) {
        p.drawText(rect(), Qt::AlignCenter, tr("The best walk so far is drawn here."));
        return;
    }
    const Gait& g = *m_gait;
    const GaitFrame& f = g.frames[size_t(std::clamp(m_frame, 0, int(g.frames.size()) - 1))];
    const BipedModel model(g.robot.biped, f.stance, {f.stanceX, 0.0});
    const auto pose = model.pose(f.angles);
    // The whole walk's span fits the width; the robot's height fits the height above the caption.
    const double x0 = g.frames.front().stanceX - 0.1 * model.lengthScale();
    const double x1 = g.frames.back().stanceX + 0.1 * model.lengthScale();
    const double tall = 1.3 * model.lengthScale() + g.robot.biped.torso.length;
    const double scale = std::min((width() - 20) / std::max(x1 - x0, 1e-3), (height() - captionHeight - 20) / tall);
    const double groundY = height() - captionHeight - 10;
    const QTransform world = worldToPixels(scale, x0, 0.5 * (width() - scale * (x1 - x0)), groundY);  // centred
    p.setPen(QPen(palette().mid().color(), 1));
    p.drawLine(QPointF(0, groundY), QPointF(width(), groundY));
    paintPose(p, model, pose, world, plotstyle::kLeft, plotstyle::kRight);
    p.setPen(palette().text().color());
    p.drawText(QRect(0, height() - captionHeight, width(), captionHeight), Qt::AlignCenter,
               QStringLiteral("%1   t = %2 s").arg(m_caption).arg(f.time, 0, 'f', 2));
}

}  // namespace gs
