#pragma once
// The replay transport under the view: play/pause, speed x0.25 to x8, a seek slider over the
// whole recording, a frame back and forward, and jumps to the previous and next mark (events,
// faults, resets), and "Take control" to fly on from the moment shown. It drives a
// fdm::record::Player; the window's timer calls refresh().
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;

namespace fdm::record {
class Player;
}

namespace flightsim::window {

class ReplayBar : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayBar(fdm::record::Player& player, QWidget* parent = nullptr);

  /// The slider, the time and the play button follow the player.
  void refresh();

  static constexpr int kSliderSteps = 10000;

 signals:
  /// The user moved the replay's time by hand (the window restarts its plots).
  void moved();
  /// "Take control": fly on live from the replayed moment.
  void take_control();

 private:
  void act(void (*f)(fdm::record::Player&));

  fdm::record::Player& player_;
  QPushButton* play_;
  QComboBox* speed_;
  QSlider* slider_;
  QLabel* time_;
  QLabel* marks_;
};

}  // namespace flightsim::window
