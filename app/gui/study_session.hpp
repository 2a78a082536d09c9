#pragma once
// Runs a parameter study off the GUI thread (a core study::Study on a thread of its own,
// whose pool uses every core) and hands the finished cells to the GUI thread in frames of
// at most 30 per second, so that the map fills in live without flooding the event loop.
// Threads: every member function on the GUI thread; the study's thread hands cells over
// through a locked list that the frame timer pulls.
#include <QObject>
#include <QTimer>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/experiment/study/study.hpp"

namespace wmr::gui {

class StudySession : public QObject {
  Q_OBJECT
 public:
  explicit StudySession(QObject* parent = nullptr);
  ~StudySession() override;  // cancels a running study and waits for it

  // Starts the study (validated by the caller); false while one runs.
  bool start(study::StudyConfig config, int threads = 0);
  void cancel();
  bool running() const { return worker_.joinable(); }
  int threads() const { return threads_; }

 signals:
  // On the GUI thread: the cells finished since the last frame, and where the study is.
  void frame(const std::vector<wmr::study::CellResult>& cells, const wmr::study::StudyProgress& progress);
  // Once all cells ran or the study was cancelled (its finished cells were all framed);
  // `error` is what stopped it otherwise, empty when nothing did.
  void finished(bool cancelled, const QString& error);

 private:
  void flush();

  std::unique_ptr<study::Study> study_;
  std::thread worker_;
  QTimer timer_;
  int threads_ = 0;
  std::mutex mutex_;  // guards the members below
  std::vector<study::CellResult> pending_;
  study::StudyProgress progress_;
  bool done_ = false;
  QString error_;
};

}  // namespace wmr::gui
