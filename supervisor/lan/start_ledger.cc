#include "supervisor/lan/start_ledger.h"

namespace atc {

bool StartLedger::first(const std::string& requester, std::uint32_t process_key, std::uint64_t run_id,
                        std::uint32_t incarnation) {
  const auto [it, fresh] = seen_.emplace(requester, process_key, run_id, incarnation);
  if (!fresh) {
    ++repeats_;
    return false;
  }
  order_.push_back(it);
  if (order_.size() > capacity_) {
    seen_.erase(order_.front());
    order_.pop_front();
  }
  return true;
}

}  // namespace atc
