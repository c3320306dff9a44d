// Values made once and shared read-only between the episodes (and threads) of one scenario: a
// sweep's first plans (executor/episode.h) and its trained recognizers
// (executor/recognizer_training.h). A cache, never an option: the value under a key is the same
// whether it was made for this episode or taken from the cache.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace cohabit::executor {

/// Thread-safe map from a key to a value made on first demand.
template <typename T>
class SharedCache {
 public:
  /// The value under `key`, made by `make` when it is not there yet (under the cache's lock:
  /// concurrent askers wait for the one value rather than making it twice).
  std::shared_ptr<const T> get(const std::string& key, const std::function<T()>& make) {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = items_[key];
    if (!slot) slot = std::make_shared<const T>(make());
    return slot;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const T>> items_;
};

}  // namespace cohabit::executor
