#include "app/gui/run_loader.hpp"

#include <QMetaObject>
#include <memory>

namespace wmr::gui {

RunLoader::RunLoader(QObject* parent) : QObject(parent) {}

RunLoader::~RunLoader() {
  cancel_ = true;
  join();
}

void RunLoader::join() {
  if (worker_.joinable()) worker_.join();
}

void RunLoader::start(const QStringList& paths, Done done) {
  cancel();
  cancel_ = false;
  busy_ = true;
  const int generation = ++generation_;
  worker_ = std::thread([this, paths, generation, done = std::move(done)]() mutable {
    auto result = std::make_shared<Result>();
    int reported = -1;
    const CsvProgress report = [this, generation, &reported](std::uint64_t read, std::uint64_t total) {
      const int permille = total > 0 ? int(std::min<std::uint64_t>(1000, read * 1000 / total)) : 0;
      if (permille != reported) {
        reported = permille;
        // Queued to the GUI thread; dropped if this object is gone by then.
        QMetaObject::invokeMethod(
            this, [this, generation, permille] { if (generation == generation_) emit this->progress(permille); },
            Qt::QueuedConnection);
      }
      return !cancel_.load();
    };
    try {
      result->runs = readRunFiles(paths, report);
    } catch (const CsvLogCancelled&) {
      return;
    } catch (const std::exception& e) {
      result->error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, generation, result, done = std::move(done)] {
          if (generation != generation_) return;
          join();
          busy_ = false;
          done(std::move(*result));
        },
        Qt::QueuedConnection);
  });
}

void RunLoader::cancel() {
  cancel_ = true;
  join();
  if (busy_) ++generation_;
  busy_ = false;
}

}  // namespace wmr::gui
