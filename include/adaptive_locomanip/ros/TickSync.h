#pragma once
// Lockstep input synchronisation: collects one message per input stamped with the same sim time and
// fires once the set is complete. A complete set for the stamp that last fired fires again with
// repeat = true (the sim re-sends tick 0 until the graph is connected; a node then re-publishes its
// cached outputs instead of computing twice). Older stamps are dropped.
#include <cstdint>
#include <functional>
#include <map>
#include <tuple>
#include <utility>

#include <boost/shared_ptr.hpp>

namespace adaptive_locomanip {
namespace ros_nodes {

template <class... Msgs>
class TickSync {
 public:
  using Callback = std::function<void(const boost::shared_ptr<const Msgs>&..., bool repeat)>;
  using Set = std::tuple<boost::shared_ptr<const Msgs>...>;

  explicit TickSync(Callback callback) : callback_(std::move(callback)) {}

  template <std::size_t I>
  void add(const boost::shared_ptr<const std::tuple_element_t<I, std::tuple<Msgs...>>>& msg) {
    const std::int64_t stamp = static_cast<std::int64_t>(msg->header.stamp.toNSec());
    if (stamp < last_fired_) return;
    Set& set = pending_[stamp];
    std::get<I>(set) = msg;
    if (!complete(set, std::index_sequence_for<Msgs...>{})) return;
    const Set ready = set;
    const bool repeat = stamp == last_fired_;
    pending_.erase(pending_.begin(), pending_.upper_bound(stamp));
    last_fired_ = stamp;
    fire(ready, repeat, std::index_sequence_for<Msgs...>{});
  }

 private:
  template <std::size_t... I>
  static bool complete(const Set& set, std::index_sequence<I...>) {
    return (... && static_cast<bool>(std::get<I>(set)));
  }
  template <std::size_t... I>
  void fire(const Set& set, bool repeat, std::index_sequence<I...>) {
    callback_(std::get<I>(set)..., repeat);
  }

  Callback callback_;
  std::map<std::int64_t, Set> pending_;
  std::int64_t last_fired_ = -1;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
