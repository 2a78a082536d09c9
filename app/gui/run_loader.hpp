#pragma once
// Run logs read on a worker thread, so that a log of a million rows does not freeze the
// window: the worker reads through core's reader (readCsvLog), which reports its progress
// and stops when asked; the result comes back on the GUI thread. One reading at a time.
#include <QObject>
#include <QStringList>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

#include "app/gui/run_files.hpp"

namespace wmr::gui {

class RunLoader : public QObject {
  Q_OBJECT
 public:
  struct Result {
    std::vector<OpenedRun> runs;
    QString error;  // the reader's message when the files could not be read
  };
  using Done = std::function<void(Result)>;

  explicit RunLoader(QObject* parent = nullptr);
  ~RunLoader() override;  // cancels a reading and waits for the worker

  // Reads `paths` on the worker; `done` is called on this object's thread, unless the
  // reading is cancelled first.
  void start(const QStringList& paths, Done done);
  // Stops the reading; `done` is not called. Returns once the worker has ended.
  void cancel();
  bool busy() const { return busy_; }

 signals:
  void progress(int permille);  // of the files' bytes, 0 to 1000

 private:
  void join();
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  bool busy_ = false;
  int generation_ = 0;  // a result of a cancelled reading is not delivered
};

}  // namespace wmr::gui
