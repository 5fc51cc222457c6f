#include "flightsim/window/replay_bar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>

#include "fdm/record/player.h"
#include "flightsim/window/status_text.h"

namespace flightsim::window {
namespace {

QPushButton* button(const QString& text, const QString& tip, const QString& name, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setToolTip(tip);
  b->setObjectName(name);
  b->setFocusPolicy(Qt::NoFocus);
  return b;
}

}  // namespace

ReplayBar::ReplayBar(fdm::record::Player& player, QWidget* parent) : QWidget(parent), player_(player) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(6, 2, 6, 2);
  auto* previous = button("|◀", "Previous mark (event, fault, reset)", "replay_previous_mark", this);
  auto* back = button("◀|", "One frame back", "replay_step_back", this);
  play_ = button("▶", "Play / pause", "replay_play", this);
  auto* forward = button("|▶", "One frame forward", "replay_step_forward", this);
  auto* next = button("▶|", "Next mark", "replay_next_mark", this);
  speed_ = new QComboBox(this);
  speed_->setObjectName("replay_speed");
  speed_->setFocusPolicy(Qt::NoFocus);
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) speed_->addItem(QString("x%1").arg(s), s);
  speed_->setCurrentIndex(2);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("replay_slider");
  slider_->setRange(0, kSliderSteps);
  slider_->setFocusPolicy(Qt::NoFocus);
  time_ = new QLabel(this);
  marks_ = new QLabel(QString("%1 marks").arg(player.marks().size()), this);
  auto* take = button("Take control", "Fly on from this moment (Ctrl+T)", "replay_take_control", this);
  for (QWidget* w : {static_cast<QWidget*>(previous), static_cast<QWidget*>(back), static_cast<QWidget*>(play_),
                     static_cast<QWidget*>(forward), static_cast<QWidget*>(next), static_cast<QWidget*>(speed_)})
    row->addWidget(w);
  row->addWidget(slider_, 1);
  row->addWidget(time_);
  row->addWidget(marks_);
  row->addWidget(take);

  connect(play_, &QPushButton::clicked, this, [this] { player_.playing() ? player_.pause() : player_.play(); refresh(); });
  connect(back, &QPushButton::clicked, this, [this] { act([](fdm::record::Player& p) { p.step_frames(-1); }); });
  connect(forward, &QPushButton::clicked, this, [this] { act([](fdm::record::Player& p) { p.step_frames(1); }); });
  connect(previous, &QPushButton::clicked, this, [this] { act([](fdm::record::Player& p) { p.jump_to_previous_mark(); }); });
  connect(next, &QPushButton::clicked, this, [this] { act([](fdm::record::Player& p) { p.jump_to_next_mark(); }); });
  connect(take, &QPushButton::clicked, this, [this] { emit take_control(); });
  connect(speed_, &QComboBox::currentIndexChanged, this, [this](int i) { player_.set_speed(speed_->itemData(i).toDouble()); });
  connect(slider_, &QSlider::sliderMoved, this, [this](int v) {
    player_.seek(player_.duration_s() * v / kSliderSteps);
    player_.advance(0.0);  // publish the frame at once
    emit moved();
  });
  refresh();
}

void ReplayBar::act(void (*f)(fdm::record::Player&)) {
  f(player_);
  player_.advance(0.0);
  emit moved();
  refresh();
}

void ReplayBar::refresh() {
  play_->setText(player_.playing() ? "❚❚" : "▶");
  const double d = player_.duration_s();
  if (!slider_->isSliderDown() && d > 0.0)
    slider_->setValue(static_cast<int>(player_.time_s() / d * kSliderSteps + 0.5));
  time_->setText(QString::fromStdString(sim_time_text(player_.time_s()) + " / " + sim_time_text(d)));
}

}  // namespace flightsim::window
