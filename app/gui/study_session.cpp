#include "app/gui/study_session.hpp"

namespace wmr::gui {

StudySession::StudySession(QObject* parent) : QObject(parent) {
  timer_.setInterval(33);  // at most 30 redraws a second
  connect(&timer_, &QTimer::timeout, this, &StudySession::flush);
}

StudySession::~StudySession() {
  if (study_) study_->cancel();
  if (worker_.joinable()) worker_.join();
}

bool StudySession::start(study::StudyConfig config, int threads) {
  if (running()) return false;
  study_ = std::make_unique<study::Study>(std::move(config), threads);
  threads_ = study_->threads();
  {
    std::lock_guard lock(mutex_);
    pending_.clear();
    progress_ = study::StudyProgress{0, study_->config().cells(), 0.0, 0.0};
    done_ = false;
    error_.clear();
  }
  study::Study* st = study_.get();
  worker_ = std::thread([this, st] {
    QString error;
    try {
      st->run([this](const study::CellResult& r, const study::StudyProgress& p) {
        std::lock_guard lock(mutex_);
        pending_.push_back(r);
        progress_ = p;
      });
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    std::lock_guard lock(mutex_);
    done_ = true;
    error_ = error;
  });
  timer_.start();
  return true;
}

void StudySession::cancel() {
  if (study_) study_->cancel();
}

void StudySession::flush() {
  std::vector<study::CellResult> cells;
  study::StudyProgress p;
  bool done = false;
  QString error;
  {
    std::lock_guard lock(mutex_);
    cells.swap(pending_);
    p = progress_;
    done = done_;
    error = error_;
  }
  if (!cells.empty()) emit frame(cells, p);
  if (!done) return;
  timer_.stop();
  worker_.join();
  emit finished(study_->cancelled(), error);
}

}  // namespace wmr::gui
