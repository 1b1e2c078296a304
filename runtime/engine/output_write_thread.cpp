#include "runtime/engine/output_write_thread.h"

#include <algorithm>

namespace csl::runtime {

OutputWriteThread::OutputWriteThread(FileWriter& writer)
    : writer_(writer), thread_([this](const std::stop_token& stop) { loop(stop); }) {}

void OutputWriteThread::submit(const std::string& path, Text text) {
  {
    std::lock_guard lock(mutex_);
    if (!error_.empty()) return;
    auto slot = std::find_if(pending_.begin(), pending_.end(),
                             [&](const auto& entry) { return entry.first == path; });
    if (slot != pending_.end()) {
      slot->second = std::move(text);  // latest wins
    } else {
      pending_.emplace_back(path, std::move(text));
    }
  }
  wake_.notify_one();
}

bool OutputWriteThread::flush(std::string& error) {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return pending_.empty() && !writing_; });
  if (error_.empty()) return true;
  error = error_;
  return false;
}

bool OutputWriteThread::check(std::string& error) const {
  std::lock_guard lock(mutex_);
  if (error_.empty()) return true;
  error = error_;
  return false;
}

void OutputWriteThread::loop(const std::stop_token& stop) {
  std::unique_lock lock(mutex_);
  // On stop the wait returns at once while something is pending: the queue is drained
  // before the thread ends.
  while (wake_.wait(lock, stop, [&] { return !pending_.empty(); })) {
    auto [path, text] = std::move(pending_.front());
    pending_.erase(pending_.begin());
    writing_ = true;
    lock.unlock();
    WriteResult result = writer_.write_atomic(path, *text);
    lock.lock();
    writing_ = false;
    if (!result.ok && error_.empty()) {
      error_ = result.error;
      pending_.clear();  // the run ends on the failure: nothing after it is written
    }
    idle_.notify_all();
  }
}

}  // namespace csl::runtime
